// scenario_player: a test-only client that connects like build/bin/player (the agent's
// ServerConnection, SensorParser, WorldModel and ActionTiming), runs one scripted behaviour per cycle
// and writes its per-cycle estimates (own frame) to a CSV for the live tests to compare with the truth.
//
//   scenario_player --port P --team NAME --scenario stand|watch|run|intercept|pass|shoot|goalie
//                   --csv FILE [--host H] [--goalie] [--a X Y] [--b X Y]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "agent/action_timing.h"
#include "agent/server_connection.h"
#include "scenario_behaviours.h"
#include "worldmodel/sensor_parser.h"
#include "worldmodel/world_model.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Options {
  std::string host = "127.0.0.1";
  int port = 6000;
  std::string team = "Live";
  bool goalie = false;
  std::string csv;
  pg::live::ScenarioSettings scenario;
};

std::optional<Options> parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto has = [&](int n) { return i + n < argc; };
    if (arg == "--host" && has(1)) o.host = argv[++i];
    else if (arg == "--port" && has(1)) o.port = std::atoi(argv[++i]);
    else if (arg == "--team" && has(1)) o.team = argv[++i];
    else if (arg == "--scenario" && has(1)) o.scenario.name = argv[++i];
    else if (arg == "--csv" && has(1)) o.csv = argv[++i];
    else if (arg == "--goalie") o.goalie = true;
    else if ((arg == "--a" || arg == "--b") && has(2)) {
      const pg::Vec2 p(std::atof(argv[i + 1]), std::atof(argv[i + 2]));
      (arg == "--a" ? o.scenario.point_a : o.scenario.point_b) = p;
      i += 2;
    } else {
      std::cerr << "scenario_player: unknown or incomplete argument '" << arg << "'\n";
      return std::nullopt;
    }
  }
  if (o.csv.empty() || o.scenario.name.empty()) {
    std::cerr << "scenario_player: --scenario and --csv are required\n";
    return std::nullopt;
  }
  return o;
}

int bodyCommandTotal(const pg::BodySense& b) {
  return b.kick_count + b.dash_count + b.turn_count + b.catch_count + b.move_count + b.tackle_count;
}

// One CSV row per decision: what the player believes right now (own frame), before its commands.
class EstimateLog {
 public:
  explicit EstimateLog(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
    if (file_)
      std::fputs("cycle,mode,self_x,self_y,body,self_seen,ball_x,ball_y,ball_seen,ball_conf,kickable,"
                 "body_counter,body_cmd\n",
                 file_);
  }
  ~EstimateLog() {
    if (file_) std::fclose(file_);
  }
  bool ok() const { return file_ != nullptr; }
  void write(const pg::WorldModel& wm, int body_counter, const pg::CommandSet& commands) {
    const pg::Self& self = wm.self();
    const pg::Ball& ball = wm.ball();
    const std::string body = commands.body.toWire();
    std::fprintf(file_, "%d,%s,%.4f,%.4f,%.3f,%d,%.4f,%.4f,%d,%.3f,%d,%d,%s\n", wm.cycle(),
                 std::string(pg::toString(wm.playMode())).c_str(), self.pos.x(), self.pos.y(), self.body.degrees(),
                 self.pose_seen_cycle == wm.cycle() ? 1 : 0, ball.pos.x(), ball.pos.y(),
                 ball.last_seen_cycle == wm.cycle() ? 1 : 0, wm.ballConfidence(), wm.ballKickable() ? 1 : 0,
                 body_counter, body.empty() ? "-" : body.c_str());
    std::fflush(file_);  // the test may stop us at any moment
  }

 private:
  std::FILE* file_;
};

class ScenarioClient {
 public:
  ScenarioClient(const Options& o, std::unique_ptr<pg::live::Behaviour> behaviour)
      : options_(o), connection_(o.host, o.port), wm_(o.team), behaviour_(std::move(behaviour)), log_(o.csv) {
    wm_.setGoalie(o.goalie);
  }

  int run() {
    if (!log_.ok()) {
      std::cerr << "scenario_player: cannot write " << options_.csv << "\n";
      return 2;
    }
    if (!connect()) return 1;
    auto last_receive = Clock::now();
    while (wm_.playMode() != pg::PlayMode::TimeOver) {
      auto timeout = 100ms;
      if (see_deadline_) timeout = std::max(1ms, std::chrono::duration_cast<std::chrono::milliseconds>(*see_deadline_ - Clock::now()));
      if (auto datagram = connection_.receive(timeout)) {
        last_receive = Clock::now();
        handle(parser_.parse(*datagram));
      } else if (Clock::now() - last_receive > 3s) {
        break;  // the server is gone
      }
      if (see_deadline_ && Clock::now() >= *see_deadline_) {
        see_deadline_.reset();
        if (timing_.onSeeDeadline()) act(false);
      }
    }
    connection_.send("(bye)");
    return 0;
  }

 private:
  bool connect() {
    const std::string hello = pg::initMessage(options_.team, 19, options_.goalie);
    for (int attempt = 0; attempt < 5 && !wm_.initialised(); ++attempt) {
      connection_.resetPeer();
      connection_.send(hello);
      const auto until = Clock::now() + 1s;
      while (!wm_.initialised() && Clock::now() < until)
        if (auto datagram = connection_.receive(50ms)) handle(parser_.parse(*datagram));
    }
    if (!wm_.initialised()) std::cerr << "scenario_player: no init reply\n";
    return wm_.initialised();
  }

  void handle(const pg::SensorMessage& message) {
    wm_.apply(message);
    if (const auto* body = std::get_if<pg::BodySense>(&message)) {
      body_counter_ = bodyCommandTotal(*body);
      sensed_ = true;
      if (wm_.serverParam().synch_mode) timing_.setSynchMode(true);
      switch (timing_.onSenseBody(body->view_width)) {
        case pg::ActionTiming::Next::ActNow: act(false); break;
        case pg::ActionTiming::Next::WaitForSee: see_deadline_ = Clock::now() + 20ms; break;
        case pg::ActionTiming::Next::WaitForThink: break;
      }
    } else if (std::holds_alternative<pg::VisualObservation>(message)) {
      if (timing_.onSee()) {
        see_deadline_.reset();
        act(false);
      }
    } else if (std::holds_alternative<pg::ThinkMessage>(message)) {
      timing_.onThink();
      see_deadline_.reset();
      if (sensed_ && timing_.pending()) act(true);
      else connection_.send("(done)");
    }
  }

  void act(bool with_done) {
    timing_.acted();
    const pg::CommandSet commands = behaviour_->step(wm_);
    log_.write(wm_, body_counter_, commands);
    wm_.recordCommand(commands);
    std::string datagram = commands.toWire();
    if (with_done) datagram += "(done)";
    if (!datagram.empty()) connection_.send(datagram);
  }

  Options options_;
  pg::ServerConnection connection_;
  pg::SensorParser parser_;
  pg::WorldModel wm_;
  pg::ActionTiming timing_;
  std::unique_ptr<pg::live::Behaviour> behaviour_;
  EstimateLog log_;
  std::optional<Clock::time_point> see_deadline_;
  bool sensed_ = false;
  int body_counter_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const auto options = parseOptions(argc, argv);
  if (!options) return 2;
  auto behaviour = pg::live::makeBehaviour(options->scenario);
  if (!behaviour) {
    std::cerr << "scenario_player: unknown scenario '" << options->scenario.name << "'\n";
    return 2;
  }
  try {
    ScenarioClient client(*options, std::move(behaviour));
    return client.run();
  } catch (const std::exception& e) {
    std::cerr << "scenario_player: " << e.what() << "\n";
    return 1;
  }
}
