#pragma once
// The 55 visual landmarks (53 flags and the 2 goal centres), the 4 field lines and the goal posts,
// with exact global coordinates. Names are written without parentheses, tokens separated by one
// space: "f r t 10" for the wire's `(f r t 10)`, "g l" for `(g l)`.
#include <array>
#include <optional>
#include <string_view>

#include "common/geom/line2.h"
#include "common/geom/vector2.h"

namespace pg {

inline constexpr int kLandmarkCount = 55;

struct Landmark {
  std::string_view name;
  Vec2 position;
};

struct FieldLine {
  std::string_view name;
  Vec2 from;
  Vec2 to;
};

// In the order the server emits them in `see`.
const std::array<Landmark, kLandmarkCount>& landmarks();
std::optional<int> landmarkIndex(std::string_view name);

// Order l, r, t, b (the emission order).
const std::array<FieldLine, 4>& fieldLines();
std::optional<int> fieldLineIndex(std::string_view name);

// Centres of the four post circles (radius ServerParam::kGoalPostRadius).
const std::array<Vec2, 4>& goalPostCenters();

}  // namespace pg
