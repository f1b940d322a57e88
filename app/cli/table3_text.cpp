#include "table3_text.hpp"

#include <cstdio>

namespace tipover {

std::string table3Text(const std::vector<Table3Comparison>& rows, double fittedArmX) {
  std::string text =
      "Table 3 (Section V.A), ours beside the paper's (N·m)\n"
      "             |dTOM|max                 TOM_max                      sqrt(sigma)"
      "                stable?\n"
      "case scheme  paper    end   run max    paper      end   run max    paper    end"
      "   run RMS    paper ours\n";
  for (const Table3Comparison& row : rows) {
    const PaperTable3Row& paper = row.paper;
    const SimulationSummary& ours = row.ours;
    char line[200];
    std::snprintf(line, sizeof line,
                  "%-4d %-6d %6.2f %7.2f %8.2f  %8.2f %8.2f %8.2f  %7.2f %6.2f %8.2f    %-4s %s\n",
                  paper.caseNumber, static_cast<int>(paper.scheme), paper.maxAbsDeltaTom,
                  ours.finalMaxAbsDeltaTom, ours.maxAbsDeltaTom, paper.tomMax, ours.finalTomMax,
                  ours.tomMax, paper.rmsSqrtSigma, ours.finalSqrtSigma, ours.rmsSqrtSigma,
                  paper.stable ? "yes" : "no", ours.stable ? "yes" : "no");
    text += line;
  }
  char note[600];
  std::snprintf(
      note, sizeof note,
      "Compared: the paper's |dTOM|max and TOM_max with ours at the end of the run (end,\n"
      "t = 2 s: its TOM_max column needs it, every run starts at scheme 1's state) and\n"
      "over the run (run max); its sqrt(sum sigma/N_t) with our run RMS (run RMS;\n"
      "end: sqrt(sigma) at t = 2 s).\n"
      "x_R = %.4f m: fitted, not in the paper (scheme 1's TOM_max set to -412.98).\n",
      fittedArmX);
  return text + note;
}

}  // namespace tipover
