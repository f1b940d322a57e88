// The exit status and the message of a failure that reaches main: bad input is the user's to
// fix (2), any other exception is a bug (3, "internal error").
#pragma once

namespace tipover {

constexpr int kExitBadInput = 2;
constexpr int kExitInternalError = 3;

// Inside a catch block, for the exception being handled: a ModelError, InputError or
// DescriptionError (a file or value the user gave) prints "tipover: <what>" and returns 2;
// anything else prints "tipover: internal error: <what> (on: <command line>); please report
// it" and returns 3. Both on standard error.
int reportFailure(int argc, char** argv);

}  // namespace tipover
