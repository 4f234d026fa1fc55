// Specification of readSto/writeSto: OpenSim .sto/.mot files in and out.
#include "Core/Trajectory/StoFile.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "Core/Common/Error.h"
#include "Tests/Support/TrajectoryTestHelpers.h"
#include "Core/Common/Text.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;

const std::string kData = std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Trajectory/data/";
const double kDegree = 3.14159265358979323846 / 180.0;

using test::bits;
using test::readText;
using test::vec;

/// A fresh folder per test, removed afterwards.
class StoFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() /
              ("spacetime_sto_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  fs::path folder_;
};

/// Values that a careless writer would not give back exactly.
Trajectory awkward() {
  Trajectory t({"/jointset/pin/q/value", "/jointset/pin/q/speed", "/forceset/f"});
  t.name = "solution";
  t.metadata["solver"] = "ipopt";
  t.metadata["objective"] = "75.25 (effort)";
  const double inf = std::numeric_limits<double>::infinity();
  t.appendRow(0.0, vec({1.0 / 3.0, -0.0, 5e-324}));
  t.appendRow(0.1, vec({0.1 + 0.2, 1.7976931348623157e308, -1e-300}));
  t.appendRow(0.1 + 0.2, vec({3.14159265358979323846, 2.0 / 3.0, 12345.678901234567}));
  t.appendRow(1.0 / 3.0, vec({std::nan(""), inf, -inf}));  // spacetime reads these back (OpenSim does not)
  for (int i = 7; i < 30; ++i) t.appendRow(0.05 * i, vec({std::sin(i), std::exp(i), -i / 7.0}));
  return t;
}

TEST_F(StoFile, RoundTripIsExactToTheBit) {
  const Trajectory original = awkward();
  writeSto(original, path("a.sto"));
  const Trajectory back = readSto(path("a.sto"));
  EXPECT_EQ(back.name, original.name);
  EXPECT_EQ(back.labels(), original.labels());
  EXPECT_EQ(back.metadata, original.metadata);
  EXPECT_FALSE(back.inDegrees);
  ASSERT_EQ(back.numRows(), original.numRows());
  for (int i = 0; i < original.numRows(); ++i) {
    EXPECT_EQ(bits(back.times()[i]), bits(original.times()[i])) << "row " << i;
    for (int j = 0; j < original.numColumns(); ++j)
      EXPECT_EQ(bits(back.value(i, j)), bits(original.value(i, j))) << "row " << i << " column " << j;
  }
}

TEST_F(StoFile, WritesTheHeaderBothOpenSimReadersAccept) {
  Trajectory t({"/x", "/y"});
  t.name = "solution";
  t.metadata["solver"] = "ipopt";
  t.appendRow(0.0, vec({0.0, -1.5}));
  t.appendRow(0.1, vec({1.0 / 3.0, 2.0}));
  writeSto(t, path("a.sto"));
  EXPECT_EQ(readText(path("a.sto")),
            "solution\n"
            "version=1\n"
            "nRows=2\n"
            "nColumns=3\n"
            "inDegrees=no\n"
            "solver=ipopt\n"
            "endheader\n"
            "time\t/x\t/y\n"
            "0\t0\t-1.5\n"
            "0.1\t0.3333333333333333\t2\n");
}

TEST_F(StoFile, ReadsAFileWrittenByOpenSimTimeSeriesTable) {
  // Written by opensim 4.6: STOFileAdapter.write(TimeSeriesTable) (no name line, version=3).
  const Trajectory t = readSto(kData + "opensim_adapter.sto");
  EXPECT_EQ(t.name, "");
  EXPECT_EQ(t.labels(), (std::vector<std::string>{"/jointset/pin/q/value", "/jointset/pin/q/speed", "/forceset/f"}));
  EXPECT_FALSE(t.inDegrees);
  EXPECT_EQ(t.metadata.count("OpenSimVersion"), 1u);
  EXPECT_EQ(t.metadata.count("DataType"), 0u);
  EXPECT_EQ(t.times(), (std::vector<double>{0, 0.1, 0.2, 0.3}));
  EXPECT_EQ(t.row(0), vec({0, 0, 0.3333333333333333}));
  EXPECT_EQ(t.row(1), vec({0.25, 2.5, -9.81}));
  EXPECT_EQ(t.row(2), vec({1e-07, -12345.67890123457, 1e10}));
  EXPECT_EQ(t.row(3), vec({3.141592653589793, 0.6666666666666666, 0}));
}

TEST_F(StoFile, ReadsALegacyStorageFileInDegreesAndConvertsRotationalColumns) {
  // Written by opensim 4.6: Storage.print with inDegrees=yes ("%16.8lf" columns).
  const auto isRotational = [](const std::string& label) { return label.find("/q/") != std::string::npos; };
  const Trajectory t = readSto(kData + "opensim_storage.mot", isRotational);
  EXPECT_EQ(t.name, "particle");
  EXPECT_FALSE(t.inDegrees);  // converted: the values held are radians
  EXPECT_EQ(t.times(), (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(t.column(0), vec({90 * kDegree, 45 * kDegree, 0}));
  EXPECT_EQ(t.column(1), vec({180 * kDegree, -30 * kDegree, 0}));
  EXPECT_EQ(t.column(2), vec({1.5, -2.25, 0.125}));  // a force: not converted
  EXPECT_NEAR(t.value(0, 0), 3.14159265358979323846 / 2, 1e-15);
}

TEST_F(StoFile, WithoutARotationalPredicateDegreesAreKeptAndFlagged) {
  const Trajectory t = readSto(kData + "opensim_storage.mot");
  EXPECT_TRUE(t.inDegrees);
  EXPECT_EQ(t.column(0), vec({90, 45, 0}));
  // Written back, the file still says degrees.
  writeSto(t, path("again.mot"));
  EXPECT_NE(readText(path("again.mot")).find("\ninDegrees=yes\n"), std::string::npos);
  EXPECT_TRUE(readSto(path("again.mot")).inDegrees);
}

TEST_F(StoFile, InRadiansNothingIsConverted) {
  const auto everything = [](const std::string&) { return true; };
  const Trajectory t = readSto(kData + "opensim_adapter.sto", everything);
  EXPECT_EQ(t.row(3), vec({3.141592653589793, 0.6666666666666666, 0}));
}

TEST_F(StoFile, ReadsWhiteSpaceSeparatedFilesWithWindowsLineEndingsAndBlankLines) {
  const std::string file = write("legacy.mot",
                                 "Coordinates\r\n"
                                 "version=1\r\n"
                                 "nRows=2\r\n"
                                 "nColumns=3\r\n"
                                 "Units are S.I. units (second, meters, Newtons, ...)\r\n"
                                 "inDegrees=yes\r\n"
                                 "  comment = free text = with equals \r\n"
                                 "endheader\r\n"
                                 "\r\n"
                                 "time   knee_angle    knee_force\r\n"
                                 "   0.0      90.0        1e3\r\n"
                                 "\r\n"
                                 "   0.5     -45.0      -2.5E-3\r\n"
                                 "\r\n");
  const Trajectory t = readSto(file, [](const std::string& label) { return label == "knee_angle"; });
  EXPECT_EQ(t.name, "Coordinates");
  EXPECT_EQ(t.metadata.at("comment"), "free text = with equals");
  EXPECT_EQ(t.labels(), (std::vector<std::string>{"knee_angle", "knee_force"}));
  EXPECT_EQ(t.times(), (std::vector<double>{0, 0.5}));
  EXPECT_EQ(t.column(0), vec({90 * kDegree, -45 * kDegree}));
  EXPECT_EQ(t.column(1), vec({1e3, -2.5e-3}));
}

TEST_F(StoFile, MissingFileIsAnError) {
  try {
    readSto(path("missing.sto"));
    FAIL() << "no error";
  } catch (const InputError&) {
    FAIL() << "a missing file is an Error, not an InputError";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.sto"), std::string::npos) << e.what();
  }
}

/// One malformed file: its text, the line the error must point at, and words of the message.
struct Malformed {
  const char* name;
  const char* text;
  int line;
  const char* message;
};

const Malformed kMalformed[] = {
    {"NoEndheader", "solution\nversion=1\ntime\ta\n0\t1\n", 4, "no 'endheader'"},
    {"EmptyFile", "", 1, "no 'endheader'"},
    {"NoLabels", "solution\nendheader\n\n", 3, "no column labels"},
    {"NoTimeColumn", "solution\nendheader\nt\ta\n0\t1\n", 3, "first column must be 'time', found 't'"},
    {"DuplicateLabels", "solution\nendheader\ntime\ta\tb\ta\n0\t1\t2\t3\n", 3, "'a' appears twice"},
    {"SecondTimeColumn", "solution\nendheader\ntime\ta\ttime\n0\t1\t2\n", 3, "reserved for the time column"},
    {"NoRows", "solution\nendheader\ntime\ta\n\n\n", 3, "no data rows"},
    {"TooFewFields", "solution\nendheader\ntime\ta\tb\n0\t1\t2\n0.1\t1\n", 5, "row has 2 fields, expected 3"},
    {"TooManyFields", "solution\nendheader\ntime\ta\n0\t1\n0.1\t1\t2\n", 5, "row has 3 fields, expected 2"},
    {"BadNumber", "solution\nendheader\ntime\ta\tb\n0\t1\t2\n0.1\t1\t2.5x\n", 5, "'2.5x' (column 'b')"},
    {"CommaDecimal", "solution\nendheader\ntime\ta\n0\t1,5\n", 4, "'1,5' (column 'a')"},
    {"Overflow", "solution\nendheader\ntime\ta\n0\t1e999\n", 4, "'1e999' (column 'a')"},
    {"BadTime", "solution\nendheader\ntime\ta\nzero\t1\n", 4, "cannot read time 'zero'"},
    {"NaNTime", "solution\nendheader\ntime\ta\n0\t1\nnan\t2\n", 5, "time 'nan' is not finite"},
    {"RepeatedTime", "solution\nendheader\ntime\ta\n0\t1\n0.5\t2\n0.5\t3\n", 6, "does not increase"},
    {"DecreasingTime", "solution\nendheader\ntime\ta\n0\t1\n0.5\t2\n\n0.25\t3\n", 7, "does not increase"},
    {"BadInDegrees", "solution\nversion=1\ninDegrees=maybe\nendheader\ntime\ta\n0\t1\n", 3, "inDegrees='maybe'"},
    {"VectorDataType", "solution\nDataType=Vec3\nendheader\ntime\ta\n0\t1\n", 2, "DataType='Vec3' is not supported"},
    {"BadNRows", "solution\nnRows=many\nendheader\ntime\ta\n0\t1\n", 2, "nRows='many'"},
    {"NRowsDoesNotMatch", "solution\nversion=1\nnRows=3\nendheader\ntime\ta\n0\t1\n0.1\t2\n", 3, "nRows=3 but there are 2"},
    {"NColumnsDoesNotMatch", "solution\nnColumns=3\nendheader\ntime\ta\n0\t1\n", 4, "nColumns=3 but there are 2"},
};

class StoFileMalformed : public StoFile, public ::testing::WithParamInterface<Malformed> {};

TEST_P(StoFileMalformed, GivesAnInputErrorAtTheRightLine) {
  const Malformed& m = GetParam();
  const std::string file = write(std::string(m.name) + ".sto", m.text);
  try {
    readSto(file);
    FAIL() << "no error for " << m.name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), m.line) << e.what();
    EXPECT_NE(e.message().find(m.message), std::string::npos) << e.what();
    const std::string prefix = file + ":" + std::to_string(m.line) + ": error: ";
    EXPECT_EQ(std::string(e.what()).substr(0, prefix.size()), prefix) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, StoFileMalformed, ::testing::ValuesIn(kMalformed),
                         [](const ::testing::TestParamInfo<Malformed>& info) { return info.param.name; });

TEST_F(StoFile, WriteRefusesWhatCouldNotBeReadBack) {
  EXPECT_THROW(writeSto(Trajectory({"/x"}), path("empty.sto")), Error);  // no rows
  Trajectory t({"/x"});
  t.appendRow(0, vec({1}));
  Trajectory badName = t;
  badName.name = "two\nlines";
  EXPECT_THROW(writeSto(badName, path("a.sto")), Error);
  badName.name = "key=value";
  EXPECT_THROW(writeSto(badName, path("a.sto")), Error);
  for (const char* key : {"nRows", "version", "inDegrees", "nColumns", "DataType", "endheader", ""}) {
    Trajectory reserved = t;
    reserved.metadata[key] = "1";
    EXPECT_THROW(writeSto(reserved, path("a.sto")), Error) << key;
  }
  Trajectory badValue = t;
  badValue.metadata["note"] = "two\nlines";
  EXPECT_THROW(writeSto(badValue, path("a.sto")), Error);
  Trajectory badKey = t;
  badKey.metadata["a=b"] = "c";
  EXPECT_THROW(writeSto(badKey, path("a.sto")), Error);
  EXPECT_FALSE(fs::exists(path("a.sto")));
}

TEST_F(StoFile, WriteIntoAMissingFolderThrows) {
  Trajectory t({"/x"});
  t.appendRow(0, vec({1}));
  EXPECT_THROW(writeSto(t, path("no/such/folder/a.sto")), Error);
}

TEST_F(StoFile, FailedWriteLeavesTheOldFileIntact) {
  Trajectory old({"/x"});
  old.appendRow(0, vec({1}));
  writeSto(old, path("a.sto"));
  const std::string before = readText(path("a.sto"));

  // 1. The target is a folder.
  fs::create_directories(path("folder.sto"));
  EXPECT_THROW(writeSto(old, path("folder.sto")), Error);
  EXPECT_TRUE(fs::is_directory(path("folder.sto")));

  // 2. The write fails part way (file size limit, as a full disk).
  Trajectory big({"/x", "/y"});
  for (int i = 0; i < 5000; ++i) big.appendRow(i, vec({1.0 / (i + 1), -1.0 / 3}));
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 8192;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    writeSto(big, path("a.sto"));
  } catch (const Error&) {
    threw = true;
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(readText(path("a.sto")), before);
  EXPECT_EQ(readSto(path("a.sto")).numRows(), 1);

  // No temporary files are left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(folder_)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
}


}  // namespace
}  // namespace spacetime
