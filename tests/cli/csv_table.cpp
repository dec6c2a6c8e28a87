#include "csv_table.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
  return out;
}

} // namespace

std::vector<double> CsvTable::numbers(const std::string& column) const {
  std::vector<double> out;
  for (const std::string& cell : cells.at(column)) out.push_back(std::stod(cell));
  return out;
}

CsvTable read_csv_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  CsvTable table;
  std::string line;
  std::getline(in, line);
  table.header = split(line);
  for (const std::string& name : table.header) table.cells[name];
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    const std::vector<std::string> cells = split(line);
    if (cells.size() != table.header.size()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(row) + ": " + std::to_string(cells.size()) +
                               " cells, the header has " + std::to_string(table.header.size()));
    }
    for (std::size_t k = 0; k < cells.size(); ++k) table.cells[table.header[k]].push_back(cells[k]);
  }
  return table;
}
