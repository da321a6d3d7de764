#include "CameraControl.h"

#include <algorithm>
#include <cmath>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

void NCL::CSC8503::UpdateCamera(Camera& camera, const InputState& input, float dt) {
    const Keyboard& keyboard = input.keyboard;
    const Vector2 motion = input.mouse.GetRelativePosition();
    const float pitch = std::clamp(camera.GetPitch() - motion.y, -90.0f, 90.0f);
    float yaw = std::fmod(camera.GetYaw() - motion.x, 360.0f);
    if (yaw < 0.0f) {
        yaw += 360.0f;
    }
    camera.SetPitch(pitch).SetYaw(yaw);

    const float frameSpeed = 100.0f * dt;
    const Matrix4 yawRotation = Matrix4::Rotation(yaw, Vector3(0, 1, 0));
    const Vector3 forward = yawRotation.TransformDirection(Vector3(0, 0, -1));
    const Vector3 right = yawRotation.TransformDirection(Vector3(1, 0, 0));
    Vector3 position = camera.GetPosition();
    if (keyboard.KeyDown(KeyboardKeys::W)) { position += forward * frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::S)) { position -= forward * frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::A)) { position -= right * frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::D)) { position += right * frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::SHIFT)) { position.y += frameSpeed; }
    if (keyboard.KeyDown(KeyboardKeys::SPACE)) { position.y -= frameSpeed; }
    camera.SetPosition(position);
}
