// The text of Json::dump(indent) (indent >= 0), byte for byte: the same
// indentation, key order, string escapes and numbers (nlohmann's shortest
// round-trip digits, Grisu2, laid out as "0.25", "12.0", "1.5e-07", "2e+20";
// NaN and infinities as null), appended straight to one string. nlohmann's
// serializer writes through an output adapter, one virtual call per token or
// character; this writer appends whole pieces (the layout costs 4.1 M instead
// of 4.8 M instructions for a 334 KB result; the digits, 7.3 M, are the same).
// Written to a file, the text never exists whole: a 334 KB result built as one
// string touches twice its size in fresh pages as the string grows.
//
// Thread safety: pure functions of their arguments.
#pragma once

#include <iosfwd>
#include <string>

#include <yieldtrack/io/json_util.h>

namespace yieldtrack::io {

std::string json_text(const Json& json, int indent = 2);

// Writes json_text(json, indent) and a newline to `stream`, in pieces of about
// 32 KiB: a document of any size costs the memory of one piece.
// `arrays`: placeholders written with the numbers of their vectors (json_util.h).
void write_json_text(std::ostream& stream, const Json& json, int indent = 2,
                     const NumberArrays& arrays = {});

// Appends the JSON text of the double x, as Json(x).dump() writes it.
void append_json_number(std::string& out, double x);

}  // namespace yieldtrack::io
