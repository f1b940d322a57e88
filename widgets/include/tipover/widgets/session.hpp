// A session as Tipover Studio holds it: the io layer's session file
// (tipover/io/session_json.hpp, read with the strict reader) with the camera as a Camera and
// the scenario as a ScenarioSource.
#pragma once

#include <QByteArray>
#include <QString>
#include <optional>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/state.hpp"
#include "tipover/loader/loader.hpp"
#include "tipover/scene/camera.hpp"
#include "tipover/widgets/playback.hpp"

namespace tipover::studio {

struct Session {
  LoadOptions model;
  QByteArray stateJson;  // the "state" object as text, for parseStateJson
  // The avoidance panel's scheme and control period.
  struct Avoidance {
    AvoidanceScheme scheme = AvoidanceScheme::ArmAndPlatform;
    double period = 1e-3;  // s
  } avoidance;
  // Algorithm 1's margins as edited; absent in older sessions (the profile's are kept).
  std::optional<TipOverMargins> margins;
  std::optional<Camera> camera;
  std::optional<ScenarioSource> scenario;
  double scenarioTime = 0.0;  // s, the instant shown
};

// The state in the state-file format (degrees for slope and heading, as the format says).
[[nodiscard]] QByteArray stateToJson(const State& state);
[[nodiscard]] QByteArray sessionToJson(const Session& session);
// Throws InputError "<fileName>: <key>: <problem>" for a file that is no session.
[[nodiscard]] Session sessionFromJson(const QByteArray& text, const QString& fileName);

}  // namespace tipover::studio
