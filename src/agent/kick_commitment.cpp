#include "agent/kick_commitment.h"

namespace pg {
namespace {
bool isMultiKick(const Intent& i) {
  return std::holds_alternative<intent::Pass>(i) || std::holds_alternative<intent::Shoot>(i) ||
         std::holds_alternative<intent::Clear>(i);
}
}  // namespace

std::optional<Intent> KickCommitment::carriedOver(long cycle_index, bool ball_kickable) const {
  if (!intent_ || !ball_kickable || cycle_index != cycle_index_ + 1 || kicks_ >= kMaxKicks) return std::nullopt;
  return intent_;
}

void KickCommitment::record(long cycle_index, const Intent& intent) {
  if (!isMultiKick(intent)) {
    intent_.reset();
    kicks_ = 0;
  } else {
    const bool continued = intent_ && cycle_index == cycle_index_ + 1 && intent_->index() == intent.index();
    kicks_ = continued ? kicks_ + 1 : 1;
    intent_ = intent;
  }
  cycle_index_ = cycle_index;
}

}  // namespace pg
