// tbeam/core/error.hpp — the two error kinds every module throws.
//
//  * InputError: a user-supplied value is missing, of the wrong type or out of
//    range. It names the field (e.g. "load.v") and its allowed range; the CLI
//    maps it to exit code 2.
//  * NumericalError: the mathematics has no (unique) answer at the requested
//    point — a singular stiffness matrix at a critical speed, an integrator that
//    gave up, confluent roots that cannot be resolved. It carries context
//    (speed, frequency, what failed) and is never replaced by a silent NaN.
#pragma once

#include <stdexcept>
#include <string>

namespace tbeam {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tbeam
