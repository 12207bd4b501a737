#include "server/net/scripted_players.h"

#include <sys/epoll.h>
#include <unistd.h>

namespace pg::server {
namespace {

// The number of player types a player_param message announces: (player_types N) from version 8 on,
// the first value before.
int playerTypesOf(const std::string& player_param) {
  const auto named = player_param.find("(player_types ");
  if (named != std::string::npos) return std::atoi(player_param.c_str() + named + 14);
  return std::atoi(player_param.c_str() + 13);
}

}  // namespace

std::optional<std::string> ScriptedPlayers::connect(int port, const std::string& team, int count, int version) {
  for (int i = 0; i < count; ++i) {
    auto p = std::make_unique<ScriptedPlayer>();
    if (!p->client.ok()) return "cannot open a client socket";
    p->team = team;
    p->client.sendTo("(init " + team + " (version " + std::to_string(version) + ")" + (i == 0 ? " (goalie)" : "") + ")",
                     port);
    const auto reply = p->client.receive(std::chrono::milliseconds(5000));
    if (!reply) return "no reply to init of " + team + " #" + std::to_string(i + 1);
    if (reply->rfind("(init ", 0) != 0) return "init refused: " + *reply;
    p->side = (*reply)[6];
    p->unum = std::atoi(reply->c_str() + 8);
    // The rest of the welcome: parameters, types and, from version 18 on, (ok synch_see).
    int types = -1, types_seen = 0;
    for (;;) {
      const auto m = p->client.receive(std::chrono::milliseconds(5000));
      if (!m) return "welcome of " + team + " #" + std::to_string(i + 1) + " incomplete";
      if (*m == "(ok synch_see)") break;
      if (m->rfind("(player_param", 0) == 0) types = playerTypesOf(*m);
      if (m->rfind("(player_type", 0) == 0 && ++types_seen == types && version < 18) break;
    }
    p->client.connectToServer();  // from now on it talks to its server socket only
    players_.push_back(std::move(p));
  }
  return std::nullopt;
}

long ScriptedPlayers::serve(const Script& script, std::chrono::milliseconds idle, const std::function<bool()>& stop) {
  const int ep = ::epoll_create1(EPOLL_CLOEXEC);
  for (std::size_t i = 0; i < players_.size(); ++i) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u64 = i;
    ::epoll_ctl(ep, EPOLL_CTL_ADD, players_[i]->client.fd(), &ev);
  }
  long answered = 0;
  std::vector<std::string> inbox;
  epoll_event events[64];
  while (!(stop && stop())) {
    const int ready = ::epoll_wait(ep, events, 64, static_cast<int>(idle.count()));
    if (ready <= 0) break;
    for (int e = 0; e < ready; ++e) {
      ScriptedPlayer& p = *players_[events[e].data.u64];
      inbox.clear();
      p.client.receiveQueued(inbox);
      for (std::string& m : inbox) {
        if (m.rfind("(think)", 0) == 0) {
          std::string commands = script ? script(p, p.thinks) : std::string();
          // Lines before the last go out as datagrams of their own.
          for (auto nl = commands.find('\n'); nl != std::string::npos; nl = commands.find('\n')) {
            p.client.send(commands.substr(0, nl));
            commands.erase(0, nl + 1);
          }
          p.client.send(commands + "(done)");
          ++p.thinks;
          ++answered;
        } else if (m.rfind("(sense_body ", 0) == 0) {
          ++p.sense_bodies;
          p.last_sense_body = std::move(m);
        } else if (m.rfind("(see ", 0) == 0) {
          ++p.sees;
          p.last_see = std::move(m);
        } else if (m.rfind("(hear ", 0) == 0) {
          ++p.hears;
        } else if (m.rfind("(error", 0) == 0) {
          ++p.errors;
        }
      }
    }
  }
  ::close(ep);
  return answered;
}

}  // namespace pg::server
