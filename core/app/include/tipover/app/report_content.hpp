// What the one-click report (`tipover report`, the studio's File → Report…) says about one
// evaluated state, as text tables: the tip-over moment of each axis, the criteria's verdicts,
// the margins in words, the model's parameters and the state. Qt-free; the picture library
// lays it out on A4 or Letter pages beside its drawings.
#pragma once

#include <string>
#include <vector>

#include "tipover/core/evaluate.hpp"
#include "tipover/core/state.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {

struct ReportTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
};

// Where the state came from and who made the report.
struct ReportSource {
  std::string state;    // "state file slope5.json", "scenario run.json at t = 1.234 s (...)"
  std::string version;  // the software's version
  std::string date;     // when the report was made, as the user reads it
};

struct ReportContent {
  std::string title;                // "Tip-over report: paper-wmm"
  std::vector<std::string> facts;   // "label: value" lines under the title
  std::string headline;             // the margins' headline (TOM_max, TOM_2, TOM_1)
  std::vector<ReportTable> tables;  // in the order shown
};

// The report's numbers as it prints them: two decimals ("-412.84"), as `tipover simulate`
// prints N·m.
[[nodiscard]] std::string reportNumber(double value, int decimals = 2);

// The content for `state` of `robot` under `parameters`; `report` is evaluate()'s result for it.
[[nodiscard]] ReportContent reportContent(const LoadedRobot& robot, const Parameters& parameters,
                                          const State& state, const Report& report,
                                          const ReportSource& source);

}  // namespace tipover
