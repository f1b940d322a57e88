#include "strict_json.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <utility>
#include <vector>

#include "tipover/core/input_limits.hpp"

namespace tipover {

InputError::InputError(ErrorKind kind, std::string file, std::string key,
                       const std::string& problem)
    : std::runtime_error(file + ": " + (key.empty() ? "" : key + ": ") + problem),
      kind_(kind),
      file_(std::move(file)),
      key_(std::move(key)) {}

std::string readInputFile(const std::string& path) {
  const bool fromStdin = path == "-";
  const std::string fileName = fromStdin ? "<stdin>" : path;
  std::ifstream file;
  if (!fromStdin) {
    std::error_code ignored;
    if (std::filesystem::is_directory(path, ignored))
      throw InputError(ErrorKind::Unreadable, fileName, "", "is a directory");
    file.open(path, std::ios::binary);
    if (!file)
      throw InputError(ErrorKind::Unreadable, fileName, "",
                       std::string("cannot open: ") + std::strerror(errno));
  }
  std::istream& in = fromStdin ? std::cin : file;
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(ErrorKind::Unreadable, fileName, "", "cannot read the file");
  if (const auto nul = limits::nulByte(text))
    throw InputError(ErrorKind::Syntax, fileName, "byte " + std::to_string(*nul),
                     "a NUL byte: not a text file");
  return text;
}

namespace strict_json {
namespace {

// "line L, column C" of the character at byte offset `byte` (0-based) of `text`.
std::string lineAndColumn(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  std::size_t line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(byte - lineStart + 1);
}

// The run of letters around byte offset `byte`: what a NaN or Infinity looks like.
std::string wordAround(const std::string& text, std::size_t byte) {
  if (byte >= text.size()) return {};
  const auto isLetter = [&](std::size_t i) {
    return std::isalpha(static_cast<unsigned char>(text[i])) != 0;
  };
  std::size_t begin = byte;
  while (begin > 0 && isLetter(begin - 1)) --begin;
  std::size_t end = byte;
  while (end < text.size() && isLetter(end)) ++end;
  return text.substr(begin, end - begin);
}

bool isNanOrInfinity(std::string word) {
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word == "nan" || word == "inf" || word == "infinity";
}

// Turns nlohmann's parse_error into "line L, column C" and its description.
InputError syntaxError(const std::string& fileName, const std::string& text,
                       const Json::parse_error& error) {
  const std::size_t failedAt = error.byte == 0 ? 0 : error.byte - 1;  // byte is 1-based
  const std::string where = lineAndColumn(text, failedAt);
  const std::string word = wordAround(text, failedAt);
  if (isNanOrInfinity(word)) {
    return InputError(
        ErrorKind::Syntax, fileName, where,
        word + " is not a JSON number (JSON has no NaN or Infinity); give a finite number");
  }
  std::string description = error.what();
  const std::size_t columnAt = description.find("column ");
  const std::size_t detailAt = description.find(": ", columnAt == std::string::npos ? 0 : columnAt);
  if (detailAt != std::string::npos) description = description.substr(detailAt + 2);
  return InputError(ErrorKind::Syntax, fileName, where, "invalid JSON: " + description);
}

// nlohmann reports a number too large for a double (1e999) as out_of_range 406, with the
// number but no position: find the number in the text for the line and column.
InputError overflowError(const std::string& fileName, const std::string& text,
                         const Json::exception& error) {
  const std::string what = error.what();
  const std::size_t open = what.find('\'');
  const std::size_t close = what.rfind('\'');
  if (open == std::string::npos || close <= open)
    return InputError(ErrorKind::OutOfRange, fileName, "", what);
  const std::string number = what.substr(open + 1, close - open - 1);
  const std::size_t at = text.find(number);
  return InputError(ErrorKind::OutOfRange, fileName,
                    at == std::string::npos ? "" : lineAndColumn(text, at),
                    number + " is not a finite number (too large for a double)");
}

// Rejects a key given twice in one object, which nlohmann would silently overwrite.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string fileName) : fileName_(std::move(fileName)) {}

  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
        open_.push_back({lastKey_, {}});
        break;
      case Json::parse_event_t::object_end:
        open_.pop_back();
        break;
      case Json::parse_event_t::key: {
        lastKey_ = parsed.get<std::string>();
        if (!open_.back().keys.insert(lastKey_).second) {
          throw InputError(ErrorKind::UnknownKey, fileName_, pathTo(lastKey_), "given twice");
        }
        break;
      }
      default:
        break;
    }
    return true;
  }

 private:
  struct OpenObject {
    std::string key;  // the key the object is the value of; empty for the root
    std::set<std::string> keys;
  };

  std::string pathTo(const std::string& key) const {
    std::string path;
    for (const OpenObject& object : open_) {
      if (!object.key.empty()) path += object.key + ".";
    }
    return path + key;
  }

  std::string fileName_;
  std::vector<OpenObject> open_;
  std::string lastKey_;
};

}  // namespace

// A JSON value as the user wrote it, short enough for a one-line message.
std::string describe(const Json& value) {
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  std::string text = value.dump();
  constexpr std::size_t kMaxLength = 40;
  if (text.size() > kMaxLength) text = text.substr(0, kMaxLength) + "...";
  return text;
}

Json parse(const std::string& text, const std::string& fileName) {
  try {
    return Json::parse(text, DuplicateKeyCheck(fileName));
  } catch (const Json::parse_error& error) {
    throw syntaxError(fileName, text, error);
  } catch (const Json::out_of_range& error) {
    throw overflowError(fileName, text, error);
  }
}

void Reader::fail(ErrorKind kind, const std::string& key, const std::string& problem) const {
  throw InputError(kind, fileName_, key, problem);
}

const Json* Reader::find(const Json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

void Reader::requireObject(const Json& value, const std::string& key) const {
  if (!value.is_object())
    fail(ErrorKind::WrongType, key, "expected an object, got " + describe(value));
}

void Reader::rejectUnknownKeys(const Json& object, const std::string& prefix,
                               std::initializer_list<const char*> known) const {
  for (const auto& [key, value] : object.items()) {
    bool isKnown = false;
    std::string expected;
    for (const char* name : known) {
      isKnown = isKnown || key == name;
      expected += (expected.empty() ? "" : ", ") + std::string(name);
    }
    if (!isKnown)
      fail(ErrorKind::UnknownKey, prefix + key, "unknown key (expected one of: " + expected + ")");
  }
}

double Reader::number(const Json& value, const std::string& key) const {
  if (!value.is_number())
    fail(ErrorKind::WrongType, key, "expected a number, got " + describe(value));
  const double number = value.get<double>();
  if (const std::string problem =
          limits::rangeProblem(number, -limits::kMagnitude, limits::kMagnitude);
      !problem.empty())
    fail(ErrorKind::OutOfRange, key, problem);
  return number;
}

Eigen::VectorXd Reader::numbers(const Json& value, const std::string& key, std::size_t count,
                                const std::string& meaning) const {
  const std::string wanted =
      std::to_string(count) + " numbers" + (meaning.empty() ? "" : " (" + meaning + ")");
  if (!value.is_array())
    fail(ErrorKind::WrongType, key, "expected an array of " + wanted + ", got " + describe(value));
  if (value.size() != count) {
    fail(ErrorKind::WrongType, key, "expected " + wanted + ", got " + std::to_string(value.size()));
  }
  Eigen::VectorXd result(static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) {
    result[static_cast<Eigen::Index>(i)] = number(value[i], key + "[" + std::to_string(i) + "]");
  }
  return result;
}

std::string Reader::string(const Json& value, const std::string& key) const {
  if (!value.is_string())
    fail(ErrorKind::WrongType, key, "expected a string, got " + describe(value));
  return value.get<std::string>();
}

}  // namespace strict_json
}  // namespace tipover
