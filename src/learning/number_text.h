#pragma once
// The shortest text that reads back as exactly the same double (std::to_chars), for the weights file
// and the episode CSV: exact round trips without 17-digit noise such as 0.10000000000000001.
#include <array>
#include <charconv>
#include <string>

namespace pg::learning {

inline std::string shortestText(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace pg::learning
