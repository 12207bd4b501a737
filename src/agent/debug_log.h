#pragma once
// A per-player debug log with levels, off by default. One file per player in the log folder, named
// after the team and uniform number once the server has told us the number.
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

namespace pg {

enum class LogLevel { Off = 0, Error = 1, Info = 2, Debug = 3, Trace = 4 };

std::optional<LogLevel> parseLogLevel(std::string_view text);

class DebugLog {
 public:
  DebugLog() = default;
  DebugLog(std::string dir, LogLevel level) : dir_(std::move(dir)), level_(level) {}

  // Opens <dir>/<team>-<unum>.log (no-op when the level is Off). Returns false if it cannot be opened.
  bool open(const std::string& team, int unum);
  bool enabled(LogLevel level) const { return level != LogLevel::Off && level <= level_ && file_.is_open(); }
  // Writes "<cycle> <LEVEL> text" as one line.
  void write(LogLevel level, int cycle, std::string_view text);
  const std::string& path() const { return path_; }

 private:
  std::string dir_;
  LogLevel level_ = LogLevel::Off;
  std::string path_;
  std::ofstream file_;
};

}  // namespace pg
