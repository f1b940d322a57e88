// A session file: the model (URDF, profile, package paths), the state, the avoidance options,
// the camera and the scenario being played, as JSON. The state is written in the state format
// of tipover_io (read back with parseStateJson, so a session and a state file share one
// reader); while a scenario plays it is the state edited before the scenario:
//   {"format": "tipover-studio-session", "version": 1,
//    "model": {"urdf": path, "profile": path or "", "package_paths": [...]},
//    "state": {…state file keys…},
//    "avoidance": {"scheme": 1|2|3, "period_s": Δt},
//    "view": {"target": [x, y, z], "yaw": rad, "pitch": rad, "distance": m},
//    "scenario": {"paper_case": 1…4, "scheme": 1|2|3, "lambda": λ, "time_s": t}
//             or {"file": path, "time_s": t}}
// "view" and "scenario" are optional; a relative scenario file is read from the session's
// folder.
#pragma once

#include "tipover/core/avoidance.hpp"
#include "tipover/loader/loader.hpp"
#include "tipover/core/state.hpp"
#include "tipover/scene/camera.hpp"
#include "tipover/widgets/playback.hpp"

#include <QByteArray>
#include <QString>

#include <optional>

namespace tipover::studio {

struct Session {
  LoadOptions model;
  QByteArray stateJson;  // the "state" object as text, for parseStateJson
  // The avoidance panel's scheme and control period.
  struct Avoidance {
    AvoidanceScheme scheme = AvoidanceScheme::ArmAndPlatform;
    double period = 1e-3;  // s
  } avoidance;
  std::optional<Camera> camera;
  std::optional<ScenarioSource> scenario;
  double scenarioTime = 0.0;  // s, the instant shown
};

// The state in the state-file format (degrees for slope and heading, as the format says).
[[nodiscard]] QByteArray stateToJson(const State& state);
[[nodiscard]] QByteArray sessionToJson(const Session& session);
// Throws std::runtime_error "<fileName>: <key>: <problem>" for a file that is no session.
[[nodiscard]] Session sessionFromJson(const QByteArray& text, const QString& fileName);

}  // namespace tipover::studio
