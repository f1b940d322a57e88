#include "tipover/widgets/session.hpp"

#include "tipover/io/session_json.hpp"

namespace tipover::studio {

QByteArray stateToJson(const State& state) { return QByteArray::fromStdString(stateJson(state)); }

QByteArray sessionToJson(const Session& session) {
  tipover::Session file;
  file.urdf = session.model.urdfPath;
  file.profile = session.model.profilePath;
  file.packagePaths = session.model.packagePaths;
  file.basePlate = session.model.basePlate;
  file.stateJson = session.stateJson.toStdString();
  file.avoidance = {session.avoidance.scheme, session.avoidance.period};
  file.margins = session.margins;
  if (session.camera) {
    const Camera& c = *session.camera;
    file.view = SessionView{c.target.cast<double>(), c.yaw, c.pitch, c.distance};
  }
  if (session.scenario) {
    const ScenarioSource& source = *session.scenario;
    file.scenario = SessionScenario{source.paperCase, source.scheme, source.lambda,
                                    source.file.toStdString(), session.scenarioTime};
  }
  return QByteArray::fromStdString(sessionJson(file));
}

Session sessionFromJson(const QByteArray& text, const QString& fileName) {
  const tipover::Session file = parseSessionJson(text.toStdString(), fileName.toStdString());
  Session session;
  session.model.urdfPath = file.urdf;
  session.model.profilePath = file.profile;
  session.model.packagePaths = file.packagePaths;
  session.model.basePlate = file.basePlate;
  session.stateJson = QByteArray::fromStdString(file.stateJson);
  session.avoidance.scheme = file.avoidance.scheme;
  session.avoidance.period = file.avoidance.period;
  session.margins = file.margins;
  if (file.view) {
    Camera camera;
    camera.target = file.view->target.cast<float>();
    camera.yaw = static_cast<float>(file.view->yaw.value_or(camera.yaw));
    camera.pitch = static_cast<float>(file.view->pitch.value_or(camera.pitch));
    camera.distance = static_cast<float>(file.view->distance.value_or(camera.distance));
    session.camera = camera;
  }
  if (file.scenario) {
    ScenarioSource source;
    source.paperCase = file.scenario->paperCase;
    source.scheme = file.scenario->scheme;
    source.lambda = file.scenario->lambda;
    source.file = QString::fromStdString(file.scenario->file);
    session.scenario = source;
    session.scenarioTime = file.scenario->time;
  }
  return session;
}

}  // namespace tipover::studio
