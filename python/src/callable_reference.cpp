#include "callable_reference.h"

#include "documents.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/sampled_reference.h>

namespace yieldtrack::python {
namespace {

const CallableInput* find(const std::vector<CallableInput>& callables, const std::string& path) {
  for (const CallableInput& c : callables)
    if (c.path == path) return &c;
  return nullptr;
}

}  // namespace

bool is_reference_callable(const std::string& callable_path, const std::string& path) {
  return callable_path == path + ".y" || callable_path == path + ".derivative";
}

void reference_placeholders(io::Json& json, const std::string& path,
                            const std::vector<CallableInput>& callables) {
  if (!json.is_object()) return;
  const bool y = find(callables, path + ".y") != nullptr;
  const bool dy = find(callables, path + ".derivative") != nullptr;
  if (y && !dy && json.contains("derivative")) {
    throw InputError(path + ".derivative", json["derivative"].dump(),
                     "with a callable y, give the derivative as a callable or leave it out (it "
                     "is then the derivative of y's interpolant)");
  }
  if (y || dy) json["derivative"] = "0";
}

void substitute_reference(const std::vector<CallableInput>& callables, const std::string& path,
                          ReferencePtr& reference, double end) {
  const CallableInput* y = find(callables, path + ".y");
  const CallableInput* dy = find(callables, path + ".derivative");
  if (!y && !dy) return;
  if (!y) {
    throw InputError(path + ".derivative", "<callable>",
                     "a callable derivative needs a callable y (or give both as formulas)");
  }
  SampledReferenceOptions o;
  o.tail = reference->tail();
  o.end = end;
  o.field = path;
  o.description =
      "python:" +
      py::str(py::getattr(y->function, "__name__", py::str("callable"))).cast<std::string>();
  reference = sampled_reference(
      python_sampler(y->function, path + ".y"),
      dy ? python_sampler(dy->function, path + ".derivative") : VectorisedSampler{}, o);
}

}  // namespace yieldtrack::python
