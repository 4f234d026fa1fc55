// CvodesIntegrator: CVODES behind one object that owns its SUNDIALS handles.
#include "Core/Verification/CvodesIntegrator.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace spacetime {
namespace {

/// y'' = -y as a first-order system: y = (cos t, -sin t) from (1, 0).
int oscillator(double, const double* y, double* ydot) {
  ydot[0] = y[1];
  ydot[1] = -y[0];
  return 0;
}

TEST(CvodesIntegrator, IntegratesAnOscillatorToItsTolerance) {
  for (bool adams : {false, true}) {
    SCOPED_TRACE(adams ? "adams" : "bdf");
    CvodesIntegrator::Settings settings;
    settings.adams = adams;
    settings.maxNumSteps = 20000;
    CvodesIntegrator cv(settings, oscillator, 0, Eigen::Vector2d(1, 0));
    double reached = 0;
    ASSERT_GE(cv.advance(2, 2, reached), 0) << cv.lastMessage();
    EXPECT_DOUBLE_EQ(reached, 2);
    EXPECT_NEAR(cv.state()[0], std::cos(2.0), 1e-6);
    EXPECT_NEAR(cv.state()[1], -std::sin(2.0), 1e-6);
    IntegratorStatistics statistics;
    cv.addStatisticsTo(statistics);
    EXPECT_GT(statistics.steps, 0);
    EXPECT_GE(statistics.rhsEvaluations, statistics.steps);
  }
}

TEST(CvodesIntegrator, NeverStepsPastTheStopTimeAndRestartsFromAGivenState) {
  double latest = 0;
  auto watched = [&latest](double t, const double* y, double* ydot) {
    latest = std::max(latest, t);
    return oscillator(t, y, ydot);
  };
  CvodesIntegrator::Settings settings;
  settings.maxNumSteps = 20000;
  CvodesIntegrator cv(settings, watched, 0, Eigen::Vector2d(1, 0));
  double reached = 0;
  ASSERT_GE(cv.advance(0.5, 0.5, reached), 0);
  EXPECT_LE(latest, 0.5);  // the forcing was never sampled beyond the breakpoint
  cv.restart(0.5, Eigen::Vector2d(std::cos(0.5), -std::sin(0.5)));
  ASSERT_GE(cv.advance(1, 1, reached), 0);
  EXPECT_NEAR(cv.state()[0], std::cos(1.0), 1e-6);
}

TEST(CvodesIntegrator, AFailingRightHandSideIsANegativeFlagNotAnException) {
  auto failing = [](double t, const double* y, double* ydot) {
    if (t > 0.25) return -1;
    return oscillator(t, y, ydot);
  };
  CvodesIntegrator cv(CvodesIntegrator::Settings{}, failing, 0, Eigen::Vector2d(1, 0));
  double reached = 0;
  EXPECT_LT(cv.advance(1, 1, reached), 0);
  EXPECT_LT(reached, 1);
}

}  // namespace
}  // namespace spacetime
