// udp_chaos: a UDP relay between players and a server that drops, duplicates, reorders and delays
// datagrams in each direction with given rates and a seed, and counts what it did. Loopback only.
//
//   udp_chaos --server-port S [--listen-port P] [--seed N] [--drop R] [--drop-to-server R]
//             [--drop-to-client R] [--duplicate R] [--reorder R] [--hold-ms MS] [--delay-ms MS]
//             [--jitter-ms MS] [--silence-after S --silence-for S] [--idle-exit S] [--stats FILE]
//
// It behaves towards a player as the server does: a datagram to the listening port goes to the
// server's well-known port; the server answers an init from a new per-client port, so the relay
// opens, per player, one socket towards the server (whose source port the server sees as the player)
// and one towards the player (the player's "per-client port" of the relay). Datagrams the player sends
// there go to the server's per-client port the relay learnt from the server's replies. What the
// server sends from its well-known port reaches the player from the listening port.
//
// Faults, drawn per datagram from one seeded generator per direction: drop (probability), duplicate
// (a second copy, with its own delay), reorder (held back --hold-ms so that later datagrams overtake
// it), delay --delay-ms plus a uniform jitter in [0, --jitter-ms]. --silence-after/--silence-for
// drop everything the server sends during that window (a server that stops sending, then comes
// back). The counts go to stdout (and --stats FILE) at the end: SIGINT/SIGTERM, or --idle-exit
// seconds without any datagram once a player has been seen.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <queue>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr std::size_t kMaxDatagram = 65536;
constexpr int kToServer = 0, kToClient = 1;

struct DirectionFaults {
  double drop = 0, duplicate = 0, reorder = 0;
};

struct Settings {
  int server_port = 0, listen_port = 0;
  std::string server_host = "127.0.0.1";
  std::uint64_t seed = 1;
  DirectionFaults faults[2];
  int hold_ms = 30, delay_ms = 0, jitter_ms = 0;
  double silence_after_s = -1, silence_for_s = 0;
  double idle_exit_s = 0;
  int max_clients = 64;
  std::string stats_file;
};

struct DirectionCounts {
  std::uint64_t received = 0, dropped = 0, duplicated = 0, held = 0, sent = 0, out_of_order = 0, silenced = 0;
  std::uint64_t send_errors = 0;
  double delay_ms_total = 0;
};

struct Session {
  sockaddr_in client{};
  int toward_server = -1;  // bound to 127.0.0.1:0, talks to the server
  int toward_client = -1;  // bound to 127.0.0.1:0, the player's per-client port of the relay
  sockaddr_in server_peer{};  // the server's per-client port once it answered
  bool peer_known = false;
  std::uint64_t next_seq[2] = {0, 0}, max_sent_seq[2] = {0, 0};
  bool sent_any[2] = {false, false};
};

struct Pending {
  Clock::time_point release;
  std::uint64_t order;  // ties keep arrival order
  std::size_t session;
  int direction;
  std::uint64_t seq;
  bool via_listen;         // to the client from the listening port (the server spoke from its well-known port)
  bool to_well_known;      // to the server's well-known port (the client spoke to our listening port)
  std::string bytes;
  bool operator>(const Pending& o) const { return release != o.release ? release > o.release : order > o.order; }
};

[[noreturn]] void fail(const std::string& what) {
  std::cerr << "udp_chaos: " << what << "\n";
  std::exit(2);
}

double rate(const char* text, const std::string& name) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v >= 0.0 && v <= 1.0)) fail(name + " needs a rate in [0, 1], got '" + text + "'");
  return v;
}

long integer(const char* text, const std::string& name, long low, long high) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < low || v > high)
    fail(name + " needs a whole number in [" + std::to_string(low) + ", " + std::to_string(high) + "], got '" + text + "'");
  return v;
}

double seconds(const char* text, const std::string& name) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v >= 0.0 && v < 1e6)) fail(name + " needs seconds >= 0, got '" + text + "'");
  return v;
}

Settings parseArguments(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << "usage: udp_chaos --server-port S [--listen-port P] [--server-host 127.0.0.1] [--seed N]\n"
                   "  [--drop R] [--drop-to-server R] [--drop-to-client R] [--duplicate R] [--reorder R]\n"
                   "  [--hold-ms MS] [--delay-ms MS] [--jitter-ms MS] [--silence-after S --silence-for S]\n"
                   "  [--idle-exit S] [--max-clients N] [--stats FILE]\n";
      std::exit(0);
    }
    if (i + 1 >= argc) fail(a + " needs a value (or is unknown; see --help)");
    const char* v = argv[++i];
    if (a == "--server-port") s.server_port = static_cast<int>(integer(v, a, 1, 65535));
    else if (a == "--listen-port") s.listen_port = static_cast<int>(integer(v, a, 0, 65535));
    else if (a == "--server-host") s.server_host = v;
    else if (a == "--seed") s.seed = static_cast<std::uint64_t>(integer(v, a, 0, 2147483647));
    else if (a == "--drop") s.faults[kToServer].drop = s.faults[kToClient].drop = rate(v, a);
    else if (a == "--drop-to-server") s.faults[kToServer].drop = rate(v, a);
    else if (a == "--drop-to-client") s.faults[kToClient].drop = rate(v, a);
    else if (a == "--duplicate") s.faults[kToServer].duplicate = s.faults[kToClient].duplicate = rate(v, a);
    else if (a == "--reorder") s.faults[kToServer].reorder = s.faults[kToClient].reorder = rate(v, a);
    else if (a == "--hold-ms") s.hold_ms = static_cast<int>(integer(v, a, 0, 60000));
    else if (a == "--delay-ms") s.delay_ms = static_cast<int>(integer(v, a, 0, 60000));
    else if (a == "--jitter-ms") s.jitter_ms = static_cast<int>(integer(v, a, 0, 60000));
    else if (a == "--silence-after") s.silence_after_s = seconds(v, a);
    else if (a == "--silence-for") s.silence_for_s = seconds(v, a);
    else if (a == "--idle-exit") s.idle_exit_s = seconds(v, a);
    else if (a == "--max-clients") s.max_clients = static_cast<int>(integer(v, a, 1, 1024));
    else if (a == "--stats") s.stats_file = v;
    else fail("unknown option " + a + " (see --help)");
  }
  if (s.server_port == 0) fail("--server-port is required");
  return s;
}

sockaddr_in loopbackAddress(const std::string& host, int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) fail("not an IPv4 address: " + host);
  // Network traffic only to loopback: 127.0.0.0/8.
  if ((ntohl(a.sin_addr.s_addr) >> 24) != 127) fail(host + " is not a loopback address (127.0.0.0/8 only)");
  return a;
}

int boundSocket(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) fail(std::string("socket: ") + std::strerror(errno));
  const int buffer = 1 << 20;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &buffer, sizeof buffer);
  const sockaddr_in a = loopbackAddress("127.0.0.1", port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    fail("bind 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno));
  return fd;
}

int localPort(int fd) {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

bool sameAddress(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

class Relay {
 public:
  explicit Relay(Settings settings)
      : s_(std::move(settings)),
        server_(loopbackAddress(s_.server_host, s_.server_port)),
        rng_{std::mt19937_64(s_.seed * 2 + 1), std::mt19937_64(s_.seed * 2 + 2)},
        started_(Clock::now()),
        last_traffic_(started_) {
    listen_ = boundSocket(s_.listen_port);
    sigset_t mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
    sigprocmask(SIG_BLOCK, &mask, nullptr);
    signals_ = ::signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
    if (signals_ < 0) fail(std::string("signalfd: ") + std::strerror(errno));
    std::cout << "udp_chaos: listening on 127.0.0.1:" << localPort(listen_) << ", server 127.0.0.1:"
              << s_.server_port << ", seed " << s_.seed << std::endl;
  }

  void run() {
    std::vector<pollfd> fds;
    std::vector<std::pair<std::size_t, int>> owners;  // (session, which socket) per fd after the first two
    while (!stopping_) {
      fds.assign({{listen_, POLLIN, 0}, {signals_, POLLIN, 0}});
      owners.clear();
      for (std::size_t i = 0; i < sessions_.size(); ++i) {
        fds.push_back({sessions_[i].toward_server, POLLIN, 0});
        owners.emplace_back(i, kToClient);  // data read there goes to the client
        fds.push_back({sessions_[i].toward_client, POLLIN, 0});
        owners.emplace_back(i, kToServer);
      }
      ::poll(fds.data(), fds.size(), nextTimeoutMs());
      if (fds[1].revents & POLLIN) stopping_ = true;
      if (fds[0].revents & POLLIN) readListening();
      for (std::size_t k = 2; k < fds.size(); ++k)
        if (fds[k].revents & POLLIN) readSession(owners[k - 2].first, owners[k - 2].second, fds[k].fd);
      releaseDue();
      if (idleTooLong()) stopping_ = true;
    }
    report();
  }

 private:
  int nextTimeoutMs() const {
    int timeout = 200;  // also the check period of --idle-exit
    if (!queue_.empty()) {
      const auto left = std::chrono::duration_cast<milliseconds>(queue_.top().release - Clock::now()).count();
      timeout = static_cast<int>(std::max<long>(0, std::min<long>(timeout, left)));
    }
    return timeout;
  }

  bool idleTooLong() const {
    return s_.idle_exit_s > 0 && !sessions_.empty() && queue_.empty() &&
           std::chrono::duration<double>(Clock::now() - last_traffic_).count() > s_.idle_exit_s;
  }

  bool silenced() const {
    if (s_.silence_after_s < 0) return false;
    const double t = std::chrono::duration<double>(Clock::now() - started_).count();
    return t >= s_.silence_after_s && t < s_.silence_after_s + s_.silence_for_s;
  }

  std::optional<std::size_t> sessionOf(const sockaddr_in& client) {
    const auto key = (std::uint64_t{client.sin_addr.s_addr} << 16) | client.sin_port;
    if (auto it = by_client_.find(key); it != by_client_.end()) return it->second;
    if (static_cast<int>(sessions_.size()) >= s_.max_clients) return std::nullopt;
    Session session;
    session.client = client;
    session.toward_server = boundSocket(0);
    session.toward_client = boundSocket(0);
    sessions_.push_back(session);
    by_client_[key] = sessions_.size() - 1;
    return sessions_.size() - 1;
  }

  void readListening() {
    char buffer[kMaxDatagram];
    for (;;) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n = ::recvfrom(listen_, buffer, sizeof buffer, 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) return;
      last_traffic_ = Clock::now();
      const auto session = sessionOf(from);
      if (!session) {
        ++refused_clients_;
        continue;
      }
      enqueue(*session, kToServer, std::string(buffer, static_cast<std::size_t>(n)), false, true);
    }
  }

  void readSession(std::size_t index, int direction, int fd) {
    char buffer[kMaxDatagram];
    for (;;) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n = ::recvfrom(fd, buffer, sizeof buffer, 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) return;
      last_traffic_ = Clock::now();
      Session& session = sessions_[index];
      std::string bytes(buffer, static_cast<std::size_t>(n));
      if (direction == kToClient) {
        const bool from_well_known = sameAddress(from, server_);
        if (!from_well_known) {
          session.server_peer = from;  // the server's per-client port (the reply to init comes from it)
          session.peer_known = true;
        }
        if (silenced()) {
          ++counts_[kToClient].received;
          ++counts_[kToClient].silenced;
          continue;
        }
        enqueue(index, kToClient, std::move(bytes), from_well_known, false);
      } else {
        if (!sameAddress(from, session.client)) continue;  // only its own player talks to this port
        enqueue(index, kToServer, std::move(bytes), false, !session.peer_known);
      }
    }
  }

  void enqueue(std::size_t session, int direction, std::string bytes, bool via_listen, bool to_well_known) {
    DirectionCounts& c = counts_[direction];
    const DirectionFaults& f = s_.faults[direction];
    auto& rng = rng_[direction];
    ++c.received;
    const std::uint64_t seq = sessions_[session].next_seq[direction]++;
    if (chance(rng, f.drop)) {
      ++c.dropped;
      return;
    }
    const int copies = chance(rng, f.duplicate) ? 2 : 1;
    if (copies == 2) ++c.duplicated;
    for (int k = 0; k < copies; ++k) {
      int delay = s_.delay_ms + (s_.jitter_ms > 0 ? static_cast<int>(rng() % (s_.jitter_ms + 1)) : 0);
      if (chance(rng, f.reorder)) {
        delay += s_.hold_ms;
        ++c.held;
      }
      c.delay_ms_total += delay;
      queue_.push(Pending{Clock::now() + milliseconds(delay), order_++, session, direction, seq, via_listen, to_well_known,
                          bytes});
    }
  }

  static bool chance(std::mt19937_64& rng, double p) {
    if (p <= 0.0) return false;
    return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p;
  }

  void releaseDue() {
    const auto now = Clock::now();
    while (!queue_.empty() && queue_.top().release <= now) {
      const Pending p = queue_.top();
      queue_.pop();
      Session& session = sessions_[p.session];
      DirectionCounts& c = counts_[p.direction];
      if (session.sent_any[p.direction] && p.seq < session.max_sent_seq[p.direction]) ++c.out_of_order;
      session.max_sent_seq[p.direction] = std::max(session.max_sent_seq[p.direction], p.seq);
      session.sent_any[p.direction] = true;
      int fd = -1;
      sockaddr_in to{};
      if (p.direction == kToServer) {
        fd = session.toward_server;
        to = p.to_well_known || !session.peer_known ? server_ : session.server_peer;
      } else {
        fd = p.via_listen ? listen_ : session.toward_client;
        to = session.client;
      }
      const ssize_t n = ::sendto(fd, p.bytes.data(), p.bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
      if (n < 0) ++c.send_errors;
      else ++c.sent;
    }
  }

  void report() const {
    std::ostringstream out;
    out << "direction\treceived\tdropped\tduplicated\theld\tsilenced\tsent\tout_of_order\tmean_delay_ms\tsend_errors\n";
    const char* names[2] = {"to_server", "to_client"};
    for (int d = 0; d < 2; ++d) {
      const DirectionCounts& c = counts_[d];
      const std::uint64_t scheduled = c.received - c.dropped - c.silenced + c.duplicated;
      char mean[32];
      std::snprintf(mean, sizeof mean, "%.1f", scheduled ? c.delay_ms_total / static_cast<double>(scheduled) : 0.0);
      out << names[d] << '\t' << c.received << '\t' << c.dropped << '\t' << c.duplicated << '\t' << c.held << '\t'
          << c.silenced << '\t' << c.sent << '\t' << c.out_of_order << '\t' << mean << '\t' << c.send_errors << '\n';
    }
    out << "clients\t" << sessions_.size() << "\trefused\t" << refused_clients_ << "\tunsent\t" << queue_.size() << '\n';
    std::cout << out.str() << std::flush;
    if (!s_.stats_file.empty()) {
      std::ofstream file(s_.stats_file);
      file << out.str();
      if (!file) std::cerr << "udp_chaos: cannot write " << s_.stats_file << "\n";
    }
  }

  Settings s_;
  sockaddr_in server_;
  std::mt19937_64 rng_[2];
  Clock::time_point started_, last_traffic_;
  int listen_ = -1, signals_ = -1;
  bool stopping_ = false;
  std::vector<Session> sessions_;
  std::map<std::uint64_t, std::size_t> by_client_;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue_;
  std::uint64_t order_ = 0;
  std::uint64_t refused_clients_ = 0;
  DirectionCounts counts_[2];
};

}  // namespace

int main(int argc, char** argv) {
  Relay relay(parseArguments(argc, argv));
  relay.run();
  return 0;
}
