// Huge and tiny numbers through every numeric key of a session file, opened by the window
// (issue 12): the session either opens to finite numbers (the core's report, the camera, the
// scenario run) or is refused with a message naming the key, and then the robot and the state
// the user was editing are still there.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "finish_run.hpp"
#include "support/json_keys.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;
using Json = nlohmann::json;
using test_support::numericKeys;

namespace {

const double kHostileValues[] = {1e308, 1e30, -1e30, 1e-308, 4.9e-324};

// A session with every section: a moving state with payload and tool force, the avoidance,
// the camera and a paper case shown at an instant.
const Json kSession = Json::parse(R"({
  "format": "tipover-studio-session", "version": 1,
  "model": {"urdf": "paper-wmm", "profile": "", "package_paths": []},
  "state": {"q": [0.26, 1.57, -2.09, 0.1, 0.52, 0.1], "qd": [0.1, 0.1, 0.1, 0.1, 0.1, 0.1],
            "qdd": [0.1, 0.1, 0.1, 0.1, 0.1, 0.1],
            "platform": {"velocity": [0.2, 0.1, 0.1], "acceleration": [0.1, 0.1, 0.1]},
            "slope_deg": 5.0, "heading_deg": 10.0,
            "payload": {"mass": 1.0, "com": [0.01, 0.01, 0.05]},
            "tool_wrench": [-30.0, 1.0, 1.0, 1.0, 1.0, 1.0]},
  "avoidance": {"scheme": 3, "period_s": 0.001},
  "view": {"target": [0.1, 0.0, 0.5], "yaw": 0.7, "pitch": 0.4, "distance": 3.0},
  "scenario": {"paper_case": 1, "scheme": 1, "lambda": 0.5, "time_s": 0.5}})");

// `pointer` ("/state/payload/mass") as the messages name it: a state key without "state."
// ("payload.mass"), the state's own reader naming it inside the state.
std::string keyName(const std::string& pointer) {
  const std::string shown = test_support::keyName(pointer);
  return shown.rfind("state.", 0) == 0 ? shown.substr(6) : shown;
}

bool finiteCamera(const Camera& camera) {
  return camera.target.allFinite() && std::isfinite(camera.yaw) && std::isfinite(camera.pitch) &&
         std::isfinite(camera.distance) && camera.distance > 0.0F;
}

}  // namespace

class HostileSessionsTest : public QObject {
  Q_OBJECT

 private slots:
  void everyNumberOpensFiniteOrIsRefusedNamingItsKey() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    // The user's work: a pose and a payload edited by hand.
    window.document()->setJointPosition(0, 0.3);
    window.document()->setPayload({7.0, Vec3(0.0, 0.0, 0.05)});
    const State edited = window.document()->state();
    QTemporaryDir dir;
    const QString path = dir.filePath("hostile.session.json");

    std::vector<std::string> keys;
    numericKeys(kSession, "", keys);
    QVERIFY(keys.size() > 30);
    for (const std::string& pointer : keys) {
      for (const double value : kHostileValues) {
        Json changed = kSession;
        changed[Json::json_pointer(pointer)] = value;
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(QByteArray::fromStdString(changed.dump()));
        file.close();
        char shown[32];
        std::snprintf(shown, sizeof shown, "%g", value);
        const std::string what = pointer + " = " + shown;

        if (!window.openSession(path, true)) {
          const std::string message = window.lastError().toStdString();
          QVERIFY2(
              message.find(keyName(pointer)) != std::string::npos,
              (what + ": the message does not name " + keyName(pointer) + ": " + message).c_str());
          // Nothing of the user's work lost: the robot and the state edited are still open.
          QVERIFY2(window.document()->state().q.isApprox(edited.q) &&
                       window.document()->state().payload.mass == edited.payload.mass,
                   (what + ": the edited state was replaced").c_str());
          continue;
        }
        QVERIFY2(finishRun(window) || !window.lastError().isEmpty(), what.c_str());
        if (!window.lastError().isEmpty()) {
          const std::string message = window.lastError().toStdString();
          QVERIFY2(message.find(keyName(pointer)) != std::string::npos,
                   (what + ": the run's message does not name the key: " + message).c_str());
        }
        try {
          requireFiniteReport(window.document()->report(), path.toStdString());
        } catch (const std::exception& error) {
          QFAIL((what + ": opened to a report that is not finite: " + error.what()).c_str());
        }
        QVERIFY2(finiteCamera(window.robotView()->camera()), what.c_str());
        // Back to the user's work for the next file.
        QVERIFY(window.openModel("paper-wmm", {}, true));
        window.document()->setState(edited);
      }
    }
  }
};

QTEST_MAIN(HostileSessionsTest)
#include "test_gui_hostile_sessions.moc"
