// Specification: error control by mesh refinement (MeshRefinement, SpacetimeTool's
// mesh_refinement). After the solve, the intervals whose law residual between the points exceeds
// the tolerance (a share of the weight) are halved and the problem solved again from the previous
// solution, until none does or a limit stops it; each round is reported; bad limits and a
// parameterization that keeps a uniform mesh are input errors at their element.
#include "Core/Tool/MeshRefinement.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Plugins/Objectives/FinalTime.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/Expectations.h"
#include "Tests/Support/RestToRestMove.h"
#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {

std::filesystem::path refinementFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("spacetime_refinement_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A shipped setup, edited, written into a fresh folder and read.
std::unique_ptr<SpacetimeTool> editedTool(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
  const auto path = refinementFolder(name + "_setup") / (name + ".xml");
  std::ofstream(path) << test::editedSetup(name, edits);
  return readSetup(path.string(), test::builtinRegistry());
}

/// The edit (for editedTool) that turns the verifier off: for tests of the solves alone, which
/// the replay would only make slower.
std::pair<std::string, std::string> withoutVerification() {
  return {"    <solver>",
          "    <verifier><ForwardDynamicsVerifier name=\"off\"><enabled>false</enabled></ForwardDynamicsVerifier>"
          "</verifier>\n    <solver>"};
}

TEST(MeshRefinement, OnlyTheIntervalsAboveTheToleranceAreSplit) {
  EXPECT_EQ(intervalsAbove({0.5, 2e-3, 1e-3, 0.0, 1.1e-3}, 1e-3, {0, 0, 0, 0, 0}, 1e-3), (std::vector<int>{0, 1, 4}));
  EXPECT_EQ(intervalsAbove({0, 0, 0}, 1e-3, {0, 5e-3, 1e-3}, 2e-3), (std::vector<int>{1}));  // either error splits
  EXPECT_TRUE(intervalsAbove({}, 1e-3, {}, 1e-3).empty());
}

TEST(MeshRefinement, AnIntervalHoldsASwitchWhereABoundsActivityChangesInsideIt) {
  // Two bound rows (constraint pointers stand for two components) on knots 0, 1, 2, 3 with midpoints.
  const Constraint* force = nullptr;
  const Constraint* other = reinterpret_cast<const Constraint*>(&force);
  const std::vector<double> knots{0, 1, 2, 3};
  std::vector<ControlBoundRow> rows;
  const int activity[7] = {1, 1, 1, 0, -1, -1, -1};  // at its upper bound, a ramp across 1.5, at its lower
  for (int j = 0; j < 7; ++j) rows.push_back({force, 0, 0.5 * j, activity[j]});
  EXPECT_EQ(switchingIntervals(rows, knots), (std::vector<int>{1}));
  // The same row's switch exactly at a knot belongs to both its intervals.
  rows[3].activity = 1;
  rows[4].activity = 0;
  EXPECT_EQ(switchingIntervals(rows, knots), (std::vector<int>{1, 2}));
  // Another row, or another component's row, is judged apart: constant activity is no switch.
  for (int j = 0; j < 7; ++j) rows.push_back({other, 0, 0.5 * j, 0});
  for (int j = 0; j < 7; ++j) rows.push_back({force, 1, 0.5 * j, -1});
  EXPECT_EQ(switchingIntervals(rows, knots), (std::vector<int>{1, 2}));
  EXPECT_TRUE(switchingIntervals({}, knots).empty());
}

TEST(MeshRefinement, AReSolveStartsTheBarrierNearTheEndOfItsPath) {
  // The sliding mass as shipped, and with Ipopt's own starting options set back through <options>.
  auto warm = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/sliding_mass_mintime.xml", test::builtinRegistry());
  auto cold = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/sliding_mass_mintime.xml", test::builtinRegistry());
  auto& options = dynamic_cast<IpoptSolver&>(cold->solver.get()).options;
  options.set("mu_init", "0.1");
  options.set("bound_push", "0.01");
  options.set("bound_frac", "0.01");
  const SpacetimeTool::Result fromWarm = warm->run(), fromCold = cold->run();
  ASSERT_GE(fromWarm.refinement.rounds.size(), 2u);
  ASSERT_GE(fromCold.refinement.rounds.size(), 2u);
  // The same first solve, then the first re-solve from the same point in fewer iterations.
  EXPECT_EQ(fromWarm.refinement.rounds[0].iterations, fromCold.refinement.rounds[0].iterations);
  EXPECT_LT(fromWarm.refinement.rounds[1].iterations, fromCold.refinement.rounds[1].iterations);
  EXPECT_NEAR(fromWarm.finalTime, 0.4, 0.4e-6);
  EXPECT_NEAR(fromCold.finalTime, 0.4, 0.4e-6);
}

TEST(MeshRefinement, AReSolveStartsFromTheCarriedMultipliersNearTheMultipliersItEndsAt) {
  // The sliding mass's minimum time (Setups/sliding_mass_mintime.xml) built from its components,
  // refined with each re-solve's start inspected.
  test::RestToRestMove move("sliding_mass.osim", 15, 50);
  const Model& model = *move.model;
  HermiteSimpsonCollocation& mesh = move.mesh;
  FinalTime time;
  time.setName("time");
  SpacetimeProblem::TimeSettings times;
  times.freeFinalTime = true;
  times.finalTimeLower = 0.1;
  times.finalTimeUpper = 2;
  IpoptSolver solver;
  solver.setName("ipopt");
  struct Start {
    double carried, zero;  // the Lagrangian's gradient in the final time with each
    double departure;      // over the constraints' rows: |carried - the re-solve's| / |the re-solve's|
  };
  std::vector<Start> starts;
  RefinementSteps steps;
  steps.build = [&] {
    return std::make_unique<SpacetimeProblem>(model, mesh, std::vector<Objective*>{&time},
                                              move.constraints(), times);
  };
  steps.solve = [&](SpacetimeProblem& p) {
    Eigen::VectorXd lambda, zL, zU;
    if (!p.initialMultipliers(lambda, zL, zU)) return solver.solve(p);
    // The final time is the one variable no (linear) collocation defect touches, whose
    // multipliers are not carried: its entry of the gradient weighs the carried ones alone.
    const Eigen::VectorXd x = p.initialGuess();
    const int tf = mesh.numVariables();
    const Eigen::VectorXd none = Eigen::VectorXd::Zero(p.numVariables());
    const double carried = p.lagrangianGradient(x, lambda, zL, zU)[tf];
    const double zero = p.lagrangianGradient(x, Eigen::VectorXd::Zero(p.numConstraints()), none, none)[tf];
    SolverResult solved = solver.solve(p);
    Eigen::VectorXd difference = Eigen::VectorXd::Zero(lambda.size()), reached = difference;
    for (int row = 0; row < p.numConstraints(); ++row)
      if (!p.describeConstraint(row, x).ofParameterization) {
        difference[row] = lambda[row] - solved.lambda[row];
        reached[row] = solved.lambda[row];
      }
    starts.push_back({std::abs(carried), std::abs(zero), difference.norm() / reached.norm()});
    return solved;
  };
  steps.motion = [](SpacetimeProblem& p, const Eigen::VectorXd& x, const Trajectory& solution) {
    SolutionMotion motion;
    motion.initialTime = solution.times().front();
    motion.finalTime = solution.times().back();
    motion.breakpoints = solution.times();
    motion.evaluate = [&p, &x](double t, Side side, MotionSample& out) {
      p.motionAt(x, t, side, out.q, out.qd, out.qdd, out.tau, out.markerForces);
    };
    return motion;
  };
  std::unique_ptr<SpacetimeProblem> problem = steps.build();
  SolverResult solved = solver.solve(*problem);
  ASSERT_TRUE(solved.success) << solved.status;
  ASSERT_EQ(solved.lambda.size(), problem->numConstraints());
  MeshRefinement refinement;
  RefinementOutcome outcome;
  problem = refinement.refine(model, mesh, std::move(problem), solved, steps, outcome, "sliding mass");
  ASSERT_GE(starts.size(), 2u);
  EXPECT_EQ(outcome.status, "converged");
  EXPECT_NEAR(problem->finalTime(solved.x), 0.4, 0.4e-6);
  for (const Start& s : starts) {
    // Zero multipliers leave the objective's gradient in tf (1) unbalanced; the force bound's and
    // the poses' carried by time balance it.
    EXPECT_LT(s.carried, 1e-6 * s.zero) << s.carried << " against " << s.zero;
    EXPECT_LT(s.departure, 1e-2);
  }
}

TEST(MeshRefinement, ANonPositiveToleranceOrNegativeLimitsAreInputErrors) {
  MeshRefinement r;
  r.residual_tolerance = 0;
  EXPECT_THROW(r.validate(), InputError);
  r.residual_tolerance = 1e-3;
  r.defect_tolerance = -1;
  EXPECT_THROW(r.validate(), InputError);
  r.defect_tolerance = 1e-2;
  r.max_rounds = -1;
  EXPECT_THROW(r.validate(), InputError);
  r.max_rounds = 2;
  r.max_intervals = 0;
  EXPECT_THROW(r.validate(), InputError);
  r.max_intervals = 100;
  r.objective_tolerance = 0;
  EXPECT_THROW(r.validate(), InputError);
}

TEST(MeshRefinement, AParameterizationWithAUniformMeshIsAnInputErrorAtTheElement) {
  try {
    editedTool("double_pendulum_swingup",
               {{"    <solver>", "    <mesh_refinement><MeshRefinement name=\"e\"/></mesh_refinement>\n    <solver>"}});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(std::string(e.what()), "keeps a uniform mesh");
    EXPECT_CONTAINS(std::string(e.what()), "mesh_refinement");
    EXPECT_GT(e.line(), 0);
  }
}

TEST(MeshRefinement, LuxoJumpRefinesUntilTheResidualBetweenThePointsIsWithinTheTolerance) {
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/luxo_jump.xml", test::builtinRegistry());
  const auto results = refinementFolder("luxo_jump");
  const SpacetimeTool::Result r = tool->run(results.string());
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");
  EXPECT_EQ(r.refinement.status, "converged");
  const auto& rounds = r.refinement.rounds;
  ASSERT_GE(rounds.size(), 2u);
  EXPECT_EQ(rounds.front().intervals, 60);  // the setup's own mesh first
  const double tolerance = tool->mesh_refinement->residual_tolerance;
  const double defectTolerance = tool->mesh_refinement->defect_tolerance;
  auto worst = [&](const RefinementRound& r) { return std::max(r.maxResidual / tolerance, r.maxDefect / defectTolerance); };
  for (size_t k = 1; k < rounds.size(); ++k) {
    EXPECT_GT(rounds[k].intervals, rounds[k - 1].intervals);
    EXPECT_LT(worst(rounds[k]), worst(rounds[k - 1]));
    EXPECT_EQ(rounds[k].status, "Solve_Succeeded");
  }
  EXPECT_LE(rounds.back().maxResidual, tolerance);
  EXPECT_LE(rounds.back().maxDefect, defectTolerance);
  EXPECT_GT(rounds.front().maxResidual, 10 * tolerance);  // the given mesh alone was far from it
  // And the optimum has settled: between the last two rounds it moves by less than the
  // tolerance's effect (a force error of 0.1% of the weight moves an effort by about as much
  // relatively), and by less than between the first two.
  const double last = rounds.back().objective, previous = rounds[rounds.size() - 2].objective;
  EXPECT_LT(std::abs(last - previous), tolerance * std::abs(last));
  EXPECT_LT(std::abs(last - previous), std::abs(rounds[1].objective - rounds[0].objective));
  // The 1 ms grid agrees (to its sampling) with the rounds' own measure: at most 1% of the weight.
  EXPECT_LE(r.soundness.maxUnactuatedResidual / r.soundness.residualScale, 0.01);
  EXPECT_TRUE(r.verification.passed) << verificationSummaryLine(r.verification);
  // summary.json lists the rounds.
  const std::string summary = test::readText(results / "summary.json");
  EXPECT_CONTAINS(summary, "\"mesh_refinement\"");
  EXPECT_CONTAINS(summary, "\"max_residual_share\"");
  EXPECT_CONTAINS(summary, "\"max_kinematic_defect_share\"");
  EXPECT_CONTAINS(summary, "\"objective\": ");
  EXPECT_CONTAINS(summary, "\"mesh_refinement_status\": \"converged\"");
  // And the final mesh with its errors per interval, for report.html's plot.
  const auto json = nlohmann::json::parse(summary);
  const auto& mesh = json["mesh_refinement_final_mesh"];
  ASSERT_EQ(mesh["knots"].size(), static_cast<size_t>(rounds.back().intervals + 1));
  ASSERT_EQ(mesh["max_kinematic_defect_share"].size(), static_cast<size_t>(rounds.back().intervals));
  double largest = 0;
  for (const auto& e : mesh["max_residual_share"]) largest = std::max(largest, e.get<double>());
  EXPECT_EQ(largest, rounds.back().maxResidual);
}

TEST(MeshRefinement, LuxoJumpsFirstReSolveFromTheCarriedMultipliersTakesFewerIterationsToTheSameOptimum) {
  const std::string once = "<MeshRefinement name=\"error_control\"><max_rounds>1</max_rounds>";
  auto carried = editedTool(
      "luxo_jump", {{"<MeshRefinement name=\"error_control\"/>", once + "</MeshRefinement>"}, withoutVerification()});
  auto estimated = editedTool("luxo_jump", {{"<MeshRefinement name=\"error_control\"/>",
                                             once + "<carry_multipliers>false</carry_multipliers></MeshRefinement>"},
                                            withoutVerification()});
  const SpacetimeTool::Result withCarried = carried->run(refinementFolder("carried").string());
  const SpacetimeTool::Result withEstimated = estimated->run(refinementFolder("estimated").string());
  ASSERT_EQ(withCarried.refinement.rounds.size(), 2u);
  ASSERT_EQ(withEstimated.refinement.rounds.size(), 2u);
  const RefinementRound &a = withCarried.refinement.rounds[1], &b = withEstimated.refinement.rounds[1];
  EXPECT_EQ(a.status, "Solve_Succeeded");
  EXPECT_EQ(a.intervals, b.intervals);
  EXPECT_LT(a.iterations, b.iterations);
  EXPECT_NEAR(a.objective, b.objective, 1e-8 * std::abs(b.objective));
}

TEST(MeshRefinement, LimitsStopItWithTheirStatusAndKeepTheLastSolution) {
  auto measured = editedTool("luxo_jump", {{"<MeshRefinement name=\"error_control\"/>",
                                            "<MeshRefinement name=\"error_control\"><max_rounds>0</max_rounds></MeshRefinement>"},
                                           withoutVerification()});
  const SpacetimeTool::Result once = measured->run(refinementFolder("rounds").string());
  EXPECT_EQ(once.refinement.status, "max_rounds");
  ASSERT_EQ(once.refinement.rounds.size(), 1u);
  EXPECT_EQ(once.refinement.rounds[0].intervals, 60);
  EXPECT_GT(once.refinement.rounds[0].maxResidual, 1e-3);
  EXPECT_EQ(once.solver.status, "Solve_Succeeded");

  auto capped = editedTool("luxo_jump", {{"<MeshRefinement name=\"error_control\"/>",
                                          "<MeshRefinement name=\"error_control\"><max_intervals>65</max_intervals></MeshRefinement>"},
                                         withoutVerification()});
  const SpacetimeTool::Result r = capped->run(refinementFolder("intervals").string());
  EXPECT_EQ(r.refinement.status, "max_intervals");
  ASSERT_EQ(r.refinement.rounds.size(), 1u);
  EXPECT_EQ(r.solver.objective, once.solver.objective);  // the same solve, kept
}

}  // namespace
}  // namespace spacetime
