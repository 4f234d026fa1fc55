// Specification of writeFileAtomically: readers see the old file or the new one, never half.
#include "Core/Common/AtomicFile.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Core/Common/Error.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;

/// A fresh empty folder for one test, removed afterwards.
class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() /
              ("spacetime_atomic_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(folder_);
  }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  static std::string read(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  /// Names in the folder (to see that no temporary file is left behind).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path folder_;
};

TEST_F(AtomicFile, WritesANewFile) {
  writeFileAtomically(path("a.json"), "{\"x\": 1}\n");
  EXPECT_EQ(read(path("a.json")), "{\"x\": 1}\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.json"});
}

TEST_F(AtomicFile, ReplacesAnExistingFileWhole) {
  writeFileAtomically(path("a.json"), std::string(10000, 'o'));
  writeFileAtomically(path("a.json"), "new");
  EXPECT_EQ(read(path("a.json")), "new");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.json"});
}

TEST_F(AtomicFile, WritesEmptyContents) {
  writeFileAtomically(path("empty"), "");
  EXPECT_EQ(read(path("empty")), "");
}

TEST_F(AtomicFile, NewFileHasTheUsualPermissions) {
  const mode_t mask = ::umask(022);
  writeFileAtomically(path("a.txt"), "x");
  ::umask(mask);
  struct stat info {};
  ASSERT_EQ(::stat(path("a.txt").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);
}

TEST_F(AtomicFile, MissingFolderThrows) {
  try {
    writeFileAtomically(path("no/such/folder/a.json"), "x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFile, TargetThatIsAFolderThrowsAndIsLeftAlone) {
  fs::create_directories(path("results"));
  writeFileAtomically(path("results/keep.txt"), "keep");
  EXPECT_THROW(writeFileAtomically(path("results"), "x"), Error);
  EXPECT_TRUE(fs::is_directory(path("results")));
  EXPECT_EQ(read(path("results/keep.txt")), "keep");
  EXPECT_EQ(entries(), std::vector<std::string>{"results"});
}


TEST_F(AtomicFile, FailureInTheMiddleOfWritingKeepsTheOldFile) {
  // A file size limit makes write() fail part way (EFBIG), as a full disk would.
  writeFileAtomically(path("a.sto"), "old contents");
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    writeFileAtomically(path("a.sto"), std::string(100000, 'n'));
  } catch (const Error& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);
  EXPECT_NE(message.find("write failed"), std::string::npos) << message;
  EXPECT_EQ(read(path("a.sto")), "old contents");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.sto"});  // the temporary file is removed
}

TEST_F(AtomicFile, FilesWrittenTogetherAllHaveTheirNewContents) {
  writeFileAtomically(path("a.sto"), "old a");
  writeFilesAtomically({{path("a.sto"), "new a"}, {path("b.json"), "new b"}});
  EXPECT_EQ(read(path("a.sto")), "new a");
  EXPECT_EQ(read(path("b.json")), "new b");
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.sto", "b.json"}));
}

TEST_F(AtomicFile, AFailureBeforeTheRenamesLeavesEveryFileAsItWas) {
  writeFileAtomically(path("a.sto"), "old a");
  EXPECT_THROW(writeFilesAtomically({{path("a.sto"), "new a"}, {path("missing/b.json"), "new b"}}), Error);
  EXPECT_EQ(read(path("a.sto")), "old a");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.sto"});  // no temporary file of a.sto's left
}

TEST_F(AtomicFile, AWritableFolderIsCheckedWithoutLeavingAnything) {
  checkWritableFolder(path("results/run"));  // not there yet: checked where it would be made
  EXPECT_TRUE(entries().empty());
  fs::create_directories(path("results"));
  checkWritableFolder(path("results"));
  EXPECT_TRUE(fs::is_empty(path("results")));
}

TEST_F(AtomicFile, AFolderThatCannotBeMadeIsNamedInTheError) {
  writeFileAtomically(path("file"), "x");
  try {
    checkWritableFolder(path("file/results"));
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write into '" + path("file/results") + "': '" + path("file") +
                                         "' is not a folder"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace spacetime
