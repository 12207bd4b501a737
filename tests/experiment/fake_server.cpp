// A stand-in for the soccer server in the experiment tests: it takes the server's command line, opens
// the player port, collects the (init TEAM ...) datagrams, writes a game log whose final score follows
// from player::random_seed, prints the RESULT line and exits. fake::hang=true makes it never end;
// fake::crash_seed=S makes the game with that seed end without a log or a result (exit code 3);
// fake::crash_once=FILE does that once: when FILE does not exist yet (it creates it);
// fake::end_cycle=C ends the game log at cycle C instead of 6000 (a server stopped early).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "scheduling_note.h"

int main(int argc, char** argv) {
  std::map<std::string, std::string> options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    if (eq != std::string::npos) options[arg.substr(0, eq)] = arg.substr(eq + 1);
  }
  const int port = std::stoi(options.at("server::port"));
  const std::filesystem::path dir = options.at("server::game_log_dir");
  const long seed = std::stol(options.at("player::random_seed"));
  const bool hang = options["fake::hang"] == "true";
  const bool crash = options.count("fake::crash_seed") && std::stol(options["fake::crash_seed"]) == seed;
  pg::experiment::testing::writeSchedulingNote(dir, "server");

  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    std::perror("fake_server: bind");
    return 1;
  }
  timeval wait{0, 200000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
  std::vector<std::string> teams;
  int inits = 0;
  const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(8);
  std::map<std::string, int> seated;  // players per team: the next uniform number, in connection order
  while (inits < 22 && std::chrono::steady_clock::now() < limit) {
    char buffer[512];
    sockaddr_in from{};
    socklen_t from_size = sizeof from;
    const ssize_t n = ::recvfrom(fd, buffer, sizeof buffer - 1, 0, reinterpret_cast<sockaddr*>(&from), &from_size);
    if (n <= 0) continue;
    const std::string message(buffer, static_cast<std::size_t>(n));
    if (message.rfind("(init ", 0) != 0) continue;
    ++inits;
    const std::string team = message.substr(6, message.find(' ', 6) - 6);
    if (std::find(teams.begin(), teams.end(), team) == teams.end()) teams.push_back(team);
    const char side = teams.front() == team ? 'l' : 'r';
    const std::string reply = std::string("(init ") + side + " " + std::to_string(++seated[team]) + " before_kick_off)";
    ::sendto(fd, reply.data(), reply.size(), 0, reinterpret_cast<const sockaddr*>(&from), from_size);
  }
  std::cout << "fake_server: " << inits << " players" << std::endl;
  while (hang) std::this_thread::sleep_for(std::chrono::seconds(1));
  if (crash) return 3;
  if (options.count("fake::crash_once") && !std::filesystem::exists(options["fake::crash_once"])) {
    std::ofstream(options["fake::crash_once"]) << "crashed once\n";
    return 3;
  }
  if (teams.size() < 2) teams.resize(2, "null");
  const long left = seed % 3, right = (seed / 3) % 3;
  const auto rcg = dir / (teams[0] + "_" + std::to_string(left) + "-vs-" + teams[1] + "_" + std::to_string(right) + ".rcg");
  const std::string end = options.count("fake::end_cycle") ? options["fake::end_cycle"] : "6000";
  std::ofstream(dir / "incomplete.rcg") << "ULG6\n(show 1 ((b) 0 0 0 0))\n(team 1 " << teams[0] << ' ' << teams[1]
                                        << " 0 0)\n(show " << end << " ((b) 0 0 0 0))\n(team " << end << ' '
                                        << teams[0] << ' ' << teams[1] << ' ' << left << ' ' << right << ")\n";
  std::filesystem::rename(dir / "incomplete.rcg", rcg);
  std::ofstream(dir / "fake.rcl") << "text log\n";
  std::cout << "RESULT " << teams[0] << ' ' << left << ' ' << right << ' ' << teams[1] << std::endl;
  return 0;
}
