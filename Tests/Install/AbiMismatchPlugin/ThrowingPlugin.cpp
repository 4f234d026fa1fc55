/// A test-only plugin whose registration throws after registering one component: the error
/// must reach the host's caller unchanged, and the registry must stay usable.
#include "Core/Common/Error.h"
#include "Core/Component/Plugin.h"
#include "Core/Problem/Objective.h"

namespace {

class ThrowingPluginObjective : public spacetime::Objective {
 public:
  std::string typeName() const override { return "ThrowingPluginObjective"; }
};

}  // namespace

SPACETIME_PLUGIN(registry) {
  registry.add<ThrowingPluginObjective>("Registered before the registration throws (test-only).");
  throw spacetime::Error("ThrowingPlugin: registration failed on purpose");
}
