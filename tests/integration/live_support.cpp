#include "live_support.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/sexp/sexp_reader.h"
#include "worldmodel/sensor_parser.h"

namespace pg::live {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// ---------------------------------------------------------------- TempDir

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "passgrad-live-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory");
  path_ = pattern;
}

TempDir::~TempDir() {
  if (std::getenv("PASSGRAD_KEEP_LIVE")) return;
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

// ---------------------------------------------------------------- ChildProcess

namespace {

// Our environment with `overrides` replacing or adding variables, as "NAME=VALUE" strings.
std::vector<std::string> environmentWith(const Environment& overrides) {
  std::vector<std::string> entries;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry = *e;
    const bool replaced = std::any_of(overrides.begin(), overrides.end(), [&](const auto& o) {
      return entry.rfind(o.first + "=", 0) == 0;
    });
    if (!replaced) entries.push_back(entry);
  }
  for (const auto& [name, value] : overrides) entries.push_back(name + "=" + value);
  return entries;
}

std::vector<char*> pointersTo(const std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (const std::string& s : strings) pointers.push_back(const_cast<char*>(s.c_str()));
  pointers.push_back(nullptr);
  return pointers;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file,
                           const std::optional<std::filesystem::path>& stdout_file,
                           const std::optional<std::filesystem::path>& working_dir,
                           const Environment& environment) {
  int pipe_fds[2] = {-1, -1};
  if (!stdout_file && pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  // Built before fork(): the child only calls async-signal-safe functions.
  std::vector<char*> args = pointersTo(argv);
  const std::vector<std::string> env_entries = environmentWith(environment);
  std::vector<char*> env = pointersTo(env_entries);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int err = open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err >= 0) dup2(err, STDERR_FILENO);
    if (stdout_file) {
      const int out = open(stdout_file->c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out >= 0) dup2(out, STDOUT_FILENO);
    } else {
      dup2(pipe_fds[1], STDOUT_FILENO);
      close(pipe_fds[0]);
      close(pipe_fds[1]);
    }
    if (working_dir && chdir(working_dir->c_str()) != 0) _exit(126);
    execve(args[0], args.data(), env.data());
    _exit(127);
  }
  if (!stdout_file) {
    close(pipe_fds[1]);
    out_fd_ = pipe_fds[0];
  }
}

ChildProcess::~ChildProcess() {
  stop(1000ms);
  if (out_fd_ >= 0) close(out_fd_);
}

bool ChildProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    status_ = status;
    pid_ = -1;
    return false;
  }
  return true;
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
  if (!running()) return status_;
  kill(pid_, SIGTERM);
  const auto until = Clock::now() + grace;
  while (Clock::now() < until) {
    if (!running()) return status_;
    std::this_thread::sleep_for(5ms);
  }
  kill(pid_, SIGKILL);
  waitpid(pid_, &status_, 0);
  pid_ = -1;
  return status_;
}

std::optional<std::string> ChildProcess::readLine(std::chrono::milliseconds timeout) {
  if (out_fd_ < 0) return std::nullopt;
  const auto until = Clock::now() + timeout;
  while (true) {
    if (const auto nl = pending_.find('\n'); nl != std::string::npos) {
      std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return line;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    if (left <= 0) return std::nullopt;
    pollfd p{out_fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left)) <= 0) continue;
    char buffer[4096];
    const ssize_t n = read(out_fd_, buffer, sizeof buffer);
    if (n <= 0) return std::nullopt;
    pending_.append(buffer, static_cast<std::size_t>(n));
  }
}

std::string binary(const std::string& name) { return std::string(PASSGRAD_BIN_DIR) + "/" + name; }

// ---------------------------------------------------------------- ServerProcess

namespace {

// True if nothing on this host holds UDP `port` (on any interface).
bool udpPortFree(int port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool free = bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  close(fd);
  return free;
}

// The first port P from 16000 up with P, P+1 and P+2 free (player, trainer, online coach).
int freePortTriple() {
  for (int port = 16000; port < 60000; port += 3)
    if (udpPortFree(port) && udpPortFree(port + 1) && udpPortFree(port + 2)) return port;
  throw std::runtime_error("no three free UDP ports for the external server");
}

// The server's seed: PASSGRAD_LIVE_SEED if set (to see the noise spread of our server), else fixed.
std::string liveSeed() {
  const char* seed = std::getenv("PASSGRAD_LIVE_SEED");
  return seed && *seed ? std::string(seed) : std::string("20261212");
}

}  // namespace

std::optional<std::string> externalServer() {
  const char* path = std::getenv("PASSGRAD_LIVE_SERVER");
  if (!path || !*path) return std::nullopt;
  return std::string(path);
}

ServerProcess::ServerProcess(const std::filesystem::path& dir, bool synch, std::vector<std::string> extra)
    : dir_(dir) {
  if (const auto path = externalServer()) startExternal(*path, synch, extra);
  else startOurs(synch, extra);
}

void ServerProcess::startOurs(bool synch, const std::vector<std::string>& extra) {
  const std::filesystem::path& dir = dir_;
  std::vector<std::string> argv = {binary("soccer_server"),
                                   "server::port=0",
                                   "server::coach_port=0",
                                   "server::olcoach_port=0",
                                   std::string("server::synch_mode=") + (synch ? "true" : "false"),
                                   "server::coach_w_referee=true",
                                   "server::game_logging=true",
                                   "server::game_log_dir=" + dir.string(),
                                   "server::text_logging=true",
                                   "server::text_log_dir=" + dir.string(),
                                   "--pregame-pause-ms",
                                   "2",
                                   "--seed",
                                   liveSeed()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  process_ = std::make_unique<ChildProcess>(argv, dir / "server.err");
  // "soccer_server: players on 127.0.0.1:PORT, trainer on PORT, ..."
  const auto until = Clock::now() + 5s;
  while (Clock::now() < until && player_port_ == 0) {
    const auto line = process_->readLine(500ms);
    if (!line) continue;
    const auto at = line->find("players on ");
    if (at == std::string::npos) continue;
    const auto colon = line->find(':', at + 11);
    const auto trainer = line->find("trainer on ");
    if (colon == std::string::npos || trainer == std::string::npos) break;
    player_port_ = std::atoi(line->c_str() + colon + 1);
    trainer_port_ = std::atoi(line->c_str() + trainer + 11);
  }
  if (player_port_ == 0 || trainer_port_ == 0)
    throw std::runtime_error("soccer_server did not report its ports (see " + (dir / "server.err").string() + ")");
}

void ServerProcess::startExternal(const std::string& path, bool synch, const std::vector<std::string>& extra) {
  external_ = true;
  const std::filesystem::path& dir = dir_;
  const int port = freePortTriple();
  const std::filesystem::path conf_dir = dir / "rcss-conf";
  std::filesystem::create_directories(conf_dir);
  std::vector<std::string> argv = {path,
                                   "server::port=" + std::to_string(port),
                                   "server::coach_port=" + std::to_string(port + 1),
                                   "server::olcoach_port=" + std::to_string(port + 2),
                                   std::string("server::synch_mode=") + (synch ? "true" : "false"),
                                   "server::coach_w_referee=true",
                                   "server::game_logging=true",
                                   "server::game_log_dir=" + dir.string(),
                                   "server::text_logging=true",
                                   "server::text_log_dir=" + dir.string(),
                                   "player::random_seed=" + liveSeed()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  process_ = std::make_unique<ChildProcess>(argv, dir / "server.err", dir / "server.out", std::nullopt,
                                            Environment{{"RCSS_CONF_DIR", conf_dir.string()}});
  // rcssserver prints no ports (and buffers its stdout): it is ready once it holds all three.
  const auto until = Clock::now() + 10s;
  bool ready = false;
  while (!ready && Clock::now() < until && process_->running()) {
    ready = !udpPortFree(port) && !udpPortFree(port + 1) && !udpPortFree(port + 2);
    if (!ready) std::this_thread::sleep_for(20ms);
  }
  if (!ready)
    throw std::runtime_error(path + " did not start (see " + (dir / "server.err").string() + ")");
  player_port_ = port;
  trainer_port_ = port + 1;
}

std::optional<std::filesystem::path> ServerProcess::logFile(const std::string& extension) const {
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    if (entry.path().extension() == extension && entry.path().stem() != "incomplete") return entry.path();
  return std::nullopt;
}

// ---------------------------------------------------------------- truth

const TruthPlayer* TruthFrame::find(const std::string& team, int unum) const {
  for (const TruthPlayer& p : players)
    if (p.team == team && p.unum == unum) return &p;
  return nullptr;
}

std::optional<TruthFrame> parseSeeGlobal(const std::string& text) {
  sexp::Document doc;
  if (doc.parse(text)) return std::nullopt;
  const sexp::Node top = doc.top();
  if (top.head() != "see_global" || !top.child(1).toInt()) return std::nullopt;
  TruthFrame frame;
  frame.time = static_cast<int>(*top.child(1).toInt());
  const auto number = [](sexp::Node n) { return n.toDouble().value_or(0.0); };
  for (std::size_t i = 2; i < top.size(); ++i) {
    const sexp::Node object = top.child(i);
    const sexp::Node name = object.child(0);
    if (name.head() == "b") {
      frame.ball_pos = Vec2(number(object.child(1)), number(object.child(2)));
      frame.ball_vel = Vec2(number(object.child(3)), number(object.child(4)));
    } else if (name.head() == "p") {
      TruthPlayer p;
      p.team = std::string(name.child(1).text());
      p.unum = static_cast<int>(name.child(2).toInt().value_or(0));
      std::size_t k = 3;
      if (name.child(k).text() == "goalie") {
        p.goalie = true;
        ++k;
      }
      p.type = static_cast<int>(name.child(k).toInt().value_or(0));
      p.pos = Vec2(number(object.child(1)), number(object.child(2)));
      p.vel = Vec2(number(object.child(3)), number(object.child(4)));
      p.body = number(object.child(5));
      frame.players.push_back(std::move(p));
    }
  }
  return frame;
}

// ---------------------------------------------------------------- Trainer

Trainer::Trainer(int port) {
  udp_.sendTo("(init (version 19))", port);
  SensorParser parser;
  const auto until = Clock::now() + 3s;
  // (init ok), then server_param, player_param and the player types.
  while (Clock::now() < until && types_.size() < 18) {
    const auto datagram = udp_.receive(200ms);
    if (!datagram) continue;
    if (datagram->rfind("(init ok)", 0) == 0) connected_ = true;
    else if (datagram->rfind("(error", 0) == 0) throw std::runtime_error("trainer refused: " + *datagram);
    const SensorMessage message = parser.parse(*datagram);
    if (const auto* sp = std::get_if<ServerParamMessage>(&message)) sp_ = sp->params;
    if (const auto* type = std::get_if<PlayerTypeMessage>(&message)) types_.push_back(type->type);
  }
  if (!connected_) throw std::runtime_error("no (init ok) from the trainer port");
  udp_.send("(eye on)");
  // rcssserver sends a trainer the referee's messages only once its ear is on (off after init).
  udp_.send("(ear on)");
}

const PlayerType& Trainer::playerType(int id) const {
  for (const PlayerType& t : types_)
    if (t.id == id) return t;
  static const PlayerType fallback{};
  return types_.empty() ? fallback : types_.front();
}

void Trainer::handle(const std::string& datagram, const Script& script, bool& stop) {
  if (datagram.rfind("(see_global", 0) == 0) {
    if (auto frame = parseSeeGlobal(datagram)) frames_.push_back(std::move(*frame));
    if (!sp_.synch_mode && !frames_.empty()) {
      for (const std::string& command : script(frames_, stop)) udp_.send(command);
    }
  } else if (datagram.rfind("(think)", 0) == 0) {
    if (!frames_.empty())
      for (const std::string& command : script(frames_, stop)) udp_.send(command);
    udp_.send("(done)");
  } else if (datagram.rfind("(hear ", 0) == 0) {
    // rcssserver 19 tells a trainer "(hear referee TIME MSG)"; players and our server say
    // "(hear TIME referee MSG)". Both are read.
    std::istringstream words(datagram.substr(6));
    int time = 0;
    std::string who, what;
    if (datagram.rfind("(hear referee ", 0) == 0) words >> who >> time >> what;
    else words >> time >> who >> what;
    if (who == "referee") {
      while (!what.empty() && what.back() == ')') what.pop_back();
      referee_.emplace_back(time, what);
      referee_frames_.push_back(frames_.size());
    }
  }
}

bool Trainer::run(const Script& script, int max_frames, std::chrono::milliseconds wall_limit) {
  const auto until = Clock::now() + wall_limit;
  bool stop = false;
  const std::size_t limit = frames_.size() + static_cast<std::size_t>(max_frames);
  while (!stop && frames_.size() < limit) {
    if (Clock::now() > until) return false;
    const auto datagram = udp_.receive(3000ms);
    if (!datagram) return false;
    handle(*datagram, script, stop);
  }
  return true;
}

// ---------------------------------------------------------------- estimates and helpers

std::vector<EstimateRow> readEstimates(const std::filesystem::path& csv) {
  std::vector<EstimateRow> rows;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) f.push_back(cell);
    if (f.size() < 13) continue;  // a torn last line
    EstimateRow r;
    r.cycle = std::atoi(f[0].c_str());
    r.mode = f[1];
    r.self = Vec2(std::atof(f[2].c_str()), std::atof(f[3].c_str()));
    r.body = std::atof(f[4].c_str());
    r.self_seen = f[5] == "1";
    r.ball = Vec2(std::atof(f[6].c_str()), std::atof(f[7].c_str()));
    r.ball_seen = f[8] == "1";
    r.ball_conf = std::atof(f[9].c_str());
    r.kickable = f[10] == "1";
    r.body_counter = std::atoi(f[11].c_str());
    r.body_cmd = f[12];
    for (std::size_t k = 13; k < f.size(); ++k) r.body_cmd += "," + f[k];
    rows.push_back(std::move(r));
  }
  return rows;
}

Vec2 toOwnFrame(const Vec2& global, Side side) { return side == Side::Left ? global : Vec2(-global); }

double median(std::vector<double> values) {
  if (values.empty()) return 1e9;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::unique_ptr<ChildProcess> startScenarioPlayer(const ServerProcess& server, const std::filesystem::path& dir,
                                                  const std::string& team, const std::string& scenario,
                                                  const std::filesystem::path& csv,
                                                  const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {binary("scenario_player"), "--port", std::to_string(server.playerPort()),
                                   "--team", team, "--scenario", scenario, "--csv", csv.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv, dir / (team + "-" + scenario + ".err"),
                                        dir / (team + "-" + scenario + ".out"));
}

}  // namespace pg::live
