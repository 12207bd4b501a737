#pragma once
// Reads the `recv PORT TEXT` lines of the real-server session capture in tests/data.
#include <fstream>
#include <string>
#include <vector>

namespace pg::test {

inline std::string dataPath(const std::string& name) { return std::string(PASSGRAD_TEST_DATA_DIR) + "/" + name; }

// Every datagram the server sent in the capture, in order, without the "recvN PORT " prefix.
inline std::vector<std::string> receivedDatagrams(const std::string& file) {
  std::ifstream in(dataPath(file));
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("recv")) continue;
    const auto first_space = line.find(' ');
    const auto second_space = line.find(' ', first_space + 1);
    if (second_space == std::string::npos) continue;
    out.push_back(line.substr(second_space + 1));
  }
  return out;
}

inline std::string firstDatagramStartingWith(const std::vector<std::string>& all, const std::string& prefix) {
  for (const auto& d : all)
    if (d.starts_with(prefix)) return d;
  return {};
}

}  // namespace pg::test
