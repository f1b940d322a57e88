#include "tipover/widgets/base_plate.hpp"

#include "tipover/render/mesh_library.hpp"

#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tipover::studio {

namespace {

constexpr double kMinimumSide = 0.2;   // m
constexpr double kSideStep = 0.01;     // m: sides are rounded up to whole centimetres
constexpr double kRoundingSlack = 1e-6;  // in steps: 0.4000000001 m stays 0.40 m
constexpr double kHeightStep = 1e-6;     // m: mesh vertices are floats, the height is kept to the µm
constexpr int kPlatformBody = -1;
constexpr int kArmRootBody = 0;

// The x–y–z bounding box of points in the root link frame.
struct Bounds {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void add(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  [[nodiscard]] bool empty() const { return !(min.x() <= max.x()); }
};

// Adds one visual's exact bounding box, the visual placed in the root frame by `linkInRoot`.
void addVisual(const VisualGeometry& visual, const Pose& linkInRoot, MeshLibrary& meshes, Bounds& bounds) {
  const Pose placed = linkInRoot.compose(visual.origin);
  switch (visual.kind) {
    case VisualGeometry::Kind::Box:
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 sign((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5, (corner & 4) ? 0.5 : -0.5);
        bounds.add(placed.apply(sign.cwiseProduct(visual.size)));
      }
      break;
    case VisualGeometry::Kind::Cylinder: {
      // Per axis: half the length along the cylinder's axis plus the radius across it.
      const Vec3 axis = placed.rotation.col(2);
      Vec3 half;
      for (int k = 0; k < 3; ++k) {
        half[k] = 0.5 * visual.length * std::abs(axis[k]) + visual.radius * std::sqrt(std::max(0.0, 1.0 - axis[k] * axis[k]));
      }
      bounds.add(placed.translation - half);
      bounds.add(placed.translation + half);
      break;
    }
    case VisualGeometry::Kind::Sphere:
      bounds.add(placed.translation - Vec3::Constant(visual.radius));
      bounds.add(placed.translation + Vec3::Constant(visual.radius));
      break;
    case VisualGeometry::Kind::Mesh: {
      const int index = meshes.load(visual.meshPath, visual.meshUri);
      if (index < 0) break;  // an unreadable mesh adds no geometry
      const std::vector<float>& vertices = meshes.mesh(index).vertices;
      for (std::size_t v = 0; v < vertices.size(); v += MeshData::kFloatsPerVertex) {
        const Vec3 p(vertices[v], vertices[v + 1], vertices[v + 2]);
        bounds.add(placed.apply(visual.meshScale.cwiseProduct(p)));
      }
      break;
    }
  }
}

// A side that holds [−reach, reach]: at least the minimum, rounded up to whole centimetres.
double plateSide(double reach) {
  const double steps = std::ceil(2.0 * reach / kSideStep - kRoundingSlack);
  return std::max(kMinimumSide, steps * kSideStep);
}

QString number(double value) { return QString::number(value, 'g', 12); }

}  // namespace

BasePlate basePlateFor(const LoadedRobot& robot, MeshLibrary& meshes) {
  const Model& model = robot.model;
  // Platform links are placed in frame M, the arm root's links in its own frame.
  const Pose armRootInM{model.armRootRotation(), model.originR()};
  Bounds bounds;
  for (const LinkDescription& link : robot.description.links) {
    if (link.body != kPlatformBody && link.body != kArmRootBody) continue;
    const Pose linkInM = link.body == kPlatformBody ? link.poseInBody : armRootInM.compose(link.poseInBody);
    const Pose linkInRoot = model.platformToM().compose(linkInM);
    for (const VisualGeometry& visual : link.visuals) addVisual(visual, linkInRoot, meshes, bounds);
  }
  if (bounds.empty()) return {};
  BasePlate plate;
  plate.width = plateSide(std::max(std::abs(bounds.min.x()), std::abs(bounds.max.x())));
  plate.depth = plateSide(std::max(std::abs(bounds.min.y()), std::abs(bounds.max.y())));
  plate.height = std::round(bounds.min.z() / kHeightStep) * kHeightStep + 0.0;  // + 0.0: no −0
  return plate;
}

std::vector<Vec3> plateCorners(const BasePlate& plate) {
  const double x = 0.5 * plate.width;
  const double y = 0.5 * plate.depth;
  return {{x, -y, plate.height}, {x, y, plate.height}, {-x, y, plate.height}, {-x, -y, plate.height}};
}

QByteArray plateProfileJson(const BasePlate& plate) {
  QStringList corners;
  for (const Vec3& c : plateCorners(plate)) corners << QString("[%1, %2, %3]").arg(number(c.x()), number(c.y()), number(c.z()));
  return QString("{\n  \"support_polygon\": [%1]\n}\n").arg(corners.join(", ")).toUtf8();
}

QString plateProfilePath(const QString& urdfPath) {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/profiles/" +
         QFileInfo(urdfPath).completeBaseName() + ".profile.json";
}

std::optional<QString> writePlateProfile(const BasePlate& plate, const QString& path) {
  if (!QDir().mkpath(QFileInfo(path).path())) return QObject::tr("%1: cannot create the folder").arg(QFileInfo(path).path());
  const QByteArray text = plateProfileJson(plate);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size() || !file.commit()) {
    return QObject::tr("%1: cannot be written: %2").arg(path, file.errorString());
  }
  return std::nullopt;
}

bool platePossible(const LoadOptions& options, std::optional<ErrorKind> failure) {
  if (failure != ErrorKind::NoSupportPolygon || !options.profilePath.empty()) return false;
  const QFileInfo urdf(QString::fromStdString(options.urdfPath));
  return !QFileInfo::exists(urdf.path() + "/" + urdf.completeBaseName() + ".profile.json");
}

BasePlate suggestBasePlate(const LoadOptions& options, MeshLibrary& meshes) {
  // A stand-in square with frame M on the root link frame, only to read the description.
  QTemporaryDir folder;
  LoadOptions probe = options;
  probe.profilePath = folder.filePath("stand-in.profile.json").toStdString();
  QSaveFile file(QString::fromStdString(probe.profilePath));
  const QByteArray text = R"({"support_polygon": [[1, -1, 0], [1, 1, 0], [-1, 1, 0], [-1, -1, 0]],
                              "frame_M": {"xyz": [0, 0, 0], "rpy": [0, 0, 0]}})";
  if (!folder.isValid() || !file.open(QIODevice::WriteOnly) || file.write(text) != text.size() || !file.commit()) {
    throw ModelError(ErrorKind::Unreadable, probe.profilePath, "(file)", "cannot write a stand-in profile: " + file.errorString().toStdString());
  }
  return basePlateFor(loadRobot(probe), meshes);
}

BasePlateDialog::BasePlateDialog(const QString& urdfPath, const BasePlate& suggested, const QString& profilePath,
                                 QWidget* parent)
    : QDialog(parent), suggested_(suggested), width_(new QDoubleSpinBox), depth_(new QDoubleSpinBox) {
  setWindowTitle(tr("Stand the robot on a base plate"));
  auto* layout = new QVBoxLayout(this);
  auto* why = new QLabel(tr("%1 has no wheels, so there is no support polygon to tip over: stand it on a base plate "
                            "under its root link instead?")
                             .arg(QFileInfo(urdfPath).fileName()));
  why->setWordWrap(true);
  layout->addWidget(why);

  auto* form = new QFormLayout;
  for (QDoubleSpinBox* box : {width_, depth_}) {
    box->setRange(0.05, 20.0);
    box->setDecimals(2);
    box->setSingleStep(kSideStep);
    box->setSuffix(" m");
  }
  width_->setValue(suggested.width);
  depth_->setValue(suggested.depth);
  width_->setToolTip(tr("Along the root link's x axis, centred under its origin."));
  depth_->setToolTip(tr("Along the root link's y axis, centred under its origin."));
  form->addRow(tr("Width (x):"), width_);
  form->addRow(tr("Depth (y):"), depth_);
  form->addRow(tr("Height (z):"), new QLabel(tr("%1 m, the lowest point of the root's geometry").arg(suggested.height, 0, 'f', 3)));
  layout->addLayout(form);

  auto* where = new QLabel(tr("The plate is written as a robot profile to %1").arg(QDir::toNativeSeparators(profilePath)));
  where->setWordWrap(true);
  where->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(where);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

BasePlate BasePlateDialog::plate() const {
  BasePlate plate = suggested_;
  plate.width = width_->value();
  plate.depth = depth_->value();
  return plate;
}

}  // namespace tipover::studio
