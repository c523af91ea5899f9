#include "telecosim/master/csv_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "telecosim/master/names.hpp"

namespace telecosim::master {

std::size_t CsvTable::index(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name || names[i] + " [" + units[i] + "]" == name) return i;
  }
  throw std::invalid_argument("no column '" + name + "'" + did_you_mean(name, names));
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  CsvTable table;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream cells(line);
    std::string cell;
    if (table.names.empty()) {
      while (std::getline(cells, cell, ',')) {
        cell.erase(0, cell.find_first_not_of(' '));
        std::string unit;
        if (const std::size_t open = cell.rfind(" [");
            open != std::string::npos && cell.back() == ']') {
          unit = cell.substr(open + 2, cell.size() - open - 3);
          cell = cell.substr(0, open);
        }
        table.names.push_back(cell);
        table.units.push_back(unit);
      }
      table.columns.resize(table.names.size());
      continue;
    }
    std::size_t k = 0;
    while (std::getline(cells, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || (*end != '\0' && *end != ' ')) {
        throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": column '" +
                                 (k < table.names.size() ? table.names[k] : std::to_string(k + 1)) +
                                 "': '" + cell + "' is not a number");
      }
      if (k >= table.columns.size()) {
        throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": more than the " +
                                 std::to_string(table.columns.size()) + " values of the header");
      }
      table.columns[k++].push_back(v);
    }
    if (k != table.columns.size()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": expected " +
                               std::to_string(table.columns.size()) + " values");
    }
    table.lines.push_back(number);
  }
  if (table.names.empty()) throw std::runtime_error(file.string() + ": empty file");
  return table;
}

}  // namespace telecosim::master
