// The mechanism of the `slow` variants (verification/slow_mode.hpp): one body defined in a suite and in its
// *Slow twin, and slowRun() true in the twin only. Against the suite name gtest reports, spelled out.
#include "slow_mode.hpp"

#include <gtest/gtest.h>

#include <string>

namespace demsph::verification {
namespace {

std::string suiteName() {
  return ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
}

DEMSPH_TEST_AND_SLOW(SlowMode, IsOnInTheSlowSuiteOnly) {
  const std::string suite = suiteName();
  EXPECT_TRUE(suite == "SlowMode" || suite == "SlowModeSlow") << suite;
  EXPECT_EQ(slowRun(), suite == "SlowModeSlow") << suite;
}

template <class T>
class TypedSlowMode : public ::testing::Test {};
template <class T>
class TypedSlowModeSlow : public ::testing::Test {};
using DefaultTypes = ::testing::Types<int>;
using SlowTypes = ::testing::Types<int, double>;
TYPED_TEST_SUITE(TypedSlowMode, DefaultTypes);
TYPED_TEST_SUITE(TypedSlowModeSlow, SlowTypes);

// A typed suite's name carries its type's index after a '/': TypedSlowModeSlow/0, TypedSlowModeSlow/1.
DEMSPH_TYPED_TEST_AND_SLOW(TypedSlowMode, IsOnInTheSlowSuiteOnly) {
  const std::string suite = suiteName();
  EXPECT_EQ(slowRun(), suite.rfind("TypedSlowModeSlow/", 0) == 0) << suite;
  EXPECT_TRUE(suite.rfind("TypedSlowMode/", 0) == 0 || suite.rfind("TypedSlowModeSlow/", 0) == 0) << suite;
}

}  // namespace
}  // namespace demsph::verification
