#pragma once
// The ordered set of referee rules (spec 4.1: time, ball stuck, offside, free kick, touch, catch,
// foul, penalty shoot-out). With server::coach=1 the set is empty (the trainer referees).
#include <memory>
#include <vector>

#include "server/core/referee/penalty_rule.h"
#include "server/core/referee/rule.h"

namespace pg::server {

class Referees {
 public:
  explicit Referees(const WorldState& world) : world_(world) {}
  void add(std::unique_ptr<RefereeRule> rule) { rules_.push_back(std::move(rule)); }
  bool empty() const { return rules_.empty(); }

  void analyse() { forActive([](RefereeRule& r) { r.analyse(); }); }
  void kickTaken(PlayerId p, double accel) { forActive([&](RefereeRule& r) { r.kickTaken(p, accel); }); }
  void failedKickTaken(PlayerId p) { forActive([&](RefereeRule& r) { r.failedKickTaken(p); }); }
  void tackleTaken(PlayerId p, double accel, bool foul) { forActive([&](RefereeRule& r) { r.tackleTaken(p, accel, foul); }); }
  void failedTackleTaken(PlayerId p, bool foul) { forActive([&](RefereeRule& r) { r.failedTackleTaken(p, foul); }); }
  void ballTouched(PlayerId p) { forActive([&](RefereeRule& r) { r.ballTouched(p); }); }
  void ballCaught(PlayerId p) { forActive([&](RefereeRule& r) { r.ballCaught(p); }); }
  void ballPunched(PlayerId p) { forActive([&](RefereeRule& r) { r.ballPunched(p); }); }
  void playModeChange(PlayMode m) { for (auto& r : rules_) r->playModeChange(m); }

 private:
  template <class F>
  void forActive(F&& f) {
    const bool shoot_out = isPenaltyShootOutMode(world_.game.play_mode);
    for (auto& r : rules_)
      if (!shoot_out || r->activeInPenaltyShootOut()) f(*r);
  }
  const WorldState& world_;
  std::vector<std::unique_ptr<RefereeRule>> rules_;
};

// Builds the default rule set for the given parameters.
std::unique_ptr<Referees> makeReferees(Simulation& sim);

}  // namespace pg::server
