// The one CSV writer: named columns in, comma-separated text out (a header line of the names,
// then one line per row, each ending in '\n'). Numbers are written in the shortest form that
// reads back to the same double; a NaN is written as an empty field.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tipover {

struct CsvColumn {
  std::string name;
  std::vector<double> numbers;    // a column of numbers, or
  std::vector<std::string> text;  // a column of words (written as they are)
};

// Columns left to right; every column holds the same number of rows (std::invalid_argument
// otherwise).
[[nodiscard]] std::string csvText(const std::vector<CsvColumn>& columns);

// One column per row of `rows` (a quantity × samples matrix), named prefix1 … prefixN.
void appendRowColumns(std::vector<CsvColumn>& columns, const std::string& prefix,
                      const Eigen::MatrixXd& rows);

// A number as CSV and the JSON writer print it: the shortest text that reads back exactly.
[[nodiscard]] std::string shortestNumber(double value);

}  // namespace tipover
