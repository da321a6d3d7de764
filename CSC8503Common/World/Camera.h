#pragma once
#include "Matrix4.h"
#include "Vector3.h"

namespace NCL::CSC8503 {
    // A perspective camera stored as the values it is built from, as in the tutorial: position,
    // pitch (degrees about world X, positive looks up) and yaw (degrees about world Y, positive
    // turns left), a vertical field of view in degrees and near/far plane distances.
    class Camera {
    public:
        Camera() = default;  // the tutorial's defaults: at the origin, pitch 0, yaw 0, fov 45, near 1, far 100
        Camera(float pitch, float yaw, const Maths::Vector3& position)
            : position(position), pitch(pitch), yaw(yaw) {}

        // Rotation(-pitch, X) * Rotation(-yaw, Y) * Translation(-position), as the tutorial's listing.
        Maths::Matrix4 BuildViewMatrix() const;
        // Matrix4::Perspective(nearPlane, farPlane, aspect, fov); aspect = width / height.
        Maths::Matrix4 BuildProjectionMatrix(float aspect) const;

        const Maths::Vector3& GetPosition() const { return position; }
        float GetPitch() const { return pitch; }
        float GetYaw() const { return yaw; }
        float GetFieldOfVision() const { return fov; }
        float GetNearPlane() const { return nearPlane; }
        float GetFarPlane() const { return farPlane; }

        Camera& SetPosition(const Maths::Vector3& p) { position = p; return *this; }
        Camera& SetPitch(float degrees) { pitch = degrees; return *this; }
        Camera& SetYaw(float degrees) { yaw = degrees; return *this; }
        Camera& SetFieldOfVision(float degrees) { fov = degrees; return *this; }
        Camera& SetNearPlane(float d) { nearPlane = d; return *this; }
        Camera& SetFarPlane(float d) { farPlane = d; return *this; }

    protected:
        Maths::Vector3 position;
        float pitch = 0.0f;
        float yaw = 0.0f;
        float fov = 45.0f;
        float nearPlane = 1.0f;
        float farPlane = 100.0f;
    };
}
