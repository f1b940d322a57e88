// A GoogleTest fixture that runs the `tipover` executable (TIPOVER_CLI_PATH) in a scratch
// folder of its own and captures its exit code, standard output and standard error.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/scratch_folder.hpp"
namespace tipover::test_support {

struct CliRun {
  int exitCode = -1;
  std::string out;
  std::string err;
};

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratchFolderPath("tipover_test");
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Runs `tipover <arguments>` with `input` on standard input.
  CliRun run(const std::string& arguments, const std::string& input = "") const {
    const std::filesystem::path in = write("stdin.txt", input), out = dir_ / "stdout.txt",
                                err = dir_ / "stderr.txt";
    const std::string command = std::string("'") + TIPOVER_CLI_PATH + "' " + arguments + " <'" +
                                in.string() + "' >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    CliRun result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = readText(out);
    result.err = readText(err);
    return result;
  }

  std::filesystem::path dir_;
};

}  // namespace tipover::test_support
