#include "fault_support.h"

#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace pg::faults {
namespace fs = std::filesystem;

int freeUdpPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  ::close(fd);
  return ntohs(addr.sin_port);
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& output) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

std::optional<int> waitUntil(pid_t pid, Clock::time_point deadline) {
  while (true) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (r < 0) return -1;
    if (Clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void killAndReap(pid_t pid) {
  if (pid <= 0) return;
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int countLinesStartingWith(const fs::path& path, const std::string& prefix) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

bool waitForLines(const fs::path& path, const std::string& prefix, int lines, Clock::time_point deadline) {
  while (Clock::now() < deadline) {
    if (countLinesStartingWith(path, prefix) >= lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

fs::path binDir() { return PASSGRAD_BIN_DIR; }
fs::path sourceDir() { return PASSGRAD_SOURCE_DIR; }

bool programsBuilt(const std::vector<std::string>& names) {
  for (const auto& n : names)
    if (!fs::exists(binDir() / n)) return false;
  return true;
}

fs::path testDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("pg_faults_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> synchServerArgs(int port, const fs::path& log_dir, double half_time, int seed) {
  const auto p = [](const char* name, const std::string& v) { return std::string("server::") + name + "=" + v; };
  std::ostringstream half;
  half << half_time;
  return {(binDir() / "soccer_server").string(), p("port", std::to_string(port)), p("coach_port", "0"),
          p("olcoach_port", "0"), p("synch_mode", "true"), p("auto_mode", "true"), p("half_time", half.str()),
          p("nr_extra_halfs", "0"), p("penalty_shoot_outs", "false"), p("kick_off_wait", "10"),
          p("game_over_wait", "10"), p("game_logging", "true"), p("game_log_dir", log_dir.string()),
          p("text_logging", "false"), "--seed", std::to_string(seed)};
}

std::vector<std::string> playerArgs(int port, const std::string& team, int unum, const std::string& policy,
                                    const fs::path& weights, double server_timeout_s) {
  const fs::path root = sourceDir();
  std::ostringstream timeout;
  timeout << server_timeout_s;
  std::vector<std::string> args{(binDir() / "player").string(), "--host", "127.0.0.1", "--port", std::to_string(port),
                                "--team", team, "--seed", std::to_string(team == "Alpha" ? 11 : 61), "--policy", policy,
                                "--episode-log", "none", "--weights", weights.string(),
                                "--conf", (root / "conf/player.conf").string(),
                                "--formations", (root / "conf/formations.conf").string(),
                                "--learning-conf", (root / "conf/learning.conf").string(),
                                "--server-timeout", timeout.str()};
  if (unum == 1) args.push_back("--goalie");
  return args;
}

std::vector<pid_t> startTeam(int port, const std::string& team, const std::string& policy, const fs::path& weights,
                             double server_timeout_s, const fs::path& dir) {
  std::vector<pid_t> pids;
  for (int unum = 1; unum <= 11; ++unum) {
    const fs::path out = dir / (team + "-" + std::to_string(unum) + ".out");
    pids.push_back(spawn(playerArgs(port, team, unum, policy, weights, server_timeout_s), out));
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while (Clock::now() < deadline && readFile(out).find("connected as") == std::string::npos)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pids;
}

}  // namespace pg::faults
