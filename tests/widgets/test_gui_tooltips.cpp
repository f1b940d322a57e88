// Hovering a number gives its definition and the paper's equation: every cell of the axes,
// criteria and avoidance tables, the avoidance panel's action and the margins panel's
// sentences carry the tooltip the definitions table (tipover/app/definitions.hpp) writes for
// their term, so no panel keeps a definition of its own.
#include <QLabel>
#include <QStandardPaths>
#include <QTableView>
#include <QTest>
#include <algorithm>

#include "tipover/app/definitions.hpp"
#include "tipover/app/margin_words.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/margins_panel.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/result_views.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

// Every definition's text, to tell a tooltip that came from the table from any other.
QStringList allDefinitions() {
  QStringList texts;
  for (int k = 0; k < static_cast<int>(Term::Count); ++k)
    texts << QString::fromStdString(definitionText(static_cast<Term>(k)));
  return texts;
}

bool startsWithADefinition(const QString& tip) {
  static const QStringList definitions = allDefinitions();
  return std::any_of(definitions.begin(), definitions.end(),
                     [&](const QString& d) { return tip.startsWith(d); });
}

}  // namespace

class TooltipTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void everyNumberOfTheTablesHasItsDefinition() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    const QAbstractItemModel* axes = window.tomBars()->table()->model();
    const QAbstractItemModel* criteria = window.criteriaPanel()->table()->model();
    const QAbstractItemModel* suggestion = window.avoidancePanel()->table()->model();
    for (const QAbstractItemModel* model : {axes, criteria, suggestion}) {
      QVERIFY(model->rowCount() > 0);
      for (int row = 0; row < model->rowCount(); ++row) {
        for (int column = 0; column < model->columnCount(); ++column) {
          if (model == axes && window.tomBars()->table()->isColumnHidden(column)) continue;
          const QString tip = model->index(row, column).data(Qt::ToolTipRole).toString();
          QVERIFY2(startsWithADefinition(tip),
                   qPrintable(QString("%1, %2: %3").arg(row).arg(column).arg(tip)));
        }
      }
    }
    // The TOM column cites the TOM's equations, the σ row Eq. 35, a joint-rate row Eq. 36.
    QVERIFY(axes->index(0, AxesModel::Tom).data(Qt::ToolTipRole).toString().contains("Eqs. 30–31"));
    QVERIFY(suggestion->index(0, 1).data(Qt::ToolTipRole).toString().contains("Eq. 35"));
    QVERIFY(suggestion->index(3, 1).data(Qt::ToolTipRole).toString().contains("Eq. 36"));
  }

  void theAvoidanceActionAndEveryMarginSentenceHaveTheirDefinition() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    QCOMPARE(window.avoidancePanel()->actionLabel()->toolTip(),
             QString::fromStdString(definitionText(Term::AvoidanceAction)));
    auto* margins = window.findChild<MarginsPanel*>();
    QVERIFY(margins);
    int sentences = 0;
    for (const QLabel* label : margins->findChildren<QLabel*>()) {
      if (label->text().isEmpty() || label->toolTip().isEmpty()) continue;
      QVERIFY2(startsWithADefinition(label->toolTip()), qPrintable(label->text()));
      ++sentences;
    }
    // The headline and the quantity and text of each sentence.
    QCOMPARE(sentences, 1 + 2 * kMarginSentenceCount);
    const QString payload = QString::fromStdString(definitionText(Term::MarginPayload));
    const auto labels = margins->findChildren<QLabel*>();
    QVERIFY(std::any_of(labels.begin(), labels.end(), [&](const QLabel* label) {
      return label->text() == "Payload" && label->toolTip() == payload;
    }));
  }
};

QTEST_MAIN(TooltipTest)
#include "test_gui_tooltips.moc"
