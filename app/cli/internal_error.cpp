#include "internal_error.hpp"

#include <exception>
#include <iostream>
#include <string>

namespace tipover {
namespace {

std::string currentException() {
  try {
    throw;
  } catch (const std::exception& error) {
    return error.what();
  } catch (...) {
    return "an exception of unknown type";
  }
}

}  // namespace

int reportInternalError(int argc, char** argv) {
  std::string line = "tipover";
  for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
  std::cerr << "tipover: internal error: " << currentException() << " (on: " << line
            << "); please report it\n";
  return 3;
}

}  // namespace tipover
