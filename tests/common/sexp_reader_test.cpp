#include "common/sexp/sexp_reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "capture_log.h"

namespace pg::sexp {
namespace {

TEST(SexpReader, ReadsEveryDatagramOfTheRealSession) {
  const auto datagrams = test::receivedDatagrams("rcssserver-19/session-v19.log");
  ASSERT_GT(datagrams.size(), 400u);
  Document doc;
  for (const auto& d : datagrams) {
    const auto err = doc.parse(d);
    EXPECT_FALSE(err.has_value()) << d.substr(0, 80) << " at " << (err ? err->position : 0);
    EXPECT_TRUE(doc.top().isList());
  }
}

TEST(SexpReader, InitMessage) {
  Document doc;
  ASSERT_FALSE(doc.parse("(init l 1 before_kick_off)"));
  const Node top = doc.top();
  EXPECT_EQ(top.head(), "init");
  ASSERT_EQ(top.size(), 4u);
  EXPECT_EQ(top.child(1).text(), "l");
  EXPECT_EQ(top.child(2).toInt(), 1);
  EXPECT_EQ(top.child(3).text(), "before_kick_off");
  EXPECT_FALSE(top.child(4).valid());
}

TEST(SexpReader, SeeWithNegativeZeroAndNestedNames) {
  Document doc;
  ASSERT_FALSE(doc.parse("(see 0 ((f c) 8.7 1 -0 -0.3) ((p \"Beta\" 1) 6 0 0 0 0 0) ((P) 3 180))"));
  const Node see = doc.top();
  ASSERT_EQ(see.size(), 5u);
  const Node flag = see.child(2);
  EXPECT_EQ(flag.first().size(), 2u);
  EXPECT_EQ(flag.first().child(1).text(), "c");
  ASSERT_TRUE(flag.child(3).toDouble());
  EXPECT_EQ(*flag.child(3).toDouble(), 0.0);
  EXPECT_TRUE(std::signbit(*flag.child(3).toDouble()));
  EXPECT_DOUBLE_EQ(*flag.child(4).toDouble(), -0.3);
  const Node player_name = see.child(3).first();
  EXPECT_TRUE(player_name.child(1).isString());
  EXPECT_EQ(player_name.child(1).text(), "Beta");
}

TEST(SexpReader, AcceptsEveryNumberFormTheServerPrints) {
  EXPECT_EQ(parseDouble("8000"), 8000.0);
  EXPECT_EQ(parseDouble("1e-05"), 1e-05);
  EXPECT_EQ(parseDouble("-0"), 0.0);
  EXPECT_EQ(parseDouble("0.006"), 0.006);
  EXPECT_EQ(parseDouble(".5"), 0.5);
  EXPECT_EQ(parseDouble("-.5"), -0.5);
  EXPECT_EQ(parseDouble("1.25E+2"), 125.0);
  EXPECT_EQ(parseDouble("125.096"), 125.096);
  EXPECT_FALSE(parseDouble(""));
  EXPECT_FALSE(parseDouble("-"));
  EXPECT_FALSE(parseDouble("inf"));
  EXPECT_FALSE(parseDouble("nan"));
  EXPECT_FALSE(parseDouble("0x10"));
  EXPECT_FALSE(parseDouble("1e"));
  EXPECT_FALSE(parseDouble("1.2.3"));
  EXPECT_FALSE(parseDouble("12abc"));
  EXPECT_FALSE(parseDouble("1e999"));
  EXPECT_EQ(parseInt("-42"), -42);
  EXPECT_FALSE(parseInt("4.2"));
  EXPECT_FALSE(parseInt("99999999999999999999"));
}

TEST(SexpReader, AcceptsTrailingNulAndSeveralTopLevelExpressions) {
  Document doc;
  const std::string with_nul("(think)\0", 8);
  ASSERT_FALSE(doc.parse(with_nul));
  EXPECT_EQ(doc.top().head(), "think");

  ASSERT_FALSE(doc.parse("(turn 30)(turn_neck -30)(done)"));
  EXPECT_EQ(doc.root().size(), 3u);
  std::vector<std::string_view> heads;
  for (Node n : doc.root()) heads.push_back(n.head());
  EXPECT_EQ(heads, (std::vector<std::string_view>{"turn", "turn_neck", "done"}));
}

TEST(SexpReader, QuotedStringsKeepSpacesAndParentheses) {
  Document doc;
  ASSERT_FALSE(doc.parse("(hear 233 0 our 2 \"a (b) c\")"));
  EXPECT_EQ(doc.top().child(5).text(), "a (b) c");
  ASSERT_FALSE(doc.parse("(server_param (fixed_teamname_l \"\")(landmark_file \"~/.x.xml\"))"));
  EXPECT_EQ(doc.top().child(1).child(1).text(), "");
  EXPECT_TRUE(doc.top().child(1).child(1).isString());
}

TEST(SexpReader, EmbeddedNewlineIsWhitespace) {
  Document doc;
  ASSERT_FALSE(doc.parse("(ok recover)\n"));
  EXPECT_EQ(doc.top().size(), 2u);
}

struct Malformed {
  std::string text;
  std::size_t position;
};

class SexpMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(SexpMalformed, ReportsAnErrorWithThePositionWhereReadingStopped) {
  Document doc;
  const auto err = doc.parse(GetParam().text);
  ASSERT_TRUE(err.has_value()) << GetParam().text;
  EXPECT_EQ(err->position, GetParam().position) << err->reason;
  EXPECT_FALSE(err->reason.empty());
  EXPECT_FALSE(doc.root().valid());  // nothing half-parsed is left behind
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, SexpMalformed,
    ::testing::Values(Malformed{"(see 1 ((f c) 1 2)", 18}, Malformed{"(init l 1))", 10}, Malformed{")", 0},
                      Malformed{"(say \"open", 5}, Malformed{"", 0}, Malformed{"   ", 0},
                      Malformed{std::string("(a)\0(b)", 7), 4}, Malformed{std::string(70, '('), 64}));

TEST(SexpReader, DocumentIsReusableAfterAnError) {
  Document doc;
  EXPECT_TRUE(doc.parse("(a (b"));
  ASSERT_FALSE(doc.parse("(a (b c))"));
  EXPECT_EQ(doc.top().child(1).child(1).text(), "c");
}

TEST(SexpReader, ListsHaveNoTextAndAtomsNoChildren) {
  Document doc;
  ASSERT_FALSE(doc.parse("(a (b))"));
  EXPECT_TRUE(doc.top().text().empty());
  EXPECT_EQ(doc.top().first().size(), 0u);
  EXPECT_FALSE(doc.top().first().first().valid());
  EXPECT_EQ(doc.top().child(1).head(), "b");
  EXPECT_FALSE(doc.top().toDouble());
}

}  // namespace
}  // namespace pg::sexp
