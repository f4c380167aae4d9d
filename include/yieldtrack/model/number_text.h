// Numbers in messages: `digits` significant digits (printf %g), so that a
// message says "0.7134" rather than "0.71342877316263".
//
// Thread safety: a pure function; safe to call from any thread.
#pragma once

#include <cstdio>
#include <string>

namespace yieldtrack {

inline std::string significant(double value, int digits = 6) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

}  // namespace yieldtrack
