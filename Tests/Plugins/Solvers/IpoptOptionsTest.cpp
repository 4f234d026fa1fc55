// Specification of IpoptSolver's <options>: any registered Ipopt option by name, read strictly
// (every problem located at its line), checked against Ipopt's own registry before the solve
// (unknown names with a "did you mean", values of the wrong type or out of range, linear solvers
// this build does not have, options the typed properties own), and passed on to Ipopt.
#include <gtest/gtest.h>

#include "Core/Component/XmlIO.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {

/// Reads an IpoptSolver element whose <options> holds `children` (the <options> element is on
/// line 2, the first child on line 3, one per line).
std::unique_ptr<IpoptSolver> readSolver(const std::string& children) {
  const std::string xml = "<IpoptSolver name=\"ipopt\">\n<options>\n" + children + "</options>\n</IpoptSolver>\n";
  auto c = readComponentString(xml, "solver.xml", "Solver", test::builtinRegistry());
  return std::unique_ptr<IpoptSolver>(static_cast<IpoptSolver*>(c.release()));
}

/// The message of the InputError reading (and validating) `children` raises; "" if none.
std::string readError(const std::string& children) {
  try {
    readSolver(children);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(IpoptOptions, ReadsNamesAndValuesInOrder) {
  const auto solver = readSolver("<option name=\"mu_strategy\" value=\"adaptive\"/>\n"
                                 "<option name=\"max_cpu_time\" value=\"30\"/>\n"
                                 "<option name=\"acceptable_iter\" value=\"5\"/>\n");
  const auto& entries = solver->options.entries();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].name, "mu_strategy");
  EXPECT_EQ(entries[0].value, "adaptive");
  EXPECT_EQ(entries[0].source.line, 3);
  EXPECT_EQ(entries[1].name, "max_cpu_time");
  EXPECT_EQ(entries[2].value, "5");
  EXPECT_EQ(entries[2].source.line, 5);
  // Written back as read.
  const std::string xml = toXmlString(*solver);
  EXPECT_CONTAINS(xml, "<option name=\"mu_strategy\" value=\"adaptive\"/>");
  auto again = readComponentString(xml, "again.xml", "Solver", test::builtinRegistry());
  EXPECT_EQ(static_cast<IpoptSolver&>(*again).options.entries().size(), 3u);
}

TEST(IpoptOptions, AnUnknownNameIsAnErrorAtItsLineWithDidYouMean) {
  const std::string e = readError("<option name=\"mu_strategy\" value=\"adaptive\"/>\n"
                                  "<option name=\"mu_stratgy\" value=\"adaptive\"/>\n");
  EXPECT_CONTAINS(e, "solver.xml:4: error:");
  EXPECT_CONTAINS(e, "unknown Ipopt option 'mu_stratgy'");
  EXPECT_CONTAINS(e, "did you mean 'mu_strategy'");
}

TEST(IpoptOptions, ValuesAreCheckedAgainstTheRegisteredTypeAndRange) {
  // A number option: text that is no number, and a number outside its range (max_cpu_time > 0).
  std::string e = readError("<option name=\"max_cpu_time\" value=\"soon\"/>\n");
  EXPECT_CONTAINS(e, "solver.xml:3: error:");
  EXPECT_CONTAINS(e, "Ipopt option max_cpu_time: 'soon' is not valid; expected a number > 0");
  EXPECT_CONTAINS(readError("<option name=\"max_cpu_time\" value=\"-1\"/>\n"), "expected a number > 0");
  // An integer option given a fraction.
  e = readError("<option name=\"acceptable_iter\" value=\"2.5\"/>\n");
  EXPECT_CONTAINS(e, "Ipopt option acceptable_iter: '2.5' is not valid; expected an integer >= 0");
  // A string option: the listed values.
  e = readError("<option name=\"mu_strategy\" value=\"fast\"/>\n");
  EXPECT_CONTAINS(e, "Ipopt option mu_strategy: 'fast' is not valid; expected one of monotone, adaptive");
}

TEST(IpoptOptions, LinearSolversOtherThanMumpsAreRefusedBeforeIpoptSeesThem) {
  for (const char* solver : {"ma27", "ma57", "ma97", "pardiso"}) {
    const std::string e = readError("<option name=\"linear_solver\" value=\"" + std::string(solver) + "\"/>\n");
    EXPECT_CONTAINS(e, "solver.xml:3: error:");
    EXPECT_CONTAINS(e, "'" + std::string(solver) + "' is not available in this Ipopt build");
  }
}

TEST(IpoptOptions, OptionsTheTypedPropertiesSetPointToTheProperty) {
  std::string e = readError("<option name=\"max_iter\" value=\"10\"/>\n");
  EXPECT_CONTAINS(e, "solver.xml:3: error:");
  EXPECT_CONTAINS(e, "Ipopt option 'max_iter' is set by IpoptSolver's <max_iterations> property");
  EXPECT_CONTAINS(readError("<option name=\"hessian_approximation\" value=\"exact\"/>\n"), "<hessian_approximation>");
  EXPECT_CONTAINS(readError("<option name=\"linear_solver\" value=\"mumps\"/>\n"), "<linear_solver>");
}

TEST(IpoptOptions, ReadingIsStrict) {
  std::string e = readError("<option name=\"mu_strategy\" value=\"adaptive\"/>\n<opton name=\"tol\" value=\"1\"/>\n");
  EXPECT_CONTAINS(e, "solver.xml:4: error:");
  EXPECT_CONTAINS(e, "unexpected element <opton> in <options>");
  EXPECT_CONTAINS(e, "did you mean 'option'");
  e = readError("<option name=\"mu_strategy\" valeu=\"adaptive\"/>\n");
  EXPECT_CONTAINS(e, "solver.xml:3: error:");
  EXPECT_CONTAINS(e, "unknown attribute 'valeu' on <option>");
  EXPECT_CONTAINS(readError("<option name=\"mu_strategy\"/>\n"), "without a value attribute");
  EXPECT_CONTAINS(readError("<option value=\"adaptive\"/>\n"), "without a name attribute");
  e = readError("<option name=\"mu_strategy\" value=\"adaptive\"/>\n<option name=\"mu_strategy\" value=\"monotone\"/>\n");
  EXPECT_CONTAINS(e, "solver.xml:4: error:");
  EXPECT_CONTAINS(e, "given twice (first at line 3)");
  EXPECT_CONTAINS(readError("mu_strategy adaptive\n"), "unexpected text 'mu_strategy adaptive'");
  EXPECT_CONTAINS(readError("<option name=\"tol\" value=\"1\">1</option>\n"), "unexpected text '1' inside <option>");
}

}  // namespace
}  // namespace spacetime
