// The report's pages: the drawings on the first (report_views.cpp, report_charts.cpp), the
// tables after them as a QTextDocument laid out page by page.
#include "tipover/picture/report_pdf.hpp"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>
#include <stdexcept>

#include "heat_map_internal.hpp"
#include "report_internal.hpp"

namespace tipover {
namespace {

constexpr double kMargin = 36.0;  // pt, on every side

QString html(const std::string& text) { return QString::fromStdString(text).toHtmlEscaped(); }

QString tableHtml(const ReportTable& table) {
  QString text = "<h3>" + html(table.title) + "</h3>";
  text += "<table border='1' cellspacing='0' cellpadding='2' width='100%'><tr>";
  for (const std::string& cell : table.header)
    text += "<th align='left' bgcolor='#e8e8e8'>" + html(cell) + "</th>";
  text += "</tr>";
  for (const std::vector<std::string>& row : table.rows) {
    text += "<tr>";
    for (const std::string& cell : row) text += "<td>" + html(cell) + "</td>";
    text += "</tr>";
  }
  return text + "</table>";
}

QString tablesHtml(const ReportContent& content) {
  QString text;
  for (const ReportTable& table : content.tables) text += tableHtml(table);
  return text;
}

// The title, the facts and the drawings.
void drawFirstPage(QPainter& painter, const QRectF& page, const ReportInput& input) {
  const ReportContent& content = input.content;
  painter.setPen(Qt::black);
  painter.setFont(QFont("DejaVu Sans", 15, QFont::Bold));
  QRectF line(page.left(), page.top(), page.width(), 22);
  painter.drawText(line, Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(content.title));
  painter.setFont(QFont("DejaVu Sans", 8));
  line.translate(0, 22);
  for (const std::string& fact : content.facts) {
    painter.drawText(line, Qt::AlignLeft | Qt::AlignTop, QString::fromStdString(fact));
    line.translate(0, 11);
  }
  painter.setFont(QFont("DejaVu Sans", 8, QFont::Bold));
  painter.drawText(line, Qt::AlignLeft | Qt::AlignTop, QString::fromStdString(content.headline));
  const double top = line.top() + 16;
  const double viewHeight = page.height() * 0.40;
  const double viewWidth = page.width() * 0.62;
  const QRectF view(page.left(), top, viewWidth, viewHeight);
  const QRectF polygon(view.right() + 6, top, page.width() - viewWidth - 6, viewHeight);
  const QRectF bars(page.left(), view.bottom() + 8, page.width(), page.height() * 0.17);
  const QRectF history(page.left(), bars.bottom() + 8, page.width(),
                       page.bottom() - bars.bottom() - 8);
  picture::drawRobotView(painter, view, input);
  picture::drawPolygonView(painter, polygon, input);
  picture::drawTomBars(painter, bars, input);
  picture::drawHistory(painter, history, input);
}

// The tables from the second page on, as many pages as they take.
void drawTables(QPdfWriter& writer, QPainter& painter, const QRectF& page,
                const ReportContent& content) {
  QTextDocument document;
  document.documentLayout()->setPaintDevice(&writer);
  document.setDefaultFont(QFont("DejaVu Sans", 8));
  document.setDocumentMargin(0);
  document.setPageSize(page.size());
  document.setHtml(tablesHtml(content));
  const int pages = document.pageCount();
  for (int k = 0; k < pages; ++k) {
    if (!writer.newPage()) throw std::runtime_error("cannot start a page of the PDF");
    painter.save();
    painter.translate(page.left(), page.top() - k * page.height());
    document.drawContents(&painter, QRectF(0, k * page.height(), page.width(), page.height()));
    painter.restore();
  }
}

}  // namespace

std::string reportPdf(const ReportInput& input) {
  picture::ensureGuiApplication();
  QBuffer bytes;
  bytes.open(QIODevice::WriteOnly);
  {
    QPdfWriter writer(&bytes);
    writer.setResolution(72);  // one unit per point
    writer.setTitle(QString::fromStdString(input.content.title));
    writer.setCreator("Tipover Studio");
    const QPageSize size(input.page == ReportPage::Letter ? QPageSize::Letter : QPageSize::A4);
    writer.setPageLayout(QPageLayout(size, QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
    const QSizeF points = size.size(QPageSize::Point);
    const QRectF page(kMargin, kMargin, points.width() - 2 * kMargin,
                      points.height() - 2 * kMargin);
    QPainter painter;
    if (!painter.begin(&writer)) throw std::runtime_error("cannot start the PDF");
    painter.setRenderHint(QPainter::Antialiasing);
    drawFirstPage(painter, page, input);
    drawTables(writer, painter, page, input.content);
    if (!painter.end()) throw std::runtime_error("cannot finish the PDF");
  }
  return bytes.data().toStdString();
}

}  // namespace tipover
