// Corrupted solutions must fail `spacetime-tool verify` (exit 4) with one line that names the
// coordinate and the time: generalized forces scaled by 5%, the time column
// shifted by one sample, the model's masses changed by 5%, a solution stopped early (Ipopt
// max_iterations 3), and a contact force dropped (on a hand-made held pendulum, and on the Luxo
// jump's solution). Each corrupts a solution the same
// command first passes. And what a verified run writes (summary.json's verification object,
// verification.sto), a disabled verifier. Run as the user runs the tool, a separate process
// (label verification).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "Core/Model/Model.h"
#include "Core/Trajectory/StoFile.h"
#include "Core/Trajectory/Trajectory.h"
#include "Tests/Support/HeldMotions.h"
#include "Tests/Support/ToolRuns.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;

const std::string kTool = SPACETIME_TOOL_PATH;
const std::string kSource = SPACETIME_SOURCE_DIR;

using test::quoted;
using test::readText;
using test::ToolRun;

fs::path freshFolder(const std::string& what) { return test::freshTestFolder("spacetime_corrupted", what); }

/// Runs the tool with `args`, logging warnings and errors only.
ToolRun runTool(const std::string& args) { return test::runTool(kTool, "--log-level warn " + args); }

/// Writes Setups/NAME.xml into `dir` with its model path absolute, after the replacements.
fs::path copySetup(const std::string& name, const fs::path& dir,
                   const std::vector<std::pair<std::string, std::string>>& replacements = {}) {
  const fs::path path = dir / (name + ".xml");
  std::ofstream(path) << test::editedSetup(name, replacements);
  return path;
}

/// The solution of Setups/NAME.xml in a fresh folder of the test's own: a copy of the results of
/// the ctest verification.NAME when SPACETIME_SOLVED_SETUPS names their folder (ctest does: this
/// file's ctests require those as a fixture), else a fresh solve.
fs::path solve(const std::string& name) {
  const fs::path setup = kSource + "/Setups/" + name + ".xml";
  const fs::path results = freshFolder(name + "_results");
  if (const char* solved = std::getenv("SPACETIME_SOLVED_SETUPS")) {
    const fs::path folder = fs::path(solved) / name;
    if (fs::exists(folder / "solution.sto")) {
      fs::copy(folder, results, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
      return results / "solution.sto";
    }
    ADD_FAILURE() << folder << " has no solution.sto: did the ctest verification." << name << " run?";
  }
  const ToolRun run = runTool("--results-dir " + quoted(results.string()) + " " + quoted(setup.string()));
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  return results / "solution.sto";
}

ToolRun verify(const fs::path& setup, const fs::path& solution) {
  return runTool("verify " + quoted(setup.string()) + " --solution " + quoted(solution.string()));
}

/// A copy of a solution file with every column `edit`ed (label, column) and the times mapped.
fs::path corrupt(const fs::path& solution, const std::string& name,
                 const std::function<void(const std::string& label, Eigen::VectorXd& column)>& edit,
                 const std::function<std::vector<double>(const std::vector<double>&)>& times = {}) {
  const Trajectory in = readSto(solution.string());
  std::vector<Eigen::VectorXd> columns;
  for (int j = 0; j < in.numColumns(); ++j) {
    columns.push_back(in.column(j));
    edit(in.labels()[j], columns.back());
  }
  const std::vector<double> t = times ? times(in.times()) : in.times();
  Trajectory out(in.labels());
  out.name = in.name;
  out.metadata = in.metadata;  // the header's kinematics, as an editor that keeps the header would
  for (int k = 0; k < in.numRows(); ++k) {
    Eigen::VectorXd row(in.numColumns());
    for (int j = 0; j < in.numColumns(); ++j) row[j] = columns[j][k];
    out.appendRow(t[k], row);
  }
  const fs::path path = solution.parent_path() / (name + ".sto");
  writeSto(out, path.string());
  return path;
}

/// Exit 4 and one error line naming a coordinate of `paths` and a time: where the motion lacks a
/// force (the backward error), where its values leave its speeds, or where its replay departs.
void expectDivergence(const ToolRun& run, const std::vector<std::string>& paths) {
  EXPECT_EQ(run.exitCode, 4) << run.out << run.err;
  const auto lines = run.errorLines();
  ASSERT_EQ(lines.size(), 1u) << run.err;
  std::cout << "  " << lines[0] << "\n";
  EXPECT_CONTAINS(lines[0], "error: verification failed: ");
  bool named = false;
  for (const auto& p : paths) named = named || lines[0].find("(" + p + ")") != std::string::npos;
  EXPECT_TRUE(named) << lines[0];
  EXPECT_TRUE(std::regex_search(lines[0], std::regex("t = [0-9.e-]+ s"))) << lines[0];
}

void expectPasses(const ToolRun& run) {
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_CONTAINS(run.out, ": verification passed: backward error ");
}

const std::vector<std::string> kPendulum{"/jointset/pin/q"};
const std::vector<std::string> kDoublePendulum{"/jointset/shoulder/q1", "/jointset/elbow/q2"};
const std::vector<std::string> kBlock{"/jointset/slider/x"};

TEST(CorruptedSolution, GeneralizedForcesScaledByFivePercentFail) {
  struct Case {
    const char* setup;
    std::vector<std::string> coordinates;
  };
  for (const Case& c : {Case{"pendulum_swingup", kPendulum}, Case{"double_pendulum_swingup", kDoublePendulum},
                        Case{"block_move", kBlock}}) {
    SCOPED_TRACE(c.setup);
    const fs::path solution = solve(c.setup);
    const fs::path setup = kSource + "/Setups/" + c.setup + ".xml";
    expectPasses(verify(setup, solution));
    const fs::path scaled = corrupt(solution, "scaled", [](const std::string& label, Eigen::VectorXd& column) {
      if (label.find("/generalized_force") != std::string::npos || label.rfind("/forceset/", 0) == 0) column *= 1.05;
    });
    expectDivergence(verify(setup, scaled), c.coordinates);
  }
}

TEST(CorruptedSolution, ForcesScaledByFivePercentFailOnTheBackwardErrorAsFivePercentOfTheForce) {
  // particle_C's replay drifts by 0.2 m anyway (its piecewise-linear kinematics explain it); the
  // force the motion lacks at its samples is 0.05 / 1.05 of the largest actuated force.
  const fs::path solution = solve("particle_C");
  const fs::path setup = kSource + "/Setups/particle_C.xml";
  expectPasses(verify(setup, solution));
  const fs::path scaled = corrupt(solution, "scaled", [](const std::string& label, Eigen::VectorXd& column) {
    if (label.find("/generalized_force") != std::string::npos || label.rfind("/forceset/", 0) == 0) column *= 1.05;
  });
  const ToolRun run = verify(setup, scaled);
  EXPECT_EQ(run.exitCode, 4) << run.out << run.err;
  ASSERT_EQ(run.errorLines().size(), 1u) << run.err;
  EXPECT_CONTAINS(run.errorLines()[0], "the motion lacks a generalized force of ");
  EXPECT_CONTAINS(run.errorLines()[0], ": 4.76190476");
  EXPECT_CONTAINS(run.errorLines()[0], "% of the largest actuated force > max_backward_error 1%");
}

TEST(CorruptedSolution, TheTimeColumnShiftedByOneSampleFails) {
  auto shift = [](const std::vector<double>& t) {
    std::vector<double> out(t.begin() + 1, t.end());
    out.push_back(t.back() + (t.back() - t[t.size() - 2]));
    return out;
  };
  auto keep = [](const std::string&, Eigen::VectorXd&) {};
  // The double pendulum's B-spline writes its knots and Gauss points, an uneven grid: shifted,
  // the forces no longer match the motion's accelerations and the replay diverges.
  {
    const fs::path solution = solve("double_pendulum_swingup");
    const fs::path setup = kSource + "/Setups/double_pendulum_swingup.xml";
    expectPasses(verify(setup, solution));
    const ToolRun run = verify(setup, corrupt(solution, "shifted", keep, shift));
    expectDivergence(run, kDoublePendulum);
    EXPECT_CONTAINS(run.err, "the solution's time column starts at t = ");
  }
  // Hermite-Simpson writes an even grid: shifted by one sample the file is the same motion
  // translated in time, which time-invariant physics replays; the time range gives it away.
  {
    const fs::path solution = solve("pendulum_swingup");
    const fs::path setup = kSource + "/Setups/pendulum_swingup.xml";
    const ToolRun run = verify(setup, corrupt(solution, "shifted", keep, shift));
    EXPECT_EQ(run.exitCode, 4) << run.out << run.err;
    ASSERT_EQ(run.errorLines().size(), 1u) << run.err;
    EXPECT_CONTAINS(run.errorLines()[0], "error: verification failed: the solution's time column starts at t = 0.01 s, "
                                         "not at the setup's initial time 0 s");
    EXPECT_CONTAINS(run.errorLines()[0], "ends at t = 1.01 s, not at the setup's final time 1 s");
  }
}

TEST(CorruptedSolution, TheModelsMassesChangedByFivePercentFail) {
  struct Case {
    const char* setup;
    const char* model;
    std::vector<std::string> coordinates;
  };
  for (const Case& c : {Case{"pendulum_swingup", "pendulum.osim", kPendulum},
                        Case{"double_pendulum_swingup", "double_pendulum.osim", kDoublePendulum}}) {
    SCOPED_TRACE(c.setup);
    const fs::path solution = solve(c.setup);
    const fs::path dir = freshFolder(std::string(c.setup) + "_heavier");
    std::string model = readText(kSource + "/Models/" + c.model);
    std::string heavier;
    const std::regex mass("<mass>([^<]*)</mass>");
    auto it = std::sregex_iterator(model.begin(), model.end(), mass);
    size_t last = 0;
    int changed = 0;
    for (; it != std::sregex_iterator(); ++it) {
      heavier += model.substr(last, it->position() - last);
      const double m = std::stod((*it)[1].str());
      std::ostringstream s;
      s.precision(17);
      s << "<mass>" << 1.05 * m << "</mass>";
      heavier += s.str();
      last = it->position() + it->length();
      changed += m > 0;
    }
    heavier += model.substr(last);
    ASSERT_GT(changed, 0);
    std::ofstream(dir / c.model) << heavier;
    const fs::path setup = copySetup(c.setup, dir);
    {
      // Point the copy at the heavier model.
      std::string text = readText(setup);
      text = std::regex_replace(text, std::regex("<model_file>[^<]*</model_file>"),
                                "<model_file>" + (dir / c.model).string() + "</model_file>");
      std::ofstream(setup) << text;
    }
    expectPasses(verify(kSource + "/Setups/" + c.setup + ".xml", solution));
    expectDivergence(verify(setup, solution), c.coordinates);
  }
}

/// A pendubot setup in `dir`: the double pendulum with its elbow actuator removed, the shoulder
/// swung 1 rad in 1 s from hanging at rest on the least effort, the free elbow moved by the
/// dynamics alone (UnactuatedDynamics), Hermite-Simpson on 20 intervals.
fs::path pendubotSetup(const fs::path& dir, int maxIterations) {
  std::string model = readText(kSource + "/Models/double_pendulum.osim");
  model = std::regex_replace(model, std::regex("<CoordinateActuator name=\"tau2\">[\\s\\S]*?</CoordinateActuator>"), "");
  std::ofstream(dir / "pendubot.osim") << model;
  const fs::path setup = dir / "pendubot.xml";
  std::ofstream(setup) << R"(<SpacetimeTool name="pendubot">
    <model_file>pendubot.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization> <HermiteSimpsonCollocation name="mesh"> <num_intervals>20</num_intervals> </HermiteSimpsonCollocation> </parameterization>
    <objectives> <Effort name="effort"/> </objectives>
    <constraints>
        <UnactuatedDynamics name="law"/>
        <PoseAtTime name="start"> <time>start</time> <coordinates>q1 q2</coordinates>
            <values>-1.5707963267948966 0</values> <speeds>0 0</speeds> </PoseAtTime>
        <PoseAtTime name="end"> <time>end</time> <coordinates>q1</coordinates> <values>-0.5707963267948966</values> </PoseAtTime>
    </constraints>
    <solver> <IpoptSolver name="ipopt"> <max_iterations>)"
                       << maxIterations << R"(</max_iterations> </IpoptSolver> </solver>
</SpacetimeTool>
)";
  return setup;
}

TEST(CorruptedSolution, ASolutionStoppedEarlyFails) {
  // Converged, the pendubot's free elbow follows its dynamics between the points too.
  const fs::path dir = freshFolder("pendubot");
  const fs::path converged = pendubotSetup(dir, 1000);
  const ToolRun solved = runTool("--results-dir " + quoted((dir / "converged").string()) + " " + quoted(converged.string()));
  ASSERT_EQ(solved.exitCode, 0) << solved.out << solved.err;
  EXPECT_CONTAINS(solved.out, "verification: passed");
  expectPasses(verify(converged, dir / "converged" / "solution.sto"));

  // Stopped after 3 Ipopt iterations: the elbow's law does not hold yet. The run says so (exit 1
  // for the solver, its verification line failed), and `verify` of the file exits 4.
  const fs::path early = pendubotSetup(freshFolder("early"), 3);
  const fs::path results = early.parent_path() / "results";
  const ToolRun run = runTool("--results-dir " + quoted(results.string()) + " " + quoted(early.string()));
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_CONTAINS(run.err, "error: the solver did not succeed (Maximum_Iterations_Exceeded)");
  EXPECT_CONTAINS(run.out, "verification: failed: ");
  expectDivergence(verify(early, results / "solution.sto"), kDoublePendulum);

  // A fully actuated model's early solution is physical all the same (its tau is the inverse
  // dynamics of its motion, and its collocation defects are linear, met in the first steps):
  // the pendulum swing-up stopped after 3 iterations replays. It is only not optimal.
  const fs::path dir3 = freshFolder("pendulum3");
  const fs::path pendulum = copySetup("pendulum_swingup", dir3,
                                      {{"<IpoptSolver name=\"ipopt\">",
                                        "<IpoptSolver name=\"ipopt\"><max_iterations>3</max_iterations>"}});
  const ToolRun three = runTool("--results-dir " + quoted((dir3 / "results").string()) + " " + quoted(pendulum.string()));
  EXPECT_EQ(three.exitCode, 1) << three.out << three.err;
  EXPECT_CONTAINS(three.out, "verification: passed");
}

TEST(CorruptedSolution, AContactForceDroppedFails) {
  // The pendulum without its actuator, held on a swing by a force at its tip given in the
  // solution's contact force columns (a motion made by hand: the force is known exactly).
  const fs::path dir = freshFolder("held");
  test::writeUnactuatedCopy(kSource + "/Models/pendulum.osim", (dir / "pendulum.osim").string());
  const auto model = Model::load((dir / "pendulum.osim").string());
  const fs::path setup = copySetup("pendulum_swingup", dir);
  {
    std::string text = readText(setup);
    text = std::regex_replace(text, std::regex("<model_file>[^<]*</model_file>"),
                              "<model_file>" + (dir / "pendulum.osim").string() + "</model_file>");
    std::ofstream(setup) << text;
  }
  const Trajectory held = test::heldSolution(*model, test::pendulumSwing(), "hold", "tip");
  writeSto(held, (dir / "solution.sto").string());
  expectPasses(verify(setup, dir / "solution.sto"));
  const fs::path dropped = corrupt(dir / "solution.sto", "dropped", [](const std::string& label, Eigen::VectorXd& c) {
    if (label.rfind("/contactset/hold/tip/", 0) == 0) c.setZero();
  });
  expectDivergence(verify(setup, dropped), kPendulum);
}

TEST(CorruptedSolution, ALuxoContactForceDroppedFails) {
  // The flagship's own solution: without the heel's force during takeoff the lamp falls over.
  const fs::path solution = solve("luxo_jump");
  const fs::path setup = kSource + "/Setups/luxo_jump.xml";
  expectPasses(verify(setup, solution));
  const fs::path dropped = corrupt(solution, "dropped", [](const std::string& label, Eigen::VectorXd& c) {
    if (label.rfind("/contactset/takeoff/heel/", 0) == 0) c.setZero();
  });
  expectDivergence(verify(setup, dropped),
                   {"/jointset/base_joint/base_rz", "/jointset/base_joint/base_tx", "/jointset/base_joint/base_ty",
                    "/jointset/lower_joint/q_lower", "/jointset/upper_joint/q_upper", "/jointset/head_joint/q_head"});
}

/// True for a solution file's force columns: generalized forces, actuator controls, contact forces.
bool isForceColumn(const std::string& label) {
  return label.find("/generalized_force") != std::string::npos || label.rfind("/forceset/", 0) == 0 ||
         label.find("/force_") != std::string::npos;
}

TEST(CorruptedSolution, EveryCorruptionFailsOnEverySetup) {
  // Each shipped setup's own solution passes `verify`; each of three corruptions then fails it:
  // the forces 5% larger, the forces one sample late, one coordinate's values off by a smooth
  // bump of 5% of its span over the middle fifth of the samples (its speeds left as they were).
  std::vector<std::string> setups;
  for (const auto& entry : fs::directory_iterator(kSource + "/Setups"))
    if (entry.path().extension() == ".xml") setups.push_back(entry.path().stem().string());
  std::sort(setups.begin(), setups.end());
  ASSERT_GE(setups.size(), 14u);
  for (const std::string& name : setups) {
    SCOPED_TRACE(name);
    const fs::path solution = solve(name);
    const fs::path setup = kSource + "/Setups/" + name + ".xml";
    expectPasses(verify(setup, solution));
    const Trajectory original = readSto(solution.string());
    const int rows = original.numRows();
    // The coordinate whose values span the most.
    std::string widest;
    double span = 0;
    for (int j = 0; j < original.numColumns(); ++j) {
      const std::string& label = original.labels()[j];
      if (label.size() < 6 || label.compare(label.size() - 6, 6, "/value") != 0) continue;
      const Eigen::VectorXd c = original.column(j);
      if (c.maxCoeff() - c.minCoeff() > span) span = c.maxCoeff() - c.minCoeff(), widest = label;
    }
    ASSERT_GT(span, 0);
    const std::map<std::string, fs::path> corrupted{
        {"forces x 1.05", corrupt(solution, "scaled",
                                  [](const std::string& label, Eigen::VectorXd& c) {
                                    if (isForceColumn(label)) c *= 1.05;
                                  })},
        {"forces one sample late", corrupt(solution, "late",
                                           [](const std::string& label, Eigen::VectorXd& c) {
                                             if (!isForceColumn(label)) return;
                                             for (Eigen::Index k = c.size() - 1; k > 0; --k) c[k] = c[k - 1];
                                           })},
        {"a coordinate bumped", corrupt(solution, "bumped", [&](const std::string& label, Eigen::VectorXd& c) {
           if (label != widest) return;
           const int first = 2 * rows / 5, last = 3 * rows / 5;
           for (int k = first; k <= last; ++k)
             c[k] += 0.05 * span * std::pow(std::sin(M_PI * (k - first) / (last - first)), 2);
         })}};
    for (const auto& [what, file] : corrupted) {
      const ToolRun run = verify(setup, file);
      EXPECT_EQ(run.exitCode, 4) << what << "\n" << run.out << run.err;
      const auto lines = run.errorLines();
      std::cout << "  " << name << ", " << what << ": " << (lines.empty() ? "" : lines[0]) << "\n";
      // The replay would count the particles' bump as drift their kinematics explain; the file's
      // kinematic defect fails it.
      if (name.rfind("particle_", 0) == 0 && what == "a coordinate bumped" && !lines.empty())
        EXPECT_CONTAINS(lines[0], "depart from its speeds (central_differences)");
    }
  }
}

TEST(CorruptedSolution, VerifyWithoutASolutionOrItsForcesIsAnInputError) {
  const fs::path dir = freshFolder("input");
  const fs::path setup = copySetup("pendulum_swingup", dir);
  const ToolRun none = runTool("verify " + quoted(setup.string()));
  EXPECT_EQ(none.exitCode, 2) << none.out << none.err;
  ASSERT_EQ(none.errorLines().size(), 1u) << none.err;
  EXPECT_CONTAINS(none.errorLines()[0], "solution.sto' does not exist (run the setup first, or give --solution FILE)");

  Trajectory noForces({"/jointset/pin/q/value", "/jointset/pin/q/speed"});
  noForces.appendRow(0, Eigen::Vector2d(-1.57, 0));
  noForces.appendRow(1, Eigen::Vector2d(1.57, 0));
  writeSto(noForces, (dir / "no_forces.sto").string());
  const ToolRun missing = verify(setup, dir / "no_forces.sto");
  EXPECT_EQ(missing.exitCode, 2) << missing.out << missing.err;
  ASSERT_EQ(missing.errorLines().size(), 1u) << missing.err;
  EXPECT_CONTAINS(missing.errorLines()[0], "no_forces.sto: error: the solution has no column "
                                           "'/jointset/pin/q/generalized_force'");
}

TEST(VerifiedRun, TheSummaryHoldsTheVerificationAndVerificationStoTheReplay) {
  const fs::path solution = solve("pendulum_swingup");
  const fs::path dir = solution.parent_path();
  const auto summary = nlohmann::json::parse(readText(dir / "summary.json"));
  const auto& v = summary["verification"];
  EXPECT_EQ(v["passed"], true);
  EXPECT_EQ(v["source"], "parameterization");
  EXPECT_EQ(v["integrator"], "bdf");
  EXPECT_EQ(v["max_coordinate_error"], 1e-3);
  EXPECT_EQ(v["relative_tolerance"], 1e-8);
  EXPECT_EQ(v["absolute_tolerance"], 1e-10);
  EXPECT_TRUE(v["first_exceedance"].is_null());
  EXPECT_LT(v["coordinates"]["/jointset/pin/q"]["max_error"].get<double>(), 1e-5);
  EXPECT_GT(v["statistics"]["steps"].get<long>(), 0);
  EXPECT_GT(v["statistics"]["rhs_evaluations"].get<long>(), 0);
  EXPECT_EQ(summary["files"]["verification"], "verification.sto");
  const Trajectory replay = readSto((dir / "verification.sto").string());
  EXPECT_EQ(replay.labels(), (std::vector<std::string>{"/jointset/pin/q/value", "/jointset/pin/q/replayed_value", "backward_error_share"}));
  EXPECT_EQ(replay.numRows(), 1001);
}

TEST(VerifiedRun, ADisabledVerifierIsSaidSoAndVerifyStillChecks) {
  const fs::path dir = freshFolder("disabled");
  const fs::path setup = copySetup("block_move", dir,
                                   {{"</solver>", "</solver>\n    <verifier> <ForwardDynamicsVerifier name=\"replay\"> "
                                                  "<enabled>false</enabled> </ForwardDynamicsVerifier> </verifier>"}});
  const ToolRun run = runTool("--results-dir " + quoted((dir / "results").string()) + " " + quoted(setup.string()));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_EQ(run.out.find("verification:"), std::string::npos) << run.out;
  const auto summary = nlohmann::json::parse(readText(dir / "results" / "summary.json"));
  EXPECT_EQ(summary["verification"], (nlohmann::json{{"enabled", false}}));
  EXPECT_FALSE(fs::exists(dir / "results" / "verification.sto"));
  // `verify` with the setup's default results: passes, and writes its files next to the solution.
  std::string text = readText(setup);
  text = std::regex_replace(text, std::regex("<time_range>"),
                            "<results_directory>" + (dir / "results").string() + "</results_directory>\n    <time_range>");
  std::ofstream(setup) << text;
  const ToolRun check = runTool("verify " + quoted(setup.string()));
  EXPECT_EQ(check.exitCode, 0) << check.out << check.err;
  EXPECT_CONTAINS(check.out, "block_move: verification passed: backward error ");
  EXPECT_TRUE(fs::exists(dir / "results" / "verification.sto"));
  const auto report = nlohmann::json::parse(readText(dir / "results" / "verification.json"));
  EXPECT_EQ(report["verification"]["passed"], true);
  EXPECT_CONTAINS(report["verification"]["source"].get<std::string>(), "interpolated samples");
}

}  // namespace
}  // namespace spacetime
