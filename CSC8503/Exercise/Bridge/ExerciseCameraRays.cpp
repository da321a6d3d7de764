// The exercise build's camera rays (NCL_EXERCISE_DIR): the engine's CollisionDetection camera
// functions are the student's CameraRays.cpp and Further Work 2, so the demo's clicks and sight
// rays start where the student's code says.
#include "CollisionDetection.h"
#include "ExerciseCollisionDetection.h"

namespace NCL::CSC8503 {
    using namespace NCL::Maths;

    Matrix4 CollisionDetection::GenerateInverseView(const Camera& c) {
        return Exercise::CollisionDetection::GenerateInverseView(c);
    }

    Matrix4 CollisionDetection::GenerateInverseProjection(float aspect, float fov, float nearPlane, float farPlane) {
        return Exercise::CollisionDetection::GenerateInverseProjection(aspect, fov, nearPlane, farPlane);
    }

    Vector3 CollisionDetection::Unproject(const Vector3& screenPos, const Camera& cam, const Vector2& screenSize) {
        return Exercise::CollisionDetection::Unproject(screenPos, cam, screenSize);
    }

    Ray CollisionDetection::BuildRayFromMouse(const Camera& cam, const Vector2& mousePos, const Vector2& screenSize) {
        return Exercise::CollisionDetection::BuildRayFromMouse(cam, mousePos, screenSize);
    }

    CollisionDetection::MouseRayBuilder::MouseRayBuilder(const Camera& cam, const Vector2& screenSize)
        : invProj(GenerateInverseProjection(screenSize.x / screenSize.y, cam.GetFieldOfVision(), cam.GetNearPlane(),
                                            cam.GetFarPlane())),
          invView(GenerateInverseView(cam)),
          screenSize(screenSize) {}

    Ray CollisionDetection::MouseRayBuilder::Build(const Vector2& mousePos) const {
        // The student's matrices; Unproject's steps at depths 0 and 1.
        const Vector4 ndcNear((mousePos.x / screenSize.x) * 2.0f - 1.0f, 1.0f - (mousePos.y / screenSize.y) * 2.0f,
                              -1.0f, 1.0f);
        const Vector4 ndcFar(ndcNear.x, ndcNear.y, 1.0f, 1.0f);
        const Vector4 nearWorld = invView * (invProj * ndcNear);
        const Vector4 farWorld = invView * (invProj * ndcFar);
        const Vector3 a = nearWorld.ToVector3() / nearWorld.w;
        const Vector3 b = farWorld.ToVector3() / farWorld.w;
        return Ray(a, b - a);
    }

    Ray CollisionDetection::BuildRayFromModelMatrix(const Matrix4& modelMatrix) {
        return Exercise::CollisionDetection::BuildRayFromModelMatrix(modelMatrix);
    }
}
