#include <gtest/gtest.h>

#include "common/geom/angle.h"
#include "common/geom/line2.h"
#include "common/geom/side.h"
#include "common/geom/spatial_queries.h"
#include "common/geom/vector2.h"

namespace pg {
namespace {

TEST(Angle, NormalisesIntoTheHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalizeDeg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(normalizeDeg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(normalizeDeg(540.0), 180.0);
  EXPECT_DOUBLE_EQ(normalizeDeg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(normalizeDeg(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(normalizeDeg(720.5), 0.5);
  EXPECT_DOUBLE_EQ(normalizeDeg(-0.0), 0.0);
  EXPECT_DOUBLE_EQ(AngleDeg(170.0).degrees() + 0.0, 170.0);
  EXPECT_DOUBLE_EQ((AngleDeg(170.0) + AngleDeg(20.0)).degrees(), -170.0);
  EXPECT_DOUBLE_EQ((AngleDeg(-170.0) - AngleDeg(20.0)).degrees(), 170.0);
}

TEST(Angle, DifferenceIsTheShortWayRound) {
  EXPECT_DOUBLE_EQ(angleBetween(AngleDeg(170.0), AngleDeg(-170.0)), 20.0);
  EXPECT_DOUBLE_EQ(angleBetween(AngleDeg(0.0), AngleDeg(180.0)), 180.0);
  EXPECT_DOUBLE_EQ(angleBetween(AngleDeg(10.0), AngleDeg(-35.0)), 45.0);
}

TEST(Vector, PolarAndDirectionAreInverse) {
  for (double deg = -179.0; deg <= 180.0; deg += 7.0) {
    const Vec2 v = polar(3.0, AngleDeg(deg));
    EXPECT_NEAR(v.norm(), 3.0, 1e-12);
    EXPECT_NEAR(directionOf(v).degrees(), deg, 1e-9);
  }
  // +y is towards the bottom touchline: 90 degrees points down the screen.
  EXPECT_NEAR(polar(1.0, AngleDeg(90.0)).y(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(directionOf(Vec2(0, 0)).degrees(), 0.0);
  EXPECT_NEAR(rotated(Vec2(1, 0), AngleDeg(90.0)).y(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(cross(Vec2(1, 0), Vec2(0, 1)), 1.0);
}

TEST(Line, ProjectionDistanceAndIntersection) {
  const Line2 horizontal = Line2::through(Vec2(-1, 2), Vec2(5, 2));
  EXPECT_DOUBLE_EQ(horizontal.distanceTo(Vec2(3, -1)), 3.0);
  EXPECT_TRUE(horizontal.projection(Vec2(3, -1)).isApprox(Vec2(3, 2)));
  EXPECT_DOUBLE_EQ(horizontal.along(Vec2(3, 7)), 4.0);
  const Line2 diagonal = Line2::fromAngle(Vec2(0, 0), AngleDeg(45.0));
  const auto x = horizontal.intersection(diagonal);
  ASSERT_TRUE(x);
  EXPECT_TRUE(x->isApprox(Vec2(2, 2)));
  EXPECT_FALSE(horizontal.intersection(Line2::through(Vec2(0, 0), Vec2(1, 0))));
}

TEST(Segment, ClosestPointIsClampedToTheEnds) {
  const Segment2 s{Vec2(0, 0), Vec2(10, 0)};
  EXPECT_DOUBLE_EQ(s.length(), 10.0);
  EXPECT_DOUBLE_EQ(s.distanceTo(Vec2(5, 3)), 3.0);
  EXPECT_DOUBLE_EQ(s.distanceTo(Vec2(-4, 3)), 5.0);
  EXPECT_DOUBLE_EQ(s.distanceTo(Vec2(13, 4)), 5.0);
  const Segment2 point_like{Vec2(1, 1), Vec2(1, 1)};
  EXPECT_DOUBLE_EQ(point_like.distanceTo(Vec2(4, 5)), 5.0);
}

TEST(Cone, ContainsPointsWithinAngleAndRadiusBordersIncluded) {
  const Cone2 cone{Vec2(0, 0), AngleDeg(0.0), 30.0, 10.0};
  EXPECT_TRUE(cone.contains(Vec2(5, 0)));
  EXPECT_TRUE(cone.contains(polar(9.999, AngleDeg(29.999))));
  EXPECT_FALSE(cone.contains(polar(5.0, AngleDeg(30.01))));
  EXPECT_FALSE(cone.contains(Vec2(10.01, 0)));
  EXPECT_TRUE(cone.contains(Vec2(0, 0)));
  const Cone2 backwards{Vec2(0, 0), AngleDeg(180.0), 10.0};
  EXPECT_TRUE(backwards.contains(polar(50.0, AngleDeg(-175.0))));  // wraps across +-180
}

TEST(SpatialQueries, InConeInCircleClosest) {
  const std::vector<Vec2> pts{Vec2(5, 0), Vec2(0, 5), Vec2(-5, 0), Vec2(4, 1)};
  EXPECT_EQ(indicesInCone(pts, Cone2{Vec2(0, 0), AngleDeg(0.0), 20.0}), (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(countInCircle(pts, Circle2{Vec2(4, 0), 1.5}), 2u);
  EXPECT_EQ(countInCircle(pts, Circle2{Vec2(4, 0), 1.0}), 2u);  // both on the border: borders count
  EXPECT_EQ(countInCircle(pts, Circle2{Vec2(4, 0), 0.99}), 0u);
  const auto c = closestTo(pts, Vec2(0, 4));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->index, 1u);
  EXPECT_DOUBLE_EQ(c->distance, 1.0);
  EXPECT_FALSE(closestTo({}, Vec2(0, 0)));
}

TEST(SideFrame, RightTeamSeesTheFieldRotatedBy180) {
  const SideFrame right(Side::Right);
  EXPECT_TRUE(right.toLocal(Vec2(52.5, -34)).isApprox(Vec2(-52.5, 34)));
  EXPECT_TRUE(right.toGlobal(right.toLocal(Vec2(3, 4))).isApprox(Vec2(3, 4)));
  EXPECT_DOUBLE_EQ(right.toGlobal(AngleDeg(0.0)).degrees(), 180.0);
  EXPECT_DOUBLE_EQ(right.toLocal(AngleDeg(90.0)).degrees(), -90.0);
  const SideFrame left(Side::Left);
  EXPECT_TRUE(left.toLocal(Vec2(1, 2)).isApprox(Vec2(1, 2)));
  EXPECT_EQ(opposite(Side::Left), Side::Right);
  EXPECT_EQ(sideFromChar('r'), Side::Right);
  EXPECT_FALSE(sideFromChar('x'));
}

}  // namespace
}  // namespace pg
