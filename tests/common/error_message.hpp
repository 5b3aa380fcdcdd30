#pragma once
// The message of the marops Error that f throws, or "no error" when it throws none. Given a category, an error of
// another category fails the test.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "marops/core/error.hpp"

namespace marops::test_support {

template <class F>
std::string error_message(F&& f, std::optional<ErrorCategory> category = std::nullopt) {
  try {
    f();
  } catch (const Error& e) {
    if (category) {
      EXPECT_EQ(e.category(), *category) << e.what();
    }
    return e.what();
  }
  return "no error";
}

}  // namespace marops::test_support
