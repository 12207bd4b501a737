// The soccer_server executable: command-line errors, a port already in use, and SIGINT/SIGTERM
// ending the game cleanly (logs renamed, RESULT printed).
#include <gtest/gtest.h>
#include <signal.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "server/app/options.h"
#include "server/net/udp_client.h"

namespace pg::server {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kServer = std::string(PASSGRAD_BIN_DIR) + "/soccer_server";

struct Process {
  pid_t pid = -1;
  fs::path out, err;
  std::string readOut() const { return read(out); }
  std::string readErr() const { return read(err); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // Waits until the server printed its start line (its signal handlers are installed by then).
  bool waitUntilStarted() const {
    for (int i = 0; i < 500; ++i) {
      if (readOut().find("soccer_server: players on") != std::string::npos) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
  int wait() const {
    int status = 0;
    for (int i = 0; i < 1000; ++i) {
      const pid_t r = ::waitpid(pid, &status, WNOHANG);
      if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      std::this_thread::sleep_for(10ms);
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return -1;
  }
};

Process spawn(const std::vector<std::string>& args, const fs::path& dir) {
  Process p;
  p.out = dir / "out.txt";
  p.err = dir / "err.txt";
  p.pid = ::fork();
  if (p.pid == 0) {
    std::freopen(p.out.c_str(), "w", stdout);
    std::freopen(p.err.c_str(), "w", stderr);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(kServer.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::chdir(dir.c_str());
    ::execv(kServer.c_str(), argv.data());
    ::_exit(127);
  }
  return p;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_ = fs::temp_directory_path() / ("pg_cli_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
};

TEST(ServerOptions, ParsesRcssserverSyntax) {
  const auto r = parseServerOptions({"server::synch_mode=true", "server::half_time=10", "player::random_seed=42",
                                     "--seed", "7", "--host", "127.0.0.2"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_TRUE(r.options->sp.synch_mode);
  EXPECT_EQ(r.options->sp.half_time, 10);
  EXPECT_EQ(r.options->pp.random_seed, 42);
  EXPECT_EQ(r.options->seed, 7u);
  EXPECT_EQ(r.options->host, "127.0.0.2");
  const auto alias = parseServerOptions({"server::random_seed=9"});
  ASSERT_TRUE(alias.options);
  EXPECT_EQ(alias.options->seed, 9u);
}

TEST(ServerOptions, CatchRulesAreNineteensUnlessThirteenIsAsked) {
  const auto plain = parseServerOptions({"server::synch_mode=true"});
  ASSERT_TRUE(plain.options) << plain.error;
  EXPECT_EQ(plain.options->catch_rules, CatchRules::Rcssserver19);
  const auto era = parseServerOptions({"--catch-rules", "13"});
  ASSERT_TRUE(era.options) << era.error;
  EXPECT_EQ(era.options->catch_rules, CatchRules::Rcssserver13);
}

TEST(ServerOptions, RejectsMalformedArguments) {
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--seed"}, {"--seed", "x"}, {"server::half_time=abc"}, {"server::half_time"},
        {"--catch-rules"}, {"--catch-rules", "14"},
        {"bogus"}, {"--conf", "/nonexistent/file.conf"}, {"team::x=1"}}) {
    const auto r = parseServerOptions(bad);
    EXPECT_FALSE(r.options) << bad[0];
    EXPECT_FALSE(r.error.empty());
  }
}

TEST_F(CliTest, AConfFileCanSetTheCatchRulesAndTheCommandLineWins) {
  std::ofstream(dir_ / "era.conf") << "server::drop_ball_time = 200\nsoccer_server::catch_rules = 13\n";
  const auto era = parseServerOptions({"--conf", (dir_ / "era.conf").string()});
  ASSERT_TRUE(era.options) << era.error;
  EXPECT_EQ(era.options->catch_rules, CatchRules::Rcssserver13);
  EXPECT_EQ(era.options->sp.drop_ball_time, 200);
  const auto overridden = parseServerOptions({"--catch-rules", "19", "--conf", (dir_ / "era.conf").string()});
  ASSERT_TRUE(overridden.options) << overridden.error;
  EXPECT_EQ(overridden.options->catch_rules, CatchRules::Rcssserver19);
  // The project's own era file is read as it is shipped.
  const auto shipped = parseServerOptions({"--conf", std::string(PASSGRAD_SOURCE_DIR) + "/conf/server/rcssserver-13.conf"});
  ASSERT_TRUE(shipped.options) << shipped.error;
  EXPECT_EQ(shipped.options->catch_rules, CatchRules::Rcssserver13);
  for (const char* bad : {"soccer_server::catch_rules = 12\n", "soccer_server::speed = 2\n", "team::x = 1\n"}) {
    std::ofstream(dir_ / "bad.conf") << bad;
    const auto r = parseServerOptions({"--conf", (dir_ / "bad.conf").string()});
    EXPECT_FALSE(r.options) << bad;
    EXPECT_NE(r.error.find("bad.conf:1: "), std::string::npos) << r.error;
  }
}

TEST_F(CliTest, ReadsAConfFile) {
  std::ofstream(dir_ / "s.conf") << "# test\nserver::synch_mode = true\nhalf_time = 20\nplayer::pt_max = 2\n";
  const auto r = parseServerOptions({"--conf", (dir_ / "s.conf").string(), "server::half_time=30"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_TRUE(r.options->sp.synch_mode);
  EXPECT_EQ(r.options->sp.half_time, 30);  // the command line wins over the file
  EXPECT_EQ(r.options->pp.pt_max, 2);
}

TEST_F(CliTest, BadArgumentsGiveUsageAndExitCode64) {
  const Process p = spawn({"server::half_time=ten"}, dir_);
  EXPECT_EQ(p.wait(), 64);
  EXPECT_NE(p.readErr().find("half_time"), std::string::npos) << p.readErr();
  EXPECT_NE(p.readErr().find("usage: soccer_server"), std::string::npos);
}

TEST_F(CliTest, PortInUseIsAClearError) {
  UdpClient holder;  // occupies a port
  ASSERT_TRUE(holder.ok());
  holder.sendTo("(hello)", 9);  // learn nothing; we just need its local port
  sockaddr_in local{};
  socklen_t len = sizeof local;
  ::getsockname(holder.fd(), reinterpret_cast<sockaddr*>(&local), &len);
  const int port = ntohs(local.sin_port);
  const Process p = spawn({"server::port=" + std::to_string(port), "server::coach_port=0", "server::olcoach_port=0",
                           "server::game_logging=false", "server::text_logging=false"},
                          dir_);
  EXPECT_EQ(p.wait(), 69);
  EXPECT_NE(p.readErr().find("already in use"), std::string::npos) << p.readErr();
}

TEST_F(CliTest, SigintEndsTheGameAndWritesTheLogs) {
  const Process p = spawn({"server::port=0", "server::coach_port=0", "server::olcoach_port=0",
                           "server::synch_mode=true", "server::game_log_dated=false", "server::text_log_dated=false"},
                          dir_);
  ASSERT_TRUE(p.waitUntilStarted());
  std::this_thread::sleep_for(100ms);
  ::kill(p.pid, SIGINT);
  EXPECT_EQ(p.wait(), 0);
  EXPECT_NE(p.readOut().find("RESULT null 0 0 null"), std::string::npos) << p.readOut() << p.readErr();
  EXPECT_TRUE(fs::exists(dir_ / "null-vs-null.rcg"));
  EXPECT_TRUE(fs::exists(dir_ / "null-vs-null.rcl"));
  EXPECT_FALSE(fs::exists(dir_ / "incomplete.rcg"));
}

// With nobody to wait for, a synch cycle never enters the think-phase poll; the signal must still end it
// (it once ran on at full CPU, deaf to SIGTERM, after its players had gone).
TEST_F(CliTest, SigtermEndsASynchServerWithNobodyToWaitFor) {
  const Process p = spawn({"server::port=0", "server::coach_port=0", "server::olcoach_port=0",
                           "server::synch_mode=true", "server::game_logging=false", "server::text_logging=false",
                           "--pregame-pause-ms", "0"},
                          dir_);
  ASSERT_TRUE(p.waitUntilStarted());
  std::this_thread::sleep_for(100ms);
  ::kill(p.pid, SIGTERM);
  EXPECT_EQ(p.wait(), 0);
  EXPECT_NE(p.readOut().find("RESULT "), std::string::npos) << p.readOut() << p.readErr();
}

TEST_F(CliTest, SigtermEndsARealTimeServer) {
  const Process p = spawn({"server::port=0", "server::coach_port=0", "server::olcoach_port=0",
                           "server::game_logging=false", "server::text_logging=false"},
                          dir_);
  ASSERT_TRUE(p.waitUntilStarted());
  std::this_thread::sleep_for(100ms);
  ::kill(p.pid, SIGTERM);
  EXPECT_EQ(p.wait(), 0);
  EXPECT_NE(p.readOut().find("RESULT "), std::string::npos);
}

}  // namespace
}  // namespace pg::server
