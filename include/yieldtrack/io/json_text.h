// The text of Json::dump(indent) (indent >= 0) in its layout: the same
// indentation, key order, string escapes and number layout ("0.25", "12.0",
// "1.5e-07", "2e+20"; NaN and infinities as null), appended straight to one
// string. The digits of a double are the shortest that read back to it
// (std::to_chars): nlohmann's Grisu2 is shortest for all but about one
// double in 2000, where it writes one digit more; both read back to the same
// double, so the values of a document are the same bit for bit, and its text
// is dump()'s wherever the two digit strings agree. nlohmann's serializer
// writes through an output adapter, one virtual call per token or character;
// this writer appends whole pieces. Written to a file, the text never exists
// whole.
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

// Appends the JSON text of the double x (shortest digits, dump()'s layout).
void append_json_number(std::string& out, double x);

}  // namespace yieldtrack::io
