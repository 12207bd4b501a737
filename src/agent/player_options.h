#pragma once
// The player's settings: command line first, then the conf file (conf/player.conf), then defaults.
// The learning settings start from conf/learning.conf (the learning module's format) and the
// command line overrides them.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "learning/learning_options.h"
#include "worldmodel/ghost_removal.h"

namespace pg {

// How the base team plays where our team and UvA Trilearn Base 2003 differ (see conf/profiles/).
// The defaults are profile passgrad's.
struct BaseTeamSettings {
  double known_player_confidence = 0.0;  // see situationFrom
  bool pass_to_goalie = true;            // pass-candidates = teammates (true) or field_players
  bool goalie_catches_teammates_ball = false;
  double possession_shift = 0.0;
  bool max_x_to_ball_when_ours = false;
  double pass_end_speed = 1.0;
  bool lead_passes = true;
  GhostRemoval ghost_removal = GhostRemoval::Fade;
  // The rules of UvA Trilearn Base 2003 (conf/profiles/uva2003-demeer5.conf says what each follows).
  bool demeer5 = false;                 // strategy = demeer5 (true) or passgrad
  bool uva_strategic_position = false;  // strategic-position = uva or passgrad
  bool uva_kick = false;                // kick-skill = uva or planner
  bool uva_look = false;                // look = uva or passgrad
  bool uva_intercept = false;           // intercept = uva or passgrad
  bool uva_stamina = false;             // stamina = uva (no reserves) or passgrad
  bool learners_pass = true;            // pass-learners = formation or none
  double ball_known_confidence = 0.85;  // the ball's position is acted on from this confidence on
};

// The formations file of a named formation (uva-433, uva-442, passgrad), else `value` itself.
std::string formationsFileFor(const std::string& value);

// The option names of the settings a profile must set (formations among them).
const std::vector<std::string>& profileSettingNames();

struct PlayerOptions {
  std::string host = "127.0.0.1";
  int port = 6000;
  std::string team = "PassGrad";
  bool goalie = false;
  std::string conf = "conf/player.conf";
  std::optional<std::uint64_t> seed;  // none: the program draws one
  std::string log_dir = ".";
  std::string log_level = "off";
  int reconnect_unum = 0;             // > 0: (reconnect TEAM UNUM) instead of (init ...)

  // Settings usually kept in the conf file.
  std::string formations = "conf/formations.conf";
  std::string learning_conf = "conf/learning.conf";
  double server_timeout_s = 5.0;      // exit when nothing came from the server for this long
  double see_wait_ms = 20.0;          // real-time mode: how long to wait for a due see after sense_body
  double init_timeout_s = 3.0;        // wait for the init reply before sending init again
  int init_attempts = 3;
  double stamina_reserve = 2600.0;    // do not dash below this stamina when positioning
  int set_play_urgency_cycles = 10;   // after this long in our set play, the second nearest goes too
  int version = 19;
  bool handle_stop_signals = false;   // set by main: SIGINT/SIGTERM end the game cleanly (bye, save)

  // The base-team profile (conf/profiles/NAME.conf, or a file): it sets every field of `base` and
  // `formations`. Empty: none (the defaults below, which are profile passgrad's).
  std::string profile;
  BaseTeamSettings base;

  learning::LearningOptions learning;
};

struct OptionsError {
  std::string message;
  std::string usage;
};
struct HelpRequested {
  std::string text;
};

using OptionsResult = std::variant<PlayerOptions, OptionsError, HelpRequested>;

// Parses argv (argv[0] is the program name). Reads the conf file named by --conf (a missing default
// conf file is not an error, a missing explicit one is) and the learning conf. A relative conf,
// formations or learning-conf path that does not exist in the current folder is looked up under
// `project_root` (main passes the folder two levels above build/bin/player), so the player also
// runs when started from elsewhere.
OptionsResult parsePlayerOptions(int argc, const char* const* argv, const std::string& project_root = {});
OptionsResult parsePlayerOptions(const std::vector<std::string>& args, const std::string& project_root = {});

}  // namespace pg
