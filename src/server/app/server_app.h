#pragma once
// The whole server process around the simulation core: the UDP ports and one socket per client,
// the init handshake, command delivery, the sensors after every step, the game and text logs, the
// auto-mode referee and the end of the game. A Timer (real time or synch) drives the cycles.
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <array>
#include <atomic>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "server/app/auto_mode.h"
#include "server/app/freeform_limits.h"
#include "server/app/options.h"
#include "server/app/see_places.h"
#include "server/app/timer.h"
#include "server/core/simulation.h"
#include "server/log/rcg_writer.h"
#include "server/log/rcl_writer.h"
#include "server/net/datagram_poller.h"
#include "server/net/udp_socket.h"
#include "server/sensors/aural_sensor.h"
#include "server/sensors/message_buffer.h"
#include "server/sensors/visual_sensor.h"

namespace pg::server {

// Where the server's wall time goes (for the benchmark).
struct ServerProfile {
  double step_s = 0;     // simulation step + referee/auto mode
  double sensors_s = 0;  // building and sending sense_body/hear/see
  double send_s = 0;     // of which sending (the burst after all are built)
  double execute_s = 0;  // executing received commands
  double wait_s = 0;     // think phases: waiting for and receiving datagrams
  long cycles = 0;
};

class ServerApp final : public CycleLoop {
 public:
  // `out` gets the result line and progress messages, `err` the errors.
  ServerApp(ServerOptions options, std::ostream& out, std::ostream& err);
  ~ServerApp() override;

  // Binds the ports and opens the logs; an error text (port in use, bad log dir) on failure.
  std::optional<std::string> start();
  // Plays until the game ends (auto mode), a signal arrives or requestStop(); returns the exit code.
  int run();
  // Thread-safe: ends the game at the next opportunity (tests; signals use the same path).
  void requestStop();

  int playerPort() const { return player_port_; }
  int trainerPort() const { return trainer_port_; }
  int onlineCoachPort() const { return olcoach_port_; }
  const Simulation& simulation() const { return sim_; }
  std::string finalGameLog() const { return final_rcg_; }
  std::string finalTextLog() const { return final_rcl_; }
  const ServerProfile& profile() const { return profile_; }

  // CycleLoop
  bool finished() const override { return finished_; }
  void poll(Clock::time_point deadline, bool stop_when_all_done) override;
  void step() override;
  void beginThink() override;
  bool allDone() const override;
  void missedCycle() override;
  Clock::duration minimumThinkTime() const override;
  // Synch auto mode before the first kick-off with players still missing: the game waits for them.
  bool holdingForTeams() const;

 private:
  struct Client {
    std::shared_ptr<UdpSocket> socket;
    UdpEndpoint peer;
    bool done = false;
    bool waited = false;                // sent (think) this cycle
    // rcssserver's one see counter: visual ticks (without synch see) or steps (with it) since the
    // last see or the init; a change_view changes only the interval it is compared with.
    int visual_count = 0;
    std::vector<std::string> pending;   // synch mode: datagrams kept until the step, in arrival order
    std::string init_text;              // the (init ...) that seated this player
    int clang_min = 0, clang_max = 0;   // coach-language versions declared by (clang (ver MIN MAX))
  };
  struct Trainer : Client {
    bool eye = false;
    bool ear = false;  // (ear on): referee messages reach the trainer only then, as on rcssserver
    double version = 19.0;
  };

  void onInitPort(const UdpEndpoint& from, std::string_view bytes);
  void onPlayerDatagram(int index, std::string_view bytes);
  void onTrainerPort(const UdpEndpoint& from, std::string_view bytes);
  void onTrainerDatagram(std::string_view bytes);
  void onOnlineCoachPort(const UdpEndpoint& from, std::string_view bytes);

  // Online coaches (online_coaches.cpp): one per team, on olcoach_port, then on their own socket.
  struct OnlineCoach : Client {
    Side side = Side::Left;
    bool eye = false;
    double version = 19.0;
    struct Freeform {
      std::string text;
      int time_recv = 0;
    };
    std::vector<Freeform> queued;  // accepted coach-language messages not yet said
  };
  void initOnlineCoach(const UdpEndpoint& from, std::string_view text);
  void onOnlineCoachDatagram(Side side, std::string_view bytes);
  void executeOnlineCoach(OnlineCoach& coach, std::string_view text);
  void onlineCoachSay(OnlineCoach& coach, std::string_view text);
  void onlineCoachBareSay(OnlineCoach& coach, std::string_view text);
  void sendCoachLanguage();
  void awardFreeformMessages();
  void sendClangVersions(OnlineCoach& coach, const PlayerState& p, const Client& client);
  void sendOnlineCoachVisuals();
  std::string teamNamesFor(Side viewer) const;
  void sendToOnlineCoaches(std::string_view text);
  void sendSaysToCoaches(const std::vector<SayMessage>& says);

  void executePlayer(int index, std::string_view text);
  void executeTrainer(std::string_view text);
  void executePending();
  void sendWelcome(Client& client, PlayerId id, bool reconnect, PlayMode mode);
  void sendParameters(Client& client, double version);
  void sendVisualTicks(int ticks);
  void dropClient(int index);

  void flushEvents();
  void sendSensors();
  void sendToPlayer(int index, std::string_view text);
  void finish();
  void deliverSignals();
  void flushAll();
  std::string playerLabel(PlayerId id) const;

  ServerOptions opt_;
  std::ostream& out_;
  std::ostream& err_;
  std::uint64_t seed_;
  boost::asio::io_context io_;
  boost::asio::signal_set signals_;
  DatagramPoller poller_;
  Simulation sim_;
  VisualSensor visual_;
  AuralSensor aural_;
  AutoMode auto_mode_;
  std::unique_ptr<Timer> timer_;
  std::mt19937_64 sensor_rng_;
  SeePlaces see_places_;  // the window place of each seat that connects while the game is held
  ExecutionOrder command_order_;  // synch mode: each step's order of the players' pending commands
  std::time_t start_time_;
  std::unique_ptr<RcgWriter> rcg_;
  std::unique_ptr<RclWriter> rcl_;

  std::shared_ptr<UdpSocket> init_socket_, trainer_socket_, olcoach_socket_;
  std::array<std::unique_ptr<Client>, kMaxPlayers> clients_;
  std::map<UdpEndpoint, int> client_of_peer_;
  std::unique_ptr<Trainer> trainer_;
  std::array<std::unique_ptr<OnlineCoach>, 2> olcoaches_;
  std::array<FreeformBudget, 2> freeform_budgets_;  // per team, for the whole game (freeform_limits.h)
  int player_port_ = 0, trainer_port_ = 0, olcoach_port_ = 0;

  bool finished_ = false;
  bool finalized_ = false;
  std::atomic<bool> stop_requested_{false};
  int consecutive_missed_ = 0;
  Clock::time_point signals_polled_{};  // last deliverSignals() that ran the io_context
  int window_phase_ = -1;     // place of the current think phase in rcssserver's 300 ms window (-1: no player yet)
  bool thinks_sent_ = false;  // sendSensors() already sent this cycle's (think)s
  std::string final_rcg_, final_rcl_;
  MessageBuffer buffer_;
  ServerProfile profile_;
};

}  // namespace pg::server
