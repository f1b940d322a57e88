// What kind of thing is wrong with an input, shared by every error the project throws for
// one: the core's DescriptionError (a model description or parameters), the loader's
// ModelError (URDF, profile) and io's InputError (states, scenarios). Code that must react
// to a failure tests the kind, never the message text.
#pragma once

#include <stdexcept>
#include <string>

namespace tipover {

enum class ErrorKind {
  Unreadable,        // a file that is missing, a folder, or cannot be read or written
  Syntax,            // not valid JSON or XML
  UnknownKey,        // a key the format does not have, or one given twice
  MissingKey,        // a key the format needs
  WrongType,         // a value of the wrong type, or a list of the wrong length
  OutOfRange,        // a number not finite, of the wrong sign, unordered or past a limit
  UnknownName,       // a link, joint or model named that does not exist
  NoSupportPolygon,  // no wheels or contacts to stand on, or a polygon that is not convex
  UnsupportedJoint,  // a joint of a type that cannot play the part asked of it
  Structure,         // parts that do not fit together (an arm that is not one chain, a tool
                     // off the arm, a wheel on the arm)
};
[[nodiscard]] const char* toString(ErrorKind kind);

// A model description or a Parameters that cannot be used. what() is one sentence that names
// the offending part; element() names it alone ("joint 'shoulder'", "support polygon",
// "joint_gains").
class DescriptionError : public std::invalid_argument {
 public:
  DescriptionError(ErrorKind kind, std::string element, const std::string& message);
  [[nodiscard]] ErrorKind kind() const { return kind_; }
  [[nodiscard]] const std::string& element() const { return element_; }

 private:
  ErrorKind kind_;
  std::string element_;
};

}  // namespace tipover
