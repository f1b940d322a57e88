// The layout of every JSON text tipover_io writes (private to tipover_io): indented by two,
// with an array that holds no object kept on one line where it fits in 100 columns.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tipover {

// Keys stay in the order written, which is the order the reader meets them in.
using Json = nlohmann::ordered_json;

// The text of `value`, ending in a newline.
[[nodiscard]] std::string readableJson(const Json& value);

}  // namespace tipover
