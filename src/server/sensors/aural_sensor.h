#pragma once
// The aural sensor (spec 8): referee messages go out at once; player says are queued and delivered
// together after the next sense_body, within audio_cut_dist of the speaker and limited by each
// listener's hear capacity (kept separately for teammates and opponents). The speaker always hears
// its own message back as `self`.
#include <array>
#include <functional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

void buildRefereeHear(int time, std::string_view message, MessageBuffer& out);

class AuralSensor {
 public:
  using Deliver = std::function<void(PlayerId listener, std::string_view text)>;

  explicit AuralSensor(const ServerParam& sp);

  void queue(const std::vector<SayMessage>& says);
  // Version 7 listeners hear a say at once, in the cycle it was said (rcssserver's v7 audio sender
  // keeps nothing for the next cycle); later versions get it through deliver().
  void deliverAtOnce(const WorldState& world, const std::vector<SayMessage>& says, const Deliver& send);
  bool hasQueued() const { return !queued_.empty() || !coach_queued_.empty(); }

  // A bare-text say of an online coach before v7 (rcssserver's sendCoachAudio), heard by every
  // player as (hear TIME online_coach_SIDE "MSG"): by v7 listeners at once (this call), by later
  // ones with the next cycle's sensors, before the players' says (deliver()).
  void coachSay(const WorldState& world, Side coach, std::string_view text, const Deliver& send);

  // One new cycle: refills capacities, then delivers every queued say that gets through.
  void deliver(const WorldState& world, std::mt19937_64& rng, const Deliver& send);

  // Restores every listener's capacity (a kick-off that starts a half recovers hearing too).
  void recoverAll();

 private:
  struct CoachSay {
    Side side;
    std::string text;
  };
  void refill();
  bool audible(const PlayerState& listener, const SayMessage& say) const;

  const ServerParam& sp_;
  std::vector<SayMessage> queued_;
  std::vector<CoachSay> coach_queued_;
  std::array<std::array<int, 2>, kMaxPlayers> capacity_{};  // [listener][0 = teammates, 1 = opponents]
  MessageBuffer text_;
};

}  // namespace pg::server
