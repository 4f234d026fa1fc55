#pragma once
/// @file An example plugin component: the template to copy for a new Objective.
#include "Core/Problem/Objective.h"

namespace example {

/// Integral of the sum of squared coordinate accelerations, sum_i q''_i^2: a smoothness goal
/// that needs no inverse dynamics.
///
/// A new objective needs only: its XML tag (typeName), its properties (declared once, as
/// members), initialize() to check them against the model, and integrand(). integrandGradient()
/// is optional (the default takes differences at one point); this one gives it exactly.
class SquaredAcceleration : public spacetime::Objective {
 public:
  std::string typeName() const override { return "SquaredAcceleration"; }
  spacetime::Property<double> scale{this, "scale", 1.0, "Multiplies every squared acceleration."};

  void initialize(const spacetime::ProblemInfo& info) override;
  bool integrandUsesTau() const override { return false; }
  double integrand(const spacetime::PointState& point) const override;
  void integrandGradient(const spacetime::PointState& point, spacetime::PointJacobian& gradient) const override;
};

}  // namespace example
