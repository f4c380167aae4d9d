// The library's validate(...) names a bad field as its key ("max_iterations",
// "tuning.l1_range"); a command reports it as the option the user typed
// ("--max-iterations", "--l1-range"). Stateless: safe from any thread.
#pragma once

#include <algorithm>
#include <string>

#include <yieldtrack/model/errors.h>

namespace yieldtrack::cli {

// "tuning.l1_range" -> "--l1-range" (prefix "tuning." dropped); "M" stays "--M".
inline std::string option_name(std::string field, const std::string& prefix = "") {
  if (!prefix.empty() && field.rfind(prefix, 0) == 0) field = field.substr(prefix.size());
  std::replace(field.begin(), field.end(), '_', '-');
  return "--" + field;
}

// Runs `validate` (a library rule check); its InputError names the option.
template <class Validate>
void validate_as_options(Validate&& validate, const std::string& prefix = "") {
  try {
    validate();
  } catch (const InputError& e) {
    throw InputError(option_name(e.field(), prefix), e.value(), e.rule());
  }
}

}  // namespace yieldtrack::cli
