#pragma once
/// @file Expectations the tests share beyond gtest's own.
#include <gtest/gtest.h>

#include <string>

/// `text` contains `part` (printing `text` when it does not).
#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)
