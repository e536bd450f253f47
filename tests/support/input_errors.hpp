// tests/support/input_errors.hpp — what the tests ask of a refusal: which
// field an InputError names.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "tbeam/core/error.hpp"

namespace tbeam::test {

/// The field the InputError thrown by `f` names; "" when `f` throws none.
inline std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

/// `f` must throw InputError naming `field`.
template <class F>
void expect_input_error(F&& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field);
  }
}

}  // namespace tbeam::test
