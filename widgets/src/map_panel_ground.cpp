// The Map panel's workspace map on the ground of the 3D view.
#include <QCheckBox>
#include <QLabel>
#include <cmath>
#include <limits>

#include "tipover/widgets/map_panel.hpp"
#include "tipover/widgets/map_runner.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {
constexpr float kGroundMapAlpha = 0.85f;
}

void MapPanel::computeWorkspaceMap(double height, double payloadMass, int count) {
  if (!document_->hasRobot()) return;
  const Model& model = document_->model();
  try {
    workspaceSpec_ =
        workspaceMapSpec(model, document_->parameters(), model.name(), document_->state(), height,
                         payloadMass, 1.0, count, "Map panel, workspace map");
  } catch (const std::exception& error) {
    workspaceSpec_.reset();
    groundStatus_->setText(QString::fromStdString(error.what()));
    return;
  }
  workspaceTomMax_.assign(static_cast<std::size_t>(cellCount(workspaceSpec_->sweep)),
                          std::numeric_limits<double>::quiet_NaN());
  groundStatus_->setText(tr("Computing %1 tool positions…").arg(workspaceTomMax_.size()));
  workspaceRunner_->start(model, document_->parameters(), workspaceSpec_->sweep);
}

bool MapPanel::isComputingWorkspace() const { return workspaceRunner_->isRunning(); }

void MapPanel::onWorkspaceBlock(const SweepResult& block) {
  for (long k = 0; k < block.count; ++k)
    workspaceTomMax_[static_cast<std::size_t>(block.first + k)] =
        block.tomMax[static_cast<std::size_t>(k)];
  showWorkspace();
}

// The cells reached so far on the ground, coloured as the map's picture colours them.
void MapPanel::showWorkspace() {
  SceneOptions options = document_->sceneOptions();
  options.groundMap.reset();
  if (groundShown_->isChecked() && workspaceSpec_ && document_->hasRobot()) {
    const std::vector<double>& xs = workspaceSpec_->sweep.axes[0].values;
    const std::vector<double>& ys = workspaceSpec_->sweep.axes[1].values;
    HeatMap scale;
    scale.values = workspaceTomMax_;
    auto map = std::make_shared<GroundMap>();
    map->cellSize = Eigen::Vector2d(xs[1] - xs[0], ys[1] - ys[0]);
    const Vec3 originR = document_->model().originR();
    for (std::size_t k = 0; k < workspaceTomMax_.size(); ++k) {
      const double v = workspaceTomMax_[k];
      if (!std::isfinite(v)) continue;
      const HeatMapColour c = heatMapColour(scale, v);
      map->centres.emplace_back(originR.x() + xs[k % xs.size()], originR.y() + ys[k / xs.size()]);
      map->colors.emplace_back(c.red / 255.0f, c.green / 255.0f, c.blue / 255.0f, kGroundMapAlpha);
    }
    options.groundMap = std::move(map);
  }
  document_->setSceneOptions(options);
}

}  // namespace tipover::studio
