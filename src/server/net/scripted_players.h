#pragma once
// Minimal scripted players for tests and benchmarks: they connect like real clients of a protocol
// version (7 <= V < 20), answer every `(think)` with a scripted command list followed by `(done)`,
// and count what they receive.
// All players share one poll() loop in the calling thread.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/net/udp_client.h"

namespace pg::server {

struct ScriptedPlayer {
  UdpClient client;
  std::string team;
  char side = '?';
  int unum = 0;
  int thinks = 0;  // (think) messages answered
  int sense_bodies = 0, sees = 0, hears = 0, errors = 0;
  std::string last_sense_body, last_see;
};

class ScriptedPlayers {
 public:
  // Commands to send before `(done)` for the player's `think`-th think phase (0-based). Lines before
  // the last (separated by '\n') are sent as datagrams of their own, before the one that ends with (done).
  using Script = std::function<std::string(const ScriptedPlayer&, int think)>;

  // Connects `count` players of `team` (the first one as goalie) to 127.0.0.1:port. Error text on failure.
  std::optional<std::string> connect(int port, const std::string& team, int count, int version = 19);

  // Answers thinks until `stop()` is true or nothing arrived for `idle`. Returns the thinks answered.
  long serve(const Script& script, std::chrono::milliseconds idle, const std::function<bool()>& stop = {});

  std::vector<std::unique_ptr<ScriptedPlayer>>& players() { return players_; }

 private:
  std::vector<std::unique_ptr<ScriptedPlayer>> players_;
};

}  // namespace pg::server
