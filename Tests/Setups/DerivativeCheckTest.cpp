// Every setup in Setups/*.xml (globbed at run time: a new setup is covered without touching this
// file) through Ipopt's own derivative checker (derivative_test first-order, no iterations, its
// report read back from output_file), and through central differences of the whole decision
// vector at a far-from-the-guess point. See IpoptSolver.cpp for the checker's perturbation.
// Ipopt 3.11's checker compares every perturbed column with the whole Jacobian (O(variables x
// nonzeros): 50 s for the 2498 variables of luxo_jump), so it runs on the setups up to
// kIpoptCheckerMaxVariables; the central differences below cover every setup, the Luxo ones
// included.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "Core/Component/Registry.h"
#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Plugins/Solvers/IpoptSolver.h"

namespace spacetime {
namespace {

std::vector<std::filesystem::path> allSetups() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(SPACETIME_SOURCE_DIR) / "Setups"))
    if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path checkerFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spacetime_derivative_check_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// What Ipopt's derivative checker wrote (file_print_level 5).
struct CheckerReport {
  bool started = false;       ///< "Starting derivative checker for first derivatives."
  bool noErrors = false;      ///< "No errors detected by derivative checker."
  int reportedErrors = -1;    ///< N of "Derivative checker detected N error(s)."
  std::vector<std::string> flagged;  ///< the lines marked '*' (value ~ difference [relative error])
  int variables = -1, equalityEntries = -1, inequalityEntries = -1;
  int checked() const { return variables + equalityEntries + inequalityEntries; }
};

CheckerReport parseReport(const std::filesystem::path& file) {
  std::ifstream in(file);
  CheckerReport r;
  std::string line;
  std::smatch m;
  const std::regex detected(R"(Derivative checker detected\s+(\d+)\s+error)");
  const std::regex count(R"(^(Total number of variables|Number of nonzeros in equality constraint Jacobian|)"
                         R"(Number of nonzeros in inequality constraint Jacobian)\.*:\s*(\d+))");
  while (std::getline(in, line)) {
    if (line.find("Starting derivative checker for first derivatives") != std::string::npos) r.started = true;
    if (line.find("No errors detected by derivative checker") != std::string::npos) r.noErrors = true;
    if (std::regex_search(line, m, detected)) r.reportedErrors = std::stoi(m[1]);
    if (!line.empty() && line[0] == '*') r.flagged.push_back(line);
    if (std::regex_search(line, m, count)) {
      const int n = std::stoi(m[2]);
      if (m[1] == "Total number of variables") r.variables = n;
      else if (std::string(m[1]).find("inequality") != std::string::npos) r.inequalityEntries = n;
      else r.equalityEntries = n;
    }
  }
  return r;
}

/// Runs a setup with Ipopt's derivative checker and no iterations; returns the report.
CheckerReport checkWithIpopt(std::unique_ptr<SpacetimeTool> tool, const std::string& name) {
  auto* ipopt = dynamic_cast<IpoptSolver*>(&tool->solver.get());
  if (!ipopt) throw std::runtime_error(name + ": the derivative check needs an IpoptSolver");
  const auto folder = checkerFolder(name);
  const auto report = folder / "ipopt.txt";
  ipopt->derivative_test = std::string("first-order");
  ipopt->max_iterations = 0;
  ipopt->output_file.set(report.string());
  // The guess is no solution: replaying it would only cost time.
  if (!tool->verifier.has()) tool->verifier.set(std::make_unique<ForwardDynamicsVerifier>());
  tool->verifier->enabled = false;
  tool->run((folder / "results").string());  // Maximum_Iterations_Exceeded: no iterations asked for
  CheckerReport r = parseReport(report);
  std::filesystem::remove_all(folder);
  return r;
}

/// The problem a tool builds, built here to evaluate it directly.
struct BuiltProblem {
  std::unique_ptr<SpacetimeTool> tool;
  std::unique_ptr<Model> model;
  std::unique_ptr<SpacetimeProblem> problem;
  explicit BuiltProblem(const std::string& file) : tool(readSetup(file, test::builtinRegistry())) {
    model = Model::load(tool->model_file.resolved());
    SpacetimeProblem::TimeSettings times;
    times.initialTime = tool->time_range.get()[0];
    times.finalTime = tool->time_range.get()[1];
    if (tool->final_time_bounds.get().size() == 2) {
      times.freeFinalTime = true;
      times.finalTimeLower = tool->final_time_bounds.get()[0];
      times.finalTimeUpper = tool->final_time_bounds.get()[1];
    }
    std::vector<Objective*> objectives;
    for (const auto& o : tool->objectives.items()) objectives.push_back(o.get());
    std::vector<Constraint*> constraints;
    for (const auto& c : tool->constraints.items()) constraints.push_back(c.get());
    problem = std::make_unique<SpacetimeProblem>(*model, tool->parameterization.get(), objectives, constraints, times);
  }
};

constexpr int kIpoptCheckerMaxVariables = 1500;

TEST(DerivativeCheck, IpoptsCheckerFindsNoErrorInAnySetup) {
  const auto setups = allSetups();
  ASSERT_GE(setups.size(), 7u) << "Setups/*.xml not found";
  for (const auto& file : setups) {
    const std::string name = file.stem().string();
    SCOPED_TRACE(name);
    if (BuiltProblem(file.string()).problem->numVariables() > kIpoptCheckerMaxVariables) {
      std::printf("%-26s larger than %d variables: central differences only (next test)\n", name.c_str(),
                  kIpoptCheckerMaxVariables);
      continue;
    }
    const CheckerReport r = checkWithIpopt(readSetup(file.string(), test::builtinRegistry()), name);
    ASSERT_TRUE(r.started) << "the checker did not run";
    ASSERT_GT(r.variables, 0);
    ASSERT_GE(r.equalityEntries, 0);
    ASSERT_GE(r.inequalityEntries, 0);
    std::string flagged;
    for (const auto& l : r.flagged) flagged += "\n  " + l;
    EXPECT_TRUE(r.noErrors) << "Ipopt's derivative checker reports errors:" << flagged;
    EXPECT_EQ(r.reportedErrors, -1);
    EXPECT_TRUE(r.flagged.empty());
    std::printf("%-26s %5d gradient + %5d Jacobian entries checked, %s\n", name.c_str(), r.variables,
                r.equalityEntries + r.inequalityEntries,
                r.noErrors ? "no errors" : (std::to_string(r.flagged.size()) + " flagged").c_str());
    RecordProperty(name + "_entries_checked", std::to_string(r.checked()));
  }
}

/// A program whose gradient is wrong in one entry by 1e-3: the checker and the parse must see it.
class WrongGradient : public NonlinearProgram {
 public:
  int numVariables() const override { return 3; }
  int numConstraints() const override { return 1; }
  void variableBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l = Eigen::VectorXd::Constant(3, -1e20);
    u = Eigen::VectorXd::Constant(3, 1e20);
  }
  void constraintBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l = Eigen::VectorXd::Zero(1);
    u = Eigen::VectorXd::Zero(1);
  }
  Eigen::VectorXd initialGuess() const override { return Eigen::VectorXd::Constant(3, 0.5); }
  double objective(const Eigen::VectorXd& x) override { return x.squaredNorm() + std::sin(x[0] * x[1]); }
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g = 2 * x;
    g[0] += x[1] * std::cos(x[0] * x[1]);
    g[1] += x[0] * std::cos(x[0] * x[1]) * (1 + 1e-3);  // the bug
  }
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& c) override {
    c.resize(1);
    c[0] = x[0] + x[1] * x[2] - 1;
  }
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = {0, 0, 0};
    cols = {0, 1, 2};
  }
  void jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& v) override {
    v.resize(3);
    v << 1, x[2], x[1];
  }
};

TEST(DerivativeCheck, TheCheckerAndTheParseSeeAWrongGradientEntry) {
  const auto folder = checkerFolder("canary");
  IpoptSolver solver;
  solver.setName("ipopt");
  solver.hessian_approximation = std::string("limited-memory");
  solver.derivative_test = std::string("first-order");
  solver.max_iterations = 0;
  solver.output_file.set((folder / "ipopt.txt").string());
  WrongGradient program;
  solver.solve(program);
  const CheckerReport r = parseReport(folder / "ipopt.txt");
  EXPECT_TRUE(r.started);
  EXPECT_FALSE(r.noErrors);
  EXPECT_EQ(r.reportedErrors, 1);
  ASSERT_EQ(r.flagged.size(), 1u);
  EXPECT_NE(r.flagged[0].find("grad_f[          1]"), std::string::npos) << r.flagged[0];
  EXPECT_EQ(r.variables, 3);
  EXPECT_EQ(r.equalityEntries, 3);
  EXPECT_EQ(r.inequalityEntries, 0);
  std::filesystem::remove_all(folder);
}

TEST(DerivativeCheck, GradientAndJacobianEqualCentralDifferencesFarFromTheGuessInEverySetup) {
  // Where Ipopt's forward differences cannot tell (its default point, the guess +-10 in every
  // variable): central differences of the whole vector, Richardson-extrapolated from h and h/2
  // (error O(h^4)), relative to max(1, |difference|) as Ipopt measures.
  for (const auto& file : allSetups()) {
    const std::string name = file.stem().string();
    SCOPED_TRACE(name);
    BuiltProblem b(file.string());
    SpacetimeProblem& p = *b.problem;
    Eigen::VectorXd lower, upper;
    p.variableBounds(lower, upper);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-10, 10);
    Eigen::VectorXd x = p.initialGuess();
    for (int i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i] + u(rng), lower[i], upper[i]);
    Eigen::VectorXd gradient, values;
    p.objectiveGradient(x, gradient);
    std::vector<int> rows, cols;
    p.jacobianStructure(rows, cols);
    p.jacobianValues(x, values);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p.numConstraints(), p.numVariables());
    for (size_t k = 0; k < rows.size(); ++k) J(rows[k], cols[k]) += values[k];

    double worstGradient = 0, worstJacobian = 0;
    int worstVariable = 0, worstRow = 0, worstColumn = 0;
    for (int j = 0; j < x.size(); ++j) {
      auto central = [&](double h, double& df, Eigen::VectorXd& dc) {
        Eigen::VectorXd y = x, cPlus, cMinus;
        y[j] = x[j] + h;
        const double fPlus = p.objective(y);
        p.constraints(y, cPlus);
        y[j] = x[j] - h;
        const double fMinus = p.objective(y);
        p.constraints(y, cMinus);
        df = (fPlus - fMinus) / (2 * h);
        dc = (cPlus - cMinus) / (2 * h);
      };
      const double h = 1e-4 * std::max(1.0, std::abs(x[j]));
      double df1, df2;
      Eigen::VectorXd dc1, dc2;
      central(h, df1, dc1);
      central(h / 2, df2, dc2);
      const double df = (4 * df2 - df1) / 3;
      const Eigen::VectorXd dc = (4 * dc2 - dc1) / 3;
      const double eg = std::abs(gradient[j] - df) / std::max(1.0, std::abs(df));
      if (eg > worstGradient) worstGradient = eg, worstVariable = j;
      for (int r = 0; r < dc.size(); ++r) {
        const double e = std::abs(J(r, j) - dc[r]) / std::max(1.0, std::abs(dc[r]));
        if (e > worstJacobian) worstJacobian = e, worstRow = r, worstColumn = j;
      }
    }
    EXPECT_LT(worstGradient, 1e-6) << "gradient entry " << worstVariable << " (" << p.variableName(worstVariable) << ")";
    EXPECT_LT(worstJacobian, 1e-6) << "Jacobian entry (" << worstRow << ", " << worstColumn << "): "
                                   << constraintRowText(p.describeConstraint(worstRow, x)) << " / " << p.variableName(worstColumn);
    std::printf("%-26s worst relative error: gradient %.1e, Jacobian %.1e\n", name.c_str(), worstGradient,
                worstJacobian);
  }
}

}  // namespace
}  // namespace spacetime
