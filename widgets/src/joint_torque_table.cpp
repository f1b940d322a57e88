#include "tipover/widgets/joint_torque_table.hpp"

#include <QBrush>
#include <QHeaderView>

#include "tipover/app/joint_torques.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {

QTableWidgetItem* readOnlyItem(Qt::Alignment alignment) {
  auto* item = new QTableWidgetItem;
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  item->setTextAlignment(alignment | Qt::AlignVCenter);
  return item;
}

}  // namespace

JointTorqueTable::JointTorqueTable(StudioDocument* document, QWidget* parent)
    : QTableWidget(parent), document_(document) {
  setColumnCount(ColumnCount);
  setHorizontalHeaderLabels({tr("joint"), tr("τ"), tr("effort limit"), tr("|τ| / limit")});
  horizontalHeaderItem(TorqueColumn)
      ->setToolTip(tr("The joint's torque (N·m) or force (N) along its axis: gravity, inertia, "
                      "payload and tool wrench, mimic joints' loads included (Eq. 28)."));
  horizontalHeaderItem(LimitColumn)->setToolTip(tr("The URDF's effort limit of the joint."));
  horizontalHeaderItem(RatioColumn)
      ->setToolTip(tr("|τ| over the effort limit: above 100 % the joint cannot hold the load."));
  horizontalHeader()->setSectionResizeMode(JointColumn, QHeaderView::Stretch);
  for (int c = TorqueColumn; c < ColumnCount; ++c)
    horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  verticalHeader()->setVisible(false);
  verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionMode(QAbstractItemView::NoSelection);
  setTextElideMode(Qt::ElideMiddle);
  connect(document_, &StudioDocument::robotChanged, this, &JointTorqueTable::rebuild);
  connect(document_, &StudioDocument::evaluated, this, &JointTorqueTable::showReport);
  rebuild();
}

double JointTorqueTable::torqueShown(int joint) const {
  return item(joint, TorqueColumn)->data(Qt::UserRole).toDouble();
}

void JointTorqueTable::rebuild() {
  const int joints = document_->hasRobot() ? document_->model().jointCount() : 0;
  setRowCount(joints);
  for (int r = 0; r < joints; ++r) {
    setItem(r, JointColumn, readOnlyItem(Qt::AlignLeft));
    for (int c = TorqueColumn; c < ColumnCount; ++c) setItem(r, c, readOnlyItem(Qt::AlignRight));
  }
  showReport();
}

void JointTorqueTable::showReport() {
  if (!document_->hasRobot()) return;
  const std::vector<JointTorqueRow> rows = jointTorqueRows(document_->model(), document_->report());
  if (static_cast<int>(rows.size()) != rowCount()) return;  // evaluated before the rebuild
  for (int r = 0; r < rowCount(); ++r) {
    const JointTorqueRow& row = rows[static_cast<std::size_t>(r)];
    const QString name = QString::fromStdString(row.joint);
    item(r, JointColumn)->setText(name);
    item(r, JointColumn)->setToolTip(name);
    item(r, TorqueColumn)->setText(QString::fromStdString(row.torqueText));
    item(r, TorqueColumn)->setData(Qt::UserRole, row.torque);
    item(r, LimitColumn)->setText(QString::fromStdString(row.limitText));
    item(r, RatioColumn)->setText(QString::fromStdString(row.ratioText));
    const QVariant colour = row.overLimit ? QVariant(QBrush(Qt::red)) : QVariant();
    for (int c = 0; c < ColumnCount; ++c) item(r, c)->setData(Qt::ForegroundRole, colour);
  }
}

}  // namespace tipover::studio
