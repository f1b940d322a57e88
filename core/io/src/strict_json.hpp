// Strict JSON input shared by the state and scenario readers (private to tipover_io): one
// parser that names the line and column of a syntax error, NaN, an overflowing number or a
// repeated key, and a reader base whose every complaint names the file and the key.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "tipover/core/model.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover::strict_json {

using Json = nlohmann::json;

// A JSON value as the user wrote it, short enough for a one-line message.
[[nodiscard]] std::string describe(const Json& value);

// Parses `text`; throws InputError naming `fileName` and where the text goes wrong.
[[nodiscard]] Json parse(const std::string& text, const std::string& fileName);

// Type and shape checks of parsed values; `key` is the dotted path shown to the user.
class Reader {
 public:
  explicit Reader(std::string fileName) : fileName_(std::move(fileName)) {}

 protected:
  [[noreturn]] void fail(ErrorKind kind, const std::string& key, const std::string& problem) const;
  [[nodiscard]] static const Json* find(const Json& object, const char* key);
  void requireObject(const Json& value, const std::string& key) const;
  // `prefix` ("payload.") is put before an unknown key in the message.
  void rejectUnknownKeys(const Json& object, const std::string& prefix,
                         std::initializer_list<const char*> known) const;
  [[nodiscard]] double number(const Json& value, const std::string& key) const;
  [[nodiscard]] std::string string(const Json& value, const std::string& key) const;
  // `count` numbers; `meaning` ("one per arm joint") is added to a complaint about the length.
  [[nodiscard]] Eigen::VectorXd numbers(const Json& value, const std::string& key,
                                        std::size_t count, const std::string& meaning = "") const;
  [[nodiscard]] Vec3 vec3(const Json& value, const std::string& key) const {
    return numbers(value, key, 3);
  }

  std::string fileName_;
};

}  // namespace tipover::strict_json
