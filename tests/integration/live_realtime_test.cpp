// Live, real-time mode (server::synch_mode=false): the player's loop keeps exactly one body command
// per cycle (issue 4, item 7), checked three ways: its own rows (one decision per cycle), the server's
// text log (when each command arrived) and the sense_body counters (how many were executed).
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <map>

#include "live_scenario.h"

namespace pg::live {
namespace {

int bodyCommandsIn(const std::string& text) {
  int n = 0;
  for (const char* head : {"(dash ", "(turn ", "(kick ", "(catch ", "(move ", "(tackle "})
    for (auto at = text.find(head); at != std::string::npos; at = text.find(head, at + 1)) ++n;
  return n;
}

struct Arrivals {
  int datagrams = 0;
  int body_commands = 0;
};

// What the server received from `who` ("Live_1"), by the cycle it arrived in.
std::map<int, Arrivals> arrivalsByCycle(const std::vector<std::string>& rcl, const std::string& who) {
  std::map<int, Arrivals> count;
  const std::string tag = "Recv " + who + ": ";
  for (const std::string& line : rcl) {
    const auto at = line.find(tag);
    if (at == std::string::npos) continue;
    Arrivals& a = count[std::atoi(line.c_str())];
    ++a.datagrams;
    a.body_commands += bodyCommandsIn(line.substr(at + tag.size()));
  }
  return count;
}

TEST(LiveRealTime, OneBodyCommandPerCycleAndLocalises) {
  ScenarioSpec spec;
  spec.scenario = "run";
  spec.synch = false;
  spec.args = {"--a", "-30", "-10", "--b", "-5", "-10"};
  spec.placement = {Vec2(-30.0, -10.0), 0.0, Vec2(-15.0, 5.0), Vec2::Zero()};
  spec.cycles = 50;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  const int first = r.start_time + 2, last = r.start_time + spec.cycles - 3;  // the edges are teleport/stop

  std::map<int, const EstimateRow*> decided;
  int doubled_decisions = 0;
  for (const EstimateRow& row : r.rows) {
    if (decided.count(row.cycle)) ++doubled_decisions;
    decided[row.cycle] = &row;
  }
  const auto arrived = arrivalsByCycle(r.rcl_lines, "Live_1");
  int missing_decisions = 0, late_or_lost = 0, doubled_on_server = 0, counter_mismatch = 0, commands = 0;
  std::vector<double> position_errors;
  for (int t = first; t <= last; ++t) {
    const auto d = decided.find(t);
    if (d == decided.end()) {
      ++missing_decisions;
      continue;
    }
    const bool sent = d->second->body_cmd != "-";
    commands += sent ? 1 : 0;
    const auto a = arrived.find(t);
    const int received = a == arrived.end() ? 0 : a->second.body_commands;
    if (sent && received == 0) ++late_or_lost;
    if (received > 1) ++doubled_on_server;
    // The counters of the next sense_body tell how many body commands the step executed.
    if (const auto next = decided.find(t + 1); next != decided.end())
      if (next->second->body_counter - d->second->body_counter != (sent ? 1 : 0)) ++counter_mismatch;
    if (const TruthFrame* f = r.frameAt(t); f && r.self(*f))
      position_errors.push_back((d->second->self - r.self(*f)->pos).norm());
  }
  std::cout << "[live] real time, cycles " << first << ".." << last << ": " << commands << " body commands, "
            << missing_decisions << " cycles without a decision, " << doubled_decisions << " doubled decisions, "
            << late_or_lost << " late/lost, " << doubled_on_server << " doubled on the server, " << counter_mismatch
            << " counter mismatches, median position error " << median(position_errors) << " m" << std::endl;
  ASSERT_GE(commands, (last - first + 1) * 3 / 4) << "the player hardly acted\n" << r.diagnostics;
  EXPECT_EQ(missing_decisions, 0);
  EXPECT_EQ(doubled_decisions, 0);
  EXPECT_EQ(late_or_lost, 0);
  EXPECT_EQ(doubled_on_server, 0);
  EXPECT_EQ(counter_mismatch, 0);
  EXPECT_LT(median(position_errors), 0.5);
}

// The real program (build/bin/player, its own decisions): one datagram per cycle, never two body
// commands in one cycle, none arriving late into the next cycle.
TEST(LiveRealTime, RealPlayerSendsOneDatagramPerCycle) {
  ScenarioSpec spec;
  spec.real_player = true;
  spec.synch = false;
  spec.placement = {Vec2(-30.0, 5.0), 0.0, Vec2(-22.0, 0.0), Vec2(0.3, 0.0)};
  spec.cycles = 50;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  const int first = r.start_time + 2, last = r.start_time + spec.cycles - 3;
  const auto arrived = arrivalsByCycle(r.rcl_lines, "Live_1");
  int silent = 0, doubled = 0, double_body = 0, body = 0;
  for (int t = first; t <= last; ++t) {
    const auto a = arrived.find(t);
    const Arrivals got = a == arrived.end() ? Arrivals{} : a->second;
    silent += got.datagrams == 0 ? 1 : 0;
    doubled += got.datagrams > 1 ? 1 : 0;
    double_body += got.body_commands > 1 ? 1 : 0;
    body += got.body_commands;
  }
  std::cout << "[live] real player, real time, cycles " << first << ".." << last << ": " << body
            << " body commands, " << silent << " cycles without a datagram, " << doubled
            << " cycles with two or more datagrams, " << double_body << " cycles with two body commands"
            << std::endl;
  ASSERT_GT(body, 0) << r.diagnostics;
  EXPECT_EQ(silent, 0);
  EXPECT_EQ(doubled, 0);
  EXPECT_EQ(double_body, 0);
}

}  // namespace
}  // namespace pg::live
