// What was loaded and what was understood of a robot, as `tipover model` prints it and the
// studio's Model panel shows it: the files, mass and COM without payload, the links, the drive,
// frames M and R, the default payload; the arm's chains, the contacts of the support polygon
// with their wheels, what was detected without a profile (where each part came from) and the
// loader's warnings. One labelled line each, in the user's units.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tipover/loader/loader.hpp"

namespace tipover {

struct SummaryLine {
  std::string label;
  std::string value;
};

struct ModelSummary {
  std::vector<SummaryLine> lines;     // robot, files, mass, COM, links, drive, frames, payload
  std::vector<SummaryLine> chains;    // chain name: its joints
  std::vector<SummaryLine> contacts;  // contact name: wheel radius, where (frame M), its axis
  std::vector<std::string> detected;  // what was found without a profile, one sentence each
  std::vector<std::string> warnings;  // "file: element: message"
};

[[nodiscard]] ModelSummary modelSummary(const LoadedRobot& robot);

// A number with `decimals` decimals, never "-0.000".
[[nodiscard]] std::string fixedText(double value, int decimals);

// [x, y, z] with the components padded to one width, so that columns of vectors line up.
template <typename Derived>
std::string vectorText(const Eigen::MatrixBase<Derived>& v, int decimals) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const std::string component = fixedText(v[i], decimals);
    const std::size_t width = static_cast<std::size_t>(decimals) + 3;  // "-0." and the decimals
    text += (i > 0 ? ", " : "") +
            std::string(width > component.size() ? width - component.size() : 0, ' ') + component;
  }
  return text + "]";
}

}  // namespace tipover
