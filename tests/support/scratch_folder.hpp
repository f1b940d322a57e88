// A scratch folder path for the running test: under the system's temporary folder, named by
// `prefix`, the process and the test, so two checkouts (or ctest -j) testing at once never
// share one.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace tipover::test_support {

inline std::filesystem::path scratchFolderPath(const std::string& prefix) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(test->test_suite_name()) + "_" + test->name();
  std::replace(name.begin(), name.end(), '/', '_');  // parameterized tests: "Suite/Case"
  return std::filesystem::temp_directory_path() /
         (prefix + "_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace tipover::test_support
