// `tipover suggest`: the avoidance suggestion for one state as a verified plan
// (tipover/core/avoidance.hpp), as text or JSON.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tipover {

inline constexpr std::string_view kSuggestUsage =
    "Usage: tipover suggest --model PATH|NAME [--profile PATH] [--package-path DIR]...\n"
    "                       --state FILE|- [--scheme K] [--horizon S] [--sequential] [--json]\n";

// Runs `tipover suggest` with the arguments after "suggest"; prints the result and returns
// the exit status. Throws InputError (exit 2) for bad input, naming the key.
int runSuggest(const std::vector<std::string>& args);

}  // namespace tipover
