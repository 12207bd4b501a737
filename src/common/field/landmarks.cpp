#include "common/field/landmarks.h"

#include <cstring>

namespace pg {

// Global coordinates of the flags and lines as rcssserver 19 places them, in the order the server emits them.
const std::array<Landmark, kLandmarkCount>& landmarks() {
  static const std::array<Landmark, kLandmarkCount> table{{
    {"f c", {0, 0}},
    {"f c t", {0, -34}},
    {"f c b", {0, 34}},
    {"f r t", {52.5, -34}},
    {"f r b", {52.5, 34}},
    {"f l t", {-52.5, -34}},
    {"f l b", {-52.5, 34}},
    {"f g r b", {52.5, 7.01}},
    {"g r", {52.5, 0}},
    {"f g r t", {52.5, -7.01}},
    {"f g l b", {-52.5, 7.01}},
    {"g l", {-52.5, 0}},
    {"f g l t", {-52.5, -7.01}},
    {"f p r b", {36, 20.16}},
    {"f p r c", {36, 0}},
    {"f p r t", {36, -20.16}},
    {"f p l b", {-36, 20.16}},
    {"f p l c", {-36, 0}},
    {"f p l t", {-36, -20.16}},
    {"f t 0", {0, -39}},
    {"f t r 10", {10, -39}},
    {"f t r 20", {20, -39}},
    {"f t r 30", {30, -39}},
    {"f t r 40", {40, -39}},
    {"f t r 50", {50, -39}},
    {"f t l 10", {-10, -39}},
    {"f t l 20", {-20, -39}},
    {"f t l 30", {-30, -39}},
    {"f t l 40", {-40, -39}},
    {"f t l 50", {-50, -39}},
    {"f b 0", {0, 39}},
    {"f b r 10", {10, 39}},
    {"f b r 20", {20, 39}},
    {"f b r 30", {30, 39}},
    {"f b r 40", {40, 39}},
    {"f b r 50", {50, 39}},
    {"f b l 10", {-10, 39}},
    {"f b l 20", {-20, 39}},
    {"f b l 30", {-30, 39}},
    {"f b l 40", {-40, 39}},
    {"f b l 50", {-50, 39}},
    {"f r 0", {57.5, 0}},
    {"f r t 10", {57.5, -10}},
    {"f r t 20", {57.5, -20}},
    {"f r t 30", {57.5, -30}},
    {"f r b 10", {57.5, 10}},
    {"f r b 20", {57.5, 20}},
    {"f r b 30", {57.5, 30}},
    {"f l 0", {-57.5, 0}},
    {"f l t 10", {-57.5, -10}},
    {"f l t 20", {-57.5, -20}},
    {"f l t 30", {-57.5, -30}},
    {"f l b 10", {-57.5, 10}},
    {"f l b 20", {-57.5, 20}},
    {"f l b 30", {-57.5, 30}},
  }};
  return table;
}

std::optional<int> landmarkIndex(std::string_view name) {
  const auto& table = landmarks();
  for (int i = 0; i < kLandmarkCount; ++i)
    if (table[static_cast<std::size_t>(i)].name == name) return i;
  return std::nullopt;
}

const std::array<FieldLine, 4>& fieldLines() {
  static const std::array<FieldLine, 4> lines{{
      {"l l", {-52.5, -34.0}, {-52.5, 34.0}},
      {"l r", {52.5, -34.0}, {52.5, 34.0}},
      {"l t", {-52.5, -34.0}, {52.5, -34.0}},
      {"l b", {-52.5, 34.0}, {52.5, 34.0}},
  }};
  return lines;
}

std::optional<int> fieldLineIndex(std::string_view name) {
  const auto& lines = fieldLines();
  for (int i = 0; i < 4; ++i)
    if (lines[static_cast<std::size_t>(i)].name == name) return i;
  return std::nullopt;
}

const std::array<Vec2, 4>& goalPostCenters() {
  // Posts are circles of radius 0.06 just inside the goal line and outside the goal mouth.
  static const std::array<Vec2, 4> posts{{
      Vec2(-52.44, -7.07), Vec2(-52.44, 7.07), Vec2(52.44, -7.07), Vec2(52.44, 7.07)}};
  return posts;
}

}  // namespace pg
