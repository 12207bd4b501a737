#pragma once
// The text a reader gets out of a game log file, gzipped or plain (zlib reads both), or nothing when
// the file cannot be opened.
#include <zlib.h>

#include <optional>
#include <string>

namespace pg::test {

inline std::optional<std::string> inflated(const std::string& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) return std::nullopt;
  std::string text;
  char buffer[8192];
  for (int n; (n = gzread(file, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  gzclose(file);
  return text;
}

}  // namespace pg::test
