// The C++ half of Tests/CrossCheck/check_sto_with_opensim.py (an optional cross-check that needs
// OpenSim from PyPI). Built as its own program, not part of ctest: the script runs it.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Core/Common/Error.h"
#include "Tests/Support/TrajectoryTestHelpers.h"
#include "Core/Common/Text.h"
#include "Core/Trajectory/StoFile.h"
#include "Core/Trajectory/Trajectory.h"

namespace fs = std::filesystem;
using namespace spacetime;

using spacetime::test::bits;
using spacetime::test::readText;
using spacetime::test::vec;

// Run by Tests/CrossCheck/check_sto_with_opensim.py, which sets SPACETIME_STO_CROSSCHECK_DIR to
// a folder of files written by OpenSim, each with "<file>.expected" (the numbers OpenSim reads
// back); this test reads each with readSto and compares bit for bit, then writes
// spacetime_written.sto (+ .expected) for the script to read with OpenSim.
TEST(StoOpenSimCrossCheck, ReadsOpenSimFilesAndWritesSample) {
  const char* folder = std::getenv("SPACETIME_STO_CROSSCHECK_DIR");
  ASSERT_NE(folder, nullptr) << "set SPACETIME_STO_CROSSCHECK_DIR (check_sto_with_opensim.py does)";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string file = entry.path().string();
    if (entry.path().extension() != ".expected" || file.find("spacetime_written") != std::string::npos) continue;
    const std::string sto = file.substr(0, file.size() - std::string(".expected").size());
    std::vector<std::string> labels, rotational;
    std::vector<double> times;
    std::vector<std::vector<double>> rows;
    std::istringstream lines(readText(file));
    for (std::string line; std::getline(lines, line);) {
      std::vector<std::string> fields;
      std::istringstream split(line);
      for (std::string f; std::getline(split, f, '\t');) fields.push_back(f);
      if (fields.empty()) continue;
      if (fields[0] == "labels") labels.assign(fields.begin() + 1, fields.end());
      if (fields[0] == "rotational") rotational.assign(fields.begin() + 1, fields.end());
      if (fields[0] == "row") {
        times.push_back(*parseDouble(fields[1]));
        rows.emplace_back();
        for (size_t j = 2; j < fields.size(); ++j) rows.back().push_back(*parseDouble(fields[j]));
      }
    }
    const Trajectory t = readSto(sto, [&](const std::string& label) {
      return std::find(rotational.begin(), rotational.end(), label) != rotational.end();
    });
    EXPECT_EQ(t.labels(), labels) << sto;
    ASSERT_EQ(t.numRows(), static_cast<int>(times.size())) << sto;
    for (int i = 0; i < t.numRows(); ++i) {
      EXPECT_EQ(bits(t.times()[i]), bits(times[i])) << sto << " row " << i;
      for (int j = 0; j < t.numColumns(); ++j)
        EXPECT_EQ(bits(t.value(i, j)), bits(rows[i][j])) << sto << " row " << i << " column " << j;
    }
    std::cout << "readSto " << entry.path().filename().replace_extension().string() << ": " << t.numColumns()
              << " columns x " << t.numRows() << " rows identical to OpenSim's reading"
              << (rotational.empty() ? "" : " (degrees converted)") << "\n";
    ++checked;
  }
  EXPECT_GT(checked, 0) << "no .expected files in " << folder;

  // spacetime -> OpenSim: finite values only (OpenSim reads "inf" as NaN and stops at "nan").
  Trajectory sample({"/jointset/pin/q/value", "/jointset/pin/q/speed", "/forceset/f"});
  sample.name = "solution";
  sample.metadata["solver"] = "ipopt";
  sample.appendRow(0.0, vec({1.0 / 3.0, -0.0, 5e-324}));
  sample.appendRow(0.1, vec({0.1 + 0.2, 1.7976931348623157e308, -1e-300}));
  sample.appendRow(0.1 + 0.2, vec({3.14159265358979323846, 2.0 / 3.0, 12345.678901234567}));
  for (int i = 7; i < 30; ++i) sample.appendRow(0.05 * i, vec({std::sin(i), std::exp(i), -i / 7.0}));
  const std::string written = std::string(folder) + "/spacetime_written.sto";
  writeSto(sample, written);
  std::string expected = "labels";
  for (const auto& label : sample.labels()) expected += "\t" + label;
  expected += "\n";
  for (int i = 0; i < sample.numRows(); ++i) {
    expected += "row\t" + formatDouble(sample.times()[i]);
    for (int j = 0; j < sample.numColumns(); ++j) expected += "\t" + formatDouble(sample.value(i, j));
    expected += "\n";
  }
  std::ofstream(written + ".expected") << expected;
  std::cout << "writeSto spacetime_written.sto: " << sample.numColumns() << " columns x " << sample.numRows()
            << " rows\n";
}
