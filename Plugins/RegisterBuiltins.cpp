/// The built-in components, registered through the same entry point an outside plugin uses.
#include "Core/Component/Plugin.h"
#include "Plugins/Constraints/ForceMagnitudeLimit.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Solvers/IpoptSolver.h"

SPACETIME_PLUGIN(registry) {
  using namespace spacetime;
  registry.add<PiecewiseLinear>("Node values on a uniform mesh with finite-difference derivatives (Witkin & Kass 1988).");
  registry.add<Effort>("Integral of weighted squared generalized forces of chosen coordinates.");
  registry.add<PoseAtTime>("Values and/or speeds of chosen coordinates at a time.");
  registry.add<ForceMagnitudeLimit>("Magnitude of the generalized forces of chosen coordinates at most a limit.");
  registry.add<IpoptSolver>("Ipopt interior-point solver with exact sparse first derivatives.");
}
