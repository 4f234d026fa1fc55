// IpoptSolver's own options: output_file and file_print_level, and that <options> reach Ipopt (the
// rest is exercised by every setup test and IpoptOptionsTest; bad values are in Tests/Malformed).
#include "Plugins/Solvers/IpoptSolver.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "Core/Common/Interruption.h"

namespace spacetime {
namespace {

/// min (x0 - 1)^2 + (x1 - 2)^2 subject to x0 + x1 = 1.
class SmallProgram : public NonlinearProgram {
 public:
  int numVariables() const override { return 2; }
  int numConstraints() const override { return 1; }
  void variableBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l = Eigen::VectorXd::Constant(2, -1e20);
    u = Eigen::VectorXd::Constant(2, 1e20);
  }
  void constraintBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l = Eigen::VectorXd::Ones(1);
    u = Eigen::VectorXd::Ones(1);
  }
  Eigen::VectorXd initialGuess() const override { return Eigen::VectorXd::Zero(2); }
  double objective(const Eigen::VectorXd& x) override { return std::pow(x[0] - 1, 2) + std::pow(x[1] - 2, 2); }
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g.resize(2);
    g << 2 * (x[0] - 1), 2 * (x[1] - 2);
  }
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& c) override {
    c.resize(1);
    c[0] = x[0] + x[1];
  }
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = {0, 0};
    cols = {0, 1};
  }
  void jacobianValues(const Eigen::VectorXd&, Eigen::VectorXd& v) override { v = Eigen::VectorXd::Ones(2); }
};

/// min (x0^2 - 1)^2 + x1^2 subject to x1 = x0 / 2, from x0 = 0.1, where the Hessian has negative
/// curvature along the constraint: minimizers x0 = +-sqrt(7/8), x1 = x0 / 2.
class DoubleWellProgram : public SmallProgram {
 public:
  void constraintBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l = Eigen::VectorXd::Zero(1);
    u = Eigen::VectorXd::Zero(1);
  }
  Eigen::VectorXd initialGuess() const override { return Eigen::Vector2d(0.1, 0.05); }
  double objective(const Eigen::VectorXd& x) override { return std::pow(x[0] * x[0] - 1, 2) + x[1] * x[1]; }
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g.resize(2);
    g << 4 * x[0] * (x[0] * x[0] - 1), 2 * x[1];
  }
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& c) override {
    c.resize(1);
    c[0] = x[1] - x[0] / 2;
  }
  void jacobianValues(const Eigen::VectorXd&, Eigen::VectorXd& v) override { v = Eigen::Vector2d(-0.5, 1); }
  bool hasHessian() const override { return true; }
  void hessianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = {0, 1};
    cols = {0, 1};
  }
  void hessianValues(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd&, Eigen::VectorXd& v) override {
    v = Eigen::Vector2d(sigma * (12 * x[0] * x[0] - 4), 2 * sigma);
  }
};

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path ipoptOutputFolder() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto dir = std::filesystem::temp_directory_path() / ("spacetime_ipopt_" + test + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

/// SmallProgram's objective times `factor`, with a force scale: min factor ((x0 - 1)^2 + (x1 - 2)^2)
/// subject to x0 + x1 = 1, minimizer (0, 1), objective 5 factor at the start (0, 0).
class ScaledSmallProgram : public SmallProgram {
 public:
  ScaledSmallProgram(double factor, double forceScale) : factor_(factor), forceScale_(forceScale) {}
  double objective(const Eigen::VectorXd& x) override { return factor_ * SmallProgram::objective(x); }
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    SmallProgram::objectiveGradient(x, g);
    g *= factor_;
  }
  double forceScale() const override { return forceScale_; }

 private:
  double factor_, forceScale_;
};

/// The note a solve's result carries when Ipopt saw its objective scaled; empty when it did not.
std::string scalingNote(const SolverResult& r) {
  for (const std::string& note : r.notes)
    if (note.find("scale_objective") != std::string::npos) return note;
  return {};
}

TEST(IpoptSolver, AnObjectiveMoreThanAHundredTimesBelowTheWeightIsScaledUpToItAndReportedUnscaled) {
  const auto folder = ipoptOutputFolder();
  IpoptSolver solver;
  solver.setName("ipopt");
  solver.output_file.set((folder / "ipopt.txt").string());
  solver.options.set("print_user_options", "yes");
  ScaledSmallProgram small(1e-3, 10);  // 0.005 at the start against 10 N: Ipopt sees it times 2000
  SolverResult r = solver.solve(small);
  // Ipopt's stopping tolerances are scaled with it, so that they mean what they say of the
  // problem as stated.
  const std::string text = readAll(folder / "ipopt.txt");
  std::filesystem::remove_all(folder);
  EXPECT_NE(text.find("obj_scaling_factor = 2000"), std::string::npos) << text.substr(0, 3000);
  EXPECT_NE(text.find("tol = 2e-05"), std::string::npos) << text.substr(0, 3000);
  EXPECT_NE(text.find("acceptable_tol = 0.002"), std::string::npos) << text.substr(0, 3000);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_NEAR(r.x[0], 0, 1e-8);
  EXPECT_NEAR(r.x[1], 1, 1e-8);
  EXPECT_NEAR(r.objective, 2e-3, 1e-12);  // 1e-3 ((0 - 1)^2 + (1 - 2)^2), not scaled
  EXPECT_NE(scalingNote(r).find("multiplied by 2000 "), std::string::npos) << scalingNote(r);

  // A later solve of the same solver (a refinement round, from near the solution) keeps the factor.
  ScaledSmallProgram later(1e-3, 10);
  r = solver.solve(later);
  EXPECT_NE(scalingNote(r).find("multiplied by 2000 "), std::string::npos) << scalingNote(r);

  IpoptSolver capped;  // at most 1e4
  ScaledSmallProgram tiny(1e-9, 10);
  r = capped.solve(tiny);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_NE(scalingNote(r).find("multiplied by 1e+04 "), std::string::npos) << scalingNote(r);
}

TEST(IpoptSolver, AnObjectiveWithinAHundredTimesOfTheWeightOrWithoutOneOrWithScalingOffOrTheUsersIsLeftToIpopt) {
  for (const auto& [factor, forceScale, scale] : {std::tuple{1e-3, 0.4, true},  // 80 times below the weight
                                                  std::tuple{1e-3, 0.0, true},  // no weight (no gravity)
                                                  std::tuple{1e-3, 10.0, false}}) {
    SCOPED_TRACE("factor " + std::to_string(factor) + ", force scale " + std::to_string(forceScale));
    IpoptSolver solver;
    solver.scale_objective = scale;
    ScaledSmallProgram program(factor, forceScale);
    const SolverResult r = solver.solve(program);
    ASSERT_TRUE(r.success) << r.status;
    EXPECT_EQ(scalingNote(r), "");
    EXPECT_NEAR(r.x[1], 1, 1e-8);
  }
  // The user's own factor is the scaling.
  IpoptSolver solver;
  solver.options.set("obj_scaling_factor", "3");
  ScaledSmallProgram program(1e-3, 10);
  const SolverResult r = solver.solve(program);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_EQ(scalingNote(r), "");
}

TEST(IpoptSolver, OutputFileGetsIpoptsReportInAFolderItCreates) {
  const auto folder = ipoptOutputFolder();
  IpoptSolver solver;
  solver.setName("ipopt");
  EXPECT_EQ(solver.file_print_level, 5);
  EXPECT_EQ(solver.output_file.text(), "");
  solver.hessian_approximation = std::string("limited-memory");
  solver.output_file.set((folder / "nested" / "ipopt.txt").string());
  SmallProgram program;
  const SolverResult r = solver.solve(program);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_NEAR(r.x[0], 0, 1e-7);
  EXPECT_NEAR(r.x[1], 1, 1e-7);
  const std::string text = readAll(folder / "nested" / "ipopt.txt");
  EXPECT_NE(text.find("Number of Iterations"), std::string::npos) << text;
  EXPECT_NE(text.find("EXIT: Optimal Solution Found."), std::string::npos) << text;
  std::filesystem::remove_all(folder);
}

TEST(IpoptSolver, FilePrintLevelZeroWritesNothingAndOutOfRangeIsAnInputError) {
  const auto folder = ipoptOutputFolder();
  IpoptSolver solver;
  solver.setName("ipopt");
  solver.hessian_approximation = std::string("limited-memory");
  solver.output_file.set((folder / "ipopt.txt").string());
  solver.file_print_level = 0;
  SmallProgram program;
  ASSERT_TRUE(solver.solve(program).success);
  EXPECT_EQ(readAll(folder / "ipopt.txt").find("Number of Iterations"), std::string::npos);
  solver.file_print_level = 13;
  EXPECT_THROW(solver.validate(), InputError);
  solver.file_print_level = -1;
  EXPECT_THROW(solver.validate(), InputError);
  solver.file_print_level = 12;
  solver.output_file.set(folder.string());
  EXPECT_THROW(solver.validate(), InputError);  // a folder
  std::filesystem::remove_all(folder);
}

TEST(IpoptSolver, InertiaCorrectionFromTheLastRegularizationReachesTheSameMinimizer) {
  // from_last shows Ipopt one more variable (its structurally zero Hessian row is what turns on
  // Ipopt's start-from-the-last-regularization mode) and hands back the program's own; both
  // modes regularize their way out of the negative curvature to the same minimizer.
  const auto folder = ipoptOutputFolder();
  for (const std::string mode : {"unregularized", "from_last"}) {
    SCOPED_TRACE(mode);
    IpoptSolver solver;
    solver.setName("ipopt");
    solver.hessian_approximation = std::string("exact");
    solver.inertia_correction = mode;
    solver.output_file.set((folder / (mode + ".txt")).string());
    DoubleWellProgram program;
    const SolverResult r = solver.solve(program);
    ASSERT_TRUE(r.success) << r.status;
    ASSERT_EQ(r.x.size(), 2);
    EXPECT_NEAR(r.x[0], std::sqrt(7.0 / 8), 1e-8);
    EXPECT_NEAR(r.x[1], std::sqrt(7.0 / 8) / 2, 1e-8);
    const std::string text = readAll(folder / (mode + ".txt"));
    const std::string variables = mode == "from_last" ? "3" : "2";
    EXPECT_NE(text.find("Total number of variables............................:        " + variables),
              std::string::npos)
        << text;
  }
  IpoptSolver solver;
  solver.inertia_correction = std::string("from_first");
  EXPECT_THROW(solver.validate(), InputError);
  std::filesystem::remove_all(folder);
}

TEST(IpoptSolver, AnInterruptionStopsTheSolveAtTheEndOfItsIterationWithThatPoint) {
  IpoptSolver solver;
  solver.setName("ipopt");
  DoubleWellProgram program;
  requestInterruption();  // as Ctrl-C under the tool's InterruptionHandler
  const SolverResult r = solver.solve(program);
  clearInterruption();
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.status, "Interrupted");
  EXPECT_EQ(r.iterations, 0);  // the first iteration's end: the starting point
  ASSERT_EQ(r.x.size(), 2);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_TRUE(r.whatToTry.empty());  // nothing failed
  const SolverResult again = solver.solve(program);  // cleared: the next solve runs to its end
  EXPECT_TRUE(again.success) << again.status;
}

TEST(IpoptSolver, TheDefaultsAreTheExactHessianAndMumps) {
  const IpoptSolver solver;
  EXPECT_EQ(solver.hessian_approximation.get(), "exact");
  EXPECT_EQ(solver.linear_solver.get(), "mumps");
  EXPECT_TRUE(solver.retry_with_mumps.get());
}

TEST(IpoptSolver, AnLdltSolveThatStopsShortIsSolvedAgainWithMumpsAndSaysSo) {
  // One iteration stops any solve short (Maximum_Iterations_Exceeded); Ipopt's report names the
  // linear solver of the last solve (ma27 is the entry point ldlt answers through).
  const auto folder = ipoptOutputFolder();
  auto linearSolverLine = [](const std::string& text) {
    const auto at = text.find("linear_solver");
    return at == std::string::npos ? std::string("(not set)") : text.substr(at, text.find('\n', at) - at);
  };
  for (const bool retry : {true, false}) {
    SCOPED_TRACE(retry);
    IpoptSolver solver;
    solver.setName("ipopt");
    solver.linear_solver = std::string("ldlt");
    solver.retry_with_mumps = retry;
    solver.max_iterations = 1;
    solver.options.set("print_user_options", "yes");
    const auto file = folder / "report.txt";
    solver.output_file.set(file.string());
    DoubleWellProgram program;
    const SolverResult first = solver.solve(program);
    EXPECT_EQ(first.status, "Maximum_Iterations_Exceeded");
    if (!retry) {
      EXPECT_TRUE(first.notes.empty());
      EXPECT_NE(linearSolverLine(readAll(file)).find("ma27"), std::string::npos) << linearSolverLine(readAll(file));
      continue;
    }
    ASSERT_EQ(first.notes.size(), 1u);
    EXPECT_NE(first.notes[0].find("ldlt ended Maximum_Iterations_Exceeded after 1 iterations; solved again from "
                                  "the same start with mumps"),
              std::string::npos)
        << first.notes[0];
    EXPECT_NE(linearSolverLine(readAll(file)).find("mumps"), std::string::npos) << linearSolverLine(readAll(file));
    // The same solver's next solve goes to mumps at once.
    const SolverResult second = solver.solve(program);
    ASSERT_EQ(second.notes.size(), 1u);
    EXPECT_NE(second.notes[0].find("solved with mumps: ldlt did not succeed on an earlier solve"), std::string::npos);
    EXPECT_NE(linearSolverLine(readAll(file)).find("mumps"), std::string::npos);
  }
  std::filesystem::remove_all(folder);
}

TEST(IpoptSolver, TheLdltLinearSolverReachesTheMinimizersMumpsReaches) {
  // SparseLdlt stands in for Ipopt's MA27 for the solve: with the limited-memory Hessian, and with
  // the exact one through negative curvature under from_last (which needs the extra variable's
  // zero row reported singular, as MUMPS does).
  for (const std::string hessian : {"limited-memory", "exact"}) {
    SCOPED_TRACE(hessian);
    std::vector<Eigen::VectorXd> minimizers;
    for (const std::string linear : {"mumps", "ldlt"}) {
      IpoptSolver solver;
      solver.setName("ipopt");
      solver.hessian_approximation = hessian;
      solver.linear_solver = linear;
      DoubleWellProgram program;
      const SolverResult r = solver.solve(program);
      ASSERT_TRUE(r.success) << linear << ": " << r.status;
      minimizers.push_back(r.x);
    }
    EXPECT_NEAR(minimizers[1][0], std::sqrt(7.0 / 8), 1e-8);
    EXPECT_LT((minimizers[0] - minimizers[1]).lpNorm<Eigen::Infinity>(), 1e-8);
  }
  IpoptSolver solver;
  solver.linear_solver = std::string("ma27");
  EXPECT_THROW(solver.validate(), InputError);
}

TEST(IpoptSolver, WithLdltIpoptTakesTheStepsAsSolvedUnlessTheOptionsSayNo) {
  // SparseLdlt refines its own solves, so Ipopt's fast_step_computation is on with ldlt (not with
  // MUMPS); <options> may turn it off. Ipopt's report lists the options as they were set.
  const auto folder = ipoptOutputFolder();
  auto report = [&](const std::string& linear, const std::string& fastStep) {
    IpoptSolver solver;
    solver.setName("ipopt");
    solver.hessian_approximation = std::string("exact");
    solver.linear_solver = linear;
    solver.options.set("print_user_options", "yes");
    if (!fastStep.empty()) solver.options.set("fast_step_computation", fastStep);
    const auto file = folder / (linear + fastStep + ".txt");
    solver.output_file.set(file.string());
    DoubleWellProgram program;
    const SolverResult r = solver.solve(program);
    EXPECT_TRUE(r.success) << linear << ": " << r.status;
    EXPECT_NEAR(std::abs(r.x[0]), std::sqrt(7.0 / 8), 1e-8) << linear;
    return readAll(file);
  };
  auto fastStepLine = [](const std::string& text) {
    const auto at = text.find("fast_step_computation");
    return at == std::string::npos ? std::string("(not set)") : text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_NE(fastStepLine(report("ldlt", "")).find("= yes"), std::string::npos) << fastStepLine(report("ldlt", ""));
  EXPECT_NE(fastStepLine(report("ldlt", "no")).find("= no"), std::string::npos);
  EXPECT_EQ(fastStepLine(report("mumps", "")), "(not set)");
  std::filesystem::remove_all(folder);
}

TEST(IpoptOptions, TheOptionsReachIpopt) {
  // A bound on the iterates that the first step (from x = 0) exceeds: the status shows Ipopt
  // applied it. (Not max_cpu_time: with a coarse CPU clock a fast iteration can measure 0 s.)
  IpoptSolver limited;
  limited.hessian_approximation = std::string("limited-memory");
  limited.options.set("diverging_iterates_tol", "1e-20");
  SmallProgram program;
  EXPECT_EQ(limited.solve(program).status, "Diverging_Iterates");
  // Set in code, checked the same way.
  IpoptSolver solver;
  solver.hessian_approximation = std::string("limited-memory");
  solver.options.set("mu_strategy", "adaptive");
  EXPECT_NO_THROW(solver.validate());
  EXPECT_TRUE(solver.solve(program).success);
  solver.options.set("mu_strategy", "quick");
  EXPECT_THROW(solver.validate(), InputError);
  EXPECT_THROW(solver.solve(program), InputError);  // solve validates first
}

}  // namespace
}  // namespace spacetime
