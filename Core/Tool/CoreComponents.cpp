#include "Core/Tool/CoreComponents.h"

#include "Core/Constraints/CoordinateBounds.h"
#include "Core/Constraints/UnactuatedDynamics.h"
#include "Core/Study/MultiStart.h"
#include "Core/Study/SpacetimeStudy.h"
#include "Core/Study/Sweep.h"
#include "Core/Tool/MeshRefinement.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Core/Verification/ForwardDynamicsVerifier.h"

namespace spacetime {

void registerCoreComponents(Registry& registry) {
  registry.add<SpacetimeTool>("A spacetime study: model, time range, parameterization, objectives, constraints, solver.");
  registry.add<ForwardDynamicsVerifier>(
      "Replays a solution's forces by forward dynamics (SUNDIALS CVODES) and compares the motion.");
  registry.add<MeshRefinement>(
      "Refines a collocation mesh until the physical law's residual between the points meets a tolerance.");
  registry.add<SpacetimeStudy>("A study: many runs of one setup, its properties swept or its guess varied (spacetime-tool study).");
  registry.add<Sweep>("One property of a study's setup or model, varied over a list of values.");
  registry.add<MultiStart>("A study's several starts of each variant, from seeded random guesses.");
  registry.add<CoordinateBounds>(
      "Coordinate values (and speeds) within bounds; default: the model's ranges (every setup has them unless its "
      "coordinate_ranges is false).");
  registry.add<UnactuatedDynamics>(
      "Zero generalized force on every unactuated coordinate (the physical law; every setup has it unless "
      "its unactuated_dynamics is false).");
}

}  // namespace spacetime
