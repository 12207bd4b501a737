#include "agent/intent.h"

namespace pg {

std::string_view intentName(const Intent& intent) {
  static constexpr std::string_view names[] = {"teleport", "face_ball", "search_ball", "intercept", "pass",
                                               "dribble",  "shoot",     "catch",       "clear",     "go_to",
                                               "turn_to"};
  return names[intent.index()];
}

}  // namespace pg
