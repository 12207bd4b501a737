#pragma once
// Reader for tests/data/rcssserver-19/physics-noise-off.log: experiment blocks of per-cycle rows
// recorded from the real server with all noise off.
#include <string>
#include <vector>

namespace pg::server::test {

struct PhysicsRow {
  int t = 0;
  double x = 0, y = 0, vx = 0, vy = 0, body = 0, neck = 0;
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
  double bx = 0, by = 0, bvx = 0, bvy = 0;
  int nkick = 0, ndash = 0, nturn = 0;
  std::string flags;
  bool has_p2 = false;
  double p2x = 0, p2y = 0, p2vx = 0, p2vy = 0;
  std::string cmd;  // "-" = nothing
};

struct PhysicsBlock {
  std::string name;
  std::vector<PhysicsRow> rows;
};

std::vector<PhysicsBlock> loadPhysicsBlocks(const std::string& path);

}  // namespace pg::server::test
