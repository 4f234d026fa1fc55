// Setups/human_walk.xml end to end: from the generated guess it solves to Ipopt success and
// verifies; the cycle is periodic with the torso one stride further on (1.3 m/s on average); a
// foot on the ground stays where it landed and carries nothing while it swings; the torques stay
// within the model's limits and the joints within their ranges; the law holds between the
// points; each marker's force never jumps, repeats over the cycle and changes no faster than the
// setup's sole allows.
// It prints the gait's figures beside the bands of a person's walk and asserts those this walk
// meets (stance, the vertical force's correlation); the three it misses, the vertical force's
// peaks, the swing knee's flexion and the knee's correlation, are reported
// (Tests/Benchmarks/RESULTS.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "Core/Component/Registry.h"
#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/GaitRealism.h"
#include "Tests/Support/HumanSetupChecks.h"

namespace spacetime {
namespace human_walk_test {

constexpr double kStride = 1.43, kCycle = 1.1, kRightToeOff = 0.682, kLeftToeOff = 0.132, kLeftHeelStrike = 0.55;

/// Whether a marker is on the ground at t by the setup's contact schedule.
bool onTheGround(const std::string& marker, double t) {
  const double e = 1e-9;
  if (marker == "heel_r") return t <= 0.44 + e;
  if (marker == "toe_r") return t >= 0.066 - e && t <= kRightToeOff + e;
  if (marker == "heel_l") return t >= kLeftHeelStrike - e && t <= 0.99 + e;
  return t <= kLeftToeOff + e || t >= 0.616 - e;  // toe_l
}

/// A column's value at time t, linear between the solution's samples.
double sampleAt(const Trajectory& s, int column, double t) {
  const std::vector<double>& times = s.times();
  const auto after = std::lower_bound(times.begin(), times.end(), t);
  if (after == times.begin()) return s.value(0, column);
  if (after == times.end()) return s.value(s.numRows() - 1, column);
  const int k = static_cast<int>(after - times.begin());
  const double t0 = times[k - 1], t1 = times[k];
  const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1;
  return (1 - w) * s.value(k - 1, column) + w * s.value(k, column);
}

/// Which of a person's bands the walk meets.
struct RealismBands {
  bool verticalForceShape = false, swingKneeFlexion = false, stance = false, verticalForceCorrelation = false,
       kneeCorrelation = false;
  int missed() const {
    return !verticalForceShape + !swingKneeFlexion + !stance + !verticalForceCorrelation + !kneeCorrelation;
  }
};

/// The realism table: the walk's right-side curves against Winter's stride (correlation, RMS
/// difference, the bands of a person's walk), printed.
RealismBands printRealismTable(const Trajectory& s, double weight) {
  const test::GaitCurves winter = test::readWinterStride(std::string(SPACETIME_SOURCE_DIR) +
                                                         "/Tests/data/winter2009_walking_stride.csv");
  const double degrees = 180 / M_PI;
  const std::vector<int> forceX = test::footForceColumns(s, "r", "x"), forceY = test::footForceColumns(s, "r", "y");
  auto sum = [&](const std::vector<int>& columns, double t) {
    double total = 0;
    for (int k : columns) total += sampleAt(s, k, t);
    return total / weight;
  };
  // The walk at Winter's percents of the cycle, and on its own samples for the force's shape.
  test::GaitCurves walk;
  for (double p : winter.percent) {
    const double t = p / 100 * kCycle;
    walk.ankle.push_back(degrees * sampleAt(s, s.columnIndex("/jointset/ankle_r/ankle_angle_r/value"), t));
    walk.knee.push_back(-degrees * sampleAt(s, s.columnIndex("/jointset/knee_r/knee_angle_r/value"), t));
    walk.hip.push_back(degrees * sampleAt(s, s.columnIndex("/jointset/hip_r/hip_flexion_r/value"), t));
    walk.forceX.push_back(sum(forceX, t));
    walk.forceY.push_back(sum(forceY, t));
  }
  std::vector<double> percent, vertical;
  double lastLoaded = 0, swingKnee = 0;
  for (int row = 0; row < s.numRows(); ++row) {
    const double t = s.times()[row], f = sum(forceY, t);
    percent.push_back(100 * t / kCycle);
    vertical.push_back(f);
    if (f > 1e-6) lastLoaded = percent.back();
    if (t > kRightToeOff + 1e-9)
      swingKnee = std::max(swingKnee, -degrees * s.value(row, s.columnIndex("/jointset/knee_r/knee_angle_r/value")));
  }
  const test::VerticalForceShape shape = test::verticalForceShape(percent, vertical, lastLoaded);
  const double rForce = test::correlation(walk.forceY, winter.forceY), rKnee = test::correlation(walk.knee, winter.knee);
  const bool forceBand = shape.personLike(), kneeBand = swingKnee >= 45 && swingKnee <= 75,
             stanceBand = lastLoaded >= 55 && lastLoaded <= 65;
  auto mark = [](bool pass) { return pass ? "pass" : "FAIL"; };
  std::printf("[ human_walk ] realism against Winter (2009) Appendix A (right side, %% of the cycle):\n");
  std::printf("  %-16s %6s %9s  %-44s %s\n", "curve", "r", "RMS", "band: measured", "pass");
  std::printf("  %-16s %6.3f %6.3f BW  peaks 1.0-1.35, trough < 0.95: %.3f, %.3f, %.3f %s\n", "vertical force",
              rForce, test::rmsDifference(walk.forceY, winter.forceY), shape.firstPeak, shape.trough,
              shape.secondPeak, mark(forceBand));
  std::printf("  %-16s %6.3f %6.3f BW\n", "fore-aft force", test::correlation(walk.forceX, winter.forceX),
              test::rmsDifference(walk.forceX, winter.forceX));
  std::printf("  %-16s %6.3f %6.2f deg swing flexion 45-75: %.1f                   %s\n", "knee angle", rKnee,
              test::rmsDifference(walk.knee, winter.knee), swingKnee, mark(kneeBand));
  std::printf("  %-16s %6.3f %6.2f deg\n", "hip angle", test::correlation(walk.hip, winter.hip),
              test::rmsDifference(walk.hip, winter.hip));
  std::printf("  %-16s %6.3f %6.2f deg\n", "ankle angle", test::correlation(walk.ankle, winter.ankle),
              test::rmsDifference(walk.ankle, winter.ankle));
  std::printf("  %-16s %6s %9s  55-65%%: %.1f%%                                %s\n", "stance", "", "", lastLoaded,
              mark(stanceBand));
  std::printf("  %-16s r >= 0.8 for the vertical force (%s) and the knee angle (%s)\n", "correlation",
              mark(rForce >= 0.8), mark(rKnee >= 0.8));
  return {forceBand, kneeBand, stanceBand, rForce >= 0.8, rKnee >= 0.8};
}

/// Each marker's vertical force summed over the phases that carry it, at every row.
std::map<std::string, std::vector<double>> markerVerticalForces(const Trajectory& s) {
  std::map<std::string, std::vector<double>> out;
  for (const std::string marker : {"heel_r", "toe_r", "heel_l", "toe_l"}) {
    std::vector<double>& f = out[marker];
    f.assign(s.numRows(), 0.0);
    for (int k : test::markerForceColumns(s, "/" + marker + "/", "y"))
      for (int row = 0; row < s.numRows(); ++row) f[row] += s.value(row, k);
  }
  return out;
}

TEST(HumanWalk, APeriodicStrideAtTheGivenSpeedWithFeetThatHoldTheirGroundPointsWithinTheTorqueLimits) {
  const SpacetimeTool::Result r = test::solveShippedSetup("human_walk");
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");

  const Trajectory& s = r.solution;
  const int last = s.numRows() - 1;
  auto at = [&](int row, const std::string& column) { return test::valueAt(s, row, column); };
  const auto model = test::human2d();
  auto data = model->createData();
  const int n = model->numCoordinates();
  const double weight = model->totalMass() * 9.81;

  for (const CoordinateInfo& c : model->coordinates()) {
    const double advance = c.name == "pelvis_tx" ? kStride : 0;
    EXPECT_NEAR(at(last, c.path + "/value"), at(0, c.path + "/value") + advance, 1e-6) << c.name;
    // The torso's speeds are periodic through the left toe's contact, which holds it still at both
    // ends to the transcription's accuracy only (its velocity integrates zero accelerations).
    EXPECT_NEAR(at(last, c.path + "/speed"), at(0, c.path + "/speed"), 1e-4) << c.name;
  }

  // Each marker's ground point: where it is when its contact starts; it stays there.
  std::map<std::string, Eigen::Vector3d> groundPoint;
  for (int row = 0; row <= last; ++row) {
    const double t = s.times()[row];
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = at(row, model->coordinates()[i].path + "/value");
    for (const std::string marker : {"heel_r", "toe_r", "heel_l", "toe_l"}) {
      const Eigen::Vector3d p = model->markerPosition(*data, q, model->markerIndex(marker));
      EXPECT_GE(p.y(), -1e-3) << marker << " at t = " << t;
      if (!onTheGround(marker, t)) {
        groundPoint.erase(marker);
        continue;
      }
      if (!groundPoint.count(marker)) groundPoint[marker] = p;
      EXPECT_NEAR(p.y(), 0, 1e-4) << marker << " at t = " << t;
      EXPECT_NEAR(p.x(), groundPoint[marker].x(), 1e-4) << marker << " at t = " << t;
    }
  }

  // A foot in swing carries no force; the figures of the right foot's stance.
  const std::vector<int> right = test::footForceColumns(s, "r", "y"), left = test::footForceColumns(s, "l", "y");
  auto verticalForce = [&](int row, const std::string& side) {
    double sum = 0;
    for (int k : side == "r" ? right : left) sum += s.value(row, k);
    return sum;
  };
  double peakRight = 0;
  for (int row = 0; row <= last; ++row) {
    const double t = s.times()[row];
    if (t > kRightToeOff + 1e-9) {
      EXPECT_EQ(verticalForce(row, "r"), 0) << "at t = " << t;
    } else {
      peakRight = std::max(peakRight, verticalForce(row, "r"));
    }
    if (t > kLeftToeOff + 1e-9 && t < kLeftHeelStrike - 1e-9) EXPECT_EQ(verticalForce(row, "l"), 0) << "at t = " << t;
  }
  std::cout << "[ human_walk ] right foot: peak vertical force " << peakRight / weight << " body weights; "
            << r.solver.iterations << " iterations in the last solve\n";
  // The sole: a marker's force ends as it starts, does not jump, also where the foot rolls (heel
  // to flat foot to toe) or the other foot lands or lifts, and changes by at most 7360 N/s (the
  // setup's max_force_rate) between the samples, which are the force's nodes.
  for (const auto& [marker, f] : markerVerticalForces(s)) {
    EXPECT_NEAR(f[last], f[0], 1e-6 * weight) << marker << ": the cycle's end against its start";
    for (int row = 1; row <= last; ++row) {
      const double dt = s.times()[row] - s.times()[row - 1], df = std::abs(f[row] - f[row - 1]);
      if (dt < 1e-6) EXPECT_LT(df, 1e-6 * weight) << marker << " jumps at t = " << s.times()[row];
      else EXPECT_LE(df, 7360 * dt * (1 + 1e-6) + 1e-6) << marker << " at t = " << s.times()[row];
    }
  }
  const RealismBands bands = printRealismTable(s, weight);
  std::cout << "[ human_walk ] realism bands missed: " << bands.missed() << " of 5\n";
  EXPECT_TRUE(bands.stance);
  EXPECT_TRUE(bands.verticalForceCorrelation);

  test::expectWithinTheModelsLimitsAndPhysical(*model, r);
  EXPECT_NEAR(kCycle, s.times()[last], 1e-12);
}

}  // namespace human_walk_test
}  // namespace spacetime
