// Fuzz target: the server core's command paths on arbitrary bytes. The first byte picks the entry
// point (player datagram, trainer datagram, init-port datagram); every few inputs the world steps,
// so commands meet every play mode. Any crash, sanitizer report or non-finite state is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "server/core/simulation.h"

namespace {

pg::server::Simulation& simulation() {
  static std::unique_ptr<pg::server::Simulation> sim = [] {
    auto s = std::make_unique<pg::server::Simulation>(pg::ServerParam{}, pg::PlayerParam{}, 1, true);
    for (int i = 0; i < 3; ++i) s->connect("Alpha", i == 0, 19);
    for (int i = 0; i < 3; ++i) s->connect("Beta", i == 0, 19);
    s->startKickOff();
    return s;
  }();
  return *sim;
}

bool finite(const pg::Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  pg::server::Simulation& sim = simulation();
  static unsigned calls = 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  const unsigned selector = data[0];
  if (selector % 8 == 0) {
    sim.executeTrainerCommand(text);
  } else if (selector % 8 == 1) {
    sim.handleInitDatagram(text);
  } else {
    sim.executePlayerCommands(pg::server::PlayerId::fromIndex(static_cast<int>(selector % pg::server::kMaxPlayers)), text);
  }
  if (++calls % 4 == 0) sim.step();
  sim.takeEvents();
  if (!finite(sim.state().ball.pos)) __builtin_trap();
  for (const auto& p : sim.state().players)
    if (!finite(p.pos) || !std::isfinite(p.body)) __builtin_trap();
  return 0;
}
