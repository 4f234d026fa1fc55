// Specification of Registry: the XML tag -> component factory map, on a fresh registry (never
// the global one, so that tests do not depend on each other).
#include "Core/Component/Registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "Core/Common/Error.h"
#include "Core/Problem/Objective.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;

using test::contains;
using test::errorMessage;

class RegistryTestObjective : public Objective {
 public:
  std::string typeName() const override { return "RegistryTestObjective"; }
  Property<double> gain{this, "gain", 2.0, "A test property."};
};

TEST(Registry, FreshRegistryIsEmpty) {
  Registry registry;
  EXPECT_TRUE(registry.typeNames().empty());
  EXPECT_TRUE(registry.kinds().empty());
  EXPECT_TRUE(registry.libraries().empty());
  EXPECT_EQ(registry.find("Effort"), nullptr);
}

TEST(Registry, LoadBuiltinsListsThemByKind) {
  Registry registry;
  registry.loadBuiltins();

  // One library: the built-in plugin library, found next to the core library.
  ASSERT_EQ(registry.libraries().size(), 1u);
  EXPECT_EQ(fs::path(registry.libraries()[0]).filename().string().rfind("libspacetime_plugins", 0), 0u)
      << registry.libraries()[0];

  const auto kinds = registry.kinds();
  for (const char* kind : {"Objective", "Constraint", "TrajectoryParameterization", "Solver"})
    EXPECT_TRUE(contains(kinds, kind)) << kind;
  EXPECT_TRUE(std::is_sorted(kinds.begin(), kinds.end()));
  // The tool itself is a core component, not a built-in plugin's.
  EXPECT_FALSE(contains(kinds, "Tool"));

  EXPECT_TRUE(contains(registry.typeNames("Objective"), "Effort"));
  EXPECT_TRUE(contains(registry.typeNames("Constraint"), "PoseAtTime"));
  EXPECT_TRUE(contains(registry.typeNames("TrajectoryParameterization"), "PiecewiseLinear"));
  EXPECT_TRUE(contains(registry.typeNames("Solver"), "IpoptSolver"));
  EXPECT_FALSE(contains(registry.typeNames("Constraint"), "Effort"));
  EXPECT_TRUE(registry.typeNames("NoSuchKind").empty());

  // Every tag appears under exactly its entry's kind; the kinds partition all tags.
  const auto all = registry.typeNames();
  EXPECT_TRUE(std::is_sorted(all.begin(), all.end()));
  size_t total = 0;
  for (const auto& kind : kinds) {
    for (const auto& tag : registry.typeNames(kind)) {
      const auto* entry = registry.find(tag);
      ASSERT_NE(entry, nullptr) << tag;
      EXPECT_EQ(entry->typeName, tag);
      EXPECT_EQ(entry->kind, kind);
      EXPECT_EQ(entry->prototype->kind(), kind);
      EXPECT_EQ(entry->prototype->typeName(), tag);
      EXPECT_FALSE(entry->doc.empty()) << tag;
      EXPECT_EQ(entry->library, registry.libraries()[0]) << tag;
      ++total;
    }
  }
  EXPECT_EQ(total, all.size());
}

TEST(Registry, LoadBuiltinsTwiceIsANoOp) {
  Registry registry;
  registry.loadBuiltins();
  const auto before = registry.typeNames();
  EXPECT_NO_THROW(registry.loadBuiltins());
  EXPECT_EQ(registry.typeNames(), before);
  EXPECT_EQ(registry.libraries().size(), 1u);
}

TEST(Registry, CoreComponentsAreRegisteredSeparately) {
  Registry registry;
  registerCoreComponents(registry);
  EXPECT_EQ(registry.kinds(), (std::vector<std::string>{"Constraint", "MeshRefinement", "MultiStart", "Study", "Sweep",
                                                         "Tool", "Verifier"}));
  EXPECT_EQ(registry.typeNames("Tool"), std::vector<std::string>{"SpacetimeTool"});
  EXPECT_EQ(registry.typeNames("Study"), std::vector<std::string>{"SpacetimeStudy"});
  EXPECT_EQ(registry.typeNames("Verifier"), std::vector<std::string>{"ForwardDynamicsVerifier"});
  EXPECT_EQ(registry.typeNames("Constraint"), (std::vector<std::string>{"CoordinateBounds", "UnactuatedDynamics"}));
  EXPECT_EQ(registry.find("SpacetimeTool")->library, "(in code)");
  // The global registry starts empty: the entry points register the core's components, so that
  // Core/Component does not depend on Core/Tool.
  EXPECT_EQ(Registry::global().find("SpacetimeTool"), nullptr);
}

TEST(Registry, CreateMakesAFreshDefaultInstance) {
  Registry registry;
  registry.loadBuiltins();
  const auto a = registry.create("Effort");
  const auto b = registry.create("Effort");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_NE(a.get(), b.get());
  EXPECT_NE(a.get(), registry.find("Effort")->prototype.get());
  EXPECT_EQ(a->typeName(), "Effort");
  EXPECT_EQ(a->kind(), "Objective");
  EXPECT_NE(dynamic_cast<Objective*>(a.get()), nullptr);
}

TEST(Registry, CreateOfAnUnknownTagSaysDidYouMean) {
  Registry registry;
  registry.loadBuiltins();
  const std::string message = errorMessage([&] { registry.create("Efort"); });
  EXPECT_CONTAINS(message, "unknown component type 'Efort'");
  EXPECT_CONTAINS(message, "did you mean 'Effort'");

  const std::string wrongCase = errorMessage([&] { registry.create("ipoptsolver"); });
  EXPECT_CONTAINS(wrongCase, "unknown component type 'ipoptsolver'");

  // Nothing near: no suggestion.
  const std::string farOff = errorMessage([&] { registry.create("Qwertyuiopasdfgh"); });
  EXPECT_CONTAINS(farOff, "unknown component type 'Qwertyuiopasdfgh'");
  EXPECT_EQ(farOff.find("did you mean"), std::string::npos) << farOff;

  // An empty registry knows nothing either.
  Registry empty;
  EXPECT_THROW(empty.create("Effort"), Error);
}

TEST(Registry, AddInCodeAndDuplicateTags) {
  Registry registry;
  registry.add<RegistryTestObjective>("A test objective.");
  const auto* entry = registry.find("RegistryTestObjective");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->kind, "Objective");
  EXPECT_EQ(entry->doc, "A test objective.");
  EXPECT_EQ(entry->library, "(in code)");
  ASSERT_NE(entry->prototype->findProperty("gain"), nullptr);
  EXPECT_EQ(registry.typeNames("Objective"), std::vector<std::string>{"RegistryTestObjective"});

  const std::string message =
      errorMessage([&] { registry.add<RegistryTestObjective>("Again."); });
  EXPECT_CONTAINS(message, "'RegistryTestObjective' registered twice");
  // The first registration is kept.
  EXPECT_EQ(registry.find("RegistryTestObjective")->doc, "A test objective.");
}

TEST(Registry, RegistriesAreIndependent) {
  Registry a;
  Registry b;
  a.add<RegistryTestObjective>("In a only.");
  EXPECT_NE(a.find("RegistryTestObjective"), nullptr);
  EXPECT_EQ(b.find("RegistryTestObjective"), nullptr);
  EXPECT_EQ(Registry::global().find("RegistryTestObjective"), nullptr);
  // b can register the same tag on its own.
  EXPECT_NO_THROW(b.add<RegistryTestObjective>("In b."));
}

}  // namespace
}  // namespace spacetime
