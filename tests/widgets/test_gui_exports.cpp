// The window's exports: a chart as PNG at a chosen size and resolution (the file's pixels and
// its DPI metadata read back), the default file name (robot, export, time) in the user's
// documents folder and the folder remembered, and File → Report…'s PDF, whose text pdftotext
// reads back with the document's TOM values and the robot's name.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

class ExportsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().remove("exports");
  }

  void aChartIsWrittenAtTheChosenSizeAndResolution() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    window.show();
    QTemporaryDir dir;
    const QString path = dir.filePath("sigma.png");
    QVERIFY(window.exportChart("sigma", path, ImageSize{QSize(1800, 600), 300}));
    const QImage image(path);
    QCOMPARE(image.size(), QSize(1800, 600));
    // PNG stores dots per metre, whole: 300 DPI is 11811 per metre.
    QCOMPARE(image.dotsPerMeterX(), static_cast<int>(std::lround(300 / 0.0254)));
    QCOMPARE(image.dotsPerMeterY(), image.dotsPerMeterX());
    // Something was drawn: not one colour.
    const QRgb corner = image.pixel(0, 0);
    bool drawn = false;
    for (int y = 0; y < image.height() && !drawn; y += 7)
      for (int x = 0; x < image.width() && !drawn; x += 7) drawn = image.pixel(x, y) != corner;
    QVERIFY(drawn);
  }

  void theDefaultNameIsTheRobotTheExportAndTheTimeInTheDocuments() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    const QString path = window.defaultExportPath("sigma", "png");
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    QCOMPARE(QFileInfo(path).absolutePath(), QDir(documents).absolutePath());
    QVERIFY2(QRegularExpression(R"(^paper-wmm_sigma_\d{4}-\d\d-\d\d_\d{4}\.png$)")
                 .match(QFileInfo(path).fileName())
                 .hasMatch(),
             qPrintable(path));
    const QString modelFolder = QString(TIPOVER_SOURCE_MODELS_DIR) + "/paper-wmm";
    QVERIFY(!path.startsWith(modelFolder));
    // The folder of the last export is offered next.
    QTemporaryDir dir;
    QSettings().setValue("exports/folder", dir.path());
    QCOMPARE(QFileInfo(window.defaultExportPath("tom", "svg")).absolutePath(), dir.path());
    QSettings().remove("exports");
  }

  void theReportPdfHoldsTheRobotAndItsTomValues() {
    if (QStandardPaths::findExecutable("pdftotext").isEmpty())
      QSKIP("pdftotext (poppler-utils) is not installed: scripts/setup.sh installs it");
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    QVERIFY2(window.exportReportPdf(pdf, ReportPage::Letter), qPrintable(window.lastError()));
    QProcess text;
    text.start("pdftotext", {pdf, "-"});
    QVERIFY(text.waitForFinished(20000));
    const QString out = QString::fromUtf8(text.readAllStandardOutput());
    QVERIFY2(out.contains("Tip-over report: paper-wmm"), qPrintable(out));
    for (double tom : window.document()->report().tom)
      QVERIFY2(out.contains(QString::number(tom, 'f', 2)), qPrintable(QString::number(tom)));
    QVERIFY(out.contains("the state edited in Tipover Studio"));
  }
};

QTEST_MAIN(ExportsTest)
#include "test_gui_exports.moc"
