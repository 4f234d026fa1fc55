#include "SquaredAcceleration.h"

#include "Core/Component/Plugin.h"

namespace example {

void SquaredAcceleration::initialize(const spacetime::ProblemInfo&) {
  if (!(scale > 0)) throw scale.error("expected a positive number");
}

double SquaredAcceleration::integrand(const spacetime::PointState& point) const {
  return scale * point.qdd.squaredNorm();
}

void SquaredAcceleration::integrandGradient(const spacetime::PointState& point,
                                            spacetime::PointJacobian& gradient) const {
  gradient.resize(1, static_cast<int>(point.q.size()));
  gradient.qdd.row(0) = 2 * scale * point.qdd.transpose();
}

}  // namespace example

// The one exported entry point: registers this library's components.
SPACETIME_PLUGIN(registry) {
  registry.add<example::SquaredAcceleration>("Integral of squared coordinate accelerations (example plugin).");
}
