#include "exit_status.hpp"

#include <exception>
#include <iostream>
#include <string>

#include "tipover/core/errors.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

// The exception being handled, as text; bad input is told apart from a bug.
struct Failure {
  std::string what;
  bool badInput = false;
};

Failure currentFailure() {
  try {
    throw;
  } catch (const ModelError& error) {
    return {error.what(), true};
  } catch (const InputError& error) {
    return {error.what(), true};
  } catch (const DescriptionError& error) {
    return {error.what(), true};
  } catch (const std::exception& error) {
    return {error.what(), false};
  } catch (...) {
    return {"an exception of unknown type", false};
  }
}

}  // namespace

int reportFailure(int argc, char** argv) {
  const Failure failure = currentFailure();
  if (failure.badInput) {
    std::cerr << "tipover: " << failure.what << "\n";
    return kExitBadInput;
  }
  std::string line = "tipover";
  for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
  std::cerr << "tipover: internal error: " << failure.what << " (on: " << line
            << "); please report it\n";
  return kExitInternalError;
}

}  // namespace tipover
