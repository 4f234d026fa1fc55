// A study file: strict reading, the variants its sweeps and starts make, and every bad path or
// value refused at its line before anything runs.
#include "Core/Study/SpacetimeStudy.h"

#include <gtest/gtest.h>

#include "Tests/Core/Study/StudyTestSupport.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {

using test::builtinRegistry;
using test::errorMessage;
using test::writeStudyFile;

const std::string kTwoSweeps =
    "  <sweeps>\n"
    "    <Sweep name=\"upper\"><path>constraints/torque_limit/upper</path><values>80; 90</values></Sweep>\n"
    "    <Sweep name=\"mesh\"><path>parameterization/num_intervals</path><values>20; 30; 40</values></Sweep>\n"
    "  </sweeps>\n";

std::vector<std::string> sweptTexts(const StudyVariant& v) {
  std::vector<std::string> out;
  for (const StudyAssignment& a : v.assignments) out.push_back(a.text);
  return out;
}

TEST(SpacetimeStudy, AGridVariesTheLastSweepFastest) {
  const auto study = readStudy(writeStudyFile(kTwoSweeps), builtinRegistry());
  const std::vector<StudyVariant> variants = study->variants();
  ASSERT_EQ(variants.size(), 6u);
  EXPECT_EQ(sweptTexts(variants[0]), (std::vector<std::string>{"80", "20"}));
  EXPECT_EQ(sweptTexts(variants[1]), (std::vector<std::string>{"80", "30"}));
  EXPECT_EQ(sweptTexts(variants[3]), (std::vector<std::string>{"90", "20"}));
  EXPECT_EQ(sweptTexts(variants[5]), (std::vector<std::string>{"90", "40"}));
  EXPECT_EQ(variants[5].name, "variant_005");
  EXPECT_EQ(variants[5].start, -1);
  EXPECT_EQ(variants[5].previous, -1);
}

TEST(SpacetimeStudy, ZippedSweepsPairTheirValuesAndMustHaveEqualCounts) {
  const std::string zipped =
      "  <combination>zip</combination>\n  <sweeps>\n"
      "    <Sweep name=\"upper\"><path>constraints/torque_limit/upper</path><values>80; 90; 95</values></Sweep>\n"
      "    <Sweep name=\"mesh\"><path>parameterization/num_intervals</path><values>20; 30; 40</values></Sweep>\n"
      "  </sweeps>\n";
  const auto study = readStudy(writeStudyFile(zipped), builtinRegistry());
  const std::vector<StudyVariant> variants = study->variants();
  ASSERT_EQ(variants.size(), 3u);
  EXPECT_EQ(sweptTexts(variants[2]), (std::vector<std::string>{"95", "40"}));

  std::string unequal = zipped;
  unequal.replace(unequal.find("20; 30; 40"), 10, "20; 30");
  const std::string message = errorMessage([&] { readStudy(writeStudyFile(unequal), builtinRegistry()); });
  EXPECT_CONTAINS(message, "study.xml:6: error:");
  EXPECT_CONTAINS(message, "2 values, but the first sweep has 3");
}

TEST(SpacetimeStudy, FromToCountGivesEvenlySpacedListsEndingExactlyAtTo) {
  const auto study = readStudy(
      writeStudyFile("  <sweeps><Sweep name=\"d\"><path>constraints/upright_at_rest/values</path>"
                     "<from>1.5</from><to>1.6</to><count>3</count></Sweep></sweeps>\n"),
      builtinRegistry());
  EXPECT_EQ(study->sweeps[0].valueTexts(), (std::vector<std::string>{"1.5", "1.55", "1.6"}));
}

TEST(SpacetimeStudy, ContinuationStartsEachValueFromThePreviousAlongTheLastSweep) {
  std::string body = kTwoSweeps + "  <continuation>true</continuation>\n";
  const auto study = readStudy(writeStudyFile(body), builtinRegistry());
  const std::vector<StudyVariant> variants = study->variants();
  EXPECT_EQ(variants[0].previous, -1);
  EXPECT_EQ(variants[1].previous, 0);
  EXPECT_EQ(variants[2].previous, 1);
  EXPECT_EQ(variants[3].previous, -1);  // the first sweep's next value starts afresh
  EXPECT_EQ(variants[4].previous, 3);
}

TEST(SpacetimeStudy, AMultiStartMakesOneVariantPerStartAndExcludesContinuation) {
  const std::string starts = "  <multi_start><MultiStart name=\"m\"><starts>4</starts></MultiStart></multi_start>\n";
  const auto study = readStudy(writeStudyFile(starts), builtinRegistry());
  const std::vector<StudyVariant> variants = study->variants();
  ASSERT_EQ(variants.size(), 4u);
  EXPECT_EQ(variants[3].start, 3);
  EXPECT_TRUE(variants[3].assignments.empty());

  const std::string message = errorMessage(
      [&] { readStudy(writeStudyFile(kTwoSweeps + starts + "  <continuation>true</continuation>\n"), builtinRegistry()); });
  EXPECT_CONTAINS(message, "study.xml:8: error:");
  EXPECT_CONTAINS(message, "exclude each other");
}

TEST(SpacetimeStudy, AStudyWithNothingToVaryIsRefused) {
  EXPECT_CONTAINS(errorMessage([&] { readStudy(writeStudyFile(""), builtinRegistry()); }),
                  "a study needs at least one <Sweep>");
}

TEST(SpacetimeStudy, AnUnknownElementIsRefusedAtItsLineWithDidYouMean) {
  const std::string message =
      errorMessage([&] { readStudy(writeStudyFile("  <sweep/>\n"), builtinRegistry()); });
  EXPECT_CONTAINS(message, "study.xml:3: error:");
  EXPECT_CONTAINS(message, "did you mean 'sweeps'");
}

TEST(SpacetimeStudy, APathNamingNoComponentIsRefusedAtTheSweepsLineWithDidYouMean) {
  const std::string message = errorMessage([&] {
    readStudy(writeStudyFile("  <sweeps>\n    <Sweep name=\"u\">\n      <path>constraints/torque_limt/upper</path>\n"
                             "      <values>80</values>\n    </Sweep>\n  </sweeps>\n"),
              builtinRegistry());
  });
  EXPECT_CONTAINS(message, "study.xml:5: error:");
  EXPECT_CONTAINS(message, "no component 'constraints/torque_limt'");
  EXPECT_CONTAINS(message, "did you mean 'constraints/torque_limit'");
}

TEST(SpacetimeStudy, APathNamingNoPropertyListsTheComponentsProperties) {
  const std::string message = errorMessage([&] {
    readStudy(writeStudyFile("  <sweeps><Sweep name=\"u\"><path>constraints/torque_limit/uper</path>"
                             "<values>80</values></Sweep></sweeps>\n"),
              builtinRegistry());
  });
  EXPECT_CONTAINS(message, "study.xml:3: error:");
  EXPECT_CONTAINS(message, "has no property 'uper' (did you mean 'upper'?)");
}

TEST(SpacetimeStudy, AValueOfTheWrongTypeIsRefusedNamingTheValue) {
  const std::string message = errorMessage([&] {
    readStudy(writeStudyFile("  <sweeps><Sweep name=\"u\"><path>parameterization/num_intervals</path>\n"
                             "    <values>20; twenty</values></Sweep></sweeps>\n"),
              builtinRegistry());
  });
  EXPECT_CONTAINS(message, "study.xml:4: error:");
  EXPECT_CONTAINS(message, "the value 'twenty' for parameterization/num_intervals");
}

TEST(SpacetimeStudy, AValueTheComponentRefusesIsRefusedAtTheSweep) {
  // Two values for one coordinate: PoseAtTime's own check, reported at the study.
  const std::string message = errorMessage([&] {
    readStudy(writeStudyFile("  <sweeps><Sweep name=\"u\"><path>constraints/upright_at_rest/values</path>\n"
                             "    <values>1.5; 1.5 0</values></Sweep></sweeps>\n"),
              builtinRegistry());
  });
  EXPECT_CONTAINS(message, "study.xml:4: error:");
  EXPECT_CONTAINS(message, "with the value '1.5 0' for constraints/upright_at_rest/values");
  EXPECT_CONTAINS(message, "expected 1 values (one per coordinate), got 2");
}

TEST(SpacetimeStudy, AValueOnlyTheProblemsBuildRefusesIsRefusedAtTheSweepBeforeAnyVariantRuns) {
  // GeneralizedForceBounds' validate() accepts any name; the build finds no coordinate 'q9'.
  const std::string message = errorMessage([&] {
    readStudy(writeStudyFile("  <sweeps><Sweep name=\"c\"><path>constraints/torque_limit/coordinates</path>\n"
                             "    <values>q; q9</values></Sweep></sweeps>\n"),
              builtinRegistry());
  });
  EXPECT_CONTAINS(message, "study.xml:4: error:");
  EXPECT_CONTAINS(message, "with the value 'q9' for constraints/torque_limit/coordinates, the problem cannot be built");
  EXPECT_CONTAINS(message, "q9");
}

TEST(SpacetimeStudy, AModelPathMustNameAnOsimPropertyAndKeepItsType) {
  std::string message = errorMessage([&] {
    readStudy(writeStudyFile("  <sweeps><Sweep name=\"m\"><path>model:bodyset/lnk/mass</path>"
                             "<values>2</values></Sweep></sweeps>\n"),
              builtinRegistry());
  });
  EXPECT_CONTAINS(message, "study.xml:3: error:");
  EXPECT_CONTAINS(message, "no component 'lnk' there (did you mean 'link'?)");
  message = errorMessage([&] {
    readStudy(writeStudyFile("  <sweeps><Sweep name=\"m\"><path>model:bodyset/link/mass</path>"
                             "<values>2; heavy</values></Sweep></sweeps>\n"),
              builtinRegistry());
  });
  EXPECT_CONTAINS(message, "the value 'heavy' for model:bodyset/link/mass: expected a number");
}

TEST(SpacetimeStudy, AModelValueTheModelRefusesIsRefusedAtTheSweepBeforeAnyVariantRuns) {
  // A number where the model has one, but no body may weigh less than nothing.
  const std::string message = errorMessage([&] {
    readStudy(writeStudyFile("  <sweeps><Sweep name=\"m\"><path>model:bodyset/link/mass</path>\n"
                             "    <values>1; -2</values></Sweep></sweeps>\n"),
              builtinRegistry());
  });
  EXPECT_CONTAINS(message, "study.xml:4: error:");
  EXPECT_CONTAINS(message, "with the value '-2' for model:bodyset/link/mass, the model is refused: mass must not be negative");
}

TEST(SpacetimeStudy, ASweepNeedsEitherValuesOrFromToCount) {
  EXPECT_CONTAINS(errorMessage([&] {
                    readStudy(writeStudyFile("  <sweeps><Sweep name=\"u\"><path>solver/max_iterations</path>"
                                             "</Sweep></sweeps>\n"),
                              builtinRegistry());
                  }),
                  "needs <values>");
  EXPECT_CONTAINS(errorMessage([&] {
                    readStudy(writeStudyFile("  <sweeps><Sweep name=\"u\"><path>solver/max_iterations</path>"
                                             "<from>1</from><to>2 3</to><count>2</count></Sweep></sweeps>\n"),
                              builtinRegistry());
                  }),
                  "2 numbers, but <from> has 1");
}

}  // namespace
}  // namespace spacetime
