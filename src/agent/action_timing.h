#pragma once
// When to decide within a cycle, so that each cycle gets exactly one decision made on the freshest
// information, and commands are neither lost (sent too late) nor doubled (two per cycle).
//
// Real-time mode: the cycle starts with sense_body. Under synch-see timing (forced for protocol >= 18)
// a see follows right after it when its counter fires: every cycle in narrow view, every 2nd in normal,
// every 3rd in wide. When a see is due we wait for it (up to a short deadline), otherwise we decide at
// once. Synch mode: we decide on (think), which comes after all of the cycle's sensors.
#include "worldmodel/sensor_messages.h"

namespace pg {

int seePeriodCycles(ViewWidth width);

class ActionTiming {
 public:
  enum class Next { ActNow, WaitForSee, WaitForThink };

  explicit ActionTiming(bool synch_mode = false) : synch_(synch_mode) {}
  void setSynchMode(bool synch) { synch_ = synch; }
  bool synchMode() const { return synch_; }

  // A new cycle begins. `width` is the view width the sense_body reports.
  Next onSenseBody(ViewWidth width);
  // A see arrived; true when the pending decision should be made now.
  bool onSee();
  // (think) arrived (it also switches to synch mode); true when a decision should be made. In synch
  // mode that is every think: each one asks for exactly one cycle's commands.
  bool onThink();
  // The see deadline passed; true when the pending decision should be made now.
  bool onSeeDeadline();
  // The decision of the current cycle was made.
  void acted() { pending_ = false; }

  bool pending() const { return pending_; }
  bool seeDue() const { return see_due_; }
  long cycleIndex() const { return sense_count_; }

 private:
  bool synch_;
  bool pending_ = false;
  bool see_due_ = false;
  long sense_count_ = 0;
  long last_see_index_ = -1000;  // sense_count_ at the last see
};

}  // namespace pg
