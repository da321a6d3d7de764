// Keyboard: one key over consecutive frames, as the tutorial's Window samples it once a frame.
#include "Keyboard.h"

#include <gtest/gtest.h>

using namespace NCL;

TEST(Keyboard, StartsWithEveryKeyUp) {
    const Keyboard kb;
    for (int k = 0; k < KEYBOARD_MAX - 1; ++k) {
        EXPECT_FALSE(kb.KeyDown(static_cast<KeyboardKeys>(k))) << k;
    }
}

TEST(Keyboard, FirstFrameDown_IsPressedNotHeld) {
    Keyboard kb;
    kb.UpdateFrameState();
    kb.SetKeyState(KeyboardKeys::Q, true);
    EXPECT_TRUE(kb.KeyDown(KeyboardKeys::Q));
    EXPECT_TRUE(kb.KeyPressed(KeyboardKeys::Q));
    EXPECT_FALSE(kb.KeyHeld(KeyboardKeys::Q));
}

TEST(Keyboard, SecondAndLaterFramesDown_AreHeldNotPressed) {
    Keyboard kb;
    kb.SetKeyState(KeyboardKeys::W, true);
    for (int frame = 0; frame < 3; ++frame) {
        kb.UpdateFrameState();   // the key stays down with no new event
        EXPECT_TRUE(kb.KeyDown(KeyboardKeys::W));
        EXPECT_TRUE(kb.KeyHeld(KeyboardKeys::W));
        EXPECT_FALSE(kb.KeyPressed(KeyboardKeys::W));
    }
}

TEST(Keyboard, ReleasedFrame_IsNeitherDownHeldNorPressed) {
    Keyboard kb;
    kb.SetKeyState(KeyboardKeys::SPACE, true);
    kb.UpdateFrameState();
    kb.SetKeyState(KeyboardKeys::SPACE, false);
    EXPECT_FALSE(kb.KeyDown(KeyboardKeys::SPACE));
    EXPECT_FALSE(kb.KeyHeld(KeyboardKeys::SPACE));
    EXPECT_FALSE(kb.KeyPressed(KeyboardKeys::SPACE));
}

TEST(Keyboard, PressAgainAfterOneUpFrame_IsPressedAgain) {
    Keyboard kb;
    kb.SetKeyState(KeyboardKeys::F1, true);
    kb.UpdateFrameState();
    kb.SetKeyState(KeyboardKeys::F1, false);
    kb.UpdateFrameState();
    kb.SetKeyState(KeyboardKeys::F1, true);
    EXPECT_TRUE(kb.KeyPressed(KeyboardKeys::F1));
}

TEST(Keyboard, KeysAreIndependent) {
    Keyboard kb;
    kb.SetKeyState(KeyboardKeys::SHIFT, true);
    kb.UpdateFrameState();
    kb.SetKeyState(KeyboardKeys::A, true);
    EXPECT_TRUE(kb.KeyHeld(KeyboardKeys::SHIFT));
    EXPECT_TRUE(kb.KeyPressed(KeyboardKeys::A));
    EXPECT_FALSE(kb.KeyDown(KeyboardKeys::B));
}

TEST(Keyboard, MaxValueIsNotAKey) {
    Keyboard kb;
    kb.SetKeyState(KeyboardKeys::MAXVALUE, true);
    EXPECT_FALSE(kb.KeyDown(KeyboardKeys::MAXVALUE));
}

TEST(Keyboard, ReleaseAll_UpNowButRemembersLastFrame) {
    Keyboard kb;
    kb.SetKeyState(KeyboardKeys::UP, true);
    kb.UpdateFrameState();
    kb.ReleaseAll();
    EXPECT_FALSE(kb.KeyDown(KeyboardKeys::UP));
    kb.SetKeyState(KeyboardKeys::UP, true);
    EXPECT_TRUE(kb.KeyHeld(KeyboardKeys::UP));   // down last frame and now: held
}
