#include "physics_fixture.h"

#include <fstream>
#include <sstream>

namespace pg::server::test {

std::vector<PhysicsBlock> loadPhysicsBlocks(const std::string& path) {
  std::vector<PhysicsBlock> blocks;
  std::ifstream in(path);
  std::string line;
  const std::string marker = "# --- experiment ";
  while (std::getline(in, line)) {
    if (line.rfind(marker, 0) == 0) {
      const std::string rest = line.substr(marker.size());
      blocks.push_back({rest.substr(0, rest.find(':')), {}});
      continue;
    }
    if (line.empty() || line[0] == '#' || blocks.empty()) continue;
    std::istringstream s(line);
    PhysicsRow r;
    s >> r.t >> r.x >> r.y >> r.vx >> r.vy >> r.body >> r.neck >> r.stamina >> r.effort >> r.recovery >> r.capacity >>
        r.bx >> r.by >> r.bvx >> r.bvy >> r.nkick >> r.ndash >> r.nturn >> r.flags;
    if (blocks.back().name == "g") {
      r.has_p2 = true;
      s >> r.p2x >> r.p2y >> r.p2vx >> r.p2vy;
    }
    std::string cmd;
    std::getline(s, cmd);
    const auto first = cmd.find_first_not_of(' ');
    r.cmd = first == std::string::npos ? "-" : cmd.substr(first);
    if (s.fail() && !s.eof()) continue;
    blocks.back().rows.push_back(r);
  }
  return blocks;
}

}  // namespace pg::server::test
