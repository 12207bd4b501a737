#pragma once
// Reads the captured rcssserver-19 logs in tests/data.
#include <fstream>
#include <string>
#include <vector>

namespace pg::test {

inline std::vector<std::string> readLines(const std::string& name) {
  std::ifstream in(std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/" + name);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace pg::test
