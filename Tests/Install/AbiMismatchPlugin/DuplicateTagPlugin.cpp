/// A test-only plugin that registers a second "Effort" (the built-in objective's tag): loaded
/// after the built-ins, registration must fail with an error naming both libraries.
#include "Core/Component/Plugin.h"
#include "Core/Problem/Objective.h"

namespace {

class DuplicateEffort : public spacetime::Objective {
 public:
  std::string typeName() const override { return "Effort"; }
};

}  // namespace

SPACETIME_PLUGIN(registry) {
  registry.add<DuplicateEffort>("A second Effort (test-only, must be refused).");
}
