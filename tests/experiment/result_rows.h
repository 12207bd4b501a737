#pragma once
// Result CSVs compared across runs that played the same seeded games: the rows without their
// wall-clock column, sorted (parallel games and cluster tasks append in the order they end).
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/util/files.h"

namespace pg::experiment::testing {

inline std::string rowsWithoutWallTime(const std::filesystem::path& csv) {
  std::istringstream in(readTextFile(csv));
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (cells.size() > 7) cells.erase(cells.begin() + 7);  // wall_seconds
    std::string row;
    for (const auto& cell : cells) row += cell + ",";
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end());
  std::string text;
  for (const auto& row : rows) text += row + "\n";
  return text;
}

}  // namespace pg::experiment::testing
