// MainWindow's exports: the played scenario and the σ history as CSV, the report as JSON or
// PDF, the charts as PNG (at a chosen size and resolution) or SVG, the 3D view and the window
// as PNG, each written through the one atomic writer (saveFile). The dialogs open on a file
// name made of the robot, the export and the time, in the folder of the last export (else the
// user's documents), never in the model's folder.
#include <QBuffer>
#include <QChartView>
#include <QCoreApplication>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QMap>
#include <QPainter>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSvgGenerator>
#include <stdexcept>

#include "tipover/app/verdicts.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/sigma_history.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {
namespace {

constexpr double kMetresPerInch = 0.0254;
constexpr int kScreenDpi = 96;
const char* const kFolderKey = "exports/folder";

// Asks for a PNG's size and resolution, starting from the last ones chosen (else twice the
// widget's size at 192 DPI); nothing when cancelled.
std::optional<ImageSize> askImageSize(QWidget* parent, const QSize& widgetSize) {
  QSettings settings;
  QDialog dialog(parent);
  dialog.setWindowTitle(QObject::tr("PNG size"));
  auto* form = new QFormLayout(&dialog);
  const auto spin = [&](const char* key, int value, int high, const QString& suffix) {
    auto* box = new QSpinBox(&dialog);
    box->setRange(16, high);
    box->setValue(settings.value(key, value).toInt());
    box->setSuffix(suffix);
    return box;
  };
  QSpinBox* width = spin("exports/pngWidth", widgetSize.width() * 2, 20000, QObject::tr(" px"));
  QSpinBox* height = spin("exports/pngHeight", widgetSize.height() * 2, 20000, QObject::tr(" px"));
  QSpinBox* dpi = spin("exports/pngDpi", 2 * kScreenDpi, 2400, QObject::tr(" DPI"));
  form->addRow(QObject::tr("Width"), width);
  form->addRow(QObject::tr("Height"), height);
  form->addRow(QObject::tr("Resolution"), dpi);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  settings.setValue("exports/pngWidth", width->value());
  settings.setValue("exports/pngHeight", height->value());
  settings.setValue("exports/pngDpi", dpi->value());
  return ImageSize{{width->value(), height->value()}, dpi->value()};
}

void setDpi(QImage& image, int dpi) {
  const int dotsPerMetre = static_cast<int>(std::lround(dpi / kMetresPerInch));
  image.setDotsPerMeterX(dotsPerMetre);
  image.setDotsPerMeterY(dotsPerMetre);
}

// The chart laid out at size / (dpi / 96) points and drawn into `size.pixels`: text and lines
// keep their size in print at that resolution.
QImage chartImage(QChartView* view, const ImageSize& size) {
  const double scale = static_cast<double>(size.dpi) / kScreenDpi;
  const QSize shown = view->size();
  const QSize layout(static_cast<int>(std::lround(size.pixels.width() / scale)),
                     static_cast<int>(std::lround(size.pixels.height() / scale)));
  view->resize(layout);
  QImage image(size.pixels, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  view->render(&painter, QRectF(QPointF(0, 0), QSizeF(size.pixels)), view->rect());
  painter.end();
  view->resize(shown);
  setDpi(image, size.dpi);
  return image;
}

}  // namespace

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

bool MainWindow::exportReportPdf(const QString& path, ReportPage page) {
  if (!document_->hasRobot()) return false;
  const Playback* playback = document_->playback();
  ReportSource source;
  source.state = playback ? tr("%1 at t = %2 s of %3 s")
                                .arg(playback->source.title())
                                .arg(playback->time(), 0, 'f', 3)
                                .arg(playback->duration(), 0, 'f', 3)
                                .toStdString()
                          : tr("the state edited in Tipover Studio").toStdString();
  source.version = QCoreApplication::applicationVersion().toStdString();
  source.date = QDateTime::currentDateTimeUtc().toString("yyyy-MM-dd HH:mm 'UTC'").toStdString();
  const ReportContent content = reportContent(document_->robot(), document_->parameters(),
                                              document_->state(), document_->report(), source);
  const ReportInput input{document_->robot(),
                          document_->parameters(),
                          document_->state(),
                          document_->workspace(),
                          content,
                          playback ? &playback->simulation.history : nullptr,
                          playback ? playback->time() : 0.0,
                          page};
  try {
    return saveFile(path, QByteArray::fromStdString(reportPdf(input)));
  } catch (const std::runtime_error& error) {
    fail(tr("Cannot export"), tr("%1: %2").arg(path, error.what()), false);
    return false;
  }
}

bool MainWindow::exportChart(const QString& which, const QString& path, const ImageSize& size) {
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
  if (size.pixels.isEmpty()) return savePng(view->grab().toImage(), path);
  return savePng(chartImage(view, size), path);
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

// The view drawn afresh by the renderer at the chosen size, or as shown.
bool MainWindow::exportView(const QString& path, const ImageSize& size) {
  if (size.pixels.isEmpty()) return savePng(robotView_->renderImage(), path);
  QImage image = robotView_->renderImage(size.pixels);
  setDpi(image, size.dpi);
  return savePng(image, path);
}

bool MainWindow::saveScreenshot(const QString& path) {
  tomBars_->refreshNow();
  sigmaHistory_->refreshNow();
  // The charts lay their legends out on a posted event: let them, or a legend whose series
  // were just renamed (a teaching preset's two runs) is grabbed half laid out.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  return savePng(grab().toImage(), path);
}

QString MainWindow::defaultExportPath(const QString& what, const QString& extension) const {
  const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  const QString folder = QSettings().value(kFolderKey, documents).toString();
  const QString robot =
      document_->hasRobot() ? QString::fromStdString(document_->model().name()) : "tipover";
  const QString time = QDateTime::currentDateTime().toString("yyyy-MM-dd_HHmm");
  return QDir(folder).filePath(QString("%1_%2_%3.%4").arg(robot, what, time, extension));
}

bool MainWindow::exportTo(const QString& what, const QString& path, const QString& filter) {
  const bool png = path.endsWith(".png", Qt::CaseInsensitive);
  const bool chart = what == "tom" || what == "sigma";
  std::optional<ImageSize> size = ImageSize{};
  if (png && (chart || what == "view")) {
    QWidget* shown = what == "view"  ? static_cast<QWidget*>(robotView_)
                     : what == "tom" ? static_cast<QWidget*>(tomBars_->chartView())
                                     : static_cast<QWidget*>(sigmaHistory_->chartView());
    size = askImageSize(this, shown->size());
    if (!size) return false;
  }
  if (what == "view") return exportView(path, *size);
  if (what == "csv") return exportHistoryCsv(path);
  if (what == "scenario") return exportScenarioCsv(path);
  if (what == "report") return exportReportJson(path);
  if (what == "pdf")
    return exportReportPdf(path, filter.contains("Letter") ? ReportPage::Letter : ReportPage::A4);
  return exportChart(what, path, *size);
}

void MainWindow::exportWithDialog(const QString& what) {
  const QString image = tr("PNG image (*.png);;SVG drawing (*.svg)");
  const QMap<QString, QString> filters{{"view", tr("PNG image (*.png)")},
                                       {"tom", image},
                                       {"sigma", image},
                                       {"csv", tr("CSV (*.csv)")},
                                       {"scenario", tr("CSV (*.csv)")},
                                       {"report", tr("JSON (*.json)")},
                                       {"pdf", tr("PDF, A4 (*.pdf);;PDF, US Letter (*.pdf)")}};
  const QString filter = filters.value(what);
  const QString extension = filter.section("(*.", 1, 1).section(')', 0, 0);
  const QMap<QString, QString> names{{"csv", "sigma"}, {"pdf", "report"}};
  QString selected;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export"), defaultExportPath(names.value(what, what), extension), filter, &selected);
  if (path.isEmpty() || !exportTo(what, path, selected)) return;
  QSettings().setValue(kFolderKey, QFileInfo(path).absolutePath());
  statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
}

}  // namespace tipover::studio
