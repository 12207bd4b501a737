#pragma once
// One parsed player command (spec section 3). The parser hands these to the executor one by one, as
// soon as each is complete, so commands before a syntax error still take effect (as on the real server).
#include <string>

namespace pg::server {

enum class CommandKind {
  Dash, DashLeftLeg, DashRightLeg, Turn, TurnNeck, ChangeFocus, Kick, LongKick, Catch, Say, SenseBody,
  Score, Move, ChangeView, Compression, Bye, Done, PointTo, PointToOff, AttentionTo, AttentionToOff,
  Tackle, Clang, Ear, SynchSee, GaussianSee,
};

// Team reference of attentionto/ear: a keyword or a team name.
enum class TeamRef { None, Our, Opp, Left, Right, Named };
enum class EarMode { Unspecified, Partial, Complete };
enum class ViewQuality { Unspecified, High, Low };

struct PlayerCommand {
  CommandKind kind = CommandKind::Done;
  double a = 0.0, b = 0.0;   // numeric arguments in order (power/dir, x/y, dist/dir, ...)
  bool has_b = false;        // dash with a direction
  int i = 0, j = 0;          // integer arguments (unum, compression level, clang versions)
  bool flag = false;         // tackle foul, ear on
  bool has_flag = false;     // tackle with an explicit foul argument
  int view_width = 1;        // 0 narrow, 1 normal, 2 wide
  ViewQuality quality = ViewQuality::Unspecified;
  TeamRef team = TeamRef::None;
  EarMode ear_mode = EarMode::Unspecified;
  std::string text;          // say message, team name
};

}  // namespace pg::server
