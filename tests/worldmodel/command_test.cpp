#include "worldmodel/command.h"

#include <gtest/gtest.h>

namespace pg {
namespace {

TEST(Command, WireForms) {
  EXPECT_EQ(BodyCommand::dash(100).toWire(), "(dash 100 0)");
  EXPECT_EQ(BodyCommand::dash(55.5, -90).toWire(), "(dash 55.5 -90)");
  EXPECT_EQ(BodyCommand::turn(-30.25).toWire(), "(turn -30.25)");
  EXPECT_EQ(BodyCommand::kick(100, 12.34567).toWire(), "(kick 100 12.3457)");
  EXPECT_EQ(BodyCommand::catchBall(-45).toWire(), "(catch -45)");
  EXPECT_EQ(BodyCommand::move(Vec2(-10, 5)).toWire(), "(move -10 5)");
  EXPECT_EQ(BodyCommand::tackle(30, true).toWire(), "(tackle 30 on)");
  EXPECT_EQ(BodyCommand::none().toWire(), "");
  CommandSet set;
  set.body = BodyCommand::turn(5.0);
  set.turn_neck = -0.00001;
  set.change_view = ViewWidth::Narrow;
  set.say = "pass 7";
  EXPECT_EQ(set.toWire(), "(turn 5)(turn_neck 0)(change_view narrow)(say \"pass 7\")");
}

TEST(Command, NumbersNeverEndInAPoint) {
  for (double v : {5.0, 0.1, -0.5, 1e-7, 123456.0, -0.0})
    EXPECT_NE(formatWireNumber(v).back(), '.') << v;
  EXPECT_EQ(formatWireNumber(-0.0), "0");
  EXPECT_EQ(formatWireNumber(1e-7), "0");
}

}  // namespace
}  // namespace pg
