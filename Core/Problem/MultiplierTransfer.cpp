#include "Core/Problem/MultiplierTransfer.h"

#include <algorithm>
#include <cmath>

#include "Core/Common/Error.h"

namespace spacetime {

namespace {

using SampleKey = MultiplierSamples::Key;
using TimeSample = MultiplierSamples::Sample;

enum SampleKeyKind { kPointRow = 0, kMultiPointRow = 1, kFinalTime = 2, kOwnVariable = 3 };

/// Each constraint's index in binding order: what keys it across meshes (a companion is built
/// again with each problem, so its address may change, its place does not).
std::map<const Constraint*, int> bindingIndices(const Transcription& t) {
  std::map<const Constraint*, int> out;
  for (size_t ci = 0; ci < t.constraints.size(); ++ci) out.emplace(t.constraints[ci], static_cast<int>(ci));
  return out;
}

/// A point's weight in its rows' multipliers: its quadrature weight at an evaluation point, 1 at a
/// point constraint's own time (its rows do not scale with the mesh).
double multiplierWeight(const Transcription& t, int point) {
  const double w = t.points.all[point].weight;
  return point < t.points.numEvaluation && w > 0 ? w : 1.0;
}

/// Where a constraint's own variable acts: its key and the evaluation point at which its force
/// weighs most (a contact force's node is the point it sits at).
struct OwnVariablePlace {
  SampleKey key;
  int point = -1;
  double weight = 0;
};

/// The places of the own variables, by variable index.
std::map<int, OwnVariablePlace> ownVariablePlaces(const Transcription& t) {
  std::vector<int> owner(t.layout.numVariables(), -1);
  for (size_t ci = 0; ci < t.constraints.size(); ++ci)
    if (const ForceVariables* f = t.layout.ownVariables(ci))
      for (int i = 0; i < f->numOwnVariables(); ++i) owner[t.layout.ownFirst(ci) + i] = static_cast<int>(ci);
  std::map<int, OwnVariablePlace> out;
  for (int p = 0; p < t.points.numEvaluation; ++p) {
    const EvaluationPoint& point = t.points.all[p];
    for (const EvaluationPoint::ForceTerm& term : point.forces)
      for (int j = 0; j < static_cast<int>(point.cols.size()); ++j) {
        const int c = point.cols[j];
        if (owner[c] < 0) continue;
        for (int axis = 0; axis < 3; ++axis) {
          const double w = std::abs(term.map(axis, j));
          const auto it = out.find(c);
          if (w > 0 && (it == out.end() || w > it->second.weight))
            out[c] = {SampleKey{kOwnVariable, owner[c], term.marker, axis}, p, w};
        }
      }
  }
  return out;
}

/// The samples' value at (s, side): a sample there, else the linear interpolation between its
/// neighbours in time, else the nearest one.
double sampledValueAt(const std::vector<TimeSample>& samples, double s, Side side) {
  const double eps = 1e-12;
  auto first = std::lower_bound(samples.begin(), samples.end(), s - eps,
                                [](const TimeSample& a, double t) { return a.s < t; });
  auto after = first;
  for (; after != samples.end() && after->s <= s + eps; ++after)
    if (after->side == side || after->side == Side::Either || side == Side::Either) return after->value;
  if (first == samples.begin()) return after == samples.end() ? 0.0 : after->value;
  const TimeSample& a = *(first - 1);
  if (after == samples.end()) return a.value;
  const double f = (s - a.s) / (after->s - a.s);
  return a.value + f * (after->value - a.value);
}

/// The value `key`'s samples carry to (s, side); 0 for a key without samples.
double carriedValue(const std::map<SampleKey, std::vector<TimeSample>>& samples, const SampleKey& key, double s,
                    Side side) {
  const auto it = samples.find(key);
  return it == samples.end() ? 0.0 : sampledValueAt(it->second, s, side);
}

/// The variables whose bounds a multiplier can hold: one bound at least, and not fixed.
std::vector<bool> variablesWithBounds(const Transcription& t) {
  Eigen::VectorXd lower, upper;
  t.layout.bounds(t.times.settings(), lower, upper);
  std::vector<bool> out(lower.size());
  for (int i = 0; i < lower.size(); ++i)
    out[i] = lower[i] < upper[i] && (std::isfinite(lower[i]) || std::isfinite(upper[i]));
  return out;
}

/// One multiplier the transfer carries: lambda's `row`, or zL's and zU's `variable` (-1 for the
/// other), its key, and its point's time, side and weight.
struct MultiplierSlot {
  SampleKey key;
  double s = 0;
  Side side = Side::Either;
  double weight = 1;
  int row = -1, variable = -1;
};

/// Every multiplier the transfer carries, in the transcription's order: the rows at points, the
/// multi-point rows, the free final time's bounds, the bounded own variables' bounds.
std::vector<MultiplierSlot> carriedSlots(const Transcription& t) {
  const std::map<const Constraint*, int> index = bindingIndices(t);
  std::vector<MultiplierSlot> out;
  for (const Binding& b : t.bindings.bindings()) {
    const EvaluationPoint& p = t.points.all[b.point];
    for (int r = 0; r < b.rows; ++r)
      out.push_back({SampleKey{kPointRow, index.at(b.constraint), r, 0}, p.s, p.side, multiplierWeight(t, b.point),
                     b.firstRow + r});
  }
  for (const MultiPointBinding& b : t.bindings.multiPointBindings())
    for (int r = 0; r < b.rows; ++r)
      out.push_back({SampleKey{kMultiPointRow, index.at(b.constraint), r, 0}, 0, Side::Either, 1, b.firstRow + r});
  if (t.layout.freeFinalTime())
    out.push_back({SampleKey{kFinalTime, 0, 0, 0}, 0, Side::Either, 1, -1, t.layout.finalTimeIndex()});
  const std::vector<bool> bounded = variablesWithBounds(t);
  for (const auto& [i, place] : ownVariablePlaces(t)) {
    if (!bounded[i]) continue;
    const EvaluationPoint& p = t.points.all[place.point];
    out.push_back({place.key, p.s, p.side, multiplierWeight(t, place.point), -1, i});
  }
  return out;
}

}  // namespace

MultiplierSamples sampleMultipliers(const Transcription& t, const Eigen::VectorXd& lambda, const Eigen::VectorXd& zL,
                                    const Eigen::VectorXd& zU) {
  if (lambda.size() != t.numConstraints() || zL.size() != t.layout.numVariables() ||
      zU.size() != t.layout.numVariables())
    throw Error("multipliers of " + std::to_string(lambda.size()) + " rows and " + std::to_string(zL.size()) +
                " variables, the problem has " + std::to_string(t.numConstraints()) + " and " +
                std::to_string(t.layout.numVariables()));
  MultiplierSamples out;
  for (const MultiplierSlot& slot : carriedSlots(t)) {
    if (slot.row >= 0) {
      out.lambda[slot.key].push_back({slot.s, slot.side, lambda[slot.row] / slot.weight});
    } else {
      out.zL[slot.key].push_back({slot.s, slot.side, zL[slot.variable] / slot.weight});
      out.zU[slot.key].push_back({slot.s, slot.side, zU[slot.variable] / slot.weight});
    }
  }
  // A point constraint's times come in its own order; a boundary's Before sample stays first.
  for (auto* samples : {&out.lambda, &out.zL, &out.zU})
    for (auto& [key, list] : *samples)
      std::stable_sort(list.begin(), list.end(), [](const TimeSample& a, const TimeSample& b) { return a.s < b.s; });
  return out;
}

void carryMultipliers(const Transcription& t, const MultiplierSamples& samples, Eigen::VectorXd& lambda,
                      Eigen::VectorXd& zL, Eigen::VectorXd& zU) {
  lambda = Eigen::VectorXd::Zero(t.numConstraints());
  zL = Eigen::VectorXd::Zero(t.layout.numVariables());
  zU = Eigen::VectorXd::Zero(t.layout.numVariables());
  for (const MultiplierSlot& slot : carriedSlots(t)) {
    if (slot.row >= 0) {
      lambda[slot.row] = slot.weight * carriedValue(samples.lambda, slot.key, slot.s, slot.side);
    } else {
      zL[slot.variable] = slot.weight * carriedValue(samples.zL, slot.key, slot.s, slot.side);
      zU[slot.variable] = slot.weight * carriedValue(samples.zU, slot.key, slot.s, slot.side);
    }
  }
}

}  // namespace spacetime
