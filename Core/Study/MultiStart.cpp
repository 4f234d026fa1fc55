#include "Core/Study/MultiStart.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "Core/Common/Text.h"

namespace spacetime {

namespace {

constexpr int kSineModes = 3;
constexpr int kRandomInnerTimes = 5;

/// A uniform draw in [-1, 1) from the generator's raw 64 bits, not std::uniform_real_distribution,
/// whose algorithm the standard leaves to each library (the same guess on every machine).
double uniformSigned(std::mt19937_64& generator) {
  return std::ldexp(static_cast<double>(generator() >> 11), -53) * 2.0 - 1.0;
}

/// The coordinate's range width, or 1 (rad or m) when it is not finite.
double rangeWidth(const CoordinateInfo& c) {
  const double width = c.rangeMax - c.rangeMin;
  return std::isfinite(width) && width > 0 ? width : 1.0;
}

/// Values at normalized times `s` of a piecewise linear function through (knots, values).
double piecewiseLinear(const std::vector<double>& knots, const std::vector<double>& values, double s) {
  const auto upper = std::upper_bound(knots.begin(), knots.end(), s);
  if (upper == knots.begin()) return values.front();
  if (upper == knots.end()) return values.back();
  const size_t k = static_cast<size_t>(upper - knots.begin());
  const double share = (s - knots[k - 1]) / (knots[k] - knots[k - 1]);
  return values[k - 1] + share * (values[k] - values[k - 1]);
}

}  // namespace

void MultiStart::validate() const {
  if (starts < 1) throw starts.error("must be at least 1");
  if (guess.get() != "perturbed" && guess.get() != "random")
    throw guess.error("expected perturbed or random, got '" + guess.get() + "'" +
                      didYouMean(guess.get(), {"perturbed", "random"}));
  if (!(perturbation > 0) || !std::isfinite(perturbation.get())) throw perturbation.error("must be a positive number");
}

Trajectory MultiStart::guessForStart(const Trajectory& generated, const Model& model, int start) const {
  if (generated.numRows() == 0) return generated;
  Eigen::MatrixXd table(generated.numRows(), generated.numColumns());
  for (int i = 0; i < generated.numRows(); ++i) table.row(i) = generated.row(i).transpose();
  // One stream per (seed, start), independent of how many starts there are.
  std::seed_seq sequence{static_cast<unsigned>(seed.get()), static_cast<unsigned>(start)};
  std::mt19937_64 generator(sequence);
  const double t0 = generated.times().front(), tf = generated.times().back();
  for (const CoordinateInfo& c : model.coordinates()) {
    if (!generated.hasColumn(c.path + "/value")) continue;
    const int column = generated.columnIndex(c.path + "/value");
    const Eigen::VectorXd q = generated.column(column);
    std::vector<double> amplitudes(kSineModes), knots{0.0}, knotValues{q[0]};
    for (int k = 0; k < kSineModes; ++k) amplitudes[k] = uniformSigned(generator) / (k + 1);
    for (int k = 1; k <= kRandomInnerTimes; ++k) {
      const double s = static_cast<double>(k) / (kRandomInnerTimes + 1);
      const bool ranged = std::isfinite(c.rangeMax - c.rangeMin);
      const double centre = ranged ? 0.5 * (c.rangeMin + c.rangeMax) : generated.interpolate(column, t0 + s * (tf - t0));
      knots.push_back(s);
      knotValues.push_back(centre + 0.5 * rangeWidth(c) * uniformSigned(generator));
    }
    knots.push_back(1.0);
    knotValues.push_back(q[q.size() - 1]);
    for (int i = 0; i < generated.numRows(); ++i) {
      const double s = tf > t0 ? (generated.times()[i] - t0) / (tf - t0) : 0.0;
      double value = q[i];
      if (guess.get() == "random") value = piecewiseLinear(knots, knotValues, s);
      else
        for (int k = 0; k < kSineModes; ++k)
          value += perturbation * rangeWidth(c) * amplitudes[k] * std::sin((k + 1) * M_PI * s);
      table(i, column) = c.clamped ? std::clamp(value, c.rangeMin, c.rangeMax) : value;
    }
  }
  Trajectory out(generated.labels());
  out.name = generated.name;
  out.metadata = generated.metadata;
  for (int i = 0; i < generated.numRows(); ++i) out.appendRow(generated.times()[i], table.row(i).transpose());
  return out;
}

}  // namespace spacetime
