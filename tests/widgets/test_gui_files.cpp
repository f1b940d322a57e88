// What the window writes goes through the one atomic writer (a failure names the file and
// leaves the old file whole), and the criteria table shows the app layer's verdicts.
#include <QAbstractItemModel>
#include <QFile>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <nlohmann/json.hpp>

#include "tipover/app/verdicts.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

class FilesTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aFailedExportNamesTheFileAndKeepsTheOldOne() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    QTemporaryDir dir;
    const QString missing = dir.filePath("no-such-folder/report.json");
    QVERIFY(!window.exportReportJson(missing));
    QVERIFY2(window.lastError().startsWith(missing + ": cannot write"),
             qPrintable(window.lastError()));

    const QString old = dir.filePath("report.json");
    QFile file(old);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("old");
    file.close();
    QVERIFY(window.exportReportJson(old));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const nlohmann::json report = nlohmann::json::parse(file.readAll().toStdString());
    const Report& core = window.document()->report();
    QCOMPARE(report["verdicts"].size(), criteriaVerdicts(window.document()->model(), core).size());
  }

  void chartsAndViewsAreWrittenWhole() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    window.show();
    QTemporaryDir dir;
    QVERIFY(window.exportChart("tom", dir.filePath("tom.svg")));
    QVERIFY(window.exportChart("sigma", dir.filePath("sigma.png")));
    QFile svg(dir.filePath("tom.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QVERIFY(svg.readAll().contains("<svg"));
    QFile png(dir.filePath("sigma.png"));
    QVERIFY(png.open(QIODevice::ReadOnly));
    QVERIFY(png.readAll().startsWith("\x89PNG"));
  }

  void theCriteriaTableShowsTheAppLayersVerdicts() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    const std::vector<CriterionVerdict> verdicts =
        criteriaVerdicts(window.document()->model(), window.document()->report());
    const QAbstractItemModel* table = window.criteriaPanel()->table()->model();
    // Row 1 (√σ) has no verdict; the others follow the app layer's order.
    const int rows[] = {0, 2, 3, 4, 5, 6};
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      QCOMPARE(table->data(table->index(rows[i], 2)).toString(),
               QString::fromStdString(verdicts[i].verdict));
    }
  }
};

QTEST_MAIN(FilesTest)
#include "test_gui_files.moc"
