#include "server/sensors/aural_sensor.h"

#include <algorithm>
#include <cmath>

#include "common/geom/angle.h"
#include "server/sensors/player_serializer.h"

namespace pg::server {

void buildRefereeHear(int time, std::string_view message, MessageBuffer& out) {
  out.put("(hear ").putInt(time).put(" referee ").put(message).put(')');
}

AuralSensor::AuralSensor(const ServerParam& sp) : sp_(sp) { recoverAll(); }

void AuralSensor::queue(const std::vector<SayMessage>& says) { queued_.insert(queued_.end(), says.begin(), says.end()); }

void AuralSensor::recoverAll() {
  for (auto& c : capacity_) c = {sp_.hear_max, sp_.hear_max};
}

void AuralSensor::refill() {
  for (auto& c : capacity_)
    for (int& v : c) v = std::min(sp_.hear_max, v + sp_.hear_inc);
}

bool AuralSensor::audible(const PlayerState& listener, const SayMessage& say) const {
  return (listener.pos - say.position).norm() <= sp_.audio_cut_dist;
}

void AuralSensor::deliverAtOnce(const WorldState& world, const std::vector<SayMessage>& says, const Deliver& send) {
  const int time = world.game.time;
  for (const PlayerState& listener : world.players) {
    if (!listener.enabled || !listener.connected || PlayerSerializer::forVersion(listener.version).family() != 7) continue;
    const PlayerSerializer& dialect = PlayerSerializer::forVersion(listener.version);
    auto& capacity = capacity_[static_cast<std::size_t>(listener.id.index())];
    for (const SayMessage& say : says) {
      text_.clear();
      if (say.speaker == listener.id) {
        dialect.selfHear(time, say.text, text_);
        send(listener.id, text_.view());
        continue;
      }
      const int group = say.speaker.side == listener.id.side ? 0 : 1;
      int& left = capacity[static_cast<std::size_t>(group)];
      if (left < sp_.hear_decay || !audible(listener, say)) continue;
      left -= sp_.hear_decay;
      const Vec2 rel = say.position - listener.pos;
      const double dir = normalizeDeg(std::atan2(rel.y(), rel.x()) * kDegPerRad - listener.body_committed);
      dialect.playerHear(time, static_cast<int>(std::rint(dir)), group == 0, say.speaker.unum, say.text, text_);
      send(listener.id, text_.view());
    }
  }
}

void AuralSensor::coachSay(const WorldState& world, Side coach, std::string_view text, const Deliver& send) {
  for (const PlayerState& listener : world.players) {
    if (!listener.enabled || !listener.connected) continue;
    const PlayerSerializer& dialect = PlayerSerializer::forVersion(listener.version);
    if (dialect.family() != 7) continue;
    text_.clear();
    dialect.coachHear(world.game.time, coach, text, text_);
    send(listener.id, text_.view());
  }
  coach_queued_.push_back({coach, std::string(text)});
}

void AuralSensor::deliver(const WorldState& world, std::mt19937_64& rng, const Deliver& send) {
  refill();
  if (queued_.empty() && coach_queued_.empty()) return;
  const int time = world.game.time;
  std::vector<const SayMessage*> candidates;
  for (const PlayerState& listener : world.players) {
    if (!listener.enabled || !listener.connected) continue;
    if (PlayerSerializer::forVersion(listener.version).family() == 7) continue;  // heard at once
    auto& capacity = capacity_[static_cast<std::size_t>(listener.id.index())];
    const PlayerSerializer& dialect = PlayerSerializer::forVersion(listener.version);
    for (const CoachSay& say : coach_queued_) {
      text_.clear();
      dialect.coachHear(time, say.side, say.text, text_);
      send(listener.id, text_.view());
    }
    for (const SayMessage& say : queued_) {
      if (say.speaker == listener.id) {
        text_.clear();
        dialect.selfHear(time, say.text, text_);
        send(listener.id, text_.view());
      }
    }
    for (int group = 0; group < 2; ++group) {
      const bool teammates = group == 0;
      candidates.clear();
      for (const SayMessage& say : queued_) {
        if (say.speaker == listener.id) continue;
        if ((say.speaker.side == listener.id.side) != teammates) continue;
        if (!listener.ear.complete[static_cast<std::size_t>(group)] || !audible(listener, say)) continue;
        candidates.push_back(&say);
      }
      // The attentionto target's message wins; otherwise the order is random.
      std::shuffle(candidates.begin(), candidates.end(), rng);
      if (listener.attention) {
        const auto it = std::find_if(candidates.begin(), candidates.end(),
                                     [&](const SayMessage* s) { return s->speaker == *listener.attention; });
        if (it != candidates.end()) std::rotate(candidates.begin(), it, it + 1);
      }
      int& left = capacity[static_cast<std::size_t>(group)];
      for (const SayMessage* say : candidates) {
        if (left < sp_.hear_decay) break;
        left -= sp_.hear_decay;
        const Vec2 rel = say->position - listener.pos;
        const double dir = normalizeDeg(std::atan2(rel.y(), rel.x()) * kDegPerRad - listener.body_committed);
        text_.clear();
        dialect.playerHear(time, static_cast<int>(dir), teammates, say->speaker.unum, say->text, text_);
        send(listener.id, text_.view());
      }
    }
  }
  queued_.clear();
  coach_queued_.clear();
}

}  // namespace pg::server
