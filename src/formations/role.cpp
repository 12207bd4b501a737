#include "formations/role.h"

namespace pg {

std::string_view toString(RoleKind kind) {
  switch (kind) {
    case RoleKind::Goalkeeper: return "goalkeeper";
    case RoleKind::Defender: return "defender";
    case RoleKind::Midfielder: return "midfielder";
    case RoleKind::Forward: return "forward";
  }
  return "defender";
}

std::optional<RoleKind> parseRoleKind(std::string_view text) {
  for (RoleKind k : {RoleKind::Goalkeeper, RoleKind::Defender, RoleKind::Midfielder, RoleKind::Forward})
    if (toString(k) == text) return k;
  return std::nullopt;
}

}  // namespace pg
