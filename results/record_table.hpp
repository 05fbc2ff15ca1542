// A CSV record read back as a table (sweep.csv, sensitivity.csv, morris.csv, trajectory.csv,
// steps.csv, fit.csv, a calibration's trace.csv): its header and rows, each cell found by its
// column's name, with RecordError naming the file, the line and the column of a damaged cell.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace gaitopt::results {

// The cells of one line of a gaitopt CSV record (no quoting; a trailing comma ends an empty cell).
std::vector<std::string> SplitCells(const std::string& line);

class RecordTable {
 public:
  // Reads the file: the header line, then one row per non-empty line, each with the header's
  // number of cells (gaitopt writes no quoting). RecordError naming the file when it is
  // missing, empty, or a row has another number of cells.
  explicit RecordTable(const std::filesystem::path& path);

  const std::string& Path() const { return path_; }
  size_t Rows() const { return rows_.size(); }
  bool Has(const std::string& column) const;
  // The index of a column; RecordError naming the file and the column when there is none.
  size_t Column(const std::string& column) const;
  // A cell as written.
  const std::string& Text(size_t row, size_t column) const { return rows_[row][column]; }
  // A cell as a number: NaN when empty; RecordError naming the file, the line and the column
  // when it is not a number.
  double Number(size_t row, size_t column) const;
  // Every row's cell of the column as a number (Number).
  std::vector<double> Numbers(const std::string& column) const;

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<size_t> lines_;  // the file's line number of each row
};

}  // namespace gaitopt::results
