#pragma once
// The file a game log is written to: plain, or gzip-compressed as it is written (rcssserver's
// server::game_log_compression 1-9). Compressing as the game goes costs the server a little CPU per
// cycle instead of a separate pass over the 20 MB file after the game. Level 1, the fastest (the
// series' level), is written by ISA-L's igzip, which takes a fifth of zlib's CPU for a smaller file;
// levels 2-9 are zlib's, for who would rather have smaller files.
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "server/log/igzip_writer.h"

namespace pg::server {

class LogOutput {
 public:
  LogOutput() = default;
  ~LogOutput();
  LogOutput(const LogOutput&) = delete;
  LogOutput& operator=(const LogOutput&) = delete;

  // level 0: plain; 1: gzip by igzip; 2-9: gzip at that zlib level. The reason (strerror) on failure.
  std::optional<std::string> open(const std::string& path, int level);
  bool isOpen() const { return plain_ != nullptr || gz_ != nullptr || igzip_.isOpen(); }
  void write(std::string_view text);
  void put(char c);
  // Flushes and closes; false when the data may not all have reached the file.
  bool close();

 private:
  std::FILE* plain_ = nullptr;
  void* gz_ = nullptr;  // gzFile, kept out of the header
  IgzipWriter igzip_;
};

}  // namespace pg::server
