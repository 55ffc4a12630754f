#pragma once
// The float/double typed-test suites every core test file uses.

#include <gtest/gtest.h>

namespace qv::test {
using FloatingTypes = ::testing::Types<float, double>;
}  // namespace qv::test

// Declares a typed test fixture `Suite` run for float and double.
#define QV_FLOATING_TEST_SUITE(Suite)          \
  template <class T>                           \
  class Suite : public ::testing::Test {};     \
  TYPED_TEST_SUITE(Suite, ::qv::test::FloatingTypes)
