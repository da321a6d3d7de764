// Edit distance and the "did you mean" threshold.
#include "EditDistance.h"

#include <gtest/gtest.h>

#include <string_view>

namespace EditDistanceTests {
    using NCL::CSC8503::ClosestName;
    using NCL::CSC8503::EditDistance;
    constexpr std::string_view commands[] = {"window", "camera", "mouse", "move", "click", "wait", "wheel"};
}

TEST(EditDistance, CountsInsertDeleteSubstituteAndSwap) {
    using EditDistanceTests::EditDistance;
    EXPECT_EQ(EditDistance("", ""), 0);
    EXPECT_EQ(EditDistance("abc", ""), 3);
    EXPECT_EQ(EditDistance("clik", "click"), 1);    // insert
    EXPECT_EQ(EditDistance("clickk", "click"), 1);  // delete
    EXPECT_EQ(EditDistance("clack", "click"), 1);   // substitute
    EXPECT_EQ(EditDistance("clikc", "click"), 1);   // swap
    EXPECT_EQ(EditDistance("CLICK", "click"), 0);   // case folded
    EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
}

TEST(EditDistance, ClosestNameSuggestsOnlyLikelyTypos) {
    using EditDistanceTests::ClosestName;
    using EditDistanceTests::commands;
    EXPECT_EQ(ClosestName("clik", commands), "click");
    EXPECT_EQ(ClosestName("camra", commands), "camera");
    EXPECT_EQ(ClosestName("windw", commands), "window");
    EXPECT_FALSE(ClosestName("xyzzy", commands));
    EXPECT_FALSE(ClosestName("x", commands));
    EXPECT_FALSE(ClosestName("click", commands));   // exact: not a typo
    EXPECT_FALSE(ClosestName(std::string(100, 'a'), commands));
}
