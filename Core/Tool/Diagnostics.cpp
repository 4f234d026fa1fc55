#include "Core/Tool/Diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <sstream>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"

namespace spacetime {

namespace {

std::string shortNumber(double v) { return formatShort(v); }

std::string boundText(double b) { return isFiniteBound(b) ? shortNumber(b) : (b < 0 ? "-inf" : "inf"); }

/// Keeps the `capacity` largest-error entries seen (a min-heap on error).
class WorstEntries {
 public:
  explicit WorstEntries(int capacity) : capacity_(std::max(0, capacity)) {}
  bool wants(double error) const {
    return capacity_ > 0 && (static_cast<int>(heap_.size()) < capacity_ || error > heap_.top().error);
  }
  void add(DerivativeDisagreement d) {
    heap_.push(std::move(d));
    if (static_cast<int>(heap_.size()) > capacity_) heap_.pop();
  }
  std::vector<DerivativeDisagreement> sorted() {
    std::vector<DerivativeDisagreement> out;
    for (; !heap_.empty(); heap_.pop()) out.push_back(heap_.top());
    std::reverse(out.begin(), out.end());
    return out;
  }

 private:
  struct Smaller {
    bool operator()(const DerivativeDisagreement& a, const DerivativeDisagreement& b) const { return a.error > b.error; }
  };
  int capacity_;
  std::priority_queue<DerivativeDisagreement, std::vector<DerivativeDisagreement>, Smaller> heap_;
};

}  // namespace

std::vector<ConstraintViolation> worstConstraintViolations(NonlinearProgram& program, const Eigen::VectorXd& x,
                                                           int count, double tolerance) {
  Eigen::VectorXd g, lower, upper;
  program.constraints(x, g);
  program.constraintBounds(lower, upper);
  std::vector<ConstraintViolation> all;
  for (int i = 0; i < g.size(); ++i) {
    double violation = 0, accepted = 0;
    if (isFiniteBound(lower[i]) && g[i] < lower[i]) {
      violation = lower[i] - g[i];
      accepted = tolerance * std::max(1.0, std::abs(lower[i]));
    }
    if (isFiniteBound(upper[i]) && g[i] > upper[i]) {
      violation = g[i] - upper[i];
      accepted = tolerance * std::max(1.0, std::abs(upper[i]));
    }
    if (std::isnan(g[i])) violation = std::numeric_limits<double>::infinity();
    if (violation > accepted) all.push_back({i, {}, "", g[i], lower[i], upper[i], violation});
  }
  const size_t keep = std::min(all.size(), static_cast<size_t>(std::max(0, count)));
  std::partial_sort(all.begin(), all.begin() + keep, all.end(),
                    [](const ConstraintViolation& a, const ConstraintViolation& b) { return a.violation > b.violation; });
  all.resize(keep);
  for (auto& v : all) {
    v.info = program.describeConstraint(v.row, x);
    v.name = constraintRowText(v.info);
  }
  return all;
}

std::string formatViolations(const std::vector<ConstraintViolation>& violations) {
  std::ostringstream out;
  for (const auto& v : violations) {
    char head[32];
    std::snprintf(head, sizeof(head), "  %9.3e  ", v.violation);
    out << head << v.name << " = " << shortNumber(v.value) << " (bounds " << boundText(v.lower) << ", "
        << boundText(v.upper) << ")\n";
  }
  return out.str();
}

DerivativeCheckReport checkDerivatives(NonlinearProgram& program, const Eigen::VectorXd& x,
                                       const DerivativeCheckOptions& options) {
  const int n = program.numVariables(), m = program.numConstraints();
  if (x.size() != n)
    throw Error("the derivative check's point has " + std::to_string(x.size()) + " variables, the problem " +
                std::to_string(n));
  DerivativeCheckReport report;
  report.numVariables = n;
  report.numConstraints = m;

  // The analytic side, once: gradient and the Jacobian's entries grouped by column (an entry
  // listed twice is summed, as Ipopt does).
  Eigen::VectorXd gradient, values;
  program.objectiveGradient(x, gradient);
  std::vector<int> rows, cols;
  program.jacobianStructure(rows, cols);
  program.jacobianValues(x, values);
  report.jacobianEntries = static_cast<int>(rows.size());
  std::vector<std::vector<int>> entriesOfColumn(n);
  for (size_t k = 0; k < rows.size(); ++k) entriesOfColumn[cols[k]].push_back(static_cast<int>(k));

  WorstEntries worst(options.worstCount);
  Eigen::VectorXd xp = x, gPlus, gMinus, analytic = Eigen::VectorXd::Zero(m);
  std::vector<char> inStructure(m, 0);
  auto consider = [&](int row, int column, double a, double d, bool structural) {
    const double error = std::abs(a - d) / std::max(1.0, std::abs(d));
    if (!(error <= options.tolerance)) ++report.entriesAboveTolerance;  // NaN counts
    double& worstOfKind = row < 0 ? report.worstGradientError : report.worstJacobianError;
    worstOfKind = std::isnan(error) ? error : std::max(worstOfKind, error);
    const double key = std::isnan(error) ? std::numeric_limits<double>::infinity() : error;
    if (key > 0 && worst.wants(key)) {
      DerivativeDisagreement e;
      e.row = row;
      e.column = column;
      e.analytic = a;
      e.differenced = d;
      e.error = key;
      e.inStructure = structural;
      worst.add(std::move(e));
    }
  };
  for (int j = 0; j < n; ++j) {
    const double h = options.relativeStep * std::max(1.0, std::abs(x[j]));
    xp[j] = x[j] + h;
    const double fPlus = program.objective(xp);
    program.constraints(xp, gPlus);
    xp[j] = x[j] - h;
    const double fMinus = program.objective(xp);
    program.constraints(xp, gMinus);
    xp[j] = x[j];
    consider(-1, j, gradient[j], (fPlus - fMinus) / (2 * h), true);
    for (int k : entriesOfColumn[j]) {
      analytic[rows[k]] += values[k];
      inStructure[rows[k]] = 1;
    }
    for (int i = 0; i < m; ++i) consider(i, j, analytic[i], (gPlus[i] - gMinus[i]) / (2 * h), inStructure[i]);
    for (int k : entriesOfColumn[j]) {
      analytic[rows[k]] = 0;
      inStructure[rows[k]] = 0;
    }
  }
  report.worst = worst.sorted();
  for (auto& e : report.worst) {
    e.rowName = e.row < 0 ? "objective" : constraintRowText(program.describeConstraint(e.row, x));
    e.variableName = program.variableName(e.column);
  }
  report.passed = report.entriesAboveTolerance == 0;
  return report;
}

std::string formatDerivativeCheck(const DerivativeCheckReport& r, double tolerance) {
  std::ostringstream out;
  out << (r.passed ? "passed" : "FAILED") << ": " << r.numVariables << " gradient entries and " << r.numVariables
      << " x " << r.numConstraints << " Jacobian entries (" << r.jacobianEntries
      << " in the structure) against central differences; worst relative error: gradient "
      << shortNumber(r.worstGradientError) << ", Jacobian " << shortNumber(r.worstJacobianError) << "; "
      << r.entriesAboveTolerance << " above the tolerance " << shortNumber(tolerance) << "\n";
  if (!r.worst.empty()) out << "worst entries (relative error, analytic vs differenced, where):\n";
  for (const auto& e : r.worst) {
    char head[96];
    std::snprintf(head, sizeof(head), "  %9.3e  %13.6e vs %13.6e  ", e.error, e.analytic, e.differenced);
    out << head << (e.row < 0 ? "objective gradient" : "d[" + e.rowName + "]") << " / d[" << e.variableName << "]"
        << (e.row < 0 ? "" : " (row " + std::to_string(e.row) + ")") << " (variable " << e.column << ")"
        << (e.inStructure ? "" : " [not in the Jacobian's structure]") << "\n";
  }
  return out.str();
}

}  // namespace spacetime
