#include "worldmodel/command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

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

// The formatter is printf's "%.4f" trimmed; compared against printf itself over ordinary command
// values, exact ties at the fifth decimal (binary fractions) and huge values.
std::string printfReference(double value) {
  if (!std::isfinite(value)) value = 0.0;
  char buffer[400];
  std::snprintf(buffer, sizeof buffer, "%.4f", value);
  std::string text(buffer);
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  if (text == "-0" || text.empty()) text = "0";
  return text;
}

TEST(Command, NumbersAreFormattedAsPrintfWouldTrimmed) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), small(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    for (double v : {angle(rng), small(rng), small(rng) * 1e-4, std::ldexp(std::round(small(rng) * 65536), -15)})
      ASSERT_EQ(formatWireNumber(v), printfReference(v)) << v;
  }
  for (double v : {0.03125, -0.03125, 1.00005, 2.5e-5, -2.5e-5, 7.5e-5, 1e300, -1e300, 123456789.123456,
                   std::numeric_limits<double>::infinity(), std::nan("")})
    EXPECT_EQ(formatWireNumber(v), printfReference(v)) << v;
  std::string appended = "(dash ";
  appendWireNumber(appended, 55.5);
  EXPECT_EQ(appended, "(dash 55.5");
}

TEST(Command, AppendedWireFormIsTheWireForm) {
  CommandSet set;
  set.body = BodyCommand::kick(87.123456, -33.3);
  set.turn_neck = 12.5;
  set.say = "k";
  set.pointto = Vec2(10.0, -20.0);
  std::string out = "x";
  set.appendWire(out);
  EXPECT_EQ(out, "x" + set.toWire());
  EXPECT_EQ(set.toWire(), "(kick 87.1235 -33.3)(turn_neck 12.5)(say \"k\")(pointto 10 -20)");
  set.pointto_off = true;
  EXPECT_EQ(set.toWire(), "(kick 87.1235 -33.3)(turn_neck 12.5)(say \"k\")(pointto off)");
}

}  // namespace
}  // namespace pg
