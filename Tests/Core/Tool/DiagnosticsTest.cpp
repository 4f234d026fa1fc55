// Specification of the diagnostics (Core/Tool/Diagnostics.h): the worst constraint violations by
// name, and the derivative check that compares a program's gradient and Jacobian with central
// differences of the whole program and names the entries that disagree, on hand-made programs
// and on a setup with a test-only constraint whose derivative is deliberately wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "Core/Component/Registry.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/Diagnostics.h"
#include "Core/Tool/SpacetimeTool.h"

namespace spacetime {
namespace {

/// min x0^2 + x1 x2 s.t. r0: x0 + x1 = 1, r1: 0 <= x1 x2 <= 4, r2: x2^3 <= 10, with bugs on request.
class ThreeRows : public NonlinearProgram {
 public:
  bool wrongJacobianEntry = false;  ///< d r1 / d x2 reported as 2 x1 instead of x1
  bool missingStructure = false;    ///< the structure leaves out (r2, x2)
  bool wrongGradient = false;       ///< d f / d x0 reported as 3 x0 instead of 2 x0

  int numVariables() const override { return 3; }
  int numConstraints() const override { return 3; }
  void variableBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l = Eigen::VectorXd::Constant(3, -1e20);
    u = Eigen::VectorXd::Constant(3, 1e20);
  }
  void constraintBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l.resize(3);
    u.resize(3);
    l << 1, 0, -1e20;
    u << 1, 4, 10;
  }
  Eigen::VectorXd initialGuess() const override { return Eigen::Vector3d(0.7, -1.3, 2.1); }
  double objective(const Eigen::VectorXd& x) override { return x[0] * x[0] + x[1] * x[2]; }
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g.resize(3);
    g << (wrongGradient ? 3 : 2) * x[0], x[2], x[1];
  }
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& c) override {
    c.resize(3);
    c << x[0] + x[1], x[1] * x[2], x[2] * x[2] * x[2];
  }
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = {0, 0, 1, 1};
    cols = {0, 1, 1, 2};
    if (!missingStructure) {
      rows.push_back(2);
      cols.push_back(2);
    }
  }
  void jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& v) override {
    v.resize(missingStructure ? 4 : 5);
    v[0] = 1;
    v[1] = 1;
    v[2] = x[2];
    v[3] = (wrongJacobianEntry ? 2 : 1) * x[1];
    if (!missingStructure) v[4] = 3 * x[2] * x[2];
  }
  ConstraintRowInfo describeConstraint(int row, const Eigen::VectorXd&) const override {
    return {"row r" + std::to_string(row), "", {}, false};
  }
  std::string variableName(int i) const override { return "x" + std::to_string(i); }
};

TEST(WholeProgramDerivativeCheck, CorrectDerivativesPassWithDifferencesAtRoundingLevel) {
  ThreeRows program;
  const DerivativeCheckReport r = checkDerivatives(program, program.initialGuess());
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.entriesAboveTolerance, 0);
  EXPECT_EQ(r.numVariables, 3);
  EXPECT_EQ(r.numConstraints, 3);
  EXPECT_EQ(r.jacobianEntries, 5);
  EXPECT_LT(r.worstGradientError, 1e-8);
  EXPECT_LT(r.worstJacobianError, 1e-8);
}

TEST(WholeProgramDerivativeCheck, AWrongJacobianEntryIsNamedByRowAndVariable) {
  ThreeRows program;
  program.wrongJacobianEntry = true;
  const DerivativeCheckReport r = checkDerivatives(program, program.initialGuess());
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.entriesAboveTolerance, 1);
  ASSERT_FALSE(r.worst.empty());
  const DerivativeDisagreement& w = r.worst.front();
  EXPECT_EQ(w.row, 1);
  EXPECT_EQ(w.column, 2);
  EXPECT_EQ(w.rowName, "row r1");
  EXPECT_EQ(w.variableName, "x2");
  EXPECT_TRUE(w.inStructure);
  EXPECT_NEAR(w.analytic, 2 * -1.3, 1e-12);
  EXPECT_NEAR(w.differenced, -1.3, 1e-8);
  EXPECT_NEAR(w.error, 1.3 / 1.3, 1e-7);  // |a - d| / max(1, |d|)
  const std::string text = formatDerivativeCheck(r, 1e-5);
  EXPECT_NE(text.find("FAILED"), std::string::npos) << text;
  EXPECT_NE(text.find("d[row r1] / d[x2]"), std::string::npos) << text;
}

TEST(WholeProgramDerivativeCheck, AnEntryMissingFromTheStructureIsReportedAsSuch) {
  ThreeRows program;
  program.missingStructure = true;
  const DerivativeCheckReport r = checkDerivatives(program, program.initialGuess());
  EXPECT_FALSE(r.passed);
  ASSERT_FALSE(r.worst.empty());
  EXPECT_EQ(r.worst.front().row, 2);
  EXPECT_EQ(r.worst.front().column, 2);
  EXPECT_FALSE(r.worst.front().inStructure);
  EXPECT_EQ(r.worst.front().analytic, 0);
  EXPECT_NEAR(r.worst.front().differenced, 3 * 2.1 * 2.1, 1e-6);
  EXPECT_NE(formatDerivativeCheck(r, 1e-5).find("not in the Jacobian's structure"), std::string::npos);
}

TEST(WholeProgramDerivativeCheck, AWrongGradientEntryIsTheObjectivesRow) {
  ThreeRows program;
  program.wrongGradient = true;
  const DerivativeCheckReport r = checkDerivatives(program, program.initialGuess());
  EXPECT_FALSE(r.passed);
  ASSERT_FALSE(r.worst.empty());
  EXPECT_EQ(r.worst.front().row, -1);
  EXPECT_EQ(r.worst.front().rowName, "objective");
  EXPECT_EQ(r.worst.front().variableName, "x0");
  EXPECT_NEAR(r.worstGradientError, 0.7 / 1.4, 1e-6);
  EXPECT_LT(r.worstJacobianError, 1e-8);
}

TEST(WholeProgramDerivativeCheck, WorstCountLimitsTheListAndAWrongSizedPointIsAnError) {
  ThreeRows program;
  program.wrongJacobianEntry = program.wrongGradient = true;
  DerivativeCheckOptions options;
  options.worstCount = 1;
  EXPECT_EQ(checkDerivatives(program, program.initialGuess(), options).worst.size(), 1u);
  options.worstCount = 0;
  const DerivativeCheckReport none = checkDerivatives(program, program.initialGuess(), options);
  EXPECT_TRUE(none.worst.empty());
  EXPECT_EQ(none.entriesAboveTolerance, 2);
  EXPECT_THROW(checkDerivatives(program, Eigen::VectorXd::Zero(2)), Error);
}

TEST(ConstraintViolations, WorstFirstByNameAndRowsWithinBoundsLeftOut) {
  ThreeRows program;
  // x = (0.7, -1.3, 2.1): r0 = -0.6 (1 below 1: 1.6), r1 = -2.73 (2.73 below 0), r2 = 9.261 (holds).
  const auto v = worstConstraintViolations(program, program.initialGuess());
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].row, 1);
  EXPECT_EQ(v[0].name, "row r1");
  EXPECT_NEAR(v[0].violation, 2.73, 1e-12);
  EXPECT_NEAR(v[0].value, -2.73, 1e-12);
  EXPECT_EQ(v[1].row, 0);
  EXPECT_NEAR(v[1].violation, 1.6, 1e-12);
  EXPECT_EQ(worstConstraintViolations(program, program.initialGuess(), 1).size(), 1u);
  const std::string text = formatViolations(v);
  EXPECT_NE(text.find("row r1 = -2.73 (bounds 0, 4)"), std::string::npos) << text;
  EXPECT_NE(text.find("row r0 = -0.6 (bounds 1, 1)"), std::string::npos) << text;
  // A feasible point has none.
  EXPECT_TRUE(worstConstraintViolations(program, Eigen::Vector3d(0.5, 0.5, 1)).empty());
}

/// A test-only path constraint, qd_tx^2 <= 100, whose Jacobian is deliberately wrong: it reports
/// d(qd^2)/dqd as 3 qd instead of 2 qd. The derivative check of a setup using it must name it.
class WrongSpeedSquared : public PathConstraint {
 public:
  std::string typeName() const override { return "WrongSpeedSquared"; }
  int numRows() const override { return 1; }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
    upper = Eigen::VectorXd::Constant(1, 100);
  }
  void evaluate(const PointState& p, Eigen::Ref<Eigen::VectorXd> values) const override { values[0] = p.qd[0] * p.qd[0]; }
  void jacobian(const PointState& p, PointJacobian& J) const override {
    J.resize(1, static_cast<int>(p.q.size()));
    J.qd(0, 0) = 3 * p.qd[0];  // the bug
  }
  void sparsity(int n, PointSparsity& s) const override {
    s.fill(1, n, false, false, false, false);
    s.qd(0, 0) = true;
  }
  std::string rowName(int) const override { return "tx speed squared"; }
};

std::string particleSetup(const std::string& extraConstraint) {
  return R"(<SpacetimeTool name="particle_check">
    <model_file>)" + std::string(SPACETIME_SOURCE_DIR) + R"(/Models/particle.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization><PiecewiseLinear name="mesh"><num_intervals>10</num_intervals></PiecewiseLinear></parameterization>
    <objectives><Effort name="fuel"/></objectives>
    <constraints>
        <PoseAtTime name="start"><time>start</time><coordinates>tx ty</coordinates><values>0 0</values><speeds>0 0</speeds></PoseAtTime>
        <PoseAtTime name="end"><time>end</time><coordinates>tx ty</coordinates><values>1 0</values></PoseAtTime>
        )" + extraConstraint + R"(
    </constraints>
    <solver><IpoptSolver name="ipopt"/></solver>
</SpacetimeTool>
)";
}

std::unique_ptr<SpacetimeTool> readTestSetup(const std::string& xml, Registry& registry) {
  const auto dir = std::filesystem::temp_directory_path() / ("spacetime_diagnostics_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / (std::to_string(std::hash<std::string>()(xml)) + ".xml");
  std::ofstream(file) << xml;
  auto tool = readSetup(file.string(), registry);
  std::filesystem::remove_all(dir);
  return tool;
}

TEST(WholeProgramDerivativeCheck, ASetupsWrongTermDerivativeIsNamedByComponentTimeAndRow) {
  Registry registry;
  registerCoreComponents(registry);
  registry.loadBuiltins();
  registry.add<WrongSpeedSquared>("Test only: qd_tx^2 <= 100 with a wrong Jacobian.");

  auto clean = readTestSetup(particleSetup(""), registry);
  const DerivativeCheckReport ok = clean->checkDerivatives();
  EXPECT_TRUE(ok.passed) << formatDerivativeCheck(ok, 1e-5);
  EXPECT_LT(ok.worstJacobianError, 1e-7);
  EXPECT_LT(ok.worstGradientError, 1e-7);

  auto buggy = readTestSetup(particleSetup(R"(<WrongSpeedSquared name="buggy"/>)"), registry);
  const DerivativeCheckReport r = buggy->checkDerivatives();
  ASSERT_FALSE(r.passed);
  ASSERT_FALSE(r.worst.empty());
  EXPECT_EQ(r.numVariables, 2 * 11);
  // Every entry above the tolerance is the buggy constraint's (the rest of the problem is right),
  // named with its type, name, time and row, and with the node variable it differentiates by.
  for (const DerivativeDisagreement& e : r.worst) {
    if (e.error <= 1e-5) continue;
    EXPECT_EQ(e.rowName.rfind("WrongSpeedSquared 'buggy' at t = ", 0), 0u) << e.rowName;
    EXPECT_NE(e.rowName.find(" s: tx speed squared"), std::string::npos) << e.rowName;
    EXPECT_NE(e.variableName.find("coordinate 0 at node "), std::string::npos) << e.variableName;
    EXPECT_TRUE(e.inStructure);
    // 3 qd instead of 2 qd: the analytic entry is 1.5 times the differenced one.
    EXPECT_NEAR(e.analytic / e.differenced, 1.5, 1e-5);
  }
  EXPECT_GT(r.worst.front().error, 1e-2);
  EXPECT_GT(r.entriesAboveTolerance, 0);
}

}  // namespace
}  // namespace spacetime
