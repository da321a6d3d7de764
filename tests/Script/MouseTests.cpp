// Mouse: buttons over consecutive frames, a pointer in an 800x600 window, motion and wheel.
#include "InputState.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace NCL;
using NCL::Maths::Vector2;

TEST(Mouse, ButtonPressedOnlyOnTheFirstFrameOfAPress) {
    Mouse m;
    m.UpdateFrameState();
    m.SetButtonState(MouseButtons::LEFT, true);
    EXPECT_TRUE(m.ButtonDown(MouseButtons::LEFT));
    EXPECT_TRUE(m.ButtonPressed(MouseButtons::LEFT));
    EXPECT_FALSE(m.ButtonHeld(MouseButtons::LEFT));
    for (int frame = 0; frame < 3; ++frame) {
        m.UpdateFrameState();
        EXPECT_TRUE(m.ButtonDown(MouseButtons::LEFT));
        EXPECT_TRUE(m.ButtonHeld(MouseButtons::LEFT));
        EXPECT_FALSE(m.ButtonPressed(MouseButtons::LEFT));
    }
    m.UpdateFrameState();
    m.SetButtonState(MouseButtons::LEFT, false);
    EXPECT_FALSE(m.ButtonDown(MouseButtons::LEFT));
    EXPECT_FALSE(m.ButtonHeld(MouseButtons::LEFT));
}

TEST(Mouse, ButtonsAreIndependentAndMaxValIsNotOne) {
    Mouse m;
    m.SetButtonState(MouseButtons::RIGHT, true);
    m.SetButtonState(MouseButtons::MAXVAL, true);
    EXPECT_TRUE(m.ButtonDown(MouseButtons::RIGHT));
    EXPECT_FALSE(m.ButtonDown(MouseButtons::LEFT));
    EXPECT_FALSE(m.ButtonDown(MouseButtons::MIDDLE));
    EXPECT_FALSE(m.ButtonDown(MouseButtons::MAXVAL));
}

TEST(Mouse, WarpSetsAbsoluteWithoutRelativeMotion) {
    Mouse m;
    m.SetAbsolutePosition({120.0f, 40.0f});
    EXPECT_EQ(m.GetAbsolutePosition(), Vector2(120.0f, 40.0f));
    EXPECT_EQ(m.GetRelativePosition(), Vector2());
}

TEST(Mouse, MotionIsScaledBySensitivityAndMovesThePointer) {
    Mouse m;
    m.SetAbsolutePositionBounds({800.0f, 600.0f});
    m.SetAbsolutePosition({400.0f, 300.0f});
    m.AddMotion({100.0f, -50.0f});
    // Relative = raw * 0.07 (float arithmetic, compared to 1e-5).
    EXPECT_NEAR(m.GetRelativePosition().x, 7.0f, 1e-5f);
    EXPECT_NEAR(m.GetRelativePosition().y, -3.5f, 1e-5f);
    EXPECT_EQ(m.GetAbsolutePosition(), Vector2(500.0f, 250.0f));
}

TEST(Mouse, MotionAccumulatesWithinAFrameAndResetsAtTheNext) {
    Mouse m;
    m.SetSensitivity(1.0f);
    m.AddMotion({1.0f, 2.0f});
    m.AddMotion({3.0f, 4.0f});
    EXPECT_EQ(m.GetRelativePosition(), Vector2(4.0f, 6.0f));
    m.UpdateFrameState();
    EXPECT_EQ(m.GetRelativePosition(), Vector2());
}

TEST(Mouse, PointerIsClampedToTheWindow) {
    Mouse m;
    m.SetAbsolutePositionBounds({800.0f, 600.0f});
    m.SetAbsolutePosition({900.0f, -5.0f});
    EXPECT_EQ(m.GetAbsolutePosition(), Vector2(800.0f, 0.0f));
    m.AddMotion({-2000.0f, 2000.0f});
    EXPECT_EQ(m.GetAbsolutePosition(), Vector2(0.0f, 600.0f));
}

TEST(Mouse, NonFiniteInputIsIgnored) {
    Mouse m;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    m.SetAbsolutePosition({10.0f, 20.0f});
    m.SetAbsolutePosition({nan, 0.0f});
    m.AddMotion({inf, 0.0f});
    m.SetSensitivity(nan);
    EXPECT_EQ(m.GetAbsolutePosition(), Vector2(10.0f, 20.0f));
    EXPECT_EQ(m.GetRelativePosition(), Vector2());
    EXPECT_EQ(m.GetSensitivity(), Mouse::DefaultSensitivity);
}

TEST(Mouse, WheelCountsNotchesForOneFrame) {
    Mouse m;
    EXPECT_FALSE(m.WheelMoved());
    m.AddWheelMovement(2);
    m.AddWheelMovement(-3);
    EXPECT_TRUE(m.WheelMoved());
    EXPECT_EQ(m.GetWheelMovement(), -1);
    m.UpdateFrameState();
    EXPECT_FALSE(m.WheelMoved());
    EXPECT_EQ(m.GetWheelMovement(), 0);
}

TEST(Mouse, WheelSaturatesInsteadOfOverflowing) {
    Mouse m;
    m.AddWheelMovement(std::numeric_limits<int>::max());
    m.AddWheelMovement(1);
    EXPECT_EQ(m.GetWheelMovement(), std::numeric_limits<int>::max());
}

TEST(InputState, UpdateFrameStateAdvancesBothDevices) {
    InputState in;
    in.keyboard.SetKeyState(KeyboardKeys::K, true);
    in.mouse.SetButtonState(MouseButtons::LEFT, true);
    in.UpdateFrameState();
    EXPECT_TRUE(in.keyboard.KeyHeld(KeyboardKeys::K));
    EXPECT_TRUE(in.mouse.ButtonHeld(MouseButtons::LEFT));
}
