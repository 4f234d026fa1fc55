/// The built-in components, registered through the same entry point an outside plugin uses.
#include "Core/Component/Plugin.h"
#include "Plugins/Contact/ContactPhase.h"
#include "Plugins/Contact/NonPenetration.h"
#include "Plugins/Constraints/MarkerHeightBound.h"
#include "Plugins/Constraints/ForceMagnitudeLimit.h"
#include "Plugins/Constraints/GeneralizedForceBounds.h"
#include "Plugins/Constraints/MarkerAtTime.h"
#include "Plugins/Constraints/Periodicity.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Objectives/SmoothnessRegularizer.h"
#include "Plugins/Objectives/FinalTime.h"
#include "Plugins/Objectives/JointSpringEffort.h"
#include "Plugins/Parameterizations/BSpline.h"
#include "Plugins/Parameterizations/CubicBezier.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Parameterizations/TrapezoidalCollocation.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Plugins/Solvers/LbfgsPenaltySolver.h"

SPACETIME_PLUGIN(registry) {
  using namespace spacetime;
  registry.add<PiecewiseLinear>("Node values on a uniform mesh with finite-difference derivatives (Witkin & Kass 1988).");
  registry.add<CubicBezier>("Piecewise cubic Bezier segments joined C1 (node values and slopes); seed's representation.");
  registry.add<BSpline>("Clamped uniform B-spline of degree 3-5, Gauss points per knot span (de Boor 1978).");
  registry.add<TrapezoidalCollocation>("q, dq/ds, d2q/ds2 at nodes with trapezoidal defects (second order).");
  registry.add<HermiteSimpsonCollocation>("q, dq/ds, d2q/ds2 at nodes and midpoints, Hermite-Simpson defects (fourth order).");
  registry.add<SmoothnessRegularizer>("Integral of the squared force rate or jerk of chosen coordinates (adjacent points).");
  registry.add<Effort>("Integral of weighted squared generalized forces of chosen coordinates.");
  registry.add<ContactPhase>("Markers on the ground plane during an interval, with unknown unilateral contact forces inside the friction cone.");
  registry.add<NonPenetration>("Markers stay above the ground plane outside given intervals.");
  registry.add<MarkerHeightBound>("Markers stay at or above a height during a time interval (a hurdle).");
  registry.add<Periodicity>("Chosen coordinates end as they start (values and/or speeds, with optional offsets).");
  registry.add<PoseAtTime>("Values and/or speeds of chosen coordinates at a time.");
  registry.add<ForceMagnitudeLimit>("Magnitude of the generalized forces of chosen coordinates at most a limit.");
  registry.add<JointSpringEffort>("Integral of squared torque beyond what joint springs supply (Witkin & Kass 1988, Luxo).");
  registry.add<FinalTime>("The final time (minimum-time problems; needs final_time_bounds).");
  registry.add<GeneralizedForceBounds>("Generalized forces within bounds; default: the actuators' control limits.");
  registry.add<MarkerAtTime>("A marker at a position in ground (chosen axes) at a time.");
  registry.add<IpoptSolver>("Ipopt interior-point solver with exact sparse first derivatives.");
  registry.add<LbfgsPenaltySolver>("Quadratic penalty method with L-BFGS-B and a growing penalty (the seed's method; baseline).");
}
