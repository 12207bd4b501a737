#pragma once
// The ordered set of referee rules (spec 4.1: time, ball stuck, offside, free kick, touch, catch,
// foul). With server::coach=1 the set is empty (the trainer referees).
#include <memory>
#include <vector>

#include "server/core/referee/rule.h"

namespace pg::server {

class Referees {
 public:
  void add(std::unique_ptr<RefereeRule> rule) { rules_.push_back(std::move(rule)); }
  bool empty() const { return rules_.empty(); }

  void analyse() { for (auto& r : rules_) r->analyse(); }
  void kickTaken(PlayerId p, double accel) { for (auto& r : rules_) r->kickTaken(p, accel); }
  void failedKickTaken(PlayerId p) { for (auto& r : rules_) r->failedKickTaken(p); }
  void tackleTaken(PlayerId p, double accel, bool foul) { for (auto& r : rules_) r->tackleTaken(p, accel, foul); }
  void failedTackleTaken(PlayerId p, bool foul) { for (auto& r : rules_) r->failedTackleTaken(p, foul); }
  void ballTouched(PlayerId p) { for (auto& r : rules_) r->ballTouched(p); }
  void ballCaught(PlayerId p) { for (auto& r : rules_) r->ballCaught(p); }
  void ballPunched(PlayerId p) { for (auto& r : rules_) r->ballPunched(p); }
  void playModeChange(PlayMode m) { for (auto& r : rules_) r->playModeChange(m); }

 private:
  std::vector<std::unique_ptr<RefereeRule>> rules_;
};

// Builds the default rule set for the given parameters.
std::unique_ptr<Referees> makeReferees(Simulation& sim);

}  // namespace pg::server
