// The `slow` variants of the tests. A statement that has a longer version (more samples, finer resolutions,
// longer runs) is defined twice from one body: in its suite Name and in NameSlow (for a typed suite,
// NameSlow/<type>), and the body asks slowRun() which one it is. demsph_add_test
// (verification/CMakeLists.txt) gives every test of a suite whose name ends in "Slow" the label `slow`
// instead of `default`, so one executable holds both and each source is compiled once. Run the slow ones of
// an executable by hand with
// --gtest_filter='*Slow*'.
#pragma once

#include <gtest/gtest.h>

#include <string_view>

namespace demsph::verification {

/// Whether the running test belongs to a `slow` suite: its suite name, up to a typed suite's '/', ends in
/// "Slow". False outside a test body.
inline bool slowRun() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info == nullptr) return false;
  std::string_view suite = info->test_suite_name();
  suite = suite.substr(0, suite.find('/'));
  return suite.ends_with("Slow");
}

}  // namespace demsph::verification

// The shared body is a static member of a class derived from ::testing::Test, so that it can use the test's
// static helpers unqualified (RecordProperty, HasFailure, ...), as a TEST body does.

/// TEST(Suite, Name) and TEST(Suite##Slow, Name) with the body that follows the macro; in it,
/// demsph::verification::slowRun() says which of the two runs.
#define DEMSPH_TEST_AND_SLOW(Suite, Name)          \
  struct Suite##_##Name##_Body : ::testing::Test { \
    static void run();                             \
    void TestBody() override {}                    \
  };                                               \
  TEST(Suite, Name) {                              \
    Suite##_##Name##_Body::run();                  \
  }                                                \
  TEST(Suite##Slow, Name) {                        \
    Suite##_##Name##_Body::run();                  \
  }                                                \
  void Suite##_##Name##_Body::run()

/// TYPED_TEST(Suite, Name) and TYPED_TEST(Suite##Slow, Name) with the body that follows the macro, a function
/// template of TypeParam. Both typed suites must be declared (TYPED_TEST_SUITE), each with its list of types:
/// the slow list may be longer.
#define DEMSPH_TYPED_TEST_AND_SLOW(Suite, Name)       \
  struct Suite##_##Name##_Body : ::testing::Test {    \
    template <class TypeParam>                        \
    static void run();                                \
    void TestBody() override {}                       \
  };                                                  \
  TYPED_TEST(Suite, Name) {                           \
    Suite##_##Name##_Body::template run<TypeParam>(); \
  }                                                   \
  TYPED_TEST(Suite##Slow, Name) {                     \
    Suite##_##Name##_Body::template run<TypeParam>(); \
  }                                                   \
  template <class TypeParam>                          \
  void Suite##_##Name##_Body::run()
