#pragma once
// The tutorial's free-fly camera, driven by the frame's input.
#include "Camera.h"
#include "InputState.h"

namespace NCL::CSC8503 {
    // One frame of the tutorial's controls: mouse motion turns (pitch -= dy, yaw -= dx, in degrees
    // of relative motion; pitch clamped to [-90, 90], yaw wrapped into [0, 360)); W/S move along
    // the yawed forward axis, A/D sideways, SHIFT up and SPACE down, at 100 units per second.
    void UpdateCamera(Camera& camera, const InputState& input, float dt);
}
