#include "tipover/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace tipover {

std::string shortestNumber(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return {buffer, result.ptr};
}

void appendRowColumns(std::vector<CsvColumn>& columns, const std::string& prefix,
                      const Eigen::MatrixXd& rows) {
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    CsvColumn column{prefix + std::to_string(i + 1), {}, {}};
    column.numbers.assign(rows.row(i).begin(), rows.row(i).end());
    columns.push_back(std::move(column));
  }
}

std::string csvText(const std::vector<CsvColumn>& columns) {
  const auto rowsOf = [](const CsvColumn& c) {
    return c.text.empty() ? c.numbers.size() : c.text.size();
  };
  const std::size_t rows = columns.empty() ? 0 : rowsOf(columns.front());
  std::string csv;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (rowsOf(columns[c]) != rows)
      throw std::invalid_argument("CSV column " + columns[c].name + " has another row count");
    if (c > 0) csv += ',';
    csv += columns[c].name;
  }
  csv += '\n';
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) csv += ',';
      const CsvColumn& column = columns[c];
      if (!column.text.empty())
        csv += column.text[r];
      else if (!std::isnan(column.numbers[r]))
        csv += shortestNumber(column.numbers[r]);
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace tipover
