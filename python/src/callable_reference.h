// A formula reference ({"type": "formula", "y": ..., "derivative": ...}) whose
// y, and optionally its derivative, are Python callables of a numpy array of
// times: sampled once, with the GIL held, into model/sampled_reference.h.
// Thread-safety: these functions call Python: call them with the GIL held.
#pragma once

#include <string>
#include <vector>

#include "convert.h"
#include <yieldtrack/model/reference.h>

namespace yieldtrack::python {

// The placeholders the reader sees at the reference object `json` (JSON path
// `path`): "1" for a callable y, "0" for a callable or missing derivative.
void reference_placeholders(io::Json& json, const std::string& path,
                            const std::vector<CallableInput>& callables);

// Whether the callable at `callable_path` belongs to the reference at `path`.
bool is_reference_callable(const std::string& callable_path, const std::string& path);

// Replaces the parsed `reference` (its tail kept) by the sampled callables, if any;
// `end` is the horizon an unbounded tail must cover.
void substitute_reference(const std::vector<CallableInput>& callables, const std::string& path,
                          ReferencePtr& reference, double end);

}  // namespace yieldtrack::python
