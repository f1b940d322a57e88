// The teaching aids over the 3D view: the status banner says what the app layer's
// statusBanner says for the core's report, and a played run that tips (hard braking with a
// heavy payload reaching forward, scheme 1) turns the robot about the core's critical axis
// (the illustration's scene against tiltAboutAxis of the document's scene) with its caption,
// and stops when the playback ends.
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "finish_run.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/scene/tilt.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/teaching.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

// Braking at 8 m/s² with 20 kg on the stretched arm: TOM_max passes 0 on the front axis.
constexpr const char* kTippingScenario = R"({
  "name": "braking with the arm out",
  "duration": 0.05,
  "initial": {"q": [0.0, 1.5707963267948966, -0.2, 0.0, 0.3, 0.0],
              "payload": {"mass": 20.0, "com": [0.0, 0.0, 0.05]}},
  "platform": [{"start": 0, "velocity": [0.4, 0, 0], "acceleration": [-8.0, 0, 0]}],
  "scheme": 1
})";

}  // namespace

class TeachingTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void theBannerSaysTheCoresStatus() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    const Report& report = window.document()->report();
    QCOMPARE(window.statusBanner()->text(), QString::fromStdString(statusBanner(report)));
    QCOMPARE(window.statusBanner()->text(),
             report.tomMax > 0.0 ? QString("TIPPING")
                                 : QString::fromUtf8(toString(report.status)).toUpper());
    QVERIFY(!window.tipIllustration()->active());
  }

  void aPlayedTipTurnsTheRobotAboutTheCriticalAxis() {
    QTemporaryDir dir;
    const QString path = dir.filePath("tipping.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(kTippingScenario);
    file.close();
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    ScenarioSource source;
    source.file = path;
    QVERIFY2(window.runScenario(source, true), qPrintable(window.lastError()));
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    StudioDocument* document = window.document();
    document->showScenarioSample(document->playback()->samples() - 1);
    const Report& report = document->report();
    QVERIFY2(report.tomMax > 0.0, qPrintable(QString::number(report.tomMax)));
    QCOMPARE(window.statusBanner()->text(), QString("TIPPING"));

    TipIllustration* tip = window.tipIllustration();
    QVERIFY(tip->active());
    QCOMPARE(tip->axis(), report.tomMaxAxis);
    QVERIFY(tip->caption().contains("illustration"));
    QVERIFY(
        tip->caption().contains(QString::fromStdString(document->model().axisName(tip->axis()))));
    // It falls, then rests at its angle; the scene drawn is the document's turned by it.
    QTRY_VERIFY_WITH_TIMEOUT(tip->angle() > 0.3, 3000);
    Scene expected = document->scene();
    tiltAboutAxis(expected, report.tomMaxAxis, static_cast<float>(tip->angle()));
    QVERIFY(tip->scene().com.isApprox(expected.com, 1e-6F));
    QVERIFY(!tip->scene().com.isApprox(document->scene().com, 1e-3F));

    document->leaveScenario();
    QVERIFY(!tip->active());
    QCOMPARE(tip->angle(), 0.0);
  }
};

QTEST_MAIN(TeachingTest)
#include "test_gui_teaching.moc"
