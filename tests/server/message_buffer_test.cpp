#include "server/sensors/message_buffer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <sstream>

namespace pg::server {
namespace {

std::string viaOstream(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

TEST(MessageBuffer, FormatsLikeOstreamForTypicalValues) {
  for (double v : {0.0, -0.0, 1.0, -1.0, 8000.0, 0.1, 62.8, -0.3, 1.0e-5, 125.096, 130600.0, 999999.0, 1000000.0,
                   1234567.0, 0.000123456789, -7.01, 0.006, 1e-300, 3.14159265358979, 52.5, 0.0049214})
    EXPECT_EQ(formatNumber(v), viaOstream(v)) << v;
  EXPECT_EQ(formatNumber(-0.0), "-0");
  EXPECT_EQ(formatNumber(-0.4 * 0.0), "-0");
}

TEST(MessageBuffer, FormatsLikeOstreamForRandomValues) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-8, 8);
  for (int i = 0; i < 20000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    ASSERT_EQ(formatNumber(v), viaOstream(v)) << v;
    const double q = std::rint(v * 10.0) / 10.0;  // quantised values as sensors print them
    ASSERT_EQ(formatNumber(q), viaOstream(q)) << q;
  }
}

TEST(MessageBuffer, BuildsMessages) {
  MessageBuffer b;
  b.put("(see ").putInt(12).put(" ((f c)").spaceNumber(8.7).spaceInt(1).spaceNumber(-0.0).spaceNumber(-0.3).put("))");
  EXPECT_EQ(b.view(), "(see 12 ((f c) 8.7 1 -0 -0.3))");
  b.clear();
  EXPECT_EQ(b.size(), 0u);
}

}  // namespace
}  // namespace pg::server
