// A stand-in for the player in the experiment tests. It sends (init TEAM ...) to the server port and,
// as a learning midfielder (numbers 6..9, from the fake server's init reply),
// adds one to the game count in its weights file and appends one episode row at once, as a player
// that saves during the game would. Then it waits until the server has gone.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>

#include "scheduling_note.h"

namespace {

bool portFree(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return free;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> options;
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) == 0 && std::string(argv[i + 1]).rfind("--", 0) != 0) options[arg] = argv[++i];
  }
  const int port = std::stoi(options.at("--port"));
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const std::string init = "(init " + options.at("--team") + " (version 19))";
  ::sendto(fd, init.data(), init.size(), 0, reinterpret_cast<sockaddr*>(&address), sizeof address);
  // The number comes from the server's reply (connection order), as for the real player.
  timeval wait{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
  char reply[128] = {};
  char side = '?';
  int unum = 0;
  if (::recv(fd, reply, sizeof reply - 1, 0) <= 0 || std::sscanf(reply, "(init %c %d", &side, &unum) != 2) return 1;
  // --fake-silent-unum N: player N leaves at once, quietly, without saying it connected (a player the
  // runner must not wait for; exit 0, since a player that exits with an error fails the game).
  if (options.count("--fake-silent-unum") && std::stoi(options["--fake-silent-unum"]) == unum) return 0;
  // The runner starts the next player once this one says so, as the real player does after the init
  // reply. One write, so that the team's lines do not interleave.
  std::cerr << ("player: connected as " + std::string(1, side) + " " + std::to_string(unum) + "\n") << std::flush;
  if (options.count("--log-dir"))
    pg::experiment::testing::writeSchedulingNote(options["--log-dir"], std::string("player_") + side + std::to_string(unum));

  if (options["--policy"] == "learn" && unum >= 6 && unum <= 9) {
    const std::filesystem::path dir = options.at("--weights");
    std::filesystem::create_directories(dir);
    const auto file = dir / ("midfielder_" + std::to_string(unum) + ".weights");
    int games = 0;
    std::ifstream(file) >> games;
    std::ofstream(file.string() + ".tmp") << games + 1 << "\n";
    std::filesystem::rename(file.string() + ".tmp", file);
    std::string log = options.at("--episode-log");
    log.replace(log.find("{unum}"), 6, std::to_string(unum));
    const bool fresh = !std::filesystem::exists(log);
    std::ofstream out(log, std::ios::app);
    if (fresh) out << "episode,begin,end,L,r,decisions,w1,w2,w3,w4,w5\n";
    const double w = games + 1;
    out << games + 1 << ",0,10,10," << -1.0 / (games + 2) << ",1," << w << ',' << 2 * w << ',' << 3 * w << ','
        << 4 * w << ',' << 5 * w << "\n";
  }
  if (options.count("--decision-log") && unum >= 6 && unum <= 9) {
    // One decision per midfielder: 6 dribbles, 7 passes back to the goalkeeper, 8 and 9 pass forward.
    std::string log = options.at("--decision-log");
    log.replace(log.find("{unum}"), 6, std::to_string(unum));
    std::filesystem::create_directories(std::filesystem::path(log).parent_path());
    std::ofstream out(log);
    out << "cycle,options,action,receiver,passer_x,passer_y,target_x,target_y,probability,u1,u2,u3,u4,u5\n";
    if (unum == 6) out << "10,11,dribble,6,0,0,0,0,0.5,10,5,9,2,9\n";
    else if (unum == 7) out << "10,11,pass,1,-20,0,-50,0,1,10,10,10,2,8\n";
    else out << "10,11,pass,10,0,0,10,0,1,10,5,9,2,9\n";
  }
  const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!portFree(port) && std::chrono::steady_clock::now() < limit)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return 0;
}
