#include "server/log/rcg_reader.h"

#include <fstream>
#include <sstream>

namespace pg::server {
namespace {

bool readTeam(const std::string& line, TeamRecord& t) {
  std::istringstream in(line.substr(6, line.size() - 7));
  return static_cast<bool>(in >> t.time >> t.left >> t.right >> t.left_score >> t.right_score);
}

}  // namespace

std::optional<RcgLog> readRcg(const std::string& path, std::string* error, bool keep_show_lines) {
  std::ifstream in(path);
  const auto bad = [&](int line_no, const std::string& what) -> std::optional<RcgLog> {
    if (error) *error = path + ":" + std::to_string(line_no) + ": " + what;
    return std::nullopt;
  };
  if (!in) return bad(0, "cannot open");
  RcgLog log;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    if (line_no == 1) {
      if (line == "ULG6") log.version = 6;
      else if (line == "ULG5") log.version = 5;
      else return bad(line_no, "not a text game log (ULG5/ULG6)");
      continue;
    }
    if (line.rfind("(show ", 0) == 0) {
      std::string why;
      auto frame = parseShow(line, &why);
      if (!frame) return bad(line_no, "show: " + why);
      log.shows.push_back(*frame);
      if (keep_show_lines) log.show_lines.push_back(line);
    } else if (line.rfind("(playmode ", 0) == 0) {
      std::istringstream s(line.substr(10, line.size() - 11));
      int t = 0;
      std::string mode;
      if (!(s >> t >> mode)) return bad(line_no, "playmode");
      log.playmodes.emplace_back(t, mode);
      log.playmode_shows.push_back(log.shows.size());
    } else if (line.rfind("(team ", 0) == 0) {
      TeamRecord t;
      if (!readTeam(line, t)) return bad(line_no, "team");
      log.teams.push_back(t);
    } else if (line.rfind("(msg ", 0) == 0) {
      log.messages.push_back(line);
    } else if (line.rfind("(server_param ", 0) == 0) {
      log.server_param = line;
    } else if (line.rfind("(player_param ", 0) == 0) {
      log.player_param = line;
    } else if (line.rfind("(player_type ", 0) == 0) {
      log.player_types.push_back(line);
    } else {
      return bad(line_no, "unknown record");
    }
  }
  if (log.version == 0) return bad(0, "empty file");
  return log;
}

}  // namespace pg::server
