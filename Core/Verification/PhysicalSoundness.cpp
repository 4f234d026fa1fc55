#include "Core/Verification/PhysicalSoundness.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "Core/Common/Error.h"

namespace spacetime {

double residualScale(const Model& model) {
  const double weight = model.totalMass() * model.gravity().norm();
  return weight > 0 ? weight : 1.0;
}

PhysicalSoundness assessPhysicalSoundness(const Model& model, const SolutionMotion& motion, std::vector<int> markers,
                                          const std::map<int, double>& frictionCoefficients, double step,
                                          double minNormalForRatio) {
  if (!(step > 0)) throw Error("assessPhysicalSoundness: the step must be positive");
  // The grid's times, and every breakpoint from both sides: a phase boundary is one.
  std::vector<std::pair<double, Side>> times;
  const double span = motion.finalTime - motion.initialTime;
  const int count = static_cast<int>(std::ceil(span / step - 1e-9));
  for (int k = 0; k <= count; ++k) times.emplace_back(std::min(motion.initialTime + k * step, motion.finalTime), Side::After);
  for (double b : motion.breakpoints)
    if (b >= motion.initialTime && b <= motion.finalTime) {
      times.emplace_back(b, Side::Before);
      times.emplace_back(b, Side::After);
    }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());

  PhysicalSoundness out;
  out.residualScale = residualScale(model);
  out.minNormalForce = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d up = model.up();
  auto data = model.createData();
  MotionSample sample;
  std::vector<std::pair<double, MotionSample>> kept;  // to check heights once the markers are known
  for (const auto& [t, side] : times) {
    motion.evaluate(t, side, sample);
    ++out.samples;
    for (int i = 0; i < model.numCoordinates(); ++i) {
      if (model.coordinates()[i].actuated) continue;
      if (std::abs(sample.tau[i]) > out.maxUnactuatedResidual) {
        out.maxUnactuatedResidual = std::abs(sample.tau[i]);
        out.timeOfMaxUnactuatedResidual = t;
        out.residualCoordinate = model.coordinates()[i].path;
      }
    }
    for (const MarkerForce& f : sample.markerForces) {
      out.hasContact = true;
      if (std::find(markers.begin(), markers.end(), f.marker) == markers.end()) markers.push_back(f.marker);
      const double normal = f.force.dot(up);
      if (normal < out.minNormalForce) {
        out.minNormalForce = normal;
        out.timeOfMinNormalForce = t;
      }
      if (normal > minNormalForRatio) {
        const double ratio = (f.force - normal * up).norm() / normal;
        if (ratio > out.maxFrictionConeRatio) {
          out.maxFrictionConeRatio = ratio;
          out.timeOfMaxFrictionConeRatio = t;
        }
        const auto mu = frictionCoefficients.find(f.marker);
        if (mu != frictionCoefficients.end() && ratio - mu->second > out.maxFrictionConeExcess) {
          out.maxFrictionConeExcess = ratio - mu->second;
          out.timeOfMaxFrictionConeExcess = t;
          out.frictionMarker = model.markers()[f.marker].name;
        }
      }
    }
    kept.emplace_back(t, sample);
  }
  if (!out.hasContact) out.minNormalForce = 0;
  for (const auto& [t, s] : kept)
    for (int m : markers) {
      const double height = model.markerPosition(*data, s.q, m).dot(up);
      if (-height > out.maxPenetration) {
        out.maxPenetration = -height;
        out.timeOfMaxPenetration = t;
        out.penetratingMarker = model.markers()[m].name;
      }
    }
  return out;
}

std::string physicalSoundnessJson(const PhysicalSoundness& s) {
  nlohmann::ordered_json j;
  j["samples"] = s.samples;
  j["max_unactuated_residual"] = s.maxUnactuatedResidual;
  j["time_of_max_unactuated_residual"] = s.timeOfMaxUnactuatedResidual;
  j["residual_coordinate"] = s.residualCoordinate;
  j["residual_scale"] = s.residualScale;
  j["max_unactuated_residual_share"] = s.maxUnactuatedResidual / s.residualScale;
  j["has_contact"] = s.hasContact;
  j["min_normal_force"] = s.minNormalForce;
  j["time_of_min_normal_force"] = s.timeOfMinNormalForce;
  j["max_friction_cone_ratio"] = s.maxFrictionConeRatio;
  j["time_of_max_friction_cone_ratio"] = s.timeOfMaxFrictionConeRatio;
  if (std::isfinite(s.maxFrictionConeExcess)) {
    j["max_friction_cone_excess"] = s.maxFrictionConeExcess;
    j["time_of_max_friction_cone_excess"] = s.timeOfMaxFrictionConeExcess;
    j["friction_marker"] = s.frictionMarker;
  }
  j["max_penetration"] = s.maxPenetration;
  j["time_of_max_penetration"] = s.timeOfMaxPenetration;
  j["penetrating_marker"] = s.penetratingMarker;
  return j.dump();
}

}  // namespace spacetime
