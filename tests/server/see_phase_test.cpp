// Issue 22: on which visual ticks a v9 client without synch see gets its see messages, by the think
// phase in which its init was handled (the place 0-2 of rcssserver's 300 ms window, see
// src/server/sensors/player_serializer.h VisualTicks and src/server/app/see_places.h).
//
// Per think phase a client gets "P" (a see before the phase's sense_body: the tick before the step),
// "S" (after it) or "-" (none). With the ticks 3, 2, 3 of places 0, 1, 2 and a see on every 4th tick
// since the init (normal view), by hand:
//   init in place 0: its own phases (places 0, 1, 2, ...) "-", "P", "S", then again;
//   init in place 1: (places 1, 2, 0) "-", "S", "S";
//   init in place 2: (places 2, 0, 1) "-", "P", "S".
// Told in the window's frame (the phases that end places 0, 1, 2): place 0 "-PS", place 1 "S-S",
// place 2 "PS-"; places 0 and 2 differ only against the window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "server/app/see_places.h"
#include "server/net/udp_client.h"
#include "test_server.h"

namespace pg::server {
namespace {

using namespace std::chrono_literals;
using testing::TestServer;

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// A player that answers every (think) with its phase's command and (done) (unless told to stop at a
// phase) and keeps the see pattern of every phase; "held" for a phase without a sense_body (our
// server's pre-game hold sends only the (think)).
struct Seat {
  UdpClient udp;
  char side = '?';
  int unum = 0;
  std::vector<std::string> phases;
  std::map<int, std::string> commands;  // phase index -> what to send before (done)
  int pause_at = -1;                    // leave this many phases' (think) unanswered: the last one
  bool paused = false;

  void connect(int port, const std::string& team, const std::string& version) {
    udp.sendTo("(init " + team + " (version " + version + "))", port);
  }
  bool seated() const { return unum > 0; }
  int index() const { return (side == 'l' ? 0 : kTeamSize) + unum - 1; }

  // Handles what has arrived within `wait` (and anything queued behind it).
  void pump(std::chrono::milliseconds wait) {
    if (paused) return;
    auto m = udp.receive(wait);
    while (m && !paused) {
      handle(*m);
      if (paused) return;
      m = udp.receive(0ms);
    }
  }
  void release() {
    paused = false;
    pause_at = -1;
    answer();
  }

 private:
  std::string current_;
  bool body_ = false;

  void handle(const std::string& m) {
    if (startsWith(m, "(init ")) {
      side = m[6];
      unum = std::atoi(m.c_str() + 8);
    } else if (startsWith(m, "(sense_body ")) {
      body_ = true;
    } else if (startsWith(m, "(see ")) {
      current_ += body_ ? "S" : "P";
    } else if (m == "(think)") {
      phases.push_back(!body_ ? "held" : current_.empty() ? "-" : current_);
      current_.clear();
      body_ = false;
      if (static_cast<int>(phases.size()) == pause_at) {
        paused = true;
        return;
      }
      answer();
    }
  }
  void answer() {
    const auto it = commands.find(static_cast<int>(phases.size()) - 1);
    if (it != commands.end()) udp.send(it->second);
    udp.send("(done)");
  }
};

// Pumps the seats until `enough` holds (or 20 s have passed).
template <class Enough>
bool pumpUntil(std::vector<Seat*> seats, Enough enough) {
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (!enough()) {
    if (std::chrono::steady_clock::now() > until) return false;
    for (Seat* s : seats) s->pump(1ms);
  }
  return true;
}

// The window's place is 0 at the first player's init and moves on with each step: after the first
// player's n-th (think) our server waits in the think of place n % 3. `pacer` (v19: synch see, no
// visual ticks of its own) is that first player; `seat` connects (and is welcomed) while the server
// waits for the pacer's (done) of think n, so its init is handled in the think of that place.
void connectInPlace(int n, TestServer& server, Seat& pacer, Seat& seat, const std::string& team = "Alpha") {
  pacer.pause_at = n;
  ASSERT_TRUE(pumpUntil({&pacer}, [&] { return pacer.paused; }));
  seat.connect(server.port(), team, "9");
  ASSERT_TRUE(pumpUntil({&seat}, [&] { return seat.seated(); }));
  seat.pump(100ms);  // the rest of the welcome; no step can come while the pacer thinks
  pacer.release();
}

std::string joined(const std::vector<std::string>& phases, std::size_t from, std::size_t count) {
  std::string out;
  for (std::size_t k = from; k < from + count && k < phases.size(); ++k) out += phases[k];
  return out;
}

TEST(SeePhase, ClientsThatConnectInEachPlaceOfTheWindowSeeOnThatPlacesTicks) {
  TestServer server({"server::synch_mode=true"});
  Seat pacer, a, b, c;
  pacer.connect(server.port(), "Alpha", "19");
  connectInPlace(3, server, pacer, a);  // place 0
  connectInPlace(4, server, pacer, b);  // place 1
  connectInPlace(5, server, pacer, c);  // place 2
  ASSERT_TRUE(pumpUntil({&pacer, &a, &b, &c}, [&] { return c.phases.size() >= 8; }));
  // Their own phases from the init: places 0 and 2 look alike, place 1 does not.
  EXPECT_EQ(joined(a.phases, 0, 6), "-PS-PS");
  EXPECT_EQ(joined(b.phases, 0, 6), "-SS-SS");
  EXPECT_EQ(joined(c.phases, 0, 6), "-PS-PS");
  // The same thinks (the pacer's 6th on, which end places 0, 1, 2, ...): a's phase 2, b's 1, c's 0.
  EXPECT_EQ(joined(a.phases, 2, 6), "S-PS-P");
  EXPECT_EQ(joined(b.phases, 1, 6), "SS-SS-");
  EXPECT_EQ(joined(c.phases, 0, 6), "-PS-PS");
}

// The recording of 9 v9 players on rcssserver 19 (tests/data/rcssserver-19/see-phases-v9.log).
struct RecordedPhase {
  int time = 0;
  std::string see, then;
};

std::map<int, std::vector<RecordedPhase>> loadSeePhases() {
  std::ifstream in(std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/see-phases-v9.log");
  std::map<int, std::vector<RecordedPhase>> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string w;
    int client = -1, phase = -1;
    RecordedPhase p;
    words >> w >> client >> w >> phase >> w >> p.time >> w >> p.see;
    const auto then = line.find(" then ");
    p.then = then == std::string::npos ? "-" : line.substr(then + 6);
    if (p.then == "-") p.then.clear();
    EXPECT_EQ(phase, static_cast<int>(out[client].size())) << line;
    out[client].push_back(p);
  }
  return out;
}

// Each recorded player's place: a player whose first three phases are "-", "S", "S" (before any view
// change) was handled in place 1 (by hand, above); the others follow from the think they share with
// it, the first of time 1 (the kick-off's cycle): (place + phase index) is the same for every player.
std::map<int, int> recordedPlaces(const std::map<int, std::vector<RecordedPhase>>& record) {
  const auto firstOfTime1 = [](const std::vector<RecordedPhase>& phases) {
    for (std::size_t j = 0; j < phases.size(); ++j)
      if (phases[j].time == 1) return static_cast<int>(j);
    return -1;
  };
  int reference = -1;
  for (const auto& [client, phases] : record)
    if (phases.size() >= 3 && phases[0].see == "-" && phases[1].see == "S" && phases[2].see == "S" &&
        phases[0].then.empty() && phases[1].then.empty())
      reference = client;
  std::map<int, int> places;
  if (reference < 0) return places;
  const int shared = 1 + firstOfTime1(record.at(reference));
  for (const auto& [client, phases] : record) places[client] = ((shared - firstOfTime1(phases)) % 3 + 3) % 3;
  return places;
}

TEST(SeePhase, EveryPlayerOfTheRcssserverRecordSeesOnOursAsThereWhenItConnectsInItsPlace) {
  const auto record = loadSeePhases();
  ASSERT_EQ(record.size(), 9u);
  const auto places = recordedPlaces(record);
  ASSERT_EQ(places.size(), 9u);
  // On rcssserver the players fell into all three places: the moment of the init decides.
  std::set<int> seen;
  for (const auto& [client, place] : places) seen.insert(place);
  EXPECT_EQ(seen.size(), 3u);
  for (const auto& [client, phases] : record) {
    SCOPED_TRACE("recorded client " + std::to_string(client) + ", place " + std::to_string(places.at(client)));
    TestServer server({"server::synch_mode=true"});
    Seat pacer, seat;
    for (std::size_t j = 0; j < phases.size(); ++j)
      if (!phases[j].then.empty()) seat.commands[static_cast<int>(j)] = phases[j].then;
    pacer.connect(server.port(), "Alpha", "19");
    const int place = places.at(client);
    connectInPlace(place == 0 ? 3 : place, server, pacer, seat);
    ASSERT_TRUE(pumpUntil({&pacer, &seat}, [&] { return seat.phases.size() >= phases.size(); }));
    std::vector<std::string> want;
    for (const auto& p : phases) want.push_back(p.see);
    seat.phases.resize(phases.size());
    // Players 0-3 change view: the counter goes on, only its interval changes, so a narrow or wide
    // spell moves the player to another place for good (player 0 from place 1's pattern to "-PS").
    EXPECT_EQ(seat.phases, want);
  }
}

// Our pre-game hold (synch auto mode before the first kick-off, until both teams are in): nothing
// moves the window, so the place of each seat is the seeded draw of see_places.h. The seats' patterns
// from the first step after the hold (window place 0), in the window's frame.
std::map<int, std::string> heldGamePatterns(std::uint64_t seed, bool interleaved) {
  TestServer server({"server::synch_mode=true", "server::auto_mode=true", "server::connect_wait=100000",
                     "--seed", std::to_string(seed)});
  std::vector<std::unique_ptr<Seat>> seats;
  std::vector<Seat*> all;
  for (int k = 0; k < 2 * kTeamSize; ++k) {
    seats.push_back(std::make_unique<Seat>());
    // Alpha's first player always connects first, so Alpha is the left team either way.
    const bool alpha = interleaved ? (k % 2 == 0) : (k < kTeamSize);
    seats.back()->connect(server.port(), alpha ? "Alpha" : "Beta", "9");
    all.push_back(seats.back().get());
    if (!pumpUntil(all, [&] { return seats.back()->seated(); })) ADD_FAILURE() << "seat " << k;
    if (interleaved) pumpUntil(all, [&, until = std::chrono::steady_clock::now() + std::chrono::milliseconds(3 * k)] {
      return std::chrono::steady_clock::now() > until;
    });
  }
  const auto afterHold = [](const Seat& s) {
    const auto first = std::find_if(s.phases.begin(), s.phases.end(), [](const std::string& p) { return p != "held"; });
    return static_cast<std::size_t>(s.phases.end() - first);
  };
  if (!pumpUntil(all, [&] { return std::all_of(all.begin(), all.end(), [&](Seat* s) { return afterHold(*s) >= 6; }); }))
    ADD_FAILURE() << "the game did not start";
  std::map<int, std::string> out;
  for (Seat* s : all) {
    const auto first = std::find_if(s->phases.begin(), s->phases.end(), [](const std::string& p) { return p != "held"; });
    out[s->index()] = joined(s->phases, static_cast<std::size_t>(first - s->phases.begin()), 6);
  }
  return out;
}

TEST(SeePhase, PlayersThatConnectDuringTheHoldSeeOnTheirSeatsSeededPlaces) {
  const std::map<int, std::string> byPlace = {{0, "-PS-PS"}, {1, "S-SS-S"}, {2, "PS-PS-"}};
  const auto a = heldGamePatterns(5, false);
  ASSERT_EQ(a.size(), 22u);
  const SeePlaces places(5);
  std::set<int> used;
  for (const auto& [index, pattern] : a) {
    EXPECT_EQ(pattern, byPlace.at(places.place(index))) << "seat " << index;
    used.insert(places.place(index));
  }
  EXPECT_EQ(used.size(), 3u) << "seed 5 puts the 22 seats in all three places";
  // The same seed, the players connecting in another order and at other moments: the same sees.
  EXPECT_EQ(heldGamePatterns(5, true), a);
  // Another seed draws other places.
  const auto b = heldGamePatterns(6, false);
  EXPECT_NE(b, a);
  const SeePlaces other(6);
  for (const auto& [index, pattern] : b) EXPECT_EQ(pattern, byPlace.at(other.place(index))) << "seat " << index;
}

TEST(SeePhase, TheSeededPlacesAreUniformOverTheThreeAndStartTheCountRight) {
  // 3000 seeds x 22 seats: each place about a third.
  std::array<int, 3> count{};
  for (std::uint64_t seed = 0; seed < 3000; ++seed) {
    const SeePlaces p(seed);
    for (int i = 0; i < kMaxPlayers; ++i) ++count[static_cast<std::size_t>(p.place(i))];
  }
  for (int c : count) EXPECT_NEAR(c / (3000.0 * kMaxPlayers), 1.0 / 3.0, 0.01);
  // The start count of a place-k seat when our window is in place 0: the ticks since the think of
  // place k (k = 1: 2 + 3 = 5, k = 2: 3), less a see per 4: 0, 1, 3.
  EXPECT_EQ(VisualTicks::between(0, 0), 0);
  EXPECT_EQ(VisualTicks::between(1, 0), 5);
  EXPECT_EQ(VisualTicks::between(2, 0), 3);
  EXPECT_EQ(VisualTicks::between(0, 2), 5);
}

}  // namespace
}  // namespace pg::server
