// `tipover report`: the one-click PDF report of one state, or of a scenario's run at its
// riskiest instant (tipover/picture/report_pdf.hpp), written through the atomic writer.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tipover {

inline constexpr std::string_view kReportUsage =
    "Usage: tipover report --model PATH|NAME [--profile PATH] [--package-path DIR]...\n"
    "                      (--state FILE|-|initial | --scenario FILE) -o PATH\n"
    "                      [--page a4|letter]\n";

// Runs `tipover report` with the arguments after "report"; returns the exit status. Throws
// InputError (exit 2) for bad input, naming the key.
int runReport(const std::vector<std::string>& args);

}  // namespace tipover
