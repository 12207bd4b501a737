#include "agent/debug_log.h"

#include <filesystem>

namespace pg {

std::optional<LogLevel> parseLogLevel(std::string_view text) {
  if (text == "off") return LogLevel::Off;
  if (text == "error") return LogLevel::Error;
  if (text == "info") return LogLevel::Info;
  if (text == "debug") return LogLevel::Debug;
  if (text == "trace") return LogLevel::Trace;
  return std::nullopt;
}

bool DebugLog::open(const std::string& team, int unum) {
  if (level_ == LogLevel::Off) return true;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  path_ = (std::filesystem::path(dir_) / (team + "-" + std::to_string(unum) + ".log")).string();
  file_.open(path_, std::ios::out | std::ios::trunc);
  return file_.is_open();
}

void DebugLog::write(LogLevel level, int cycle, std::string_view text) {
  if (!enabled(level)) return;
  static constexpr const char* names[] = {"OFF", "ERROR", "INFO", "DEBUG", "TRACE"};
  file_ << cycle << ' ' << names[static_cast<int>(level)] << ' ' << text << '\n';
  // Errors and the rare info lines reach the disk at once, even if the process is killed later.
  if (level <= LogLevel::Info) file_.flush();
}

}  // namespace pg
