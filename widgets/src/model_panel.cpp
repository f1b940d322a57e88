#include "tipover/widgets/model_panel.hpp"

#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include "tipover/app/model_summary.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {

QLabel* wrapped(const QString& text) {
  auto* label = new QLabel(text);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

// A file shown by its name, the whole path in its tip (a path does not wrap).
QLabel* fileLabel(const std::string& path) {
  const QString full = QString::fromStdString(path);
  QLabel* label = wrapped(QFileInfo(full).fileName().isEmpty() ? full : QFileInfo(full).fileName());
  label->setToolTip(full);
  return label;
}

QGroupBox* section(const QString& title, const std::vector<SummaryLine>& lines) {
  auto* box = new QGroupBox(title);
  auto* form = new QFormLayout(box);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  for (const SummaryLine& line : lines) {
    const bool file = line.label == "URDF" || (line.label == "Profile" && line.value != "none");
    form->addRow(QString::fromStdString(line.label),
                 file ? fileLabel(line.value) : wrapped(QString::fromStdString(line.value)));
  }
  return box;
}

QGroupBox* sentences(const QString& title, const std::vector<std::string>& items,
                     const QString& none) {
  auto* box = new QGroupBox(title);
  auto* layout = new QVBoxLayout(box);
  if (items.empty()) layout->addWidget(wrapped(none));
  for (const std::string& item : items)
    layout->addWidget(wrapped("• " + QString::fromStdString(item)));
  return box;
}

}  // namespace

ModelPanel::ModelPanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), layout_(new QVBoxLayout(this)) {
  setToolTip(
      tr("What was loaded and what was understood of the robot, as `tipover model` "
         "prints it."));
  connect(document_, &StudioDocument::robotChanged, this, &ModelPanel::rebuild);
  rebuild();
}

void ModelPanel::rebuild() {
  delete content_;
  content_ = new QWidget;
  layout_->addWidget(content_);
  auto* layout = new QVBoxLayout(content_);
  layout->setContentsMargins(0, 0, 0, 0);
  if (!document_->hasRobot()) {
    layout->addWidget(wrapped(tr("No robot open.")));
    return;
  }
  const ModelSummary summary = modelSummary(document_->robot());
  layout->addWidget(section(tr("Robot"), summary.lines));
  layout->addWidget(section(tr("Arm chains"), summary.chains));
  layout->addWidget(section(tr("Wheels and contacts"), summary.contacts));
  layout->addWidget(sentences(tr("Detected without a profile"), summary.detected,
                              tr("Nothing: the profile names every part.")));
  layout->addWidget(sentences(tr("Warnings"), summary.warnings, tr("None.")));
  layout->addStretch(1);
}

}  // namespace tipover::studio
