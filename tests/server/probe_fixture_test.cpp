// Issue 22's fidelity fixtures: what scripts/server_probe.py's player and trainer received from a
// real rcssserver 19 as protocol 7, 9 and 13 clients (tests/data/rcssserver-19/probe-v*.log). The
// same script against our server must give every message equal, phase by phase, except the change
// fields of landmarks and the ball that both servers draw at random (and the server's own ports).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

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

class ProbeFixture : public ::testing::TestWithParam<int> {};

TEST_P(ProbeFixture, OurServerSendsWhatRcssserverSent) {
  if (run("python3 -c 'pass' > /dev/null 2>&1") != 0) GTEST_SKIP() << "needs python3";
  const int version = GetParam();
  const fs::path capture = kData / "rcssserver-19" / ("probe-v" + std::to_string(version) + ".log");
  ASSERT_TRUE(fs::exists(capture)) << capture;
  const fs::path ours = fs::temp_directory_path() / ("pg_probe_v" + std::to_string(version) + "_" +
                                                     std::to_string(::getpid()) + ".log");
  {
    // The record's settings (src/server/README.md): noise off, the same player types, trainer allowed.
    TestServer server({"server::synch_mode=true", "server::coach_w_referee=true", "server::player_rand=0",
                       "server::ball_rand=0", "server::kick_rand=0", "server::wind_rand=0", "player::random_seed=42"});
    ASSERT_EQ(run("python3 " + kProbe.string() + " record --out " + ours.string() + " --version " +
                  std::to_string(version) + " --port " + std::to_string(server.port()) + " --coach-port " +
                  std::to_string(server.trainerPort()) + " > " + ours.string() + ".out 2>&1"),
              0);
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

INSTANTIATE_TEST_SUITE_P(Versions, ProbeFixture, ::testing::Values(7, 9, 13),
                         [](const auto& param_info) { return "v" + std::to_string(param_info.param); });

}  // namespace
}  // namespace pg::server
