#pragma once
/// @file The core's own component types, registered by the entry points (the tool's main, the
/// Python module, the tests' registries) next to the built-in plugins. Here rather than in
/// Registry::global() so that Core/Component does not depend on the tool that sits above it.
#include "Core/Component/Registry.h"

namespace spacetime {

/// Registers the core's own component types, SpacetimeTool (kind Tool), ForwardDynamicsVerifier
/// (kind Verifier) and UnactuatedDynamics (the physical law, a Constraint), in `registry`.
/// @throws Error when a tag is already registered there.
void registerCoreComponents(Registry& registry);

}  // namespace spacetime
