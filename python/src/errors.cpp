// python/src/errors.cpp — the library's error kinds (core/error.hpp) as the
// package's exceptions (python/tbeam/errors.py): InputError (a ValueError,
// with .key: the field exit 2 names), CannotJudge (a NumericalError),
// NumericalError (a RuntimeError), IoError (an OSError, with .filename).
#include <string>

#include "bindings.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::python {
namespace {

/// Raises tbeam.errors.<name>(message, detail) as the pending Python error.
void raise(const char* name, const char* message, const std::string& detail) {
  const py::object cls = py::module_::import("tbeam.errors").attr(name);
  const py::object error = detail.empty() ? cls(message) : cls(message, detail);
  PyErr_SetObject(cls.ptr(), error.ptr());
}

}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise("InputError", e.what(), e.field());
    } catch (const CannotJudge& e) {
      raise("CannotJudge", e.what(), "");
    } catch (const NumericalError& e) {
      raise("NumericalError", e.what(), "");
    } catch (const IoError& e) {
      raise("IoError", e.what(), e.path());
    }
  });
}

}  // namespace tbeam::python
