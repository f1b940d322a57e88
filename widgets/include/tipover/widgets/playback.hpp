// A scenario played in Tipover Studio: where it comes from (one of the paper's cases or a
// scenario file), what the core's simulate() recorded for it, and the instant shown. The
// state of an instant is the one the simulator recorded; the views get it evaluated by the
// core like any edited state.
#pragma once

#include <Eigen/Core>
#include <QString>
#include <memory>
#include <vector>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/core/state.hpp"

namespace tipover::studio {

struct ScenarioSource {
  int paperCase = 0;  // 1 … 4 (Section V.A); 0: the scenario file `file`, or auto-avoid
  AvoidanceScheme scheme = AvoidanceScheme::ArmAdjustment;
  double lambda = kPaperCase1DefaultLambda;  // case 1's ramp only
  QString file;                              // docs/scenario-format.md
  // > 0: "auto-avoid", avoidanceScenario() from the edited state for this long (s), under the
  // document's avoidance options; sessions do not keep it.
  double autoAvoidSeconds = 0.0;
  // Also simulate the scenario without avoidance (scheme 1) and overlay it (the teaching
  // preset); sessions do not keep it.
  bool withBaseline = false;

  [[nodiscard]] bool isPaperCase() const { return paperCase != 0; }
  [[nodiscard]] bool isAutoAvoid() const { return autoAvoidSeconds > 0.0; }
  // "paper case 3, scheme 2", "paper case 1 (λ = 0.2), scheme 1", "auto-avoid for 2 s" or the
  // file's name.
  [[nodiscard]] QString title() const;
};

struct Playback {
  ScenarioSource source;
  Scenario scenario;  // with the parameters it runs under
  Simulation simulation;
  std::shared_ptr<const Simulation> baseline;  // the run without avoidance, or null
  // O_M's path on the ground (frame S, m) at every sample (app travel()); the baseline's.
  std::vector<Eigen::Vector2f> path;
  std::vector<Eigen::Vector2f> baselinePath;
  int sample = 0;                       // the instant shown, 0 … samples − 1
  double simulationMilliseconds = 0.0;  // wall time simulate() took on the worker

  [[nodiscard]] int samples() const { return simulation.history.samples(); }
  [[nodiscard]] double time() const {
    return simulation.history.time[static_cast<std::size_t>(sample)];
  }
  [[nodiscard]] double duration() const { return simulation.history.time.back(); }
  // The recorded sample nearest to `seconds`, clamped to the run.
  [[nodiscard]] int sampleAt(double seconds) const;
};

// The sample of `time` (ascending, s) nearest to `seconds`, clamped to it; 0 when empty.
[[nodiscard]] int nearestSample(const std::vector<double>& time, double seconds);

// O_M's path on the ground, frame S (m): app travel()'s positions.
[[nodiscard]] std::vector<Eigen::Vector2f> groundPath(const SimulationHistory& history);

}  // namespace tipover::studio
