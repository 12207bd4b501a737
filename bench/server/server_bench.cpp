// Throughput of soccer_server in synch mode: 22 minimal scripted clients (one thread, one poll loop)
// play a full 6000-cycle game against an in-process server (its own thread). Prints cycles/second.
//   server_bench [--cycles-per-half N] [--logs] [--seed N]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "server/app/options.h"
#include "server/app/server_app.h"
#include "server/net/scripted_players.h"

using namespace std::chrono;

namespace {
// CPU time (user + system) of the calling thread, in seconds.
double threadCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}
}  // namespace

int main(int argc, char** argv) {
  int half_seconds = 300;  // 3000 cycles per half
  bool logs = false;
  std::string seed = "1";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cycles-per-half" && i + 1 < argc) half_seconds = std::max(1, std::atoi(argv[++i]) / 10);
    else if (a == "--logs") logs = true;
    else if (a == "--seed" && i + 1 < argc) seed = argv[++i];
    else {
      std::cerr << "usage: server_bench [--cycles-per-half N] [--logs] [--seed N]\n";
      return 64;
    }
  }
  const auto log_dir = std::filesystem::temp_directory_path() / "pg_server_bench";
  std::filesystem::create_directories(log_dir);
  std::vector<std::string> args = {"server::port=0", "server::coach_port=0", "server::olcoach_port=0",
                                   "server::synch_mode=true", "server::auto_mode=true",
                                   "server::half_time=" + std::to_string(half_seconds), "server::nr_extra_halfs=0",
                                   "server::penalty_shoot_outs=false",
                                   "server::kick_off_wait=1", "server::game_over_wait=1", "server::connect_wait=100000",
                                   "server::game_log_dir=" + log_dir.string(), "server::text_log_dir=" + log_dir.string(),
                                   std::string("server::game_logging=") + (logs ? "true" : "false"),
                                   std::string("server::text_logging=") + (logs ? "true" : "false"), "--seed", seed,
                                   "--pregame-pause-ms", "20"};
  auto parsed = pg::server::parseServerOptions(args);
  if (!parsed.options) {
    std::cerr << parsed.error << '\n';
    return 1;
  }
  std::ostringstream out, err;
  pg::server::ServerApp app(std::move(*parsed.options), out, err);
  if (auto e = app.start()) {
    std::cerr << *e << '\n';
    return 1;
  }
  double server_cpu = 0;
  std::thread server([&] {
    app.run();
    server_cpu = threadCpuSeconds();
  });

  pg::server::ScriptedPlayers players;
  for (const char* team : {"Left", "Right"})
    if (auto e = players.connect(app.playerPort(), team, 11)) {
      std::cerr << *e << '\n';
      app.requestStop();
      server.join();
      return 1;
    }
  const auto script = [](const pg::server::ScriptedPlayer& p, int think) -> std::string {
    switch ((think + p.unum) % 3) {
      case 0: return "(dash 60)";
      case 1: return "(turn 20)";
      default: return "(turn_neck 10)";
    }
  };
  const auto start = steady_clock::now();
  const double client_cpu_start = threadCpuSeconds();
  const long thinks = players.serve(script, milliseconds(2000));
  const double client_cpu = threadCpuSeconds() - client_cpu_start;
  const double seconds = duration<double>(steady_clock::now() - start).count() - 2.0;  // minus the idle timeout
  server.join();
  const int cycles = app.simulation().state().game.time;
  long sees = 0, bodies = 0;
  for (const auto& p : players.players()) {
    sees += p->sees;
    bodies += p->sense_bodies;
  }
  std::printf("server_bench: %d cycles (game time) in %.2f s = %.0f cycles/s; %ld thinks, %ld sense_body, %ld see "
              "received by 22 clients; logs %s\n",
              cycles, seconds, cycles / seconds, thinks, bodies, sees, logs ? "on" : "off");
  const auto& prof = app.profile();
  const double per_cycle_server = 1e6 * server_cpu / cycles, per_cycle_clients = 1e6 * client_cpu / cycles;
  std::printf("CPU per cycle: server thread %.1f us, 22 clients (one thread) %.1f us; bound on 2 idle cores "
              "(threads overlapped) %.0f cycles/s, one core %.0f cycles/s\n",
              per_cycle_server, per_cycle_clients, 1e6 / std::max(per_cycle_server, per_cycle_clients),
              1e6 / (per_cycle_server + per_cycle_clients));
  std::printf("server thread per cycle (%ld steps): step %.1f us, sensors %.1f us (of which sending %.1f us), "
              "execute commands %.1f us, think-phase wait/receive %.1f us\n",
              prof.cycles, 1e6 * prof.step_s / static_cast<double>(prof.cycles),
              1e6 * prof.sensors_s / static_cast<double>(prof.cycles),
              1e6 * prof.send_s / static_cast<double>(prof.cycles),
              1e6 * prof.execute_s / static_cast<double>(prof.cycles),
              1e6 * prof.wait_s / static_cast<double>(prof.cycles));
  std::printf("%s", out.str().c_str());
  return 0;
}
