#include "server/log/rcl_writer.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace pg::server {

RclWriter::RclWriter(const ServerParam& sp, std::time_t start) : start_(start) {
  naming_.dir = sp.text_log_dir;
  naming_.fixed = sp.text_log_fixed;
  naming_.fixed_name = sp.text_log_fixed_name;
  naming_.dated = sp.text_log_dated;
  naming_.date_format = sp.log_date_format;
  naming_.suffix = ".rcl";
}

RclWriter::~RclWriter() {
  if (file_) std::fclose(file_);
}

std::optional<std::string> RclWriter::open() {
  const std::string path = naming_.runningPath();
  std::error_code ec;
  std::filesystem::create_directories(withSlash(naming_.dir), ec);  // a missing log folder is made
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) return "cannot open text log '" + path + "': " + std::strerror(errno);
  return std::nullopt;
}

void RclWriter::begin(const GameState& game) {
  line_.clear();
  line_.putInt(game.time).put(',').putInt(game.stoppage).put('\t');
}

void RclWriter::end() {
  line_.put('\n');
  std::fwrite(line_.view().data(), 1, line_.size(), file_);
}

void RclWriter::received(const GameState& game, std::string_view who, std::string_view text) {
  if (!file_) return;
  // The datagram as the client sent it, without its terminating NUL or trailing newlines.
  while (!text.empty() && (text.back() == '\0' || text.back() == '\n')) text.remove_suffix(1);
  begin(game);
  line_.put("Recv ").put(who).put(": ").put(text);
  end();
}

void RclWriter::referee(const GameState& game, std::string_view message) {
  if (!file_) return;
  begin(game);
  line_.put("(referee ").put(message).put(')');
  end();
}

void RclWriter::typeChange(const GameState& game, PlayerId player, int type) {
  if (!file_) return;
  begin(game);
  line_.put("(change_player_type ").put(sideChar(player.side)).spaceInt(player.unum).spaceInt(type).put(')');
  end();
}

std::string RclWriter::finish(const GameState& game) {
  if (!file_) return {};
  std::fclose(file_);
  file_ = nullptr;
  const std::string from = naming_.runningPath();
  const std::string to = naming_.finalPath(game, start_);
  if (from != to && std::rename(from.c_str(), to.c_str()) != 0) return from;
  return to;
}

}  // namespace pg::server
