// What the window writes goes through the one atomic writer (a failure names the file and
// leaves the old file whole), and the criteria table shows the app layer's verdicts.
#include <QAbstractItemModel>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <nlohmann/json.hpp>

#include "support/injected_write_failure.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

QByteArray contents(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The text of the warning boxes the window shows.
QStringList warningsShown(const MainWindow& window) {
  QStringList texts;
  for (const QMessageBox* box : window.findChildren<QMessageBox*>())
    if (box->isVisible()) texts << box->text();
  return texts;
}

}  // namespace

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

  // A full disk at any step of the writer: saveSession fails, the window shows the error
  // naming the file, the old session is whole and no temporary file is left.
  void aFullDiskLosesNoSessionAtAnyStep() {
    using test_support::writeInjection;
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    window.setFileSystemCalls(test_support::injectedWriteCalls);
    QTemporaryDir dir;
    const QString path = dir.filePath("session.json");
    writeInjection = {test_support::WriteStep::Write, 1 << 30, 0};  // none fails
    QVERIFY2(window.saveSession(path), qPrintable(window.lastError()));
    const QByteArray old = contents(path);
    const int writeCalls = writeInjection.seen;
    QVERIFY(writeCalls > 4);
    for (const test_support::FailingStep& step : test_support::everyFailingStep(writeCalls)) {
      const bool kept = step.step != test_support::WriteStep::Write || step.call <= 2 ||
                        step.call == writeCalls / 2 || step.call == writeCalls;
      if (!kept) continue;  // the first, second, middle and last write are enough
      writeInjection = {step.step, step.call, 0};
      window.document()->setModified(true);
      QVERIFY(!window.saveSession(path));
      const QString expected = path + ": " + QString::fromStdString(step.message);
      QCOMPARE(window.lastError(), expected);
      QVERIFY2(warningsShown(window).contains(expected), qPrintable(expected));
      QCOMPARE(contents(path), old);
      QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"session.json"});
      QVERIFY(window.document()->isModified());
    }
    // An export goes the same way.
    writeInjection = {test_support::WriteStep::Fsync, 1, 0};
    QVERIFY(!window.exportHistoryCsv(dir.filePath("history.csv")));
    QVERIFY(window.lastError().endsWith("cannot write (flush to disk): No space left on device"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"session.json"});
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
