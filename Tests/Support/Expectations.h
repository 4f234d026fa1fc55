#pragma once
/// @file Expectations the tests share beyond gtest's own.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include "Core/Common/Error.h"

/// `text` contains `part` (printing `text` when it does not).
#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

namespace spacetime::test {

/// `item` is one of `list`.
inline bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

/// The message of the Error `f` throws ("" and a test failure if it throws none).
template <class F>
std::string errorMessage(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a spacetime::Error, got: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected a spacetime::Error, nothing was thrown";
  return "";
}

}  // namespace spacetime::test
