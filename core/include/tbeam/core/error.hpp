// tbeam/core/error.hpp — the three error kinds every module throws.
//
//  * InputError: a user-supplied value is missing, of the wrong type or out of
//    range. It names the field (e.g. "load.v") and its allowed range; the CLI
//    maps it to exit code 2.
//  * NumericalError: the mathematics has no (unique) answer at the requested
//    point — a singular stiffness matrix at a critical speed, an integrator that
//    gave up, confluent roots that cannot be resolved. It carries context
//    (speed, frequency, what failed) and is never replaced by a silent NaN.
//    The CLI maps it to exit code 3.
//  * CannotJudge (a NumericalError): the input is well formed but holds too
//    little to judge — another code's file shorter than one load period, too
//    few samples to show it is steady. Exit code 3, verdict cannot_judge.
//  * IoError: reading or writing a file or a stream failed (disk full, a
//    closed standard output, a file-size limit). It names the path the user
//    gave, never a temporary file; the CLI maps it to exit code 4.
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

class CannotJudge : public NumericalError {
 public:
  explicit CannotJudge(const std::string& message) : NumericalError(message) {}
};

class IoError : public std::runtime_error {
 public:
  IoError(std::string path, const std::string& message)
      : std::runtime_error(path + ": " + message), path_(std::move(path)) {}
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

}  // namespace tbeam
