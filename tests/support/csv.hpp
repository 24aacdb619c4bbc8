// tests/support/csv.hpp — episodes.csv compared between runs apart from its
// times (the wall_seconds column), header-only so that any test can use it.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace rl::test {

// `csv` without the column named `column` (every line; commas inside fields
// are not expected: episodes.csv has none).
inline std::string without_column(const std::string& csv, const std::string& column) {
  std::istringstream in(csv);
  std::string line, out;
  long drop = -1;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream cells(line);
    while (std::getline(cells, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (header) {
      for (size_t i = 0; i < fields.size(); ++i)
        if (fields[i] == column) drop = static_cast<long>(i);
      header = false;
    }
    bool first = true;
    for (size_t i = 0; i < fields.size(); ++i) {
      if (static_cast<long>(i) == drop) continue;
      if (!first) out += ',';
      out += fields[i];
      first = false;
    }
    out += "\n";
  }
  return out;
}

// episodes.csv apart from its times.
inline std::string episodes_without_times(const std::string& csv) {
  return without_column(csv, "wall_seconds");
}

}  // namespace rl::test
