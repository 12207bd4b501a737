#pragma once
// Reads a text game log (.rcg v5/v6) into its records, for tests, tools and round-trip checks.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "server/log/show_frame.h"

namespace pg::server {

struct TeamRecord {
  int time = 0;
  std::string left, right;
  int left_score = 0, right_score = 0;
};

struct RcgLog {
  int version = 0;                      // 5 or 6
  std::string server_param, player_param;
  std::vector<std::string> player_types;
  std::vector<std::pair<int, std::string>> playmodes;  // (time, mode)
  std::vector<std::size_t> playmode_shows;  // parallel to playmodes: the shows read before each one
  std::vector<TeamRecord> teams;
  std::vector<std::string> messages;    // the `(msg ...)` lines verbatim
  std::vector<ShowFrame> shows;
  std::vector<std::string> show_lines;  // verbatim, parallel to shows (kept only when asked)
};

// Parses the whole file. Returns nullopt and sets `error` (with the line number) on malformed input.
std::optional<RcgLog> readRcg(const std::string& path, std::string* error, bool keep_show_lines = false);

}  // namespace pg::server
