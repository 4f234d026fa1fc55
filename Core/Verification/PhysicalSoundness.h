#pragma once
/// @file Physical soundness of a solution between its evaluation points: the physical law and
/// the contact conditions checked on a fine time grid (summary.json's `physical_soundness`).
///
/// A spacetime solution satisfies the law and the contact rows only at its evaluation points;
/// between them the parameterization's motion and forces may disagree with physics. This samples
/// a SolutionMotion every `step` seconds (plus its breakpoints) and reports the worst values of
/// what ground contact and the law demand: unactuated generalized forces zero, normal forces
/// non-negative, tangential forces inside the friction cone, no marker below the ground.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "Core/Model/Model.h"
#include "Core/Verification/SolutionMotion.h"

namespace spacetime {

/// The worst values over the grid, and when they occur.
struct PhysicalSoundness {
  int samples = 0;
  double maxUnactuatedResidual = 0;  ///< max |tau_i| over unactuated coordinates (N or N m)
  double timeOfMaxUnactuatedResidual = 0;
  std::string residualCoordinate;    ///< where that maximum is
  double residualScale = 1;          ///< residualScale(model): what the residual is a share of
  bool hasContact = false;           ///< some sample carries a contact force
  double minNormalForce = 0;         ///< min over contact forces of F . up (N); >= 0 is unilateral
  double timeOfMinNormalForce = 0;
  double maxFrictionConeRatio = 0;   ///< max |F_t| / F_n over forces with F_n > `minNormalForForRatio`
  double timeOfMaxFrictionConeRatio = 0;
  /// max |F_t| / F_n - mu over the forces whose marker has a friction coefficient mu (and
  /// F_n > `minNormalForRatio`): positive outside the cone; where, and the marker.
  double maxFrictionConeExcess = -std::numeric_limits<double>::infinity();
  double timeOfMaxFrictionConeExcess = 0;
  std::string frictionMarker;
  double maxPenetration = 0;         ///< max of -(marker height) over the checked markers (m), 0 if none below
  double timeOfMaxPenetration = 0;
  std::string penetratingMarker;
};

/// What an unactuated residual is measured against: the model's weight M |g| (N), or 1 without
/// gravity. The residual over it is the backward error of the motion as a share of its weight.
double residualScale(const Model& model);

/// Samples `motion` on [initialTime, finalTime] every `step` s and at its breakpoints. "Up" is
/// Model::up() (minus gravity; +y without gravity), as for the contact rows. `markers`: the
/// markers whose height is checked (e.g. every marker a contact or non-penetration constraint
/// names); markers that carry a contact force in some sample are
/// added. Forces with a normal component below `minNormalForRatio` N count for the normal-force
/// minimum but not for the cone ratio, whose quotient is meaningless there: a solver meets the
/// cone |F_t| <= mu F_n to its constraint tolerance (Ipopt's 1e-8 N), which near F_n = 0 is any
/// ratio at all (at F_n = 1e-6 N up to mu + 0.01); from 1e-4 N on the ratio is within 1e-4 of
/// what the solver holds. `frictionCoefficients`: per marker index, the mu of the cone its forces
/// must stay in (markers without one are not compared). Throws Error if `step` is not positive
/// or the motion throws.
PhysicalSoundness assessPhysicalSoundness(const Model& model, const SolutionMotion& motion, std::vector<int> markers,
                                          const std::map<int, double>& frictionCoefficients = {},
                                          double step = 1e-3, double minNormalForRatio = 1e-4);

/// The report as a JSON object (text), for summary.json.
std::string physicalSoundnessJson(const PhysicalSoundness& soundness);

}  // namespace spacetime
