#include "tipover/widgets/base_plate.hpp"

#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "tipover/io/file_io.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover::studio {

namespace {

constexpr double kSideStep = 0.01;  // m: the sides' spin step

}  // namespace

QString plateProfilePath(const QString& urdfPath) {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/profiles/" +
         QFileInfo(urdfPath).completeBaseName() + ".profile.json";
}

std::optional<QString> writePlateProfile(const BasePlate& plate, const QString& path,
                                         const FileSystemCalls& calls) {
  if (!QDir().mkpath(QFileInfo(path).path()))
    return QObject::tr("%1: cannot create the folder").arg(QFileInfo(path).path());
  try {
    writeFileAtomically(path.toStdString(), plateProfileJson(plate), calls);
  } catch (const InputError& error) {
    return QString::fromStdString(error.what());
  }
  return std::nullopt;
}

bool platePossible(const LoadOptions& options, std::optional<ErrorKind> failure) {
  if (failure != ErrorKind::NoSupportPolygon || !options.profilePath.empty()) return false;
  const QFileInfo urdf(QString::fromStdString(options.urdfPath));
  return !QFileInfo::exists(urdf.path() + "/" + urdf.completeBaseName() + ".profile.json");
}

BasePlateDialog::BasePlateDialog(const QString& urdfPath, const BasePlate& suggested,
                                 const QString& profilePath, QWidget* parent)
    : QDialog(parent),
      suggested_(suggested),
      width_(new QDoubleSpinBox),
      depth_(new QDoubleSpinBox) {
  setWindowTitle(tr("Stand the robot on a base plate"));
  auto* layout = new QVBoxLayout(this);
  auto* why = new QLabel(
      tr("%1 has no wheels, so there is no support polygon to tip over: stand it on a base plate "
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
  form->addRow(
      tr("Height (z):"),
      new QLabel(
          tr("%1 m, the lowest point of the root's geometry").arg(suggested.height, 0, 'f', 3)));
  layout->addLayout(form);

  auto* where = new QLabel(tr("The plate is written as a robot profile to %1")
                               .arg(QDir::toNativeSeparators(profilePath)));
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
