// Tokens and numbers: the lexical layer under every script message.
#include "ScriptLexer.h"

#include <gtest/gtest.h>

#include <string>

using namespace NCL::CSC8503;
using namespace NCL::Maths;

TEST(ScriptLexer, SplitsOnBlanksAndDropsComments) {
    std::vector<ScriptToken> t;
    TokenizeLine("  click\tLEFT 10 20 # select", t);
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[0].text, "click");
    EXPECT_EQ(t[0].column, 3);
    EXPECT_EQ(t[1].text, "LEFT");
    EXPECT_EQ(t[1].column, 9);
    EXPECT_EQ(t[3].text, "20");
    TokenizeLine("wait 5#no space needed", t);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[1].text, "5");
    TokenizeLine("   # only a comment", t);
    EXPECT_TRUE(t.empty());
}

TEST(ScriptLexer, FloatsAcceptDecimalForms) {
    float f = 0.0f;
    EXPECT_EQ(ParseFloatToken("12", f), NumberStatus::Ok);
    EXPECT_EQ(f, 12.0f);
    EXPECT_EQ(ParseFloatToken("-0.5", f), NumberStatus::Ok);
    EXPECT_EQ(f, -0.5f);
    EXPECT_EQ(ParseFloatToken("+3", f), NumberStatus::Ok);
    EXPECT_EQ(f, 3.0f);
    EXPECT_EQ(ParseFloatToken("1e3", f), NumberStatus::Ok);
    EXPECT_EQ(f, 1000.0f);
    EXPECT_EQ(ParseFloatToken("1e-60", f), NumberStatus::Ok);   // underflows to zero
    EXPECT_EQ(f, 0.0f);
}

TEST(ScriptLexer, FloatsRejectJunkNonFiniteAndOverflow) {
    float f = 7.0f;
    EXPECT_EQ(ParseFloatToken("12abc", f), NumberStatus::NotANumber);
    EXPECT_EQ(ParseFloatToken("0x10", f), NumberStatus::NotANumber);
    EXPECT_EQ(ParseFloatToken("1e", f), NumberStatus::NotANumber);
    EXPECT_EQ(ParseFloatToken("--1", f), NumberStatus::NotANumber);
    EXPECT_EQ(ParseFloatToken("", f), NumberStatus::NotANumber);
    EXPECT_EQ(ParseFloatToken("nan", f), NumberStatus::NotFinite);
    EXPECT_EQ(ParseFloatToken("-INF", f), NumberStatus::NotFinite);
    EXPECT_EQ(ParseFloatToken("Infinity", f), NumberStatus::NotFinite);
    EXPECT_EQ(ParseFloatToken("1e39", f), NumberStatus::OutOfRange);
    EXPECT_EQ(ParseFloatToken("-1e400", f), NumberStatus::OutOfRange);
    EXPECT_EQ(f, 7.0f);
}

TEST(ScriptLexer, IntegersRejectFractionsAndOverflow) {
    std::int64_t i = 0;
    EXPECT_EQ(ParseIntegerToken("42", i), NumberStatus::Ok);
    EXPECT_EQ(i, 42);
    EXPECT_EQ(ParseIntegerToken("-5", i), NumberStatus::Ok);
    EXPECT_EQ(i, -5);
    EXPECT_EQ(ParseIntegerToken("1.5", i), NumberStatus::NotWhole);
    EXPECT_EQ(ParseIntegerToken("1e3", i), NumberStatus::NotWhole);
    EXPECT_EQ(ParseIntegerToken("12abc", i), NumberStatus::NotANumber);
    EXPECT_EQ(ParseIntegerToken("99999999999999999999", i), NumberStatus::OutOfRange);
    EXPECT_EQ(ParseIntegerToken("nan", i), NumberStatus::NotFinite);
    EXPECT_EQ(i, -5);
}

TEST(ScriptLexer, QuoteCutsLongTokens) {
    EXPECT_EQ(QuoteToken("clik"), "'clik'");
    EXPECT_EQ(QuoteToken(std::string(100, 'x')), "'" + std::string(40, 'x') + "...'");
}
