// Reads the formations file line by line; every error names the source and the line.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "formations/formation.h"

namespace pg {
namespace {

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

std::optional<double> toNumber(std::string_view s) {
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> toInteger(std::string_view s) {
  int v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<bool> toFlag(std::string_view s) {
  if (s == "1" || s == "yes" || s == "true") return true;
  if (s == "0" || s == "no" || s == "false") return false;
  return std::nullopt;
}

// A formation being read, with which uniform numbers it has seen.
struct PartialFormation {
  Formation formation;
  std::array<bool, kTeamSize> seen{};
  int first_line = 0;
};

class Parser {
 public:
  explicit Parser(std::string_view source) : source_(source) {}

  // Returns an error message (without location) or nullopt.
  std::optional<std::string> line(const std::vector<std::string_view>& w) {
    if (w[0] == "role") return role(w);
    if (w[0] == "formation") return formation(w);
    if (w[0] == "player") return player(w);
    if (w[0] == "learners") return learners(w);
    return "unknown keyword '" + std::string(w[0]) + "' (expected role, formation, player or learners)";
  }

  FormationLoadResult finish(int last_line) {
    const PartialFormation* kick_off = find("kick_off");
    const PartialFormation* play = find("play");
    if (kick_off == nullptr) return error(last_line, "missing formation 'kick_off'");
    if (play == nullptr) return error(last_line, "missing formation 'play'");
    for (const PartialFormation* f : {kick_off, play})
      for (int i = 0; i < kTeamSize; ++i)
        if (!f->seen[i])
          return error(f->first_line,
                       "formation '" + f->formation.name + "' has no player " + std::to_string(i + 1));
    if (roles_[play->formation.role[0]].kind != RoleKind::Goalkeeper)
      return error(play->first_line, "player 1 of formation 'play' must be a goalkeeper");
    FormationSet set(roles_, kick_off->formation, play->formation);
    if (learners_) set.setLearners(*learners_);
    return set;
  }

  FormationLoadError error(int line_no, const std::string& what) const {
    return {std::string(source_) + ":" + std::to_string(line_no) + ": " + what};
  }

  void setLine(int n) { line_no_ = n; }

 private:
  std::optional<std::string> role(const std::vector<std::string_view>& w) {
    if (w.size() != 8)
      return "role needs 7 fields: NAME KIND ATTRACTION_X ATTRACTION_Y MIN_X MAX_X BEHIND_BALL";
    Role r;
    r.name = std::string(w[1]);
    if (findRole(r.name) >= 0) return "role '" + r.name + "' defined twice";
    auto kind = parseRoleKind(w[2]);
    if (!kind) return "unknown role kind '" + std::string(w[2]) + "' (goalkeeper, defender, midfielder, forward)";
    r.kind = *kind;
    auto ax = toNumber(w[3]), ay = toNumber(w[4]), lo = toNumber(w[5]), hi = toNumber(w[6]);
    if (!ax || !ay || !lo || !hi) return "role '" + r.name + "': attraction and x limits must be numbers";
    if (*lo > *hi) return "role '" + r.name + "': MIN_X is greater than MAX_X";
    auto behind = toFlag(w[7]);
    if (!behind) return "role '" + r.name + "': BEHIND_BALL must be yes/no or 1/0";
    r.attraction = Vec2(*ax, *ay);
    r.min_x = *lo;
    r.max_x = *hi;
    r.behind_ball = *behind;
    roles_.push_back(std::move(r));
    return std::nullopt;
  }

  std::optional<std::string> formation(const std::vector<std::string_view>& w) {
    if (w.size() != 2 || (w[1] != "kick_off" && w[1] != "play"))
      return "expected 'formation kick_off' or 'formation play'";
    if (find(w[1])) return "formation '" + std::string(w[1]) + "' defined twice";
    PartialFormation f;
    f.formation.name = std::string(w[1]);
    f.first_line = line_no_;
    formations_.push_back(std::move(f));
    current_ = static_cast<int>(formations_.size()) - 1;
    return std::nullopt;
  }

  std::optional<std::string> player(const std::vector<std::string_view>& w) {
    if (current_ < 0) return "player line before any 'formation' line";
    if (w.size() != 5) return "player needs 4 fields: UNUM ROLE X Y";
    auto unum = toInteger(w[1]);
    if (!unum || *unum < 1 || *unum > kTeamSize) return "uniform number must be 1..11, got '" + std::string(w[1]) + "'";
    int role_index = findRole(w[2]);
    if (role_index < 0) return "unknown role '" + std::string(w[2]) + "' (define it with a role line first)";
    auto x = toNumber(w[3]), y = toNumber(w[4]);
    if (!x || !y) return "player position must be two numbers";
    if (std::fabs(*x) > 52.5 || std::fabs(*y) > 34.0) return "player position lies outside the field";
    auto& f = formations_[current_];
    if (f.seen[*unum - 1]) return "player " + std::to_string(*unum) + " listed twice in this formation";
    if (f.formation.name == "kick_off" && *x > 0.0) return "kick-off positions must be in our half (x <= 0)";
    f.seen[*unum - 1] = true;
    f.formation.home[*unum - 1] = Vec2(*x, *y);
    f.formation.role[*unum - 1] = role_index;
    return std::nullopt;
  }

  // learners UNUM...: the players that choose passes and learn (instead of the play formation's
  // midfielders), e.g. 6 7 8 9 of UvA's FT_433_OFFENSIVE, whose 9 is a striker.
  std::optional<std::string> learners(const std::vector<std::string_view>& w) {
    if (learners_) return "learners given twice";
    std::array<bool, kTeamSize> chosen{};
    for (std::size_t i = 1; i < w.size(); ++i) {
      const auto unum = toInteger(w[i]);
      if (!unum || *unum < 2 || *unum > kTeamSize)
        return "learners: '" + std::string(w[i]) + "' is not a field player's number (2..11)";
      if (chosen[static_cast<std::size_t>(*unum) - 1]) return "learners: " + std::string(w[i]) + " given twice";
      chosen[static_cast<std::size_t>(*unum) - 1] = true;
    }
    learners_ = chosen;
    return std::nullopt;
  }

  int findRole(std::string_view name) const {
    for (std::size_t i = 0; i < roles_.size(); ++i)
      if (roles_[i].name == name) return static_cast<int>(i);
    return -1;
  }
  const PartialFormation* find(std::string_view name) const {
    for (const auto& f : formations_)
      if (f.formation.name == name) return &f;
    return nullptr;
  }

  std::string_view source_;
  std::vector<Role> roles_;
  std::vector<PartialFormation> formations_;
  std::optional<std::array<bool, kTeamSize>> learners_;
  int current_ = -1;
  int line_no_ = 0;
};

}  // namespace

const Role& FormationSet::roleOf(int unum) const {
  const int index = std::clamp(unum, 1, kTeamSize) - 1;
  return roles_[play_.role[index]];
}

FormationLoadResult parseFormations(std::string_view text, std::string_view source) {
  Parser parser(source);
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    ++line_no;
    pos = end + 1;
    if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const auto words = splitWords(line);
    if (words.empty()) continue;
    parser.setLine(line_no);
    if (auto err = parser.line(words)) return parser.error(line_no, *err);
  }
  return parser.finish(line_no);
}

FormationLoadResult loadFormations(const std::string& path) {
  std::ifstream in(path);
  if (!in) return FormationLoadError{path + ": cannot open formations file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseFormations(text.str(), path);
}

}  // namespace pg
