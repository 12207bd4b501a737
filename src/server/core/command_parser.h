#pragma once
// Parser for a player datagram: a non-empty sequence of commands following the grammar of the real
// server (spec section 3). Each command is passed to `sink` right after its closing parenthesis;
// parse() returns false at the first syntax error (the caller then replies
// `(error illegal_command_form)`; commands already passed to the sink have taken effect).
#include <functional>
#include <string_view>

#include "server/core/player_command.h"

namespace pg::server {

using CommandSink = std::function<void(const PlayerCommand&)>;

bool parsePlayerCommands(std::string_view datagram, const CommandSink& sink);

}  // namespace pg::server
