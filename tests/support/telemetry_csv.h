#pragma once
// Reads a telemetry.csv that build/bin/match writes: the header's column names and every row's
// values, for tests that check signals over a run.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace adultsim::test {

struct TelemetryCsv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;

  /// Index of the column `name`; throws when there is none, naming it.
  std::size_t column(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::runtime_error("telemetry has no column " + name);
    return static_cast<std::size_t>(it - names.begin());
  }

  static TelemetryCsv read(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    TelemetryCsv csv;
    std::string line;
    std::getline(in, line);
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) csv.names.push_back(name);
    while (std::getline(in, line)) {
      std::stringstream cells(line);
      auto& row = csv.rows.emplace_back();
      for (std::string value; std::getline(cells, value, ',');) row.push_back(std::stod(value));
    }
    return csv;
  }
};

}  // namespace adultsim::test
