#pragma once
/// @file The plugin contract: a shared library registers its components through one exported C
/// function. In exactly one .cpp file of the library:
///
///     #include "Core/Component/Plugin.h"
///     SPACETIME_PLUGIN(registry) {
///       registry.add<MyObjective>("What it minimizes, in one line.");
///     }
///
/// The host calls `spacetime_plugin_register(&registry, hostAbi)`. The plugin registers only if
/// hostAbi equals the ABI it was compiled against, and returns its own ABI either way, so both
/// sides see a mismatch (the host then reports it as an error naming both versions).
#include "Core/Component/Registry.h"

/// Bumped whenever a change to Core breaks compiled plugins (class layouts, virtual functions).
#define SPACETIME_PLUGIN_ABI_VERSION 6
#define SPACETIME_PLUGIN_ENTRY_POINT "spacetime_plugin_register"

extern "C" {
typedef int (*SpacetimePluginRegisterFunction)(spacetime::Registry* registry, int hostAbiVersion);
}

#define SPACETIME_PLUGIN(registryName)                                                        \
  static void spacetimePluginRegisterComponents(spacetime::Registry& registryName);           \
  extern "C" __attribute__((visibility("default"))) int spacetime_plugin_register(            \
      spacetime::Registry* registry, int hostAbiVersion) {                                     \
    if (hostAbiVersion != SPACETIME_PLUGIN_ABI_VERSION) return SPACETIME_PLUGIN_ABI_VERSION; \
    spacetimePluginRegisterComponents(*registry);                                              \
    return SPACETIME_PLUGIN_ABI_VERSION;                                                       \
  }                                                                                            \
  static void spacetimePluginRegisterComponents(spacetime::Registry& registryName)
