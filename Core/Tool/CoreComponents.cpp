#include "Core/Tool/CoreComponents.h"

#include "Core/Tool/SpacetimeTool.h"
#include "Core/Verification/ForwardDynamicsVerifier.h"

namespace spacetime {

void registerCoreComponents(Registry& registry) {
  registry.add<SpacetimeTool>("A spacetime study: model, time range, parameterization, objectives, constraints, solver.");
  registry.add<ForwardDynamicsVerifier>(
      "Replays a solution's forces by forward dynamics (SUNDIALS CVODES) and compares the motion.");
}

}  // namespace spacetime
