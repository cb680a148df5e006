#include "validation/reference_data.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"

namespace parallax {

std::vector<double> Table::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] != name) continue;
    std::vector<double> out;
    for (const auto& row : rows) out.push_back(row.at(c));
    return out;
  }
  throw std::out_of_range("no column '" + name + "'");
}

std::filesystem::path reference_dir() {
  return std::filesystem::path(PARALLAX_SOURCE_DIR) / "validation" / "reference";
}

Table read_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read reference data");
  Table t;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();  // an empty last value (getline drops it)
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())  // a short row would fail in Table::column
      throw InputError(file.string() + ":" + std::to_string(number) + ": " +
                       std::to_string(cells.size()) + " values, the header has " +
                       std::to_string(t.columns.size()) + " columns");
    std::vector<double> row;
    for (const auto& c : cells) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      row.push_back(end == c.c_str() ? NAN : v);  // text columns read as NaN
    }
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace parallax
