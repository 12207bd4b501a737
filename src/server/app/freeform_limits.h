#pragma once
// When an online coach (v7+) may say a coach-language freeform, and how many it may say, as
// rcssserver 19's OnlineCoach decides it (canSendFreeform, awardFreeformMessageCount, and the
// stadium's step that calls the latter).
#include "common/params/server_param.h"
#include "common/protocol/play_mode.h"

namespace pg::server {

// Outside play_on a freeform may always be said. In play_on only in windows: counted from the
// cycle play_on began, a window of freeform_send_period cycles opens each freeform_wait_period
// cycles, the first one only after a whole wait period has passed (so with rcssserver's 600/20 a
// coach may speak in play_on cycles 601-619, 1200-1219, 1800-1819, ...: the first window is one cycle
// shorter, because rcssserver asks for more than a wait period before it takes the remainder).
// rcssserver divides by the wait period; ours treats a wait period of 0 or less as no window at all.
inline bool freeformWindowOpen(PlayMode mode, int time, int last_playon_start, const ServerParam& sp) {
  if (mode != PlayMode::PlayOn) return true;
  const int since_playon = time - last_playon_start;
  if (sp.freeform_wait_period <= 0 || since_playon <= sp.freeform_wait_period) return false;
  return since_playon % sp.freeform_wait_period < sp.freeform_send_period;
}

// A team's freeform count. It belongs to the team's coach slot, not to one connection: rcssserver
// keeps one OnlineCoach per team for the whole game, so a coach that leaves and comes back goes on
// with the count of the one before.
struct FreeformBudget {
  int said = 0;
  int allowed = 0;  // negative: no limit

  static FreeformBudget fromParams(const ServerParam& sp) { return {0, sp.say_coach_cnt_max}; }
  bool mayGo() const { return allowed < 0 || said < allowed; }
  // At the end of each normal game time (and each as long again after it) a team is given
  // say_coach_cnt_max more; a limit of 0 stays 0 (nothing more for a coach that was never allowed one).
  void award(const ServerParam& sp) {
    if (allowed > 0) allowed += sp.say_coach_cnt_max;
  }
};

// rcssserver's condition for the award, checked after each step: no stoppage, past the first cycle,
// and at a multiple of the normal game time (nr_normal_halfs * the half's cycles).
inline bool freeformAwardDue(int time, int stoppage, const ServerParam& sp) {
  const int game_cycles = sp.normalTimeCycles();
  return stoppage == 0 && time > 0 && sp.nr_normal_halfs > 0 && game_cycles > 0 && time % game_cycles == 0;
}

}  // namespace pg::server
