#include "server/sensors/message_buffer.h"

#include <gtest/gtest.h>

#include <cmath>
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

// The fast fixed-notation path must agree with ostream where rounding is hardest: six-digit ties,
// the neighbours of powers of ten, and the quantised steps the sensors print (0.1, 0.01, 0.02 * d).
TEST(MessageBuffer, FormatsLikeOstreamAtTiesPowersOfTenAndSensorSteps) {
  for (int e = -5; e <= 6; ++e) {
    const double p = std::pow(10.0, e);
    for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e9), p * 0.9999995, p * 0.99999949, p * 0.99999951,
                     p * 1.0000005, p * 1.0000015})
      for (double s : {v, -v}) ASSERT_EQ(formatNumber(s), viaOstream(s)) << s;
  }
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<long> six_digits(100000, 999999);
  std::uniform_int_distribution<int> exponent(-9, 4);
  for (int i = 0; i < 20000; ++i) {
    // d.ddddd5 * 10^k: a tie at the sixth digit in decimal (not exactly in binary).
    const double tie = (static_cast<double>(six_digits(rng)) + 0.5) * std::pow(10.0, exponent(rng));
    ASSERT_EQ(formatNumber(tie), viaOstream(tie)) << tie;
    ASSERT_EQ(formatNumber(std::nextafter(tie, 0.0)), viaOstream(std::nextafter(tie, 0.0))) << tie;
  }
  for (int k = -20000; k <= 20000; ++k) {
    for (double step : {0.1, 0.01, 0.02, 0.001}) {
      const double q = std::rint(k * 0.37 / step) * step;
      ASSERT_EQ(formatNumber(q), viaOstream(q)) << q;
      const double d = 47.3 * q;  // DISTCHG-like products
      ASSERT_EQ(formatNumber(d), viaOstream(d)) << d;
    }
  }
}

TEST(MessageBuffer, BuildsMessages) {
  MessageBuffer b;
  b.put("(see ").putInt(12).put(" ((f c)").spaceNumber(8.7).spaceInt(1).spaceNumber(-0.0).spaceNumber(-0.3).put("))");
  EXPECT_EQ(b.view(), "(see 12 ((f c) 8.7 1 -0 -0.3))");
  b.clear();
  EXPECT_EQ(b.size(), 0u);
}

// Messages far longer than the first storage (4 KB) grow it without losing or moving a byte, each put
// writing exactly what an ostream would, and a cleared buffer starts again from nothing.
TEST(MessageBuffer, GrowsWithoutLosingAByte) {
  MessageBuffer b;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> number(-200.0, 200.0);
  std::uniform_int_distribution<int> kind(0, 4);
  for (int round = 0; round < 3; ++round) {
    std::ostringstream expected;
    b.clear();
    for (int i = 0; i < 20000; ++i) {
      const double v = std::rint(number(rng) * 100.0) / 100.0;
      switch (kind(rng)) {
        case 0: b.put('('); expected << '('; break;
        case 1: b.put(" ((f r t 30)"); expected << " ((f r t 30)"; break;
        case 2: b.putInt(static_cast<long long>(v * 1000.0)); expected << static_cast<long long>(v * 1000.0); break;
        case 3: b.spaceNumber(v); expected << ' ' << v; break;
        default: b.spaceInt(static_cast<long long>(v)); expected << ' ' << static_cast<long long>(v); break;
      }
    }
    ASSERT_GT(b.size(), 100000u);
    ASSERT_EQ(b.view(), expected.str());
    EXPECT_EQ(b.str(), expected.str());
  }
}

}  // namespace
}  // namespace pg::server
