// Setups/human_sit_to_stand.xml end to end: from the generated guess it solves to Ipopt success
// and verifies; it starts at rest at seat-off with the knees at 90 degrees and ends standing
// upright at rest; the feet stay flat on their points and carry the whole body from the start
// (no seat); the torques stay within the model's limits and the joints within their ranges; the
// law holds between the points.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/HumanSetupChecks.h"

namespace spacetime {
namespace {

TEST(HumanSitToStand, RisesFromSeatOffAtRestToStandingUprightAtRestOnFeetThatStayFlat) {
  const SpacetimeTool::Result r = test::solveShippedSetup("human_sit_to_stand");
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");
  const Trajectory& s = r.solution;
  const int last = s.numRows() - 1;
  auto at = [&](int row, const std::string& column) { return test::valueAt(s, row, column); };
  const auto model = test::human2d();
  auto data = model->createData();
  const int n = model->numCoordinates();
  EXPECT_NEAR(at(0, "/jointset/knee_r/knee_angle_r/value"), -M_PI / 2, 1e-6);
  EXPECT_NEAR(at(0, "/jointset/knee_l/knee_angle_l/value"), -M_PI / 2, 1e-6);
  for (const CoordinateInfo& c : model->coordinates()) {
    EXPECT_NEAR(at(0, c.path + "/speed"), 0, 1e-6) << c.name;     // at rest at seat-off
    // Standing at rest: the torso's speeds through the feet's contact, which holds them still to
    // the transcription's accuracy only (their velocity integrates zero accelerations).
    EXPECT_NEAR(at(last, c.path + "/speed"), 0, c.actuated ? 1e-6 : 1e-4) << c.name;
    if (c.actuated) EXPECT_NEAR(at(last, c.path + "/value"), 0, 1e-6) << c.name;
  }
  // Standing upright on flat feet: the torso upright too, and the feet where they were.
  EXPECT_NEAR(at(last, "/jointset/ground_pelvis/pelvis_tilt/value"), 0, 1e-6);
  double peakVertical = 0;
  for (int row = 0; row <= last; ++row) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = at(row, model->coordinates()[i].path + "/value");
    for (const auto& [marker, x] : {std::pair{"heel_r", -0.0648586}, {"toe_r", 0.121934}, {"heel_l", -0.0648586},
                                    {"toe_l", 0.121934}}) {
      const Eigen::Vector3d p = model->markerPosition(*data, q, model->markerIndex(marker));
      EXPECT_NEAR(p.x(), x, 1e-4) << marker << " at t = " << s.times()[row];
      EXPECT_NEAR(p.y(), 0, 1e-4) << marker << " at t = " << s.times()[row];
    }
    double vertical = 0;
    for (const std::string marker : {"heel_r", "toe_r", "heel_l", "toe_l"})
      vertical += at(row, "/contactset/feet_on_the_ground/" + marker + "/force_y");
    EXPECT_GT(vertical, 0) << "at t = " << s.times()[row];
    peakVertical = std::max(peakVertical, vertical);
  }
  std::cout << "[ human_sit_to_stand ] trunk lean at seat-off "
            << -at(0, "/jointset/ground_pelvis/pelvis_tilt/value") * 180 / M_PI << " degrees, hip flexion "
            << at(0, "/jointset/hip_r/hip_flexion_r/value") * 180 / M_PI << " degrees; peak vertical force "
            << peakVertical / (model->totalMass() * 9.81) << " body weights\n";
  test::expectWithinTheModelsLimitsAndPhysical(*model, r);
}

}  // namespace
}  // namespace spacetime
