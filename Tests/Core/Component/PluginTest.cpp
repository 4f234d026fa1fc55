// Specification of plugin loading (Plugin.h, Registry::loadLibrary): what loads, what is refused
// and with which message, and a setup that uses a plugin's objective end to end.
//
// dlopen'd libraries stay loaded for the life of the process, so every test uses a fresh
// Registry: a library already loaded by another registry registers again into the new one.
#include "Core/Component/Plugin.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "Core/Common/Error.h"
#include "Core/Component/Registry.h"
#include "Core/Problem/Objective.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/Expectations.h"

#ifndef SPACETIME_CORE_LIBRARY_PATH
#define SPACETIME_CORE_LIBRARY_PATH SPACETIME_BINARY_DIR "/lib/libspacetime.so"
#endif

/// Expects `text` to contain `part`, printing the whole text if not.
namespace spacetime {
namespace {
namespace fs = std::filesystem;

const std::string kExamplePlugin = SPACETIME_EXAMPLE_PLUGIN_PATH;
const std::string kAbiMismatchPlugin = SPACETIME_ABI_MISMATCH_PLUGIN_PATH;
const std::string kDuplicateTagPlugin = SPACETIME_DUPLICATE_TAG_PLUGIN_PATH;
const std::string kThrowingPlugin = SPACETIME_THROWING_PLUGIN_PATH;
const std::string kCoreLibrary = SPACETIME_CORE_LIBRARY_PATH;

std::string canonical(const std::string& path) { return fs::weakly_canonical(path).string(); }

using test::contains;
using test::errorMessage;

class PluginTestObjective : public Objective {
 public:
  std::string typeName() const override { return "PluginTestObjective"; }
};

/// A fresh empty folder for one test, removed afterwards.
class Plugin : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() /
              ("spacetime_plugin_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  /// The example plugin's path relative to this test's folder.
  std::string pluginFromFolder() const {
    return fs::relative(fs::weakly_canonical(kExamplePlugin), fs::weakly_canonical(folder_)).string();
  }
  /// readSetup into a registry like the tool's: the core's components and the built-in plugins.
  static std::unique_ptr<SpacetimeTool> readWithBuiltins(const std::string& setup, Registry& registry) {
    registerCoreComponents(registry);
    registry.loadBuiltins();
    return readSetup(setup, registry);
  }
  static void write(const std::string& file, const std::string& text) {
    std::ofstream out(file);
    out << text;
  }
  static std::string read(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path folder_;
};

TEST_F(Plugin, ExamplePluginRegistersSquaredAcceleration) {
  Registry registry;
  registry.loadLibrary(kExamplePlugin);
  const auto* entry = registry.find("SquaredAcceleration");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->kind, "Objective");
  EXPECT_EQ(entry->library, canonical(kExamplePlugin));
  EXPECT_FALSE(entry->doc.empty());
  EXPECT_EQ(registry.typeNames("Objective"), std::vector<std::string>{"SquaredAcceleration"});
  EXPECT_EQ(registry.libraries(), std::vector<std::string>{canonical(kExamplePlugin)});

  const auto objective = registry.create("SquaredAcceleration");
  EXPECT_NE(dynamic_cast<Objective*>(objective.get()), nullptr);
  EXPECT_NE(objective->findProperty("scale"), nullptr);
  EXPECT_NE(objective->findProperty("weight"), nullptr);

  // Alongside the built-ins, in another fresh registry.
  Registry withBuiltins;
  withBuiltins.loadBuiltins();
  withBuiltins.loadLibrary(kExamplePlugin);
  const auto objectives = withBuiltins.typeNames("Objective");
  EXPECT_TRUE(contains(objectives, "Effort"));
  EXPECT_TRUE(contains(objectives, "SquaredAcceleration"));
  EXPECT_EQ(withBuiltins.libraries().size(), 2u);
}

TEST_F(Plugin, LoadingTheSameLibraryTwiceIsANoOp) {
  Registry registry;
  registry.loadLibrary(kExamplePlugin);
  const auto before = registry.typeNames();
  EXPECT_NO_THROW(registry.loadLibrary(kExamplePlugin));
  // The same file by another spelling of its path is the same library.
  const fs::path file(kExamplePlugin);
  const std::string otherSpelling =
      (file.parent_path() / "." / ".." / file.parent_path().filename() / file.filename()).string();
  EXPECT_NO_THROW(registry.loadLibrary(otherSpelling));
  EXPECT_EQ(registry.typeNames(), before);
  EXPECT_EQ(registry.libraries().size(), 1u);
}

TEST_F(Plugin, AFreshRegistryLoadsALibraryAlreadyLoadedByAnother) {
  Registry first;
  first.loadLibrary(kExamplePlugin);
  ASSERT_NE(first.find("SquaredAcceleration"), nullptr);

  // The library is already in the process: the entry point registers into the new registry.
  Registry second;
  EXPECT_EQ(second.find("SquaredAcceleration"), nullptr);
  second.loadLibrary(kExamplePlugin);
  ASSERT_NE(second.find("SquaredAcceleration"), nullptr);
  EXPECT_EQ(second.libraries(), first.libraries());
  EXPECT_NE(second.create("SquaredAcceleration"), nullptr);
  // And the first is untouched (its factories still work).
  EXPECT_EQ(first.typeNames(), second.typeNames());
  EXPECT_NE(first.create("SquaredAcceleration"), nullptr);

  // The same for the built-ins, loaded by every registry of every test.
  Registry third;
  Registry fourth;
  third.loadBuiltins();
  fourth.loadBuiltins();
  EXPECT_EQ(third.typeNames(), fourth.typeNames());
  EXPECT_FALSE(fourth.typeNames().empty());
}

TEST_F(Plugin, AMissingFileIsAClearError) {
  Registry registry;
  const std::string missing = path("no_such_plugin.so");
  const std::string message = errorMessage([&] { registry.loadLibrary(missing); });
  EXPECT_CONTAINS(message, "plugin library '" + missing + "' does not exist");
  EXPECT_TRUE(registry.libraries().empty());
  EXPECT_TRUE(registry.typeNames().empty());
}

TEST_F(Plugin, AFileThatIsNoLibraryIsAClearError) {
  Registry registry;
  const std::string bogus = path("not_a_library.so");
  write(bogus, "this is not an ELF file\n");
  const std::string message = errorMessage([&] { registry.loadLibrary(bogus); });
  EXPECT_CONTAINS(message, "cannot load plugin library '" + bogus + "'");
  EXPECT_TRUE(registry.libraries().empty());
}

TEST_F(Plugin, ALibraryWithoutTheEntryPointIsNotAPlugin) {
  // The core library itself exports no spacetime_plugin_register.
  ASSERT_TRUE(fs::exists(kCoreLibrary)) << kCoreLibrary;
  Registry registry;
  const std::string message = errorMessage([&] { registry.loadLibrary(kCoreLibrary); });
  EXPECT_CONTAINS(message, "'" + kCoreLibrary + "' is not a spacetime plugin");
  EXPECT_CONTAINS(message, SPACETIME_PLUGIN_ENTRY_POINT);
  EXPECT_CONTAINS(message, "SPACETIME_PLUGIN");
  EXPECT_TRUE(registry.libraries().empty());
  EXPECT_TRUE(registry.typeNames().empty());
}

TEST_F(Plugin, AnAbiMismatchNamesBothVersions) {
  Registry registry;
  registry.loadBuiltins();
  const auto before = registry.typeNames();
  const std::string message = errorMessage([&] { registry.loadLibrary(kAbiMismatchPlugin); });
  EXPECT_CONTAINS(message, "plugin '" + kAbiMismatchPlugin + "'");
  EXPECT_CONTAINS(message, "ABI version 999");
  EXPECT_CONTAINS(message, "ABI version " + std::to_string(SPACETIME_PLUGIN_ABI_VERSION));
  EXPECT_CONTAINS(message, "rebuild the plugin");
  // Nothing registered, and the library is not recorded as loaded: trying again fails again.
  EXPECT_EQ(registry.typeNames(), before);
  EXPECT_FALSE(contains(registry.libraries(), canonical(kAbiMismatchPlugin)));
  EXPECT_THROW(registry.loadLibrary(kAbiMismatchPlugin), Error);
}

TEST_F(Plugin, ADuplicateTagNamesBothLibraries) {
  Registry registry;
  registry.loadBuiltins();
  const std::string builtins = registry.libraries().at(0);
  const std::string message = errorMessage([&] { registry.loadLibrary(kDuplicateTagPlugin); });
  EXPECT_CONTAINS(message, "component type 'Effort' registered twice");
  EXPECT_CONTAINS(message, builtins);
  EXPECT_CONTAINS(message, canonical(kDuplicateTagPlugin));
  // The built-in Effort stays, and the failed library is not recorded as loaded.
  EXPECT_EQ(registry.find("Effort")->library, builtins);
  EXPECT_FALSE(contains(registry.libraries(), canonical(kDuplicateTagPlugin)));

  // Without the built-ins the same library loads: the tag clash was the only problem.
  Registry alone;
  EXPECT_NO_THROW(alone.loadLibrary(kDuplicateTagPlugin));
  ASSERT_NE(alone.find("Effort"), nullptr);
  EXPECT_EQ(alone.find("Effort")->library, canonical(kDuplicateTagPlugin));
}

TEST_F(Plugin, AnErrorThrownByTheRegistrationReachesTheCaller) {
  Registry registry;
  const std::string message = errorMessage([&] { registry.loadLibrary(kThrowingPlugin); });
  EXPECT_CONTAINS(message, "ThrowingPlugin: registration failed on purpose");
  EXPECT_FALSE(contains(registry.libraries(), canonical(kThrowingPlugin)));
  // The registry stays usable, and what is added in code afterwards is not attributed to the
  // library that failed.
  registry.add<PluginTestObjective>("Added after the failed load.");
  EXPECT_EQ(registry.find("PluginTestObjective")->library, "(in code)");
  EXPECT_NO_THROW(registry.loadLibrary(kExamplePlugin));
  EXPECT_EQ(registry.find("SquaredAcceleration")->library, canonical(kExamplePlugin));
}

/// particle_A plus the example plugin's objective; `plugins` is the <plugins> text.
std::string particleSetupWithPlugin(const std::string& plugins) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<SpacetimeTool name="particle_plugin">
    <model_file>)" SPACETIME_SOURCE_DIR R"(/Models/particle.osim</model_file>
    <plugins>)" + plugins + R"(</plugins>
    <time_range>0 1</time_range>
    <parameterization>
        <PiecewiseLinear name="mesh">
            <num_intervals>20</num_intervals>
        </PiecewiseLinear>
    </parameterization>
    <objectives>
        <Effort name="fuel"/>
        <SquaredAcceleration name="smooth">
            <scale>0.001</scale>
        </SquaredAcceleration>
    </objectives>
    <constraints>
        <PoseAtTime name="start_at_a_at_rest">
            <time>start</time>
            <coordinates>tx ty</coordinates>
            <values>0 0</values>
            <speeds>0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="end_at_b">
            <time>end</time>
            <coordinates>tx ty</coordinates>
            <values>1 0</values>
        </PoseAtTime>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt"/>
    </solver>
</SpacetimeTool>
)";
}

TEST_F(Plugin, ASetupUsesAPluginObjectiveEndToEnd) {
  // <plugins> relative to the setup file's folder (not to the working directory).
  const std::string relative = pluginFromFolder();
  ASSERT_FALSE(relative.empty());
  ASSERT_TRUE(fs::path(relative).is_relative());
  ASSERT_FALSE(fs::exists(relative)) << "the relative path must not resolve from the working directory";
  const std::string setup = path("particle_plugin.xml");
  write(setup, particleSetupWithPlugin(relative));

  Registry registry;
  auto tool = readWithBuiltins(setup, registry);
  EXPECT_TRUE(contains(registry.libraries(), canonical(kExamplePlugin)));
  ASSERT_EQ(tool->objectives.size(), 2u);

  const auto result = tool->run(path("results"));
  EXPECT_TRUE(result.solver.success) << result.solver.status;
  std::vector<std::string> names;
  double smooth = -1;
  for (const auto& [name, value] : result.objectiveBreakdown) {
    names.push_back(name);
    if (name == "smooth") smooth = value;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"fuel", "smooth"}));
  EXPECT_GT(smooth, 0);
  const std::string summary = read(path("results/summary.json"));
  EXPECT_CONTAINS(summary, "\"smooth\"");
  EXPECT_CONTAINS(summary, "\"fuel\"");
}

TEST_F(Plugin, AWrittenSetupLoadsItsPluginFromAnotherFolder) {
  const std::string relative = pluginFromFolder();
  const std::string setup = path("particle_plugin.xml");
  write(setup, particleSetupWithPlugin(relative));
  Registry registry;
  auto tool = readWithBuiltins(setup, registry);

  fs::create_directories(folder_ / "elsewhere" / "deeper");
  const std::string moved = path("elsewhere/deeper/setup.xml");
  writeSetup(*tool, moved);
  Registry fresh;  // loads the library again, from the path as written
  auto again = readWithBuiltins(moved, fresh);
  ASSERT_EQ(again->plugins.get().size(), 1u);
  EXPECT_NE(again->plugins.get()[0], relative);
  EXPECT_EQ(fs::weakly_canonical(fs::path(moved).parent_path() / again->plugins.get()[0]),
            fs::weakly_canonical(kExamplePlugin));
  EXPECT_EQ(again->objectives.size(), 2);
  EXPECT_TRUE(contains(fresh.libraries(), canonical(kExamplePlugin)));
}

TEST_F(Plugin, ASetupWithoutItsPluginSaysWhatIsUnknown) {
  // The same setup with no <plugins>: SquaredAcceleration is an unknown tag.
  const std::string setup = path("particle_no_plugin.xml");
  std::string text = particleSetupWithPlugin("");
  text.erase(text.find("    <plugins></plugins>\n"), std::string("    <plugins></plugins>\n").size());
  write(setup, text);
  Registry registry;
  registerCoreComponents(registry);
  registry.loadBuiltins();
  const std::string message = errorMessage([&] { readSetup(setup, registry); });
  EXPECT_CONTAINS(message, setup);
  EXPECT_CONTAINS(message, "SquaredAcceleration");
}

TEST_F(Plugin, ASetupNamingAMissingPluginIsAnInputError) {
  const std::string setup = path("particle_missing_plugin.xml");
  write(setup, particleSetupWithPlugin("plugins/libnot_there.so"));
  Registry registry;
  registerCoreComponents(registry);
  registry.loadBuiltins();
  try {
    readSetup(setup, registry);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), setup);
    EXPECT_EQ(e.line(), 4);  // the <plugins> element
    EXPECT_CONTAINS(e.what(), "SpacetimeTool/plugins");
    EXPECT_CONTAINS(e.what(), (folder_ / "plugins/libnot_there.so").string());
    EXPECT_CONTAINS(e.what(), "does not exist");
  }
}

}  // namespace
}  // namespace spacetime
