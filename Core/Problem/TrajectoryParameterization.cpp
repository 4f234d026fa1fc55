#include "Core/Problem/TrajectoryParameterization.h"

#include <algorithm>

#include "Core/Common/Error.h"

namespace spacetime {

void TrajectoryParameterization::linearConstraints(SparseRows& A, Eigen::VectorXd& lower,
                                                   Eigen::VectorXd& upper) const {
  A.resize(0, numVariables());
  lower.resize(0);
  upper.resize(0);
}

TrajectoryParameterization::LinearRowDescription TrajectoryParameterization::describeLinearConstraint(int index) const {
  LinearRowDescription row;
  row.what = "linear constraint " + std::to_string(index);
  return row;
}

std::string TrajectoryParameterization::variableName(int i) const {
  return typeName() + " variable " + std::to_string(i);
}

std::vector<double> TrajectoryParameterization::meshKnots() const {
  const int N = meshSize();
  std::vector<double> knots(N + 1);
  for (int i = 0; i <= N; ++i) knots[i] = static_cast<double>(i) / N;
  return knots;
}

void TrajectoryParameterization::splitIntervals(const std::vector<int>&) {
  throw Error(typeName() + " '" + name() + "' has no mesh refinement: its mesh is uniform");
}

Eigen::VectorXd TrajectoryParameterization::fitMotion(
    const std::function<void(double s, Side side, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq)>&
        motion) const {
  return fit([&](double s) {
    Eigen::VectorXd q, dq, ddq;
    motion(s, Side::Either, q, dq, ddq);
    return q;
  });
}

std::vector<Side> TrajectoryParameterization::evaluationSides() const {
  return std::vector<Side>(evaluationTimes().size(), Side::Either);
}

std::vector<std::pair<int, double>> TrajectoryParameterization::pointInterpolation(double s, Side side) const {
  const std::vector<double> times = evaluationTimes();
  const int K = static_cast<int>(times.size());
  if (K == 0) return {};
  // The points around s: the last at or before it and the first after it; at a shared time the
  // side picks the point (the first is the end of the phase before).
  const int before = static_cast<int>(std::upper_bound(times.begin(), times.end(), s) - times.begin()) - 1;
  if (before < 0) return {{0, 1.0}};
  if (times[before] == s) {
    const int first = static_cast<int>(std::lower_bound(times.begin(), times.end(), s) - times.begin());
    return {{side == Side::Before ? first : before, 1.0}};
  }
  if (before == K - 1) return {{K - 1, 1.0}};
  const double w = (s - times[before]) / (times[before + 1] - times[before]);
  return {{before, 1 - w}, {before + 1, w}};
}

std::vector<std::vector<std::pair<int, double>>> TrajectoryParameterization::interpolationControlPoints() const {
  std::vector<std::vector<std::pair<int, double>>> out;
  for (int k = 0; k < static_cast<int>(evaluationTimes().size()); ++k) out.push_back({{k, 1.0}});
  return out;
}

void TrajectoryParameterization::setPhaseBoundaries(std::vector<double> boundaries) {
  boundaries.erase(std::remove_if(boundaries.begin(), boundaries.end(), [](double s) { return !(s > 0 && s < 1); }),
                   boundaries.end());
  std::sort(boundaries.begin(), boundaries.end());
  // Times that differ by rounding only (the same touchdown computed twice) are one boundary.
  boundaries.erase(std::unique(boundaries.begin(), boundaries.end(), [](double a, double b) { return b - a < 1e-12; }),
                   boundaries.end());
  phaseBoundaries_ = std::move(boundaries);
}

}  // namespace spacetime
