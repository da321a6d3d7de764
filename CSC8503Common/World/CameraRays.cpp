#include "CollisionDetection.h"
#include "Vector4.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;

Matrix4 CollisionDetection::GenerateInverseView(const Camera& c) {
    // BuildViewMatrix with its factors reversed and un-negated.
    return Matrix4::Translation(c.GetPosition()) *
           Matrix4::Rotation(c.GetYaw(), Vector3(0, 1, 0)) *
           Matrix4::Rotation(c.GetPitch(), Vector3(1, 0, 0));
}

Matrix4 CollisionDetection::GenerateInverseProjection(float aspect, float fov, float nearPlane, float farPlane) {
    // Perspective is [a 0 0 0; 0 b 0 0; 0 0 c d; 0 0 e 0] with a = f / aspect, b = f (f the
    // cotangent of half the field of view), c = (n + f) / (n - f), d = 2 n f / (n - f), e = -1.
    // Its inverse is [1/a 0 0 0; 0 1/b 0 0; 0 0 0 1/e; 0 0 1/d -c/(d e)] (Hook, "mousepick").
    const float t = std::tan(fov * PI_OVER_360);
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

Vector3 CollisionDetection::Unproject(const Vector3& screenPos, const Camera& cam, const Vector2& screenSize) {
    const float aspect = screenSize.x / screenSize.y;
    const Matrix4 invViewProj = GenerateInverseView(cam) *
        GenerateInverseProjection(aspect, cam.GetFieldOfVision(), cam.GetNearPlane(), cam.GetFarPlane());

    // Window (top-left origin, depth in [0, 1]) to NDC (bottom-left origin, all axes in [-1, 1]).
    const Vector4 ndc((screenPos.x / screenSize.x) * 2.0f - 1.0f,
                      1.0f - (screenPos.y / screenSize.y) * 2.0f,
                      screenPos.z * 2.0f - 1.0f,
                      1.0f);
    const Vector4 world = invViewProj * ndc;
    return world.ToVector3() / world.w;  // divide by the "inverse w"
}

Ray CollisionDetection::BuildRayFromMouse(const Camera& cam, const Vector2& mousePos, const Vector2& screenSize) {
    return MouseRayBuilder(cam, screenSize).Build(mousePos);
}

CollisionDetection::MouseRayBuilder::MouseRayBuilder(const Camera& cam, const Vector2& screenSize)
    : invProj(GenerateInverseProjection(screenSize.x / screenSize.y, cam.GetFieldOfVision(), cam.GetNearPlane(),
                                        cam.GetFarPlane())),
      invView(GenerateInverseView(cam)),
      screenSize(screenSize) {}

Ray CollisionDetection::MouseRayBuilder::Build(const Vector2& mousePos) const {
    // Unproject(depth 0) and Unproject(depth 1), done in two steps: NDC to view space with the
    // inverse projection, then to world with the inverse view. Taking the difference in view
    // space, before the camera's translation is added, keeps the direction exact to float
    // precision however far the camera is from the world origin.
    const float ndcX = (mousePos.x / screenSize.x) * 2.0f - 1.0f;
    const float ndcY = 1.0f - (mousePos.y / screenSize.y) * 2.0f;
    const Vector4 nearClip = invProj * Vector4(ndcX, ndcY, -1.0f, 1.0f);
    const Vector4 farClip = invProj * Vector4(ndcX, ndcY, 1.0f, 1.0f);
    const Vector3 nearView = nearClip.ToVector3() / nearClip.w;
    const Vector3 farView = farClip.ToVector3() / farClip.w;
    return Ray(invView * nearView, invView.TransformDirection(farView - nearView));
}

Ray CollisionDetection::BuildRayFromModelMatrix(const Matrix4& modelMatrix) {
    return Ray(modelMatrix.GetPositionVector(), -modelMatrix.GetColumn(2).ToVector3());
}
