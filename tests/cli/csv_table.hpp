#pragma once
// A CSV file the CLI wrote, read back by column (comma-separated, one header line, no quoting: the
// CLI's tables have none).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

struct CsvTable {
  std::vector<std::string> header;
  std::map<std::string, std::vector<std::string>> cells; // by column name, in row order

  // The column as numbers; throws std::out_of_range for a column the file does not have.
  std::vector<double> numbers(const std::string& column) const;
  std::size_t rows() const { return cells.empty() ? 0 : cells.begin()->second.size(); }
};

// Throws std::runtime_error naming the file when it cannot be read or a row has the wrong length.
CsvTable read_csv_table(const std::filesystem::path& file);
