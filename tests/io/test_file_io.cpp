// The one atomic writer and the one CSV writer.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "support/injected_write_failure.hpp"
#include "support/scratch_folder.hpp"
#include "tipover/io/csv.hpp"
#include "tipover/io/file_io.hpp"
#include "tipover/io/json_io.hpp"

namespace fs = std::filesystem;
using namespace tipover;

namespace {

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class AtomicWriteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::scratchFolderPath("tipover_atomic");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    target_ = dir_ / "session.json";
    std::ofstream(target_, std::ios::binary) << "old contents\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The error writing `text` to `path` with `calls`, after checking the old file is whole and
  // no temporary file is left.
  std::string failure(const fs::path& path, const FileSystemCalls& calls) const {
    try {
      writeFileAtomically(path.string(), "new contents\n", calls);
    } catch (const InputError& error) {
      EXPECT_EQ(readText(target_), "old contents\n");
      EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1)
          << "a temporary file was left behind";
      EXPECT_EQ(error.file(), path.string());
      return error.what();
    }
    ADD_FAILURE() << "the write should have failed";
    return {};
  }

  fs::path dir_;
  fs::path target_;
};

int failsFsyncWithEio(int) {
  errno = EIO;
  return -1;
}

}  // namespace

TEST_F(AtomicWriteTest, ReplacesTheFileWhole) {
  writeFileAtomically(target_.string(), "new contents\n");
  EXPECT_EQ(readText(target_), "new contents\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicWriteTest, AFullDiskAtEveryStepLeavesTheOldFileAndNamesTheFile) {
  using test_support::writeInjection;
  // "new contents\n" is 13 bytes: 4 write calls.
  for (const test_support::FailingStep& step : test_support::everyFailingStep(4)) {
    SCOPED_TRACE(step.message + ", call " + std::to_string(step.call));
    writeInjection = {step.step, step.call, 0};
    EXPECT_EQ(failure(target_, test_support::injectedWriteCalls),
              target_.string() + ": " + step.message);
    EXPECT_EQ(writeInjection.seen, step.call) << "the failing call was not made";
  }
  // The same calls with no failure among them write the file whole, 4 bytes at a time.
  writeInjection = {test_support::WriteStep::Write, 100, 0};
  writeFileAtomically(target_.string(), "new contents\n", test_support::injectedWriteCalls);
  EXPECT_EQ(readText(target_), "new contents\n");
  EXPECT_EQ(writeInjection.seen, 4);
}

TEST_F(AtomicWriteTest, AFailedFlushLeavesTheOldFile) {
  FileSystemCalls calls = realFileSystemCalls();
  calls.fsync = failsFsyncWithEio;
  EXPECT_EQ(failure(target_, calls),
            target_.string() + ": cannot write (flush to disk): Input/output error");
}

TEST_F(AtomicWriteTest, AMissingFolderIsNamed) {
  const fs::path path = dir_ / "no-such-folder" / "out.csv";
  const std::string message = failure(path, realFileSystemCalls());
  EXPECT_EQ(message, path.string() + ": cannot write: No such file or directory");
}

TEST_F(AtomicWriteTest, AFolderInTheWayIsNamed) {
  const fs::path folder = dir_ / "taken";
  fs::create_directory(folder);
  try {
    writeFileAtomically(folder.string(), "text");
    FAIL() << "a folder cannot be replaced by a file";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), folder.string());
    EXPECT_TRUE(fs::is_directory(folder));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);
  }
}

TEST(Csv, NamedColumnsBecomeAHeaderAndRows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string text = csvText({{"t", {0.0, 0.1}, {}},
                                    {"tom_1", {-448.0806990801539, nan}, {}},
                                    {"status", {}, {"safe", "stop"}}});
  EXPECT_EQ(text, "t,tom_1,status\n0,-448.0806990801539,safe\n0.1,,stop\n");
}

TEST(Csv, MatrixRowsBecomeNumberedColumns) {
  Eigen::MatrixXd rows(2, 3);
  rows << 1, 2, 3, 4, 5, 6;
  std::vector<CsvColumn> columns;
  appendRowColumns(columns, "q", rows);
  EXPECT_EQ(csvText(columns), "q1,q2\n1,4\n2,5\n3,6\n");
}

TEST(Csv, ColumnsOfUnequalLengthAreRefused) {
  EXPECT_THROW((void)csvText({{"a", {1.0}, {}}, {"b", {1.0, 2.0}, {}}}), std::invalid_argument);
}
