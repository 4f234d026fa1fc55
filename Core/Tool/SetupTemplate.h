#pragma once
/// @file Setups a newcomer starts from: print-xml's SpacetimeTool template, and `spacetime-tool
/// new`'s runnable setup for a given model.
#include <memory>
#include <string>

#include "Core/Component/Registry.h"
#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"

namespace spacetime {

/// print-xml's SpacetimeTool: every required element present, each component the usual choice
/// (HermiteSimpsonCollocation, Effort, IpoptSolver, ForwardDynamicsVerifier). Throws Error if the
/// registry lacks one of them (the built-ins not loaded).
std::unique_ptr<SpacetimeTool> spacetimeToolTemplate(const Registry& registry);

/// A commented setup named `name` for `model` (`modelFile`, as the setup names it, relative to
/// the setup's folder): its coordinates, actuators and markers listed in a comment; from the
/// model's default pose at rest to a pose that moves each actuated coordinate by 0.2 rad (or
/// 0.05 m) within its range, at rest, in 1 s, minimizing effort, on 50 Hermite-Simpson intervals,
/// solved by IpoptSolver at its defaults. A model with unactuated coordinates and markers (a
/// floating base) stands on its lowest markers (a ContactPhase over the whole time, within 1 cm
/// of the lowest at the default pose), which then place the base; without markers the unactuated
/// coordinates start and end at their default values at rest.
std::string newSetupXml(const Model& model, const std::string& modelFile, const std::string& name);

}  // namespace spacetime
