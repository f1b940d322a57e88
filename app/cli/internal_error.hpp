// Exit status 3: an exception that reaches main is a bug, never bad input.
#pragma once

namespace tipover {

// Inside a catch block: prints "tipover: internal error: <what> (on: <command line>); please
// report it" on standard error and returns 3.
int reportInternalError(int argc, char** argv);

}  // namespace tipover
