// The ranges of bounded inputs (planner/value_range.h): what they accept and what they say, against
// hand-written expectations.
#include <gtest/gtest.h>

#include "planner/value_range.h"

namespace srsplan::planner {
namespace {

TEST(ValueRange, ChecksBothEndsAndSaysWhichWithTheValueAsWritten) {
  EXPECT_FALSE(kSizeRange.Check(0.5, "0.5"));
  EXPECT_FALSE(kSizeRange.Check(100.0, "100"));
  EXPECT_EQ(kSizeRange.Check(0.0, "0").value_or("(accepted)"), "expected a positive number, got 0");
  EXPECT_EQ(kSizeRange.Check(-0.1, "-0.1").value_or("(accepted)"), "expected a positive number, got -0.1");
  EXPECT_EQ(kSizeRange.Check(1e308, "1e308").value_or("(accepted)"), "expected at most 100 m, got 1e308");
  EXPECT_FALSE(kLengthRange.Check(0.0, "0"));
  EXPECT_EQ(kLengthRange.Check(-1e-9, "-1e-9").value_or("(accepted)"), "expected a non-negative number, got -1e-9");
  EXPECT_EQ(kPositionRange.Check(-1e308, "-1e308").value_or("(accepted)"), "expected at least -100 m, got -1e308");
  EXPECT_EQ(kMotionStepRange.Check(1e-9, "1e-9").value_or("(accepted)"), "expected at least 0.0001 rad, got 1e-9");
  EXPECT_EQ(kTracIkTimeoutMsRange.Check(9.2e18, "9223372036854775808").value_or("(accepted)"), "expected at most 600000 ms, got 9223372036854775808");
}

TEST(ValueRange, ParsesOnlyFiniteNumbersAndWholeNumbersForCounts) {
  EXPECT_EQ(kPlanTimeLimitRange.Parse("2.5").value.value_or(-1.0), 2.5);
  EXPECT_EQ(kPlanTimeLimitRange.Parse("nan").error, "expected a positive number, got nan");
  EXPECT_EQ(kPlanTimeLimitRange.Parse("inf").error, "expected a positive number, got inf");
  EXPECT_EQ(kPlanTimeLimitRange.Parse("1e400").error, "expected a positive number, got 1e400");
  EXPECT_EQ(kPlanTimeLimitRange.Parse("10s").error, "expected a positive number, got 10s");
  EXPECT_EQ(kPlanTimeLimitRange.Parse("-1").error, "expected a positive number, got -1");
  EXPECT_EQ(kPlanTimeLimitRange.Parse("4000").error, "expected at most 3600 s, got 4000");
  EXPECT_EQ(kSelfCollisionSamplesRange.Parse("0").value.value_or(-1.0), 0.0);
  EXPECT_EQ(kSelfCollisionSamplesRange.Parse("1.5").error, "expected a non-negative integer, got 1.5");
  EXPECT_EQ(kSelfCollisionSamplesRange.Parse("10000000").error, "expected at most 1000000, got 10000000");
  EXPECT_EQ(kSelfCollisionSamplesRange.Parse("99999999999999999999").error, "expected at most 1000000, got 99999999999999999999");
  EXPECT_EQ(kPlanIterationsRange.Parse("0").error, "expected a positive integer, got 0");
  EXPECT_EQ(kPlanIterationsRange.Parse("-5").error, "expected a positive integer, got -5");
  // A count checked as a number (bench clearance's counts are) must be whole too.
  EXPECT_EQ(kPlanIterationsRange.Check(1.5, "1.5").value_or("(accepted)"), "expected a positive integer, got 1.5");
  EXPECT_FALSE(kPlanIterationsRange.Check(2.0, "2"));
}

TEST(ValueRange, TextIsTheIntervalWithItsUnit) {
  EXPECT_EQ(kSizeRange.Text(), "(0, 100] m");
  EXPECT_EQ(kPositionRange.Text(), "[-100, 100] m");
  EXPECT_EQ(kSelfCollisionSamplesRange.Text(), "[0, 1000000]");
  EXPECT_EQ(kPlanIterationsRange.Text(), "[1, 1000000000]");
}

}  // namespace
}  // namespace srsplan::planner
