// Issue 22's fidelity fixtures: what scripts/server_probe.py's player and trainer (and, in the
// probe-olcoach-v* records, an online coach) received from a real rcssserver 19
// (tests/data/rcssserver-19/probe-*.log): players of protocol 7, 9 and 13, the same with fullstate
// on for 7 and 9, and online coaches of 5, 6, 7, 9, 13 and 19 beside a v19 player. The same script
// against our server must give every message equal, phase by phase, except the change fields of
// landmarks and the ball that both servers draw at random (and the server's own ports).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "test_server.h"

namespace pg::server {
namespace {

using testing::TestServer;
namespace fs = std::filesystem;

const fs::path kData = PASSGRAD_TEST_DATA_DIR;
const fs::path kProbe = kData / ".." / ".." / "scripts" / "server_probe.py";

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Probe {
  std::string name;        // the record is probe-NAME.log
  int version;             // the player's and the trainer's
  int olcoach_version;     // 0: no online coach
  std::string server_arg;  // beside the record's common settings ("" for none)
};

void PrintTo(const Probe& probe, std::ostream* os) { *os << probe.name; }

class ProbeFixture : public ::testing::TestWithParam<Probe> {};

TEST_P(ProbeFixture, OurServerSendsWhatRcssserverSent) {
  if (run("python3 -c 'pass' > /dev/null 2>&1") != 0) GTEST_SKIP() << "needs python3";
  const Probe& probe = GetParam();
  const fs::path capture = kData / "rcssserver-19" / ("probe-" + probe.name + ".log");
  ASSERT_TRUE(fs::exists(capture)) << capture;
  const fs::path ours = fs::temp_directory_path() / ("pg_probe_" + probe.name + "_" + std::to_string(::getpid()) + ".log");
  {
    // The record's settings (src/server/README.md): noise off, the same player types, trainer allowed.
    std::vector<std::string> args = {"server::synch_mode=true", "server::coach_w_referee=true", "server::player_rand=0",
                                     "server::ball_rand=0",     "server::kick_rand=0",          "server::wind_rand=0",
                                     "player::random_seed=42"};
    if (!probe.server_arg.empty()) args.push_back(probe.server_arg);
    TestServer server(args);
    std::string command = "python3 " + kProbe.string() + " record --out " + ours.string() + " --version " +
                          std::to_string(probe.version) + " --port " + std::to_string(server.port()) +
                          " --coach-port " + std::to_string(server.trainerPort());
    if (probe.olcoach_version > 0)
      command += " --olcoach-version " + std::to_string(probe.olcoach_version) + " --olcoach-port " +
                 std::to_string(server.onlineCoachPort());
    ASSERT_EQ(run(command + " > " + ours.string() + ".out 2>&1"), 0);
  }
  const fs::path report = ours.string() + ".compare";
  const int differ = run("python3 " + kProbe.string() + " compare --strict --ignore-ports " + capture.string() + " " +
                         ours.string() + " > " + report.string() + " 2>&1");
  std::string text;
  if (FILE* f = std::fopen(report.c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    std::fclose(f);
  }
  EXPECT_EQ(differ, 0) << text;
  EXPECT_NE(text.find(" messages equal, 0 differ"), std::string::npos) << text;
  if (!HasFailure()) {
    fs::remove(ours);
    fs::remove(ours.string() + ".out");
    fs::remove(report);
  }
}

INSTANTIATE_TEST_SUITE_P(Records, ProbeFixture,
                         ::testing::Values(Probe{"v7", 7, 0, ""}, Probe{"v9", 9, 0, ""}, Probe{"v13", 13, 0, ""},
                                           Probe{"v7-fullstate", 7, 0, "server::fullstate_l=true"},
                                           Probe{"v9-fullstate", 9, 0, "server::fullstate_l=true"},
                                           Probe{"olcoach-v5", 19, 5, ""}, Probe{"olcoach-v6", 19, 6, ""},
                                           Probe{"olcoach-v7", 19, 7, ""}, Probe{"olcoach-v9", 19, 9, ""},
                                           Probe{"olcoach-v13", 19, 13, ""}, Probe{"olcoach-v19", 19, 19, ""}),
                         [](const auto& param_info) {
                           std::string name = param_info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace pg::server
