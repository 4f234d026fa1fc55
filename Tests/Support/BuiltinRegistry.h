#pragma once
/// @file The registry a test reads setups with: like the tool's, the core's components and the
/// built-in plugin library.
#include "Core/Component/Registry.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"

namespace spacetime::test {

/// One per test process, built on first use.
inline Registry& builtinRegistry() {
  static Registry registry = [] {
    Registry r;
    registerCoreComponents(r);
    r.loadBuiltins();
    return r;
  }();
  return registry;
}

}  // namespace spacetime::test
