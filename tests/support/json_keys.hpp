// Every numeric key of a JSON document, and how the readers' messages name a key: for the
// sweeps of hostile numbers through every file format (issue 12).
#pragma once

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tipover::test_support {

// Every numeric leaf of `document`, as JSON pointers ("/payload/mass", "/q/0").
inline void numericKeys(const nlohmann::json& document, const std::string& pointer,
                        std::vector<std::string>& keys) {
  if (document.is_number()) keys.push_back(pointer);
  if (document.is_array())
    for (std::size_t i = 0; i < document.size(); ++i)
      numericKeys(document[i], pointer + "/" + std::to_string(i), keys);
  if (document.is_object())
    for (const auto& [key, item] : document.items()) numericKeys(item, pointer + "/" + key, keys);
}

// `pointer` ("/payload/mass", "/q/0") as the messages name it ("payload.mass", "q[0]").
inline std::string keyName(const std::string& pointer) {
  std::string shown;
  std::size_t start = 1;
  while (start <= pointer.size()) {
    const std::size_t end = std::min(pointer.find('/', start), pointer.size());
    const std::string token = pointer.substr(start, end - start);
    const bool index = !token.empty() && std::isdigit(static_cast<unsigned char>(token[0]));
    shown += index ? "[" + token + "]" : (shown.empty() ? "" : ".") + token;
    start = end + 1;
  }
  return shown;
}

}  // namespace tipover::test_support
