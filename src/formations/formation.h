#pragma once
// A set of home positions for the eleven players (own frame: we attack towards +x) and the roles,
// loaded from a text file (format documented in conf/formations.conf).
#include <array>
#include <string>
#include <variant>
#include <vector>

#include "common/geom/vector2.h"
#include "formations/role.h"

namespace pg {

inline constexpr int kTeamSize = 11;

// One arrangement, e.g. the kick-off formation or the play formation.
struct Formation {
  std::string name;
  std::array<Vec2, kTeamSize> home{};  // index = uniform number - 1
  std::array<int, kTeamSize> role{};   // index into FormationSet::roles
};

class FormationSet {
 public:
  FormationSet(std::vector<Role> roles, Formation kick_off, Formation play)
      : roles_(std::move(roles)), kick_off_(std::move(kick_off)), play_(std::move(play)) {
    for (int u = 1; u <= kTeamSize; ++u) learners_[u - 1] = roleOf(u).kind == RoleKind::Midfielder;
  }

  const Formation& kickOff() const { return kick_off_; }
  const Formation& play() const { return play_; }
  // The role in the play formation of uniform number unum (1..11); unum is clamped into range.
  const Role& roleOf(int unum) const;
  const std::vector<Role>& roles() const { return roles_; }
  // The pass learners: the midfielders of the play formation, unless the file names them (`learners`).
  bool isLearner(int unum) const { return unum >= 1 && unum <= kTeamSize && learners_[unum - 1]; }
  void setLearners(const std::array<bool, kTeamSize>& learners) { learners_ = learners; }

 private:
  std::array<bool, kTeamSize> learners_{};
  std::vector<Role> roles_;
  Formation kick_off_;
  Formation play_;
};

struct FormationLoadError {
  std::string message;  // "FILE:LINE: what is wrong"
};

using FormationLoadResult = std::variant<FormationSet, FormationLoadError>;

// Parses the text of a formations file; `source` names it in error messages.
FormationLoadResult parseFormations(std::string_view text, std::string_view source);
FormationLoadResult loadFormations(const std::string& path);

}  // namespace pg
