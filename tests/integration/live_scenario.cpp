#include "live_scenario.h"

#include <fstream>
#include <map>
#include <sstream>

namespace pg::live {
namespace {

std::string number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string fileText(const std::filesystem::path& path, std::size_t limit = 1500) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.size() > limit) text = text.substr(0, limit) + "...";
  return text;
}

// The trainer's placement: our player, the ball (with its velocity), then play on.
std::vector<std::string> placementCommands(const Placement& p, bool right_side,
                                           const std::optional<TeammateSpec>& mate) {
  std::vector<std::string> c;
  c.push_back("(move (player Live 1) " + number(p.self.x()) + " " + number(p.self.y()) + " " + number(p.body) +
              " 0 0)");
  if (mate)
    c.push_back("(move (player Live 2) " + number(mate->position.x()) + " " + number(mate->position.y()) + " " +
                number(mate->body) + " 0 0)");
  c.push_back("(move (ball) " + number(p.ball.x()) + " " + number(p.ball.y()) + " 0 " + number(p.ball_vel.x()) +
              " " + number(p.ball_vel.y()) + ")");
  // The standing opponent of the right-side case is kept far from the scene.
  if (right_side) c.push_back("(move (player Other 1) -40 30 0 0 0)");
  c.push_back("(recover)");
  c.push_back("(change_mode play_on)");
  return c;
}

}  // namespace

const TruthFrame* ScenarioResult::frameAt(int time) const {
  for (const TruthFrame& f : frames)
    if (f.time == time) return &f;
  return nullptr;
}

const EstimateRow* ScenarioResult::rowAt(int cycle) const {
  for (const EstimateRow& r : rows)
    if (r.cycle == cycle) return &r;
  return nullptr;
}

std::string vecText(const Vec2& v) { return "(" + number(v.x()) + ", " + number(v.y()) + ")"; }

ScenarioResult runScenario(const ScenarioSpec& spec) {
  ScenarioResult result;
  TempDir dir;
  ServerProcess server(dir.path(), spec.synch, spec.server_args);
  Trainer trainer(server.trainerPort());
  const auto csv = dir.path() / "live.csv";
  std::unique_ptr<ChildProcess> other, player, mate;
  const auto startOurs = [&] {
    if (!spec.real_player) {
      player = startScenarioPlayer(server, dir.path(), "Live", spec.scenario, csv, spec.args);
      return;
    }
    // The real player reads conf/ relative to the project root; random passes write no weights.
    std::vector<std::string> argv = {binary("player"), "--host", "127.0.0.1", "--port",
                                     std::to_string(server.playerPort()), "--team", "Live", "--policy", "random",
                                     "--seed", "7", "--log-dir", dir.path().string()};
    argv.insert(argv.end(), spec.args.begin(), spec.args.end());
    player = std::make_unique<ChildProcess>(argv, dir.path() / "Live-player.err", dir.path() / "Live-player.out",
                                            std::filesystem::path(PASSGRAD_SOURCE_DIR));
  };
  if (spec.right_side) other = startScenarioPlayer(server, dir.path(), "Other", "stand", dir.path() / "other.csv");
  else startOurs();

  int placed_at = -1;
  const Trainer::Script script = [&](const std::vector<TruthFrame>& frames, bool& stop) -> std::vector<std::string> {
    const TruthFrame& now = frames.back();
    if (!player && now.find("Other", 1)) startOurs();  // the right side is ours once Other holds the left
    if (placed_at < 0) {
      if (frames.size() > 1000) stop = true;  // the player never connected: give up (not completed)
      if (!now.find("Live", 1)) return {};
      if (spec.teammate && !mate)
        mate = startScenarioPlayer(server, dir.path(), "Live", spec.teammate->scenario, dir.path() / "mate.csv",
                                   spec.teammate->args);
      if (spec.teammate && !now.find("Live", 2)) return {};
      placed_at = now.time;
      return placementCommands(spec.placement, spec.right_side, spec.teammate);
    }
    if (now.time >= placed_at + spec.cycles) stop = true;
    const int since = now.time - placed_at;
    const std::size_t k = static_cast<std::size_t>(since / spec.ball_period);
    if (since > 0 && since % spec.ball_period == 0 && k <= spec.later_balls.size()) {
      const Vec2& b = spec.later_balls[k - 1];
      result.ball_moved_at.push_back(now.time + 1);
      return {"(move (ball) " + number(b.x()) + " " + number(b.y()) + " 0 0 0)"};
    }
    return {};
  };
  // Generous wall limit: synch cycles take milliseconds, real-time ones 100 ms each.
  const auto limit = std::chrono::milliseconds(spec.synch ? 15000 : 3000 + 120 * spec.cycles);
  result.completed = trainer.run(script, 100000, limit) && placed_at >= 0;

  if (player) player->stop();
  if (mate) mate->stop();
  if (other) other->stop();
  server.stop();
  result.start_time = placed_at + 1;
  result.sp = trainer.serverParam();
  result.referee = trainer.referee();
  std::map<int, TruthFrame> by_time;  // the last frame of each cycle
  for (const TruthFrame& f : trainer.frames())
    if (placed_at >= 0 && f.time > placed_at) by_time[f.time] = f;
  for (auto& [time, frame] : by_time) result.frames.push_back(frame);
  for (EstimateRow& r : readEstimates(csv))
    if (placed_at >= 0 && r.cycle > placed_at) result.rows.push_back(std::move(r));
  if (!result.frames.empty()) {
    if (const TruthPlayer* me = result.self(result.frames.front())) result.type = trainer.playerType(me->type);
  }
  result.side = spec.right_side ? Side::Right : Side::Left;
  const std::string player_name = spec.real_player ? std::string("player") : spec.scenario;
  result.diagnostics = "server: " + fileText(dir.path() / "server.err") +
                       "\nplayer: " + fileText(dir.path() / ("Live-" + player_name + ".err"));
  // The text log is read before the temporary directory goes.
  if (const auto rcl = server.logFile(".rcl")) {
    std::ifstream in(*rcl);
    for (std::string line; std::getline(in, line);) result.rcl_lines.push_back(line);
  }
  return result;
}

}  // namespace pg::live
