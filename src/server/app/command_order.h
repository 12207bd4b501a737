#pragma once
// The order in which one synch-mode think phase's player commands are executed at the step.
//
// rcssserver 19 executes a command when it reads it: its synch loop (Stadium::doRecvFromClients via
// udp_recv_message and recv_from_clients) polls every synch_micro_sleep, each poll in a freshly
// shuffled order of the players, reading each one's waiting datagrams in full. So its order is
// the order of arrival, and where several datagrams wait at one poll, a uniformly shuffled order of
// their players. Rules that read what earlier commands of the same phase did (a catch voided by a
// later kick, a kick refused after a foul, the foul check's "dashed in this cycle", the last toucher
// of two equal kicks) make the order matter.
//
// Ours keeps every datagram of the phase until the step, so that a seeded game does not depend on
// arrival timing, and executes them player by player in one of these orders:
//  - Shuffled (the default): a permutation of the player slots drawn afresh each cycle from the
//    server's seed and the cycle (time and stoppage count), so a seeded game still repeats. It is rcssserver's order
//    when every datagram already waits at one poll, and, like arrival order between two mirrored
//    teams, favours neither side.
//  - Sides: the slot order, left 1-11 then right 1-11 (the order before issue 26). A left player's
//    command always comes before every right player's: a right keeper's catch never meets a later
//    left kick, a left one always meets a later right kick.
// Neither reproduces what arrival order adds on rcssserver with agent2d (the player at the ball
// answers late, docs/fidelity.md); only executing on arrival would, at the price of repeatability.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace pg::server {

enum class CommandOrder { Shuffled, Sides };

std::optional<CommandOrder> parseCommandOrder(std::string_view text);  // "shuffled" | "sides"
std::string_view toString(CommandOrder order);

class ExecutionOrder {
 public:
  ExecutionOrder(CommandOrder order, std::uint64_t seed);

  // The order of the slots 0..n-1 in the cycle (time, stoppage). A function of the seed and the
  // cycle only, not of how many steps came before: the steps that wait for the teams before the
  // kick-off are as many as the connection timing makes them, and a seeded game must not see them.
  const std::vector<int>& forCycle(int n, int time, int stoppage);
  CommandOrder order() const { return order_; }

 private:
  CommandOrder order_;
  std::uint64_t seed_;
  std::vector<int> slots_;
};

}  // namespace pg::server
