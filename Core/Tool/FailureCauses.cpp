#include "Core/Tool/FailureCauses.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "Core/Common/Text.h"

namespace spacetime {

namespace {

std::string fourDigits(double v) { return formatShort(v, 4); }

/// "at t = 0.5 s" or "on t = 0.2 to 0.9 s" over the times seen.
std::string timeSpan(double first, double last) {
  if (std::isnan(first)) return "";
  return first == last ? " at t = " + fourDigits(first) + " s"
                       : " on t = " + fourDigits(first) + " to " + fourDigits(last) + " s";
}

/// The rows of one component's quantity (a force limit's "x generalized force"), gathered.
struct RowGroup {
  std::string component, quantity;
  int rows = 0, atLower = 0, atUpper = 0;
  double lower = 0, upper = 0;  // the bounds reached
  double firstTime = NAN, lastTime = NAN;
  double worstMiss = 0, worstMissTime = NAN;
  void seeTime(const std::vector<double>& times) {
    if (times.empty()) return;
    if (std::isnan(firstTime) || times.front() < firstTime) firstTime = times.front();
    if (std::isnan(lastTime) || times.back() > lastTime) lastTime = times.back();
  }
  std::string what() const { return component + (quantity.empty() ? "" : ": " + quantity); }
};

}  // namespace

std::vector<std::string> physicalCauses(NonlinearProgram& program, const Eigen::VectorXd& x, double tolerance,
                                        int count) {
  const double activeTolerance = std::max(1e-6, 10 * tolerance);
  std::vector<std::pair<double, std::string>> ranked;  // (rank, sentence): variables first, then by points

  Eigen::VectorXd xl, xu;
  program.variableBounds(xl, xu);
  for (int i = 0; i < x.size(); ++i)
    for (double b : {xl[i], xu[i]})
      if (isFiniteBound(b) && xl[i] < xu[i] && std::abs(x[i] - b) <= activeTolerance * std::max(1.0, std::abs(b)))
        ranked.emplace_back(1e300, "the " + program.variableName(i) + " is at its " +
                                       (b == xu[i] ? "upper" : "lower") + " bound " + fourDigits(b) +
                                       ": the task may need it beyond that bound");

  Eigen::VectorXd g, lower, upper;
  program.constraints(x, g);
  program.constraintBounds(lower, upper);
  std::map<std::string, RowGroup> inequalities, equalities;
  std::vector<std::string> order;  // first-seen order, so equal ranks keep the program's order
  for (int i = 0; i < g.size(); ++i) {
    const bool equality = lower[i] == upper[i];
    if (!isFiniteBound(lower[i]) && !isFiniteBound(upper[i])) continue;
    const ConstraintRowInfo info = program.describeConstraint(i, x);
    if (info.ofParameterization) continue;
    const std::string key = info.component + "\n" + info.quantity;
    RowGroup& group = (equality ? equalities : inequalities)[key];
    if (group.rows++ == 0) {
      group.component = info.component;
      group.quantity = info.quantity;
      order.push_back(key);
    }
    if (equality) {
      const double miss = std::isnan(g[i]) ? INFINITY : std::abs(g[i] - lower[i]);
      if (miss > tolerance * std::max(1.0, std::abs(lower[i])) && miss > group.worstMiss) {
        group.worstMiss = miss;
        group.worstMissTime = info.times.empty() ? NAN : info.times.front();
      }
      continue;
    }
    for (double b : {lower[i], upper[i]}) {
      if (!isFiniteBound(b)) continue;
      const double slack = b == upper[i] ? b - g[i] : g[i] - b;  // < 0 past it
      if (slack <= activeTolerance * std::max(1.0, std::abs(b))) {
        if (b == upper[i]) {
          ++group.atUpper;
          group.upper = b;
        } else {
          ++group.atLower;
          group.lower = b;
        }
        group.seeTime(info.times);
      }
    }
  }
  for (const std::string& key : order) {
    if (auto it = inequalities.find(key); it != inequalities.end() && it->second.atLower + it->second.atUpper > 0) {
      const RowGroup& r = it->second;
      std::string where;
      if (r.atLower > 0) where = "its lower bound " + fourDigits(r.lower) + " at " + std::to_string(r.atLower);
      if (r.atLower > 0 && r.atUpper > 0) where += " and ";
      if (r.atUpper > 0) where += "its upper bound " + fourDigits(r.upper) + " at " + std::to_string(r.atUpper);
      ranked.emplace_back(r.atLower + r.atUpper, r.what() + " is held at " + where + " of its " +
                                                     std::to_string(r.rows) + " points" +
                                                     timeSpan(r.firstTime, r.lastTime) +
                                                     ": the task may need more than this limit allows");
    }
    if (auto it = equalities.find(key); it != equalities.end() && it->second.worstMiss > 0) {
      const RowGroup& r = it->second;
      const double at = r.worstMissTime;
      // Below any bound-holding group: a missed task is where the solver ended, a limit is why.
      ranked.emplace_back(-1 / (1 + r.worstMiss), r.what() + " is missed by up to " + fourDigits(r.worstMiss) +
                                                      timeSpan(at, at));
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::string> out;
  for (size_t k = 0; k < ranked.size() && static_cast<int>(k) < count; ++k) out.push_back(ranked[k].second);
  return out;
}

std::vector<std::string> numericalCauses(NonlinearProgram& program, const Eigen::VectorXd& x, double tolerance) {
  Eigen::VectorXd g, lower, upper;
  program.constraints(x, g);
  program.constraintBounds(lower, upper);
  double worst = 0;
  int worstRow = -1, missed = 0;
  for (int i = 0; i < g.size(); ++i) {
    if (lower[i] != upper[i]) continue;
    const double miss = std::isnan(g[i]) ? INFINITY : std::abs(g[i] - lower[i]);
    if (miss <= tolerance * std::max(1.0, std::abs(lower[i]))) continue;
    if (!program.describeConstraint(i, x).ofParameterization) continue;
    ++missed;
    if (miss > worst) worst = miss, worstRow = i;
  }
  if (worstRow < 0) return {};
  return {"the kinematics between the points do not hold at " + std::to_string(missed) +
          (missed == 1 ? " row: " : " rows, worst ") +
          constraintRowText(program.describeConstraint(worstRow, x)) + " misses by " + fourDigits(worst) +
          ": the solver stopped before it found a motion"};
}

}  // namespace spacetime
