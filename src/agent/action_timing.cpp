#include "agent/action_timing.h"

namespace pg {

int seePeriodCycles(ViewWidth width) {
  switch (width) {
    case ViewWidth::Narrow: return 1;
    case ViewWidth::Normal: return 2;
    case ViewWidth::Wide: return 3;
  }
  return 2;
}

ActionTiming::Next ActionTiming::onSenseBody(ViewWidth width) {
  ++sense_count_;
  pending_ = true;
  see_due_ = sense_count_ - last_see_index_ >= seePeriodCycles(width);
  if (synch_) return Next::WaitForThink;
  return see_due_ ? Next::WaitForSee : Next::ActNow;
}

bool ActionTiming::onSee() {
  last_see_index_ = sense_count_;
  see_due_ = false;
  return !synch_ && pending_;
}

bool ActionTiming::onThink() {
  synch_ = true;
  see_due_ = false;
  return true;
}

bool ActionTiming::onSeeDeadline() {
  see_due_ = false;
  return !synch_ && pending_;
}

}  // namespace pg
