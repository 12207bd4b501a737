#pragma once
// Writes the game log `.rcg` in text format 6 (or 5), spec 10.1: header (ULG6, server_param with the
// log-only entries, player_param, player types), then per simulator step the playmode/team lines when
// they changed and one show line. Nothing is written before the first kick-off; time_over is written
// once. finish() appends the result message and the final team line and renames the file. With
// server::game_log_compression 1-9 the file is FILE.rcg.gz, gzipped as it is written.
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "common/params/player_param.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/log/log_names.h"
#include "server/log/log_output.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

// server_param as the game log carries it: the 200 v19 entries plus coach_msg_file and max_monitors.
std::string serializeServerParamForLog(const ServerParam& sp);

// "(team T LEFT RIGHT SL SR[ PEN...])", the team record of the game log (also what the server prints
// at the end of the game, see ServerApp::finish).
void formatTeamRecord(const GameState& game, MessageBuffer& out);

class RcgWriter {
 public:
  RcgWriter(const ServerParam& sp, std::time_t start);
  ~RcgWriter();
  RcgWriter(const RcgWriter&) = delete;
  RcgWriter& operator=(const RcgWriter&) = delete;

  // Opens the running file and writes the header. Returns an error text on failure.
  std::optional<std::string> open(const PlayerParam& pp, const std::vector<PlayerType>& types);
  bool isOpen() const { return file_.isOpen(); }

  // After every step (and after a trainer or referee change the caller wants recorded).
  void recordStep(const WorldState& world);
  void recordMessage(int time, int board, const std::string& text);
  // Writes the result and renames the file; returns the final path.
  std::string finish(const WorldState& world);
  // The cycle of the last (show ...) written; -1 before the first.
  int lastShowCycle() const { return last_show_cycle_; }

 private:
  void writeLine(std::string_view text);
  void writeTeamLine(const GameState& game);

  const ServerParam& sp_;
  std::time_t start_;
  LogNaming naming_;
  LogOutput file_;
  PlayMode last_mode_ = PlayMode::BeforeKickOff;
  std::optional<GameState> last_team_;
  bool time_over_written_ = false;
  int last_show_cycle_ = -1;
  MessageBuffer line_;
};

}  // namespace pg::server
