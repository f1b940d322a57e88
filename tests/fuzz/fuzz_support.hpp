// What every fuzz target shares: the paper robot the readers read for, a scratch folder for
// the readers that take a path, and the one rule of the targets: bad input is one of our
// documented errors (InputError, ModelError, DescriptionError); anything else (another
// exception, a crash, a leak, a hang) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "tipover/core/errors.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover::fuzz {

// The built-in paper robot, loaded once.
[[nodiscard]] const LoadedRobot& paperRobot();

// The fuzzer's bytes as text.
[[nodiscard]] inline std::string text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// `bytes` written to `name` in this process's scratch folder; returns the file's path.
[[nodiscard]] std::string writeScratchFile(const std::string& name, const std::string& bytes);

// Runs `read`; the documented errors of bad input end it quietly, anything else escapes.
template <class Read>
int readGuarded(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const ModelError&) {
  } catch (const DescriptionError&) {
  }
  return 0;
}

}  // namespace tipover::fuzz
