// A Tipover Studio session as JSON: the model options, the state, the parameter overrides the
// GUI makes, the camera as plain numbers and the scenario being played. Qt-free; the GUI
// converts the camera and the scenario to its own types.
//   {"format": "tipover-studio-session", "version": 1,
//    "model": {"urdf": path or built-in name, "profile": path or "", "package_paths": [...],
//              "base_plate": true or {"width": m, "depth": m}},
//    "state": {…state file keys, json_io.hpp…},
//    "avoidance": {"scheme": 1|2|3, "period_s": Δt from 1e-6 to 1 s},
//    "margins": {"tom1": N·m, "tom2": N·m}   (Algorithm 1's, tom2 < tom1; absent: the profile's),
//    "view": {"target": [x, y, z], "yaw": rad, "pitch": rad, "distance": m from 1e-3 to 1e4},
//    "scenario": {"paper_case": 1…4, "scheme": 1|2|3, "lambda": λ, "time_s": t}
//             or {"file": path, "time_s": t}}
// "model.urdf" and "state" are required, every other key is optional; an unknown or repeated
// key, a wrong type, a number that is not finite or out of range is refused with InputError
// naming the file and the key. A relative scenario file is read from the session's folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {

// The camera as numbers: what it looks at (m, frame of the ground) and from where (rad, m);
// an angle or distance left out keeps the viewer's default.
struct SessionView {
  Vec3 target = Vec3::Zero();
  std::optional<double> yaw;
  std::optional<double> pitch;
  std::optional<double> distance;
};

struct SessionScenario {
  int paperCase = 0;  // 1 … 4; 0: the scenario file `file`
  AvoidanceScheme scheme = AvoidanceScheme::ArmAdjustment;
  double lambda = kPaperCase1DefaultLambda;
  std::string file;   // as read: resolved against the session's folder
  double time = 0.0;  // s, the instant shown
};

// The avoidance panel's scheme and control period.
struct SessionAvoidance {
  AvoidanceScheme scheme = AvoidanceScheme::ArmAndPlatform;
  double period = 1e-3;  // s
};

struct Session {
  std::string urdf;  // a URDF path or a built-in model's name
  std::string profile;
  std::vector<std::string> packagePaths;
  std::optional<BasePlateRequest> basePlate;  // as LoadOptions::basePlate
  std::string stateJson = "{}";               // the "state" object as JSON text, for parseStateJson
  SessionAvoidance avoidance;
  std::optional<TipOverMargins> margins;
  std::optional<SessionView> view;
  std::optional<SessionScenario> scenario;
};

// Throws InputError naming `fileName` and the key for a file that is no session.
[[nodiscard]] Session parseSessionJson(const std::string& text, const std::string& fileName);
// Indented JSON text ending in a newline; parseSessionJson reads it back.
[[nodiscard]] std::string sessionJson(const Session& session);
// The state in the state-file format (degrees for slope and heading, as the format says).
[[nodiscard]] std::string stateJson(const State& state);

}  // namespace tipover
