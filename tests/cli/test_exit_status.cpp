// The exit status main gives a failure (issue 12): what the user gave that is unusable (a
// model, an input file, a description) is 2 with its one line; any other exception reaching
// main is a bug: 3, "internal error", with the command line, never mixed up with bad input.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "exit_status.hpp"
#include "tipover/core/errors.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

struct Reported {
  int status = -1;
  std::string err;
};

// What main reports when `fail` throws while running "tipover eval --model m".
template <typename Throw>
Reported reportedFor(Throw fail) {
  std::string arguments[] = {"tipover", "eval", "--model", "m"};
  char* argv[] = {arguments[0].data(), arguments[1].data(), arguments[2].data(),
                  arguments[3].data()};
  Reported reported;
  testing::internal::CaptureStderr();
  try {
    fail();
  } catch (...) {
    reported.status = reportFailure(4, argv);
  }
  reported.err = testing::internal::GetCapturedStderr();
  return reported;
}

TEST(ExitStatus, BadInputIsTwoWithItsOneLine) {
  const Reported model =
      reportedFor([] { throw ModelError(ErrorKind::WrongType, "r.urdf", "link", "no name"); });
  EXPECT_EQ(model.status, 2);
  EXPECT_EQ(model.err.find("internal error"), std::string::npos) << model.err;
  EXPECT_EQ(model.err.rfind("tipover: ", 0), 0u) << model.err;

  const Reported input =
      reportedFor([] { throw InputError(ErrorKind::WrongType, "s.json", "q[0]", "not a number"); });
  EXPECT_EQ(input.status, 2);
  EXPECT_NE(input.err.find("s.json"), std::string::npos) << input.err;
  EXPECT_EQ(input.err.find("internal error"), std::string::npos) << input.err;

  const Reported description = reportedFor(
      [] { throw DescriptionError(ErrorKind::OutOfRange, "time_step", "must be positive"); });
  EXPECT_EQ(description.status, 2);
  EXPECT_EQ(description.err.find("internal error"), std::string::npos) << description.err;
}

TEST(ExitStatus, AnyOtherExceptionIsAnInternalErrorThree) {
  const Reported logic = reportedFor([] { throw std::logic_error("map::at"); });
  EXPECT_EQ(logic.status, 3);
  EXPECT_EQ(logic.err,
            "tipover: internal error: map::at (on: tipover eval --model m); please report it\n");

  const Reported unknown = reportedFor([] { throw 42; });
  EXPECT_EQ(unknown.status, 3);
  EXPECT_NE(unknown.err.find("internal error: an exception of unknown type"), std::string::npos)
      << unknown.err;
}

}  // namespace
}  // namespace tipover
