// A fixed-base arm (no wheels, no profile) stood on a base plate: the plate's corners from a
// box base written here, the robot loading with the plate profile, and the third-party arms
// opening through the non-interactive path.
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <cstring>

#include "tipover/loader/loader.hpp"
#include "tipover/render/mesh_library.hpp"
#include "tipover/widgets/base_plate.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

constexpr double kTolerance = 1e-12;

// A 2-joint arm on a box base and no wheels (tests/models/box_arm/box_arm.urdf). The base box
// is 0.24 × 0.30 × 0.10 m, yawed by 90° and centred at (0.05, 0, 0): it spans x ∈ [−0.10, 0.20],
// y ∈ [−0.12, 0.12], z ∈ [−0.05, 0.05] in the base link frame. A big sphere on the moving arm
// must not count.
QByteArray armOnBox() {
  QFile file(TIPOVER_TEST_MODELS_DIR "/box_arm/box_arm.urdf");
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size()) return {};
  return path;
}

// The URDF with its box base and no visual at all on the base.
QByteArray withoutBaseGeometry() {
  QByteArray text = armOnBox();
  const qsizetype from = text.indexOf("<visual><origin xyz=\"0.05");
  const qsizetype to = text.indexOf("</visual>", from) + qsizetype(std::strlen("</visual>"));
  return text.remove(from, to - from);
}

void verifyCorners(const std::vector<Vec3>& actual, const std::vector<Vec3>& expected) {
  QCOMPARE(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    QVERIFY2((actual[i] - expected[i]).norm() < kTolerance,
             qPrintable(QString("corner %1: (%2, %3, %4)")
                            .arg(i)
                            .arg(actual[i].x())
                            .arg(actual[i].y())
                            .arg(actual[i].z())));
  }
}

}  // namespace

class BasePlateTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void plateHoldsTheBaseBoxCentredUnderItsOrigin() {
    QTemporaryDir dir;
    const QString urdf = writeFile(dir, "box_arm.urdf", armOnBox());
    QVERIFY(!urdf.isEmpty());
    LoadOptions options;
    options.urdfPath = urdf.toStdString();
    try {
      (void)loadRobot(options);
      QFAIL("a URDF without wheels and profile should not load");
    } catch (const ModelError& error) {
      QCOMPARE(error.element(), std::string("wheels"));
      QCOMPARE(error.kind(), ErrorKind::NoSupportPolygon);
      QVERIFY(platePossible(options, error.kind()));
    }

    const BasePlate plate = suggestBasePlate(options);
    // Centred under the origin, the plate reaches x = ±0.20 (the box's far end) and y = ±0.12;
    // it lies at the box's bottom, z = −0.05.
    verifyCorners(
        plateCorners(plate),
        {{0.20, -0.12, -0.05}, {0.20, 0.12, -0.05}, {-0.20, 0.12, -0.05}, {-0.20, -0.12, -0.05}});
  }

  void noBaseGeometryGivesTheDefaultPlate() {
    QTemporaryDir dir;
    LoadOptions options;
    options.urdfPath = writeFile(dir, "bare_arm.urdf", withoutBaseGeometry()).toStdString();
    verifyCorners(plateCorners(suggestBasePlate(options)),
                  {{0.2, -0.2, 0}, {0.2, 0.2, 0}, {-0.2, 0.2, 0}, {-0.2, -0.2, 0}});
  }

  void robotLoadsOnThePlateProfile() {
    QTemporaryDir dir;
    LoadOptions options;
    options.urdfPath = writeFile(dir, "box_arm.urdf", armOnBox()).toStdString();
    const BasePlate plate = suggestBasePlate(options);
    const QString profile = dir.filePath("box_arm.plate.profile.json");
    QVERIFY(!writePlateProfile(plate, profile));
    options.profilePath = profile.toStdString();
    const LoadedRobot robot = loadRobot(options);

    // Frame M sits at the plate's centre on its plane; the polygon is the plate in it.
    QVERIFY((robot.model.platformToM().translation - Vec3(0, 0, -0.05)).norm() < kTolerance);
    const std::vector<Vec2> expected{{0.20, -0.12}, {0.20, 0.12}, {-0.20, 0.12}, {-0.20, -0.12}};
    QCOMPARE(robot.model.polygon().size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
      QVERIFY((robot.model.polygon()[i] - expected[i]).norm() < kTolerance);
    // Read back from the loaded robot (frame M no longer on the root), the plate is the same.
    const BasePlate again = basePlateFor(robot);
    verifyCorners(plateCorners(again), plateCorners(plate));
  }

  void quietOpenStandsTheArmOnThePlateAndSaysSo() {
    QTemporaryDir dir;
    const QString urdf = writeFile(dir, "box_arm.urdf", armOnBox());
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    QSignalSpy assumed(&window, &MainWindow::basePlateAssumed);
    QVERIFY2(window.openModel(urdf, {}, true), qPrintable(window.lastError()));
    QCOMPARE(assumed.count(), 1);
    QVERIFY(assumed.front().front().toString().contains("0.40 × 0.24 m"));

    // The robot is opened with the per-user profile, which sessions then store.
    const QString profile = plateProfilePath(urdf);
    QCOMPARE(QString::fromStdString(window.document()->loadOptions().profilePath), profile);
    QVERIFY(QFileInfo::exists(profile));
    QCOMPARE(window.document()->model().polygon().size(), std::size_t{4});
    QCOMPARE(window.document()->model().name(), std::string("box_arm"));
  }

  void dialogEditsOnlyTheSides() {
    const BasePlate suggested{0.4, 0.24, -0.05};
    BasePlateDialog dialog("box_arm.urdf", suggested, "/somewhere/box_arm.profile.json");
    QCOMPARE(dialog.widthBox()->value(), 0.4);
    QCOMPARE(dialog.depthBox()->value(), 0.24);
    dialog.widthBox()->setValue(0.55);
    const BasePlate edited = dialog.plate();
    QCOMPARE(edited.width, 0.55);
    QCOMPARE(edited.depth, 0.24);
    QCOMPARE(edited.height, -0.05);
  }

  void sharedFixedArmsOpenWithTheirMeshes_data() {
    QTest::addColumn<QString>("urdf");
    QTest::newRow("ur5") << "ur5_ur10/ur_description/urdf/ur5.urdf";
    QTest::newRow("ur10") << "ur5_ur10/ur_description/urdf/ur10.urdf";
    QTest::newRow("tx60") << "staubli_tx60/staubli_tx60_support/urdf/tx60.urdf";
    QTest::newRow("panda") << "panda/example-robot-data/robots/panda_description/urdf/panda.urdf";
  }

  void sharedFixedArmsOpenWithTheirMeshes() {
    QFETCH(QString, urdf);
    const QString path = QString(TIPOVER_SHARED_MODELS_DIR) + "/" + urdf;
    if (!QFileInfo::exists(path))
      QSKIP(qPrintable("../shared/models is absent: " + path + " not found"));
    MainWindow window;
    QVERIFY2(window.openModel(path, {}, true), qPrintable(window.lastError()));
    StudioDocument* document = window.document();
    QCOMPARE(document->model().polygon().size(), std::size_t{4});
    MeshLibrary meshes;
    for (const LinkDescription& link : document->robot().description.links) {
      for (const VisualGeometry& visual : link.visuals) {
        if (visual.kind != VisualGeometry::Kind::Mesh) continue;
        QVERIFY2(!visual.meshPath.empty(), qPrintable(QString::fromStdString(visual.meshUri)));
        QVERIFY2(meshes.load(visual.meshPath, visual.meshUri) >= 0,
                 qPrintable(QString::fromStdString(visual.meshUri)));
      }
    }
    QVERIFY(meshes.size() > 0);
  }
};

QTEST_MAIN(BasePlateTest)
#include "test_gui_base_plate.moc"
