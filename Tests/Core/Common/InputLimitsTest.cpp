// Specification of the size limits: hostile sizes are refused at their line before anything is
// allocated for them, by default at sizes far above any real use, and a limit can be raised.
#include "Core/Common/InputLimits.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "Core/Common/Error.h"
#include "Core/Component/XmlIO.h"
#include "Core/Model/OsimReader.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {

using test::errorMessage;

TEST(InputLimits, AnUnknownLimitIsRefusedNamingTheOnesThereAre) {
  const std::string error = errorMessage([] { setInputLimit("interval=5"); });
  EXPECT_NE(error.find("unknown limit 'interval'; expected intervals, list-length or bodies"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean 'intervals'"), std::string::npos) << error;
}

TEST(InputLimits, ALimitTakesAPositiveInteger) {
  for (const char* bad : {"bodies=0", "bodies=x", "bodies", "bodies=-3"})
    EXPECT_NE(errorMessage([&] { setInputLimit(bad); }).find("expected bodies=N with N a positive integer"),
              std::string::npos)
        << bad;
}

TEST(InputLimits, RaisingALimitLetsTheLargerSizeThrough) {
  const InputLimits saved = inputLimits();
  setInputLimit("intervals=50000");
  EXPECT_EQ(inputLimits().intervals, 50000);
  inputLimits() = saved;
}

TEST(InputLimits, AMillionValueListIsRefusedAtItsLineByDefault) {
  std::string names;
  for (int i = 0; i < 1000000; ++i) names += "q ";
  const std::string xml = "<PoseAtTime name=\"pose\">\n<time>start</time>\n<coordinates>" + names +
                          "</coordinates>\n</PoseAtTime>";
  const std::string error =
      errorMessage([&] { readComponentString(xml, "big.xml", "Constraint", test::builtinRegistry()); });
  EXPECT_NE(error.find("big.xml:3: error:"), std::string::npos) << error.substr(0, 300);
  EXPECT_NE(error.find("a list of 1000000 values, above the limit of 100000 values (raise it with --limit "
                       "list-length=N)"),
            std::string::npos)
      << error.substr(0, 300);
}

TEST(InputLimits, AModelOfAHundredThousandBodiesIsRefusedAtTheFirstBodyAboveTheLimit) {
  const auto file = std::filesystem::temp_directory_path() / ("spacetime_bodies_" + std::to_string(::getpid()) + ".osim");
  {
    std::ofstream out(file);
    out << "<OpenSimDocument Version=\"40000\">\n<Model name=\"huge\">\n<BodySet name=\"bodyset\">\n<objects>\n";
    for (int i = 0; i < 100000; ++i) out << "<Body name=\"b" << i << "\"><mass>1</mass></Body>\n";
    out << "</objects>\n</BodySet>\n</Model>\n</OpenSimDocument>\n";
  }
  const std::string error = errorMessage([&] { readOsim(file.string()); });
  std::filesystem::remove(file);
  // Line 5 holds the first body: the 2001st is on line 2005.
  EXPECT_NE(error.find(".osim:2005: error:"), std::string::npos) << error;
  EXPECT_NE(error.find("body 2001 is above the limit of 2000 bodies (raise it with --limit bodies=N)"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace spacetime
