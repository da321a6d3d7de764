#pragma once
// Mouse state for one frame, with the tutorial framework's (NCL) semantics. Set by the caller
// (the script runner): UpdateFrameState() at the start of each frame, then the setters for what
// happened in it. Plain data; copyable.
#include "Vector2.h"

#include <array>

namespace NCL {
    enum class MouseButtons {
        LEFT   = 0,
        RIGHT  = 1,
        MIDDLE = 2,
        FOUR   = 3,
        FIVE   = 4,
        MAXVAL = 5   // not a button
    };

    constexpr int MOUSE_BUTTON_MAX = static_cast<int>(MouseButtons::MAXVAL);

    class Mouse {
    public:
        using Vector2 = Maths::Vector2;

        // NCL's default: UpdateCamera (CSC8503/Game) turns 0.07 degrees per raw count of motion.
        static constexpr float DefaultSensitivity = 0.07f;

        Mouse() = default;

        // Down this frame / down this frame and the frame before / down this frame but not the
        // frame before (one frame per press: the one for clicks). MAXVAL reads as up.
        bool ButtonDown(MouseButtons button) const;
        bool ButtonHeld(MouseButtons button) const;
        bool ButtonPressed(MouseButtons button) const;

        // Window pixels, top-left origin, +y down; inside [0, bounds] once bounds are set.
        Vector2 GetAbsolutePosition() const { return absolutePosition; }
        // This frame's motion times the sensitivity (degrees for UpdateCamera); zero
        // without motion. Warping (SetAbsolutePosition) is not motion.
        Vector2 GetRelativePosition() const { return relativePosition; }
        // Wheel notches this frame (+ away from the user); 0 / false without wheel movement.
        bool WheelMoved() const { return frameWheel != 0; }
        int GetWheelMovement() const { return frameWheel; }
        float GetSensitivity() const { return sensitivity; }

        // Sets whether the button is down in the current frame. Ignores MAXVAL.
        void SetButtonState(MouseButtons button, bool down);

        // Warps the pointer to pos (window pixels, top-left origin), clamped to the bounds if
        // set. Produces no relative motion. Non-finite components are ignored (left as they were).
        void SetAbsolutePosition(const Vector2& pos);

        // The window's size in pixels: from now on the absolute position is clamped to
        // [0, bounds.x] x [0, bounds.y] (the current position is clamped at once). Components
        // must be finite and >= 0; other values are ignored.
        void SetAbsolutePositionBounds(const Vector2& bounds);

        // Physical motion of `rawDelta` counts this frame: the relative position grows by
        // rawDelta * sensitivity, and the pointer moves by rawDelta (clamped to the bounds).
        // Calls within one frame accumulate. Non-finite deltas are ignored.
        void AddMotion(const Vector2& rawDelta);

        // `notches` of wheel movement this frame; calls within one frame accumulate.
        void AddWheelMovement(int notches);

        // Non-finite or negative values are ignored.
        void SetSensitivity(float amount);

        // Starts a new frame: this frame's button states become "the frame before" (buttons
        // stay down until changed), and the relative motion and wheel movement reset to zero.
        void UpdateFrameState();

        // Releases every button in the current frame; positions are kept.
        void ReleaseAll();

    private:
        Vector2 Clamped(const Vector2& pos) const;

        std::array<bool, MOUSE_BUTTON_MAX> buttons{};      // down this frame
        std::array<bool, MOUSE_BUTTON_MAX> holdButtons{};  // down the frame before
        Vector2 absolutePosition;
        Vector2 relativePosition;
        Vector2 bounds;
        bool hasBounds = false;
        int frameWheel = 0;
        float sensitivity = DefaultSensitivity;
    };
}
