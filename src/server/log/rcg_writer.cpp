#include "server/log/rcg_writer.h"

#include <filesystem>

#include "common/params/param_io.h"
#include "server/log/show_frame.h"

namespace pg::server {

std::string serializeServerParamForLog(const ServerParam& sp) {
  std::string text = serializeServerParam(sp, 999);
  // The two log-only entries, in their alphabetical places.
  const auto insertBefore = [&text](std::string_view next_entry, std::string_view entry) {
    const auto at = text.find(next_entry);
    if (at != std::string::npos) text.insert(at, entry);
  };
  if (text.find("(coach_msg_file ") == std::string::npos) insertBefore("(coach_port ", "(coach_msg_file \"\")");
  if (text.find("(max_monitors ") == std::string::npos) insertBefore("(max_tackle_power ", "(max_monitors -1)");
  return text;
}

RcgWriter::RcgWriter(const ServerParam& sp, std::time_t start) : sp_(sp), start_(start) {
  naming_.dir = sp.game_log_dir;
  naming_.fixed = sp.game_log_fixed;
  naming_.fixed_name = sp.game_log_fixed_name;
  naming_.dated = sp.game_log_dated;
  naming_.date_format = sp.log_date_format;
  naming_.suffix = sp.game_log_compression > 0 ? ".rcg.gz" : ".rcg";
}

RcgWriter::~RcgWriter() = default;

std::optional<std::string> RcgWriter::open(const PlayerParam& pp, const std::vector<PlayerType>& types) {
  const std::string path = naming_.runningPath();
  std::error_code ec;
  std::filesystem::create_directories(withSlash(naming_.dir), ec);  // a missing log folder is made
  if (auto reason = file_.open(path, sp_.game_log_compression)) return "cannot open game log '" + path + "': " + *reason;
  const int version = sp_.game_log_version == 5 ? 5 : 6;
  writeLine(version == 5 ? "ULG5" : "ULG6");
  writeLine(serializeServerParamForLog(sp_));
  writeLine(serializePlayerParam(pp, 999));
  for (const PlayerType& t : types) writeLine(serializePlayerType(t, 999));
  return std::nullopt;
}

void RcgWriter::writeLine(std::string_view text) {
  file_.write(text);
  file_.put('\n');
}

void RcgWriter::recordStep(const WorldState& world) {
  if (!file_.isOpen()) return;
  const GameState& g = world.game;
  if (g.play_mode == PlayMode::BeforeKickOff || time_over_written_) return;
  if (g.play_mode != last_mode_) {
    line_.clear();
    line_.put("(playmode ").putInt(g.time).put(' ').put(toString(g.play_mode)).put(')');
    writeLine(line_.view());
    last_mode_ = g.play_mode;
  }
  if (!last_team_ || last_team_->team_names != g.team_names || last_team_->score != g.score ||
      last_team_->penalty_score != g.penalty_score || last_team_->penalty_miss != g.penalty_miss) {
    writeTeamLine(g);
    last_team_ = g;
  }
  line_.clear();
  formatShow(frameFromWorld(world, sp_), sp_.game_log_version == 5 ? 5 : 6, line_);
  writeLine(line_.view());
  last_show_cycle_ = g.time;
  if (g.play_mode == PlayMode::TimeOver) time_over_written_ = true;
}

// (team T LEFT RIGHT SL SR [PEN_SCORE_L PEN_MISS_L PEN_SCORE_R PEN_MISS_R]) once penalties were taken.
void formatTeamRecord(const GameState& g, MessageBuffer& out) {
  out.put("(team ").putInt(g.time);
  for (int s = 0; s < 2; ++s) {
    const std::string& name = g.team_names[static_cast<std::size_t>(s)];
    out.put(' ').put(name.empty() ? std::string_view("null") : std::string_view(name));
  }
  out.spaceInt(g.score[0]).spaceInt(g.score[1]);
  if (g.penalty_score[0] + g.penalty_score[1] + g.penalty_miss[0] + g.penalty_miss[1] > 0)
    out.spaceInt(g.penalty_score[0]).spaceInt(g.penalty_miss[0]).spaceInt(g.penalty_score[1]).spaceInt(g.penalty_miss[1]);
  out.put(')');
}

void RcgWriter::writeTeamLine(const GameState& g) {
  line_.clear();
  formatTeamRecord(g, line_);
  writeLine(line_.view());
}

void RcgWriter::recordMessage(int time, int board, const std::string& text) {
  line_.clear();
  line_.put("(msg ").putInt(time).put(' ').putInt(board).put(" \"").put(text).put("\")");
  writeLine(line_.view());
}

std::string RcgWriter::finish(const WorldState& world) {
  if (!file_.isOpen()) return {};
  const GameState& g = world.game;
  recordMessage(g.time, 1, "(result " + formatLocalTime("%Y%m%d%H%M", start_) + " " + teamNameScore(g) + ")");
  last_team_.reset();
  writeTeamLine(g);
  file_.close();
  const std::string from = naming_.runningPath();
  const std::string to = naming_.finalPath(g, start_);
  if (from != to && std::rename(from.c_str(), to.c_str()) != 0) return from;
  return to;
}

}  // namespace pg::server
