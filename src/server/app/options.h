#pragma once
// The soccer_server command line, in rcssserver's syntax:
//   soccer_server [server::NAME=VALUE ...] [player::NAME=VALUE ...] [--conf FILE] [--seed N] [--host ADDR]
//   [--catch-rules 19|13] [--command-order shuffled|sides]
// plus `-help`/`--help`. A conf file holds the same assignments, one per line (pg::loadParamFile).
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/params/player_param.h"
#include "common/params/server_param.h"
#include "server/app/command_order.h"
#include "server/core/simulation.h"

namespace pg::server {

struct ServerOptions {
  ServerParam sp;
  PlayerParam pp;
  std::optional<std::uint64_t> seed;  // --seed or server::random_seed; nullopt = from the clock
  std::string host = "127.0.0.1";
  bool help = false;
  // Synch mode before the first kick-off while players are still missing: each think phase lasts at
  // least this long, so auto mode's connect_wait leaves clients time to connect (rcssserver: 50 ms).
  int pregame_pause_ms = 50;
  // --catch-rules 13: the goalkeeper catch of rcssserver 13.2.2 (Simulation::CatchRules); 19 = default.
  CatchRules catch_rules = CatchRules::Rcssserver19;
  // --command-order shuffled|sides: the order of one synch think phase's player commands at the step
  // (command_order.h says why shuffled is the default).
  CommandOrder command_order = CommandOrder::Shuffled;
  std::vector<std::string> warnings;  // unknown parameters (kept, not used)
};

struct OptionsResult {
  std::optional<ServerOptions> options;
  std::string error;  // set when options is empty
};

OptionsResult parseServerOptions(const std::vector<std::string>& args);
std::string serverUsage();

}  // namespace pg::server
