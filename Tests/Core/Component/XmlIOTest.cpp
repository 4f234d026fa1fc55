// Reading and writing components: round trips, strictness, line numbers, paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"

namespace spacetime {
namespace {

/// A component with one property of every kind, registered in a private registry.
class Widget : public ComponentOfKind<Widget> {
 public:
  static constexpr const char* kKind = "Widget";
  std::string typeName() const override { return "Widget"; }
  Property<double> mass{this, "mass", 1.5, "A number."};
  Property<int> count{this, "count", 3, "An int."};
  Property<bool> enabled{this, "enabled", true, "A bool."};
  Property<std::string> label{this, "label", "hello", "A string."};
  Property<std::vector<double>> gravity{this, "gravity", {0, -9.81, 0}, "Three numbers.", Required::No, 3};
  Property<std::vector<std::string>> names{this, "names", {}, "Names."};
  Property<double> needed{this, "needed", 0, "Required.", Required::Yes};
  PathProperty file{this, "file", "", "A path."};
  ComponentListProperty<Widget> children{this, "children", "Nested widgets."};
};

Registry& widgets() {
  static Registry registry = [] {
    Registry r;
    r.add<Widget>("A test component.");
    return r;
  }();
  return registry;
}

std::unique_ptr<Widget> read(const std::string& xml) {
  auto c = readComponentString(xml, "widget.xml", "Widget", widgets());
  return std::unique_ptr<Widget>(static_cast<Widget*>(c.release()));
}

/// The error reading `xml` as a Widget ("no error" when it reads).
std::string readingError(const std::string& xml) {
  try {
    read(xml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(XmlIO, ReadsEveryPropertyKind) {
  auto w = read(R"(<Widget name="w">
    <mass>2.5</mass> <count>7</count> <enabled>false</enabled> <label> text </label>
    <gravity>0 0 -1</gravity> <names>a b c</names> <needed>1e-3</needed>
    <children> <Widget name="c1"><needed>1</needed></Widget> <Widget name="c2"><needed>2</needed></Widget> </children>
  </Widget>)");
  EXPECT_EQ(w->name(), "w");
  EXPECT_DOUBLE_EQ(w->mass, 2.5);
  EXPECT_EQ(w->count.get(), 7);
  EXPECT_FALSE(w->enabled.get());
  EXPECT_EQ(w->label.get(), "text");
  EXPECT_EQ(w->gravity.get(), (std::vector<double>{0, 0, -1}));
  EXPECT_EQ(w->names.get(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_DOUBLE_EQ(w->needed, 1e-3);
  ASSERT_EQ(w->children.size(), 2);
  EXPECT_EQ(w->children[1].name(), "c2");
  EXPECT_DOUBLE_EQ(w->children[1].needed, 2);
}

TEST(XmlIO, DefaultsApplyWhenAPropertyIsAbsent) {
  auto w = read("<Widget><needed>0</needed></Widget>");
  EXPECT_DOUBLE_EQ(w->mass, 1.5);
  EXPECT_EQ(w->name(), "widget");  // default name: the type, first letter lower-cased
  EXPECT_FALSE(w->mass.isSet());
  EXPECT_TRUE(w->needed.isSet());
}

TEST(XmlIO, WriteThenReadRoundTripsExactly) {
  auto w = read(R"(<Widget name="w"><mass>0.1</mass><needed>3.141592653589793</needed>
    <children><Widget name="c"><needed>1</needed><gravity>1 2 3</gravity></Widget></children></Widget>)");
  const std::string once = toXmlString(*w);
  const std::string twice = toXmlString(*read(once));
  EXPECT_EQ(once, twice);
  EXPECT_DOUBLE_EQ(read(once)->mass, 0.1);
  EXPECT_EQ(read(once)->needed.get(), 3.141592653589793);  // bit-exact
}

TEST(XmlIO, TemplatesWithDocsReadBack) {
  Widget w;
  w.needed = 1.0;
  const std::string withDocs = toXmlString(w, true);
  EXPECT_NE(withDocs.find("<!-- Three numbers."), std::string::npos);
  EXPECT_EQ(toXmlString(*read(withDocs)), toXmlString(w));
}

TEST(XmlIO, UnknownPropertySuggestsTheNearMiss) {
  const std::string e = readingError("<Widget>\n<needed>1</needed>\n<mas>2</mas>\n</Widget>");
  EXPECT_NE(e.find("widget.xml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown element <mas>"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'mass'"), std::string::npos) << e;
}

TEST(XmlIO, UnknownComponentTypeSuggestsTheNearMiss) {
  const std::string e = readingError("<Widget><needed>1</needed><children>\n<Widgit/></children></Widget>");
  EXPECT_NE(e.find(":2:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'Widget'"), std::string::npos) << e;
}

TEST(XmlIO, BadValuesNameWhatWasExpected) {
  EXPECT_NE(readingError("<Widget><needed>1</needed><mass>1.2.3</mass></Widget>").find("expected a number, got '1.2.3'"),
            std::string::npos);
  EXPECT_NE(readingError("<Widget><needed>1</needed><count>2.5</count></Widget>").find("expected an integer"),
            std::string::npos);
  EXPECT_NE(readingError("<Widget><needed>1</needed><enabled>yes</enabled></Widget>").find("true or false"),
            std::string::npos);
  EXPECT_NE(readingError("<Widget><needed>1</needed><gravity>0 1</gravity></Widget>").find("expected 3 values, got 2"),
            std::string::npos);
  EXPECT_NE(readingError("<Widget><needed>1</needed><gravity>0 x 1</gravity></Widget>").find("value 2"),
            std::string::npos);
}

TEST(XmlIO, MissingRequiredPropertyNamesIt) {
  const std::string e = readingError("<Widget name=\"w\">\n</Widget>");
  EXPECT_NE(e.find("missing required property <needed>"), std::string::npos) << e;
  EXPECT_NE(e.find("widget.xml:1:"), std::string::npos) << e;
}

TEST(XmlIO, StrayAttributesTextAndDuplicatesAreErrors) {
  EXPECT_NE(readingError("<Widget nme=\"w\"><needed>1</needed></Widget>").find("unknown attribute 'nme'"), std::string::npos);
  EXPECT_NE(readingError("<Widget>junk<needed>1</needed></Widget>").find("unexpected text 'junk'"), std::string::npos);
  EXPECT_NE(readingError("<Widget><needed>1</needed><needed>2</needed></Widget>").find("given twice"), std::string::npos);
  EXPECT_NE(readingError("<Widget><needed>1</needed><children><Widget name=\"a\"><needed>1</needed></Widget>"
                         "<Widget name=\"a\"><needed>1</needed></Widget></children></Widget>")
                .find("names in a list must be unique"),
            std::string::npos);
  EXPECT_NE(readingError("<Widget><needed>1<x/></needed></Widget>").find("expected text"), std::string::npos);
}

TEST(XmlIO, ErrorsCarryTheElementPath) {
  const std::string e = readingError(
      "<Widget name=\"top\"><needed>1</needed><children><Widget name=\"kid\"><needed>oops</needed></Widget>"
      "</children></Widget>");
  EXPECT_NE(e.find("Widget[name=top]/children/Widget[name=kid]/needed"), std::string::npos) << e;
}

TEST(XmlIO, MalformedXmlGivesTheParserLine) {
  const std::string e = readingError("<Widget>\n<needed>1</needed>\n<mass>1</mas>\n</Widget>");
  EXPECT_NE(e.find("widget.xml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
}

TEST(XmlIO, PathsResolveAgainstTheFileThatNamesThem) {
  const auto dir = std::filesystem::temp_directory_path() / "spacetime_xmlio_paths" / "sub";
  std::filesystem::create_directories(dir);
  const auto file = dir / "w.xml";
  std::ofstream(file) << "<Widget><needed>1</needed><file>../models/m.osim</file></Widget>";
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(std::filesystem::temp_directory_path());
  auto c = readComponentFile(file.string(), "Widget", widgets());
  std::filesystem::current_path(cwd);
  const auto& w = static_cast<Widget&>(*c);
  EXPECT_EQ(w.file.text(), "../models/m.osim");
  EXPECT_EQ(w.file.resolved(), (dir.parent_path() / "models" / "m.osim").string());
}

TEST(XmlIO, AWrittenFileNamesTheSameFilesFromItsOwnFolder) {
  const auto root = std::filesystem::temp_directory_path() / "spacetime_xmlio_rebase";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "a");
  std::ofstream(root / "a" / "w.xml") << "<Widget><needed>1</needed><file>../models/m.osim</file>"
                                         "<children><Widget name=\"c\"><needed>1</needed><file>data/c.sto</file>"
                                         "</Widget></children></Widget>";
  auto w = readComponentFile((root / "a" / "w.xml").string(), "Widget", widgets());
  static_cast<Widget&>(*w).label = "/absolute/stays.txt";  // not a path property: as it is
  const auto written = root / "b" / "c" / "w.xml";
  std::filesystem::create_directories(written.parent_path());
  writeComponentFile(*w, written.string());
  auto again = readComponentFile(written.string(), "Widget", widgets());
  const auto& parent = static_cast<Widget&>(*again);
  EXPECT_EQ(parent.file.text(), "../../models/m.osim");
  EXPECT_EQ(parent.file.resolved(), (root / "models" / "m.osim").string());
  EXPECT_EQ(parent.children[0].file.resolved(), (root / "a" / "data" / "c.sto").string());
  EXPECT_EQ(parent.label.get(), "/absolute/stays.txt");
  // In memory nothing changed, and to_xml still shows the paths as read.
  EXPECT_EQ(static_cast<Widget&>(*w).file.text(), "../models/m.osim");
  std::filesystem::remove_all(root);
}

TEST(XmlIO, MissingFileIsAnError) {
  EXPECT_THROW(readComponentFile("/no/such/file.xml", "Widget", widgets()), Error);
}

TEST(XmlIO, WrongKindInASlotIsAnError) {
  Registry r;
  registerCoreComponents(r);
  r.add<Widget>("A test component.");
  try {
    readComponentString("<Widget><needed>1</needed></Widget>", "x.xml", "Tool", r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a Widget, but a Tool is expected"), std::string::npos) << e.what();
  }
}

TEST(XmlIO, TheParticleSetupRoundTrips) {
  Registry r;
  registerCoreComponents(r);
  r.loadBuiltins();
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/particle_B.xml", r);
  const std::string once = toXmlString(*tool);
  auto again = readComponentString(once, "again.xml", "Tool", r);
  EXPECT_EQ(toXmlString(*again), once);
  EXPECT_NE(once.find("<ForceMagnitudeLimit name=\"thrust_limit\">"), std::string::npos);
}

}  // namespace
}  // namespace spacetime
