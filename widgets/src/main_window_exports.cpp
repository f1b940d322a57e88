// MainWindow's exports: the played scenario and the σ history as CSV, the report as JSON,
// the charts as PNG or SVG, the 3D view and the window as PNG, each written through the one
// atomic writer (saveFile).
#include <QBuffer>
#include <QChartView>
#include <QFileDialog>
#include <QMap>
#include <QPainter>
#include <QStatusBar>
#include <QSvgGenerator>

#include "tipover/app/verdicts.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/sigma_history.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

bool MainWindow::exportScenarioCsv(const QString& path) {
  const Playback* playback = document_->playback();
  if (!playback) {
    fail(tr("Cannot export"),
         tr("No scenario is playing: run a paper case or open a scenario file first."), false);
    return false;
  }
  return saveFile(path, QByteArray::fromStdString(
                            simulationCsv(document_->model(), playback->simulation.history)));
}

bool MainWindow::exportHistoryCsv(const QString& path) {
  return saveFile(path, sigmaHistory_->csv().toUtf8());
}

bool MainWindow::exportReportJson(const QString& path) {
  if (!document_->hasRobot()) return false;
  const Report& report = document_->report();
  return saveFile(
      path, QByteArray::fromStdString(reportJson(document_->model(), report,
                                                 criteriaVerdicts(document_->model(), report))));
}

bool MainWindow::exportChart(const QString& which, const QString& path) {
  QChartView* view = which == "tom" ? tomBars_->chartView() : sigmaHistory_->chartView();
  if (which == "tom")
    tomBars_->refreshNow();
  else
    sigmaHistory_->refreshNow();
  QBuffer image;
  image.open(QIODevice::WriteOnly);
  if (path.endsWith(".svg", Qt::CaseInsensitive)) {
    QSvgGenerator generator;
    generator.setOutputDevice(&image);
    generator.setSize(view->size());
    generator.setViewBox(view->rect());
    generator.setTitle(which == "tom" ? tr("Tip-over moment per axis") : tr("σ history"));
    QPainter painter(&generator);
    view->render(&painter);
    if (!painter.end()) return false;
    return saveFile(path, image.data());
  }
  return savePng(view->grab().toImage(), path);
}

bool MainWindow::savePng(const QImage& picture, const QString& path) {
  QBuffer image;
  image.open(QIODevice::WriteOnly);
  if (!picture.save(&image, "PNG")) {
    fail(tr("Cannot export"), tr("%1: cannot encode the image").arg(path), false);
    return false;
  }
  return saveFile(path, image.data());
}

bool MainWindow::exportView(const QString& path) {
  return savePng(robotView_->renderImage(), path);
}

bool MainWindow::saveScreenshot(const QString& path) {
  tomBars_->refreshNow();
  sigmaHistory_->refreshNow();
  return savePng(grab().toImage(), path);
}

void MainWindow::exportWithDialog(const QString& what) {
  const QMap<QString, QString> filters{{"view", tr("PNG image (*.png)")},
                                       {"tom", tr("PNG image (*.png);;SVG drawing (*.svg)")},
                                       {"sigma", tr("PNG image (*.png);;SVG drawing (*.svg)")},
                                       {"csv", tr("CSV (*.csv)")},
                                       {"scenario", tr("CSV (*.csv)")},
                                       {"report", tr("JSON (*.json)")}};
  QString selected;
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export"), {}, filters.value(what), &selected);
  if (path.isEmpty()) return;
  bool ok = false;
  if (what == "view")
    ok = exportView(path);
  else if (what == "csv")
    ok = exportHistoryCsv(path);
  else if (what == "scenario")
    ok = exportScenarioCsv(path);
  else if (what == "report")
    ok = exportReportJson(path);
  else
    ok = exportChart(what, path);
  if (ok) statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
}

}  // namespace tipover::studio
