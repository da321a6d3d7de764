// The tutorial's Further Work (Physics - Raycasting), optional and graded apart. Until written
// each does what the demo did without it: the mask is ignored, the sight ray hits nothing, no
// line is drawn.
#include "Debug.h"
#include "ExerciseGameWorld.h"

namespace NCL::CSC8503::Exercise {
using namespace NCL::Maths;

// Further Work 1 (layers): as Raycast, but test only objects whose layer is in the mask
// (LayerBit(object->GetLayer()) & layerMask). Replace this line, which ignores the mask.
bool GameWorld::Raycast(Ray& r, RayCollision& closestCollision, bool closestObject, LayerMask layerMask) const {
    return Raycast(r, closestCollision, closestObject);
}

// Further Work 2 (sight): the ray from the model matrix's position along its forward (-Z) axis.
// Ray() is invalid and hits nothing.
Ray CollisionDetection::BuildRayFromModelMatrix(const Matrix4& modelMatrix) {
    return Ray();
}

// Further Work 3 (debug lines): Debug::DrawLine from the ray's origin to the hit point when
// `hit`, else `missLength` along the ray, in `colour`, for `seconds`.
void CollisionDetection::DrawRay(const Ray& r, bool hit, const RayCollision& collision, float missLength,
                                 const Vector4& colour, float seconds) {
}

}  // namespace NCL::CSC8503::Exercise
