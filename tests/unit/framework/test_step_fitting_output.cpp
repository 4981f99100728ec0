// The step a case takes is the requested one unless it does not fit a whole number of times
// into the output interval (framework/run/case_runner.h stepFittingOutput); the summary
// states the step taken.
#include "framework/run/case_runner.h"

#include <gtest/gtest.h>

using trackbed::stepFittingOutput;

// Steps are compared to 1e-15 s: a few ulp of 2.5e-4 s, far below any physical step change.
constexpr double kTol = 1e-15;

TEST(StepFittingOutput, AStepThatDividesTheIntervalIsKept) {
    // Default: 2.5e-4 s step, 2000 Hz output (1/2000 is not exact in binary).
    EXPECT_EQ(stepFittingOutput(2.5e-4, 1.0 / 2000), 2.5e-4);
    EXPECT_EQ(stepFittingOutput(1e-4, 1.0 / 1000), 1e-4);
    EXPECT_EQ(stepFittingOutput(1e-3, 1.0 / 1000), 1e-3);
}

TEST(StepFittingOutput, AStepThatDoesNotFitIsShortenedToAnEqualDivision) {
    EXPECT_NEAR(stepFittingOutput(3e-4, 5e-4), 2.5e-4, kTol);   // 2 steps per output
    EXPECT_NEAR(stepFittingOutput(2e-4, 5e-4), 5e-4 / 3, kTol); // 3 steps per output
}

TEST(StepFittingOutput, AStepLongerThanTheIntervalBecomesTheInterval) {
    // The time-step fault test asks for 5e-3 s with 100 Hz output: 5e-3 fits twice.
    EXPECT_EQ(stepFittingOutput(5e-3, 1.0 / 100), 5e-3);
    EXPECT_NEAR(stepFittingOutput(5e-3, 1.0 / 2000), 5e-4, kTol);
}
