// Base-team profiles (conf/profiles/*.conf) as the player reads them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "agent/player_options.h"

namespace pg {
namespace {

const std::string kRoot = PASSGRAD_SOURCE_DIR;

OptionsResult parseWith(std::vector<std::string> args) {
  std::vector<std::string> full{"--conf", "/dev/null", "--learning-conf", "/none"};
  full.insert(full.end(), args.begin(), args.end());
  return parsePlayerOptions(full, kRoot);
}

PlayerOptions ok(const OptionsResult& r) {
  if (const auto* e = std::get_if<OptionsError>(&r)) ADD_FAILURE() << e->message;
  return std::get<PlayerOptions>(r);
}

std::string errorOf(const OptionsResult& r) {
  const auto* e = std::get_if<OptionsError>(&r);
  return e ? e->message : std::string("(no error)");
}

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

std::string profileText(const std::string& name) {
  std::ifstream in(kRoot + "/conf/profiles/" + name + ".conf");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Profiles, Uva2003SetsUvasValues) {
  const PlayerOptions o = ok(parseWith({"--profile", "uva2003"}));
  EXPECT_DOUBLE_EQ(o.base.known_player_confidence, 0.85);
  EXPECT_TRUE(o.base.pass_to_goalie);
  EXPECT_TRUE(o.base.goalie_catches_teammates_ball);
  EXPECT_NE(o.formations.find("formations-uva2003.conf"), std::string::npos) << o.formations;
  EXPECT_DOUBLE_EQ(o.base.possession_shift, 5.0);
  EXPECT_TRUE(o.base.max_x_to_ball_when_ours);
  EXPECT_DOUBLE_EQ(o.base.pass_end_speed, 1.7);
  EXPECT_FALSE(o.base.lead_passes);
  EXPECT_EQ(o.base.ghost_removal, GhostRemoval::ConeEdge);
}

// uva2003 is uva2003-demeer5 (UvA's own team) plus the learning midfielders: every setting but
// pass-learners is the same, the formation a choice of UvA's two (uva-433, uva-442).
TEST(Profiles, Uva2003IsUvasOwnTeamPlusTheLearners) {
  const PlayerOptions own = ok(parseWith({"--profile", "uva2003-demeer5"}));
  EXPECT_TRUE(own.base.demeer5);
  EXPECT_FALSE(own.base.learners_pass);
  EXPECT_TRUE(own.base.uva_strategic_position && own.base.uva_kick && own.base.uva_look && own.base.uva_stamina);
  EXPECT_NE(own.formations.find("formations-uva2003-433.conf"), std::string::npos) << own.formations;
  const PlayerOptions paper = ok(parseWith({"--profile", "uva2003"}));
  EXPECT_TRUE(paper.base.learners_pass);
  EXPECT_EQ(paper.base.demeer5, own.base.demeer5);
  EXPECT_EQ(paper.base.uva_strategic_position, own.base.uva_strategic_position);
  EXPECT_EQ(paper.base.uva_kick, own.base.uva_kick);
  EXPECT_EQ(paper.base.uva_look, own.base.uva_look);
  EXPECT_EQ(paper.base.uva_stamina, own.base.uva_stamina);
  // UvA's intercept in both; passgrad keeps ours; the command line can choose either.
  EXPECT_TRUE(own.base.uva_intercept);
  EXPECT_EQ(paper.base.uva_intercept, own.base.uva_intercept);
  EXPECT_FALSE(ok(parseWith({"--profile", "passgrad"})).base.uva_intercept);
  EXPECT_FALSE(ok(parseWith({"--profile", "uva2003-demeer5", "--intercept", "passgrad"})).base.uva_intercept);
  EXPECT_DOUBLE_EQ(paper.base.known_player_confidence, own.base.known_player_confidence);
  EXPECT_DOUBLE_EQ(own.base.ball_known_confidence, 0.90);  // UvA's ball_conf_thr
  EXPECT_DOUBLE_EQ(paper.base.ball_known_confidence, own.base.ball_known_confidence);
  EXPECT_DOUBLE_EQ(ok(parseWith({"--profile", "passgrad"})).base.ball_known_confidence, 0.85);
  EXPECT_EQ(paper.base.goalie_catches_teammates_ball, own.base.goalie_catches_teammates_ball);
  EXPECT_DOUBLE_EQ(paper.base.possession_shift, own.base.possession_shift);
  EXPECT_EQ(paper.base.ghost_removal, own.base.ghost_removal);
  // The formation names and a bad choice.
  EXPECT_NE(ok(parseWith({"--profile", "uva2003", "--formations", "uva-433"})).formations.find("formations-uva2003-433.conf"),
            std::string::npos);
  EXPECT_NE(ok(parseWith({"--profile", "uva2003", "--formations", "uva-442"})).formations.find("formations-uva2003.conf"),
            std::string::npos);
  EXPECT_NE(errorOf(parseWith({"--profile", "uva2003", "--strategy", "fcportugal"})).find("strategy must be demeer5 or passgrad"),
            std::string::npos);
}

TEST(Profiles, PassgradIsTheProgramsDefaultBaseTeam) {
  const PlayerOptions passgrad = ok(parseWith({"--profile", "passgrad"}));
  const PlayerOptions none = ok(parseWith({}));
  EXPECT_DOUBLE_EQ(passgrad.base.known_player_confidence, none.base.known_player_confidence);
  EXPECT_EQ(passgrad.base.pass_to_goalie, none.base.pass_to_goalie);
  EXPECT_EQ(passgrad.base.goalie_catches_teammates_ball, none.base.goalie_catches_teammates_ball);
  EXPECT_DOUBLE_EQ(passgrad.base.possession_shift, none.base.possession_shift);
  EXPECT_EQ(passgrad.base.max_x_to_ball_when_ours, none.base.max_x_to_ball_when_ours);
  EXPECT_DOUBLE_EQ(passgrad.base.pass_end_speed, none.base.pass_end_speed);
  EXPECT_EQ(passgrad.base.lead_passes, none.base.lead_passes);
  EXPECT_EQ(passgrad.base.ghost_removal, none.base.ghost_removal);
  EXPECT_NE(passgrad.formations.find("conf/formations.conf"), std::string::npos);
  EXPECT_FALSE(passgrad.base.goalie_catches_teammates_ball);
  EXPECT_EQ(passgrad.base.ghost_removal, GhostRemoval::Fade);
}

TEST(Profiles, ThePlayerConfNamesTheDefaultProfile) {
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", kRoot + "/conf/player.conf"}, kRoot);
  EXPECT_EQ(ok(r).profile, "uva2003");
  EXPECT_EQ(ok(r).base.ghost_removal, GhostRemoval::ConeEdge);
  // The command line picks another one, and `none` picks none.
  const auto other = parsePlayerOptions(std::vector<std::string>{"--conf", kRoot + "/conf/player.conf", "--profile",
                                                                 "passgrad"}, kRoot);
  EXPECT_EQ(ok(other).base.ghost_removal, GhostRemoval::Fade);
  const auto none = parsePlayerOptions(std::vector<std::string>{"--conf", kRoot + "/conf/player.conf", "--profile",
                                                                "none"}, kRoot);
  EXPECT_TRUE(ok(none).profile.empty());
  EXPECT_DOUBLE_EQ(ok(none).base.known_player_confidence, 0.0);
}

TEST(Profiles, TheCommandLineWinsOverTheProfile) {
  const PlayerOptions o = ok(parseWith({"--profile", "uva2003", "--pass-end-speed", "1.9", "--ghost-removal", "fade"}));
  EXPECT_DOUBLE_EQ(o.base.pass_end_speed, 1.9);
  EXPECT_EQ(o.base.ghost_removal, GhostRemoval::Fade);
  EXPECT_DOUBLE_EQ(o.base.known_player_confidence, 0.85);  // the rest from the profile
}

TEST(Profiles, AnEditedCopyIsAProfileToo) {
  std::string text = profileText("uva2003");
  const auto at = text.find("pass-candidates = teammates");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("pass-candidates = teammates").size(), "pass-candidates = field_players");
  const auto path = writeTemp("pg_profile_copy.conf", text);
  const PlayerOptions o = ok(parseWith({"--profile", path.string()}));
  std::filesystem::remove(path);
  EXPECT_FALSE(o.base.pass_to_goalie);
  EXPECT_TRUE(o.base.goalie_catches_teammates_ball);
}

TEST(Profiles, UnknownNamesAndBadFilesAreClearErrors) {
  const std::string unknown = errorOf(parseWith({"--profile", "uva2004"}));
  EXPECT_NE(unknown.find("unknown profile 'uva2004'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("passgrad, uva2003"), std::string::npos) << unknown;
  EXPECT_NE(errorOf(parseWith({"--profile", "/nonexistent/p.conf"})).find("cannot open profile"), std::string::npos);

  std::string text = profileText("uva2003");
  const auto ghost = text.find("ghost-removal = cone_edge");
  ASSERT_NE(ghost, std::string::npos);
  const auto incomplete = writeTemp("pg_profile_incomplete.conf", text.substr(0, ghost));
  const std::string missing = errorOf(parseWith({"--profile", incomplete.string()}));
  EXPECT_NE(missing.find("does not set 'ghost-removal'"), std::string::npos) << missing;

  const auto unknown_key = writeTemp("pg_profile_unknown.conf", text + "\ncolour = red\n");
  EXPECT_NE(errorOf(parseWith({"--profile", unknown_key.string()})).find("colour"), std::string::npos);

  for (const auto& [key, bad] : std::vector<std::pair<std::string, std::string>>{
           {"ghost-removal = cone_edge", "ghost-removal = sometimes"},
           {"pass-candidates = teammates", "pass-candidates = everyone"},
           {"known-player-confidence = 0.85", "known-player-confidence = 1.5"},
           {"pass-end-speed = 1.7", "pass-end-speed = 0"},
           {"possession-shift = 5", "possession-shift = -3"},
           {"lead-passes = no", "lead-passes = perhaps"}}) {
    std::string edited = text;
    const auto at = edited.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    edited.replace(at, key.size(), bad);
    const auto path = writeTemp("pg_profile_bad.conf", edited);
    EXPECT_TRUE(std::holds_alternative<OptionsError>(parseWith({"--profile", path.string()}))) << bad;
  }
  for (const auto& p : {incomplete, unknown_key}) std::filesystem::remove(p);
}

TEST(Profiles, RewardBaselineIsALearningOption) {
  const PlayerOptions o = ok(parseWith({"--reward-baseline", "none"}));
  (void)o;
  EXPECT_TRUE(std::holds_alternative<OptionsError>(parseWith({"--reward-baseline", "median"})));
}

}  // namespace
}  // namespace pg
