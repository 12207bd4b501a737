#pragma once
// Generation of the heterogeneous player types (spec 4.6): type 0 is the server_param values, types
// 1..N-1 are drawn with their own Mersenne twister so that a given player::random_seed reproduces the
// real server's types exactly.
#include <cstdint>
#include <vector>

#include "common/params/player_param.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"

namespace pg::server {

// `seed` is what seeds the generator (the caller resolves random_seed = -1 to a concrete seed).
std::vector<PlayerType> generatePlayerTypes(const ServerParam& sp, const PlayerParam& pp, std::uint32_t seed);

}  // namespace pg::server
