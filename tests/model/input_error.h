// The InputError a call throws (a test failure when it throws none), for
// checking its field, value and rule; or only the field it names.
#pragma once

#include <gtest/gtest.h>

#include <string>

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

// The field named by the InputError a call throws, or "no error".
template <class F>
std::string error_field_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "no error";
}

}  // namespace yieldtrack::testing
