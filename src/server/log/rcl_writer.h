#pragma once
// The text log `.rcl` (spec 10.2): one `TIME,STOPPAGE<TAB>TEXT` line per received player datagram,
// referee announcement and type change. Named like the game log (incomplete.rcl, renamed at the end).
#include <cstdio>
#include <ctime>
#include <optional>
#include <string>
#include <string_view>

#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/log/log_names.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

class RclWriter {
 public:
  RclWriter(const ServerParam& sp, std::time_t start);
  ~RclWriter();
  RclWriter(const RclWriter&) = delete;
  RclWriter& operator=(const RclWriter&) = delete;

  std::optional<std::string> open();
  bool isOpen() const { return file_ != nullptr; }

  // `Recv TEAM_UNUM: TEXT` (`who` = "TEAM_UNUM", "Coach" or "TEAM_Coach").
  void received(const GameState& game, std::string_view who, std::string_view text);
  void referee(const GameState& game, std::string_view message);
  void typeChange(const GameState& game, PlayerId player, int type);
  std::string finish(const GameState& game);

 private:
  void begin(const GameState& game);
  void end();

  LogNaming naming_;
  std::time_t start_;
  std::FILE* file_ = nullptr;
  MessageBuffer line_;
};

}  // namespace pg::server
