// Errors that yieldtrack reports to its users.
//
// InputError: the user's input breaks a rule (a malformed file, an unknown
// key, a formula that does not parse, a failed assumption such as A1 or B1).
// It names the field (a JSON path such as "model.birth_kernel" where one
// exists), the offending value and the rule. The CLI exits with code 2.
//
// NumericalError: a computation that should have worked did not (a root
// finder that did not converge, a non-finite intermediate). The CLI exits
// with code 1.
//
// Thread safety: the exception types are values like std::runtime_error; format_number keeps no
// state.
#pragma once

#include <stdexcept>
#include <string>

namespace yieldtrack {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string value, std::string rule)
      : std::runtime_error(compose(field, value, rule)),
        field_(std::move(field)),
        value_(std::move(value)),
        rule_(std::move(rule)) {}

  const std::string& field() const { return field_; }  // JSON path or option name
  const std::string& value() const { return value_; }  // the offending value, as text
  const std::string& rule() const { return rule_; }    // what the value should satisfy

  // The same error, with `prefix` put in front of the field path
  // (for example "plant_model" + "birth_kernel" -> "plant_model.birth_kernel").
  InputError within(const std::string& prefix) const {
    return InputError(field_.empty() ? prefix : prefix + "." + field_, value_, rule_);
  }

 private:
  static std::string compose(const std::string& field, const std::string& value,
                             const std::string& rule) {
    std::string message = field.empty() ? std::string("input") : field;
    if (!value.empty()) message += " = " + value;
    message += ": " + rule;
    return message;
  }

  std::string field_;
  std::string value_;
  std::string rule_;
};

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Formats a double for messages: shortest form that round-trips, "nan"/"inf" spelled out.
std::string format_number(double value);

}  // namespace yieldtrack
