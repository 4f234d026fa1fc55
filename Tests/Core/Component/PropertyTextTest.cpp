// Specification: a value property set from its XML text and read back as text, whatever its
// type; a property holding components is not a value.
#include <gtest/gtest.h>

#include "Core/Component/Component.h"
#include "Core/Component/PropertyText.h"

namespace spacetime {
namespace {

class Gadget : public ComponentOfKind<Gadget> {
 public:
  static constexpr const char* kKind = "Gadget";
  std::string typeName() const override { return "Gadget"; }
  Property<double> mass{this, "mass", 1.5, "A number."};
  Property<bool> enabled{this, "enabled", true, "A flag."};
  Property<std::vector<double>> gravity{this, "gravity", {0, -9.81, 0}, "Three numbers.", Required::No, 3};
  PathProperty file{this, "file", "", "A path."};
  ComponentListProperty<Gadget> children{this, "children", "Nested gadgets."};
};

TEST(PropertyText, AValueOfEveryTypeIsSetFromItsTextAndReadBackAsText) {
  Gadget g;
  EXPECT_EQ(setPropertyFromText(g.mass, "2.5", "/base"), "");
  EXPECT_EQ(g.mass.get(), 2.5);
  EXPECT_EQ(setPropertyFromText(g.enabled, "false", "/base"), "");
  EXPECT_FALSE(g.enabled.get());
  EXPECT_EQ(setPropertyFromText(g.gravity, "0 0 -1", "/base"), "");
  EXPECT_EQ(g.gravity.get(), (std::vector<double>{0, 0, -1}));
  EXPECT_EQ(propertyValueText(g.gravity), g.gravity.text());
  EXPECT_EQ(setPropertyFromText(g.file, "model.osim", "/base"), "");
  EXPECT_EQ(g.file.resolved(), "/base/model.osim");
  EXPECT_EQ(propertyValueText(g.file), "model.osim");  // as written
}

TEST(PropertyText, TextOfTheWrongShapeSaysWhatWasExpectedAndChangesNothing) {
  Gadget g;
  EXPECT_NE(setPropertyFromText(g.mass, "heavy", ""), "");
  EXPECT_EQ(g.mass.get(), 1.5);
  EXPECT_NE(setPropertyFromText(g.gravity, "0 1", ""), "");
  EXPECT_EQ(g.gravity.get(), (std::vector<double>{0, -9.81, 0}));
}

TEST(PropertyText, APropertyHoldingComponentsIsNotAValue) {
  Gadget g;
  EXPECT_EQ(propertyValueText(g.children), std::nullopt);
  EXPECT_NE(setPropertyFromText(g.children, "<Gadget/>", "").find("holds components"), std::string::npos);
}

}  // namespace
}  // namespace spacetime
