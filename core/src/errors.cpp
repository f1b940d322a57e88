#include "tipover/core/errors.hpp"

namespace tipover {

const char* toString(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Unreadable:
      return "unreadable";
    case ErrorKind::Syntax:
      return "syntax";
    case ErrorKind::UnknownKey:
      return "unknown key";
    case ErrorKind::MissingKey:
      return "missing key";
    case ErrorKind::WrongType:
      return "wrong type";
    case ErrorKind::OutOfRange:
      return "out of range";
    case ErrorKind::UnknownName:
      return "unknown name";
    case ErrorKind::NoSupportPolygon:
      return "no support polygon";
    case ErrorKind::UnsupportedJoint:
      return "unsupported joint";
    case ErrorKind::Structure:
      return "structure";
  }
  return "unknown";
}

DescriptionError::DescriptionError(ErrorKind kind, std::string element, const std::string& message)
    : std::invalid_argument(message), kind_(kind), element_(std::move(element)) {}

}  // namespace tipover
