#include "results/record_table.hpp"

#include <cmath>
#include <sstream>

#include "objective/parse.hpp"
#include "results/record_json.hpp"

namespace gaitopt::results {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

RecordTable::RecordTable(const std::filesystem::path& path) : path_(path.string()) {
  std::istringstream in(ReadRecordText(path));
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      header_ = SplitCells(line);
      if (header_.empty()) throw RecordError(path_ + ": the header line is empty");
      continue;
    }
    if (line.empty()) continue;
    auto cells = SplitCells(line);
    if (cells.size() != header_.size()) {
      throw RecordError(path_ + " line " + std::to_string(number) + " has " +
                        std::to_string(cells.size()) + " cells: expected " +
                        std::to_string(header_.size()) + " (the header's)");
    }
    rows_.push_back(std::move(cells));
    lines_.push_back(number);
  }
  if (number == 0) throw RecordError(path_ + " is empty: expected a header line");
}

bool RecordTable::Has(const std::string& column) const {
  for (const auto& name : header_)
    if (name == column) return true;
  return false;
}

size_t RecordTable::Column(const std::string& column) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return i;
  throw RecordError(path_ + ": the header has no column '" + column + "'");
}

double RecordTable::Number(size_t row, size_t column) const {
  const std::string& cell = rows_.at(row).at(column);
  if (cell.empty()) return std::nan("");
  const auto v = objective::ParseReal(cell);
  if (!v) {
    throw RecordError(path_ + " line " + std::to_string(lines_[row]) + ": " + header_[column] +
                      " '" + cell + "' is not a number");
  }
  return *v;
}

std::vector<double> RecordTable::Numbers(const std::string& column) const {
  const size_t c = Column(column);
  std::vector<double> out;
  out.reserve(rows_.size());
  for (size_t r = 0; r < rows_.size(); ++r) out.push_back(Number(r, c));
  return out;
}

}  // namespace gaitopt::results
