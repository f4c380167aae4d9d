// The InputError a call throws (a test failure when it throws none), for
// checking its field, value and rule.
#pragma once

#include <gtest/gtest.h>

#include <yieldtrack/model/errors.h>

namespace yieldtrack::testing {

template <class F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "");
}

}  // namespace yieldtrack::testing
