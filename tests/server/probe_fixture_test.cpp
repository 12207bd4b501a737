// Issue 22's fidelity fixtures: what scripts/server_probe.py's player and trainer (and, in the
// probe-olcoach-v* records, an online coach) received from a real rcssserver 19
// (tests/data/rcssserver-19/probe-*.log): players of protocol 7, 9 and 13, the same with fullstate
// on for 7 and 9, online coaches of 5, 6, 7, 9, 13 and 19 beside a v19 player, and the scenarios:
// a coach saying in every phase under small freeform windows (5, 7, 19), a rival player's foul seen
// by coaches of 13, 14 and 19, and the same with fixed team names. The same script
// against our server must give every message equal, phase by phase, except the change fields of
// landmarks and the ball that both servers draw at random (and the server's own ports).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>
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
  std::string server_args;  // beside the record's common settings, space-separated ("" for none)
  std::string probe_args = {};  // the probe's scenario options (--coach-says-every-phase, --rival)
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
    std::istringstream extra(probe.server_args);
    for (std::string a; extra >> a;) args.push_back(a);
    TestServer server(args);
    std::string command = "python3 " + kProbe.string() + " record --out " + ours.string() + " --version " +
                          std::to_string(probe.version) + " --port " + std::to_string(server.port()) +
                          " --coach-port " + std::to_string(server.trainerPort());
    if (probe.olcoach_version > 0)
      command += " --olcoach-version " + std::to_string(probe.olcoach_version) + " --olcoach-port " +
                 std::to_string(server.onlineCoachPort());
    if (!probe.probe_args.empty()) command += " " + probe.probe_args;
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

// The settings of the scenario records (scripts/server_probe.py --coach-says-every-phase, --rival).
constexpr const char* kWindows =
    "server::freeform_wait_period=4 server::freeform_send_period=2 server::say_coach_cnt_max=6 "
    "server::clang_mess_delay=2";
constexpr const char* kFoulSeen = "server::foul_detect_probability=1";
constexpr const char* kFixedNames =
    "server::foul_detect_probability=1 server::fixed_teamname_l=Anon_L server::fixed_teamname_r=Anon_R";

INSTANTIATE_TEST_SUITE_P(Records, ProbeFixture,
                         ::testing::Values(Probe{"v7", 7, 0, ""}, Probe{"v9", 9, 0, ""}, Probe{"v13", 13, 0, ""},
                                           Probe{"v7-fullstate", 7, 0, "server::fullstate_l=true"},
                                           Probe{"v9-fullstate", 9, 0, "server::fullstate_l=true"},
                                           Probe{"olcoach-v5", 19, 5, ""}, Probe{"olcoach-v6", 19, 6, ""},
                                           Probe{"olcoach-v7", 19, 7, ""}, Probe{"olcoach-v9", 19, 9, ""},
                                           Probe{"olcoach-v13", 19, 13, ""}, Probe{"olcoach-v19", 19, 19, ""},
                                           // Freeform windows 4/2, at most 6, heard 2 cycles later.
                                           Probe{"olcoach-v5-windows", 19, 5, kWindows, "--coach-says-every-phase"},
                                           Probe{"olcoach-v7-windows", 19, 7, kWindows, "--coach-says-every-phase"},
                                           Probe{"olcoach-v19-windows", 19, 19, kWindows, "--coach-says-every-phase"},
                                           // A rival's foul: " f" and " y" from coach version 14 on.
                                           Probe{"olcoach-v13-rival", 19, 13, kFoulSeen, "--rival"},
                                           Probe{"olcoach-v14-rival", 19, 14, kFoulSeen, "--rival"},
                                           Probe{"olcoach-v19-rival", 19, 19, kFoulSeen, "--rival"},
                                           Probe{"olcoach-v19-fixed", 19, 19, kFixedNames, "--rival"}),
                         [](const auto& param_info) {
                           std::string name = param_info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace pg::server
