// Key and button names: the tutorial's enumerator names, any case, both ways.
#include "InputNames.h"

#include <gtest/gtest.h>

using namespace NCL;

TEST(InputNames, TutorialKeyNamesLookUpInAnyCase) {
    EXPECT_EQ(KeyboardKeyFromName("Q"), KeyboardKeys::Q);
    EXPECT_EQ(KeyboardKeyFromName("q"), KeyboardKeys::Q);
    EXPECT_EQ(KeyboardKeyFromName("F1"), KeyboardKeys::F1);
    EXPECT_EQ(KeyboardKeyFromName("f12"), KeyboardKeys::F12);
    EXPECT_EQ(KeyboardKeyFromName("UP"), KeyboardKeys::UP);
    EXPECT_EQ(KeyboardKeyFromName("NUM7"), KeyboardKeys::NUM7);
    EXPECT_EQ(KeyboardKeyFromName("numpad7"), KeyboardKeys::NUMPAD7);
    EXPECT_EQ(KeyboardKeyFromName("Shift"), KeyboardKeys::SHIFT);
    EXPECT_EQ(KeyboardKeyFromName("SPACE"), KeyboardKeys::SPACE);
    EXPECT_EQ(KeyboardKeyFromName("ESCAPE"), KeyboardKeys::ESCAPE);
    EXPECT_EQ(KeyboardKeyFromName("PLUS"), KeyboardKeys::PLUS);
    EXPECT_EQ(KeyboardKeyFromName("MINUS"), KeyboardKeys::MINUS);
}

TEST(InputNames, AliasesLookUpToCanonicalKeys) {
    EXPECT_EQ(KeyboardKeyFromName("enter"), KeyboardKeys::RETURN);
    EXPECT_EQ(KeyboardKeyFromName("ESC"), KeyboardKeys::ESCAPE);
    EXPECT_EQ(KeyboardKeyFromName("ctrl"), KeyboardKeys::CONTROL);
    EXPECT_EQ(KeyboardKeyName(KeyboardKeys::RETURN), "RETURN");
}

TEST(InputNames, NonKeysAreRejected) {
    EXPECT_FALSE(KeyboardKeyFromName(""));
    EXPECT_FALSE(KeyboardKeyFromName("7"));
    EXPECT_FALSE(KeyboardKeyFromName("F13"));
    EXPECT_FALSE(KeyboardKeyFromName("MAXVALUE"));
    EXPECT_FALSE(KeyboardKeyFromName("Q "));
    EXPECT_EQ(KeyboardKeyName(KeyboardKeys::MAXVALUE), "");
}

TEST(InputNames, EveryKeyNameRoundTrips) {
    ASSERT_GE(KeyboardKeyNames().size(), 26u + 10u + 10u + 12u + 4u);
    for (std::string_view name : KeyboardKeyNames()) {
        const auto key = KeyboardKeyFromName(name);
        ASSERT_TRUE(key) << name;
        EXPECT_EQ(KeyboardKeyName(*key), name);
    }
}

TEST(InputNames, MouseButtonsRoundTrip) {
    EXPECT_EQ(MouseButtonFromName("left"), MouseButtons::LEFT);
    EXPECT_EQ(MouseButtonFromName("RIGHT"), MouseButtons::RIGHT);
    EXPECT_EQ(MouseButtonFromName("Middle"), MouseButtons::MIDDLE);
    EXPECT_FALSE(MouseButtonFromName("MAXVAL"));
    EXPECT_EQ(MouseButtonName(MouseButtons::MIDDLE), "MIDDLE");
    EXPECT_EQ(MouseButtonName(MouseButtons::MAXVAL), "");
    for (std::string_view name : MouseButtonNames()) {
        EXPECT_EQ(MouseButtonName(*MouseButtonFromName(name)), name);
    }
}
