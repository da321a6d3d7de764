// Provided by the tutorial, already filled in: the camera's inverse matrices, Unproject and the
// ray through the mouse. The demo's clicks use these; change them only if you mean to.
#include "ExerciseCollisionDetection.h"

namespace NCL::CSC8503::Exercise {
using namespace NCL::Maths;

// Section "Calculating an inverse view matrix": BuildViewMatrix's factors reversed, un-negated.
Matrix4 CollisionDetection::GenerateInverseView(const Camera& c) {
    return Matrix4::Translation(c.GetPosition()) *
           Matrix4::Rotation(c.GetYaw(), Vector3(0, 1, 0)) *
           Matrix4::Rotation(c.GetPitch(), Vector3(1, 0, 0));
}

// Section "Calculating an inverse projection matrix": the perspective matrix is
// [a 0 0 0; 0 b 0 0; 0 0 c d; 0 0 e 0]; its inverse [1/a 0 0 0; 0 1/b 0 0; 0 0 0 1/e; 0 0 1/d -c/(d e)].
Matrix4 CollisionDetection::GenerateInverseProjection(float aspect, float fov, float nearPlane, float farPlane) {
    const float t = std::tan(fov * PI_OVER_360);  // 1 / f, f the cotangent of half the field of view
    const float negDepth = nearPlane - farPlane;
    const float c = (farPlane + nearPlane) / negDepth;
    const float d = 2.0f * (nearPlane * farPlane) / negDepth;
    const float e = -1.0f;

    Matrix4 m;
    m(0, 0) = aspect * t;  // 1 / a
    m(1, 1) = t;           // 1 / b
    m(2, 2) = 0.0f;
    m(3, 2) = 1.0f / d;
    m(2, 3) = 1.0f / e;
    m(3, 3) = -c / (d * e);
    return m;
}

// Section "Rays from the mouse pointer": window pixels (top-left origin) and a depth in [0, 1]
// to world space, through the inverse view-projection and the divide by the "inverse w".
Vector3 CollisionDetection::Unproject(const Vector3& screenPos, const Camera& cam, const Vector2& screenSize) {
    const float aspect = screenSize.x / screenSize.y;
    const Matrix4 invViewProj = GenerateInverseView(cam) *
        GenerateInverseProjection(aspect, cam.GetFieldOfVision(), cam.GetNearPlane(), cam.GetFarPlane());
    const Vector4 ndc((screenPos.x / screenSize.x) * 2.0f - 1.0f,
                      1.0f - (screenPos.y / screenSize.y) * 2.0f,
                      screenPos.z * 2.0f - 1.0f,
                      1.0f);
    const Vector4 world = invViewProj * ndc;
    return world.ToVector3() / world.w;
}

// Section "Rays from the mouse pointer": from the near plane (depth 0) towards the far plane
// (depth 1) through the mouse position.
Ray CollisionDetection::BuildRayFromMouse(const Camera& cam, const Vector2& mousePos, const Vector2& screenSize) {
    const Vector3 nearPos = Unproject(Vector3(mousePos.x, mousePos.y, 0.0f), cam, screenSize);
    const Vector3 farPos = Unproject(Vector3(mousePos.x, mousePos.y, 1.0f), cam, screenSize);
    return Ray(nearPos, farPos - nearPos);
}

}  // namespace NCL::CSC8503::Exercise
