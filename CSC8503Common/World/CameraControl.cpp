#include "Camera.h"
#include "Keyboard.h"
#include "Mouse.h"

#include <algorithm>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

void Camera::UpdateCamera(float dt, const Keyboard& keyboard, const Mouse& mouse) {
    const Vector2 motion = mouse.GetRelativePosition();
    pitch -= motion.y;
    yaw -= motion.x;
    pitch = std::clamp(pitch, -90.0f, 90.0f);
    yaw = std::fmod(yaw, 360.0f);
    if (yaw < 0.0f) {
        yaw += 360.0f;
    }

    const float frameSpeed = 100.0f * dt;
    const Matrix4 yawRotation = Matrix4::Rotation(yaw, Vector3(0, 1, 0));
    const Vector3 forward = yawRotation.TransformDirection(Vector3(0, 0, -1));
    const Vector3 right = yawRotation.TransformDirection(Vector3(1, 0, 0));
    if (keyboard.KeyDown(KeyboardKeys::W)) { position += forward * frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::S)) { position -= forward * frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::A)) { position -= right * frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::D)) { position += right * frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::SHIFT)) { position.y += frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::SPACE)) { position.y -= frameSpeed; }
}
