// The tutorial's ray tests (Physics - Raycasting). Each function starts as the tutorial starts
// it, returning false: fill them in as the tutorial goes. A test that hits sets
// collision.collidedAt (world space) and collision.rayDistance; a miss leaves `collision` alone.
#include "ExerciseCollisionDetection.h"

namespace NCL::CSC8503::Exercise {
using namespace NCL::Maths;

// Section "CollisionDetection::RayIntersection": switch on the volume's type, call its test.
bool CollisionDetection::RayIntersection(const Ray& r, GameObject& object, RayCollision& collision) {
    return false;
}

// Section "Ray / Sphere Intersection Code".
bool CollisionDetection::RaySphereIntersection(const Ray& r, const Transform& worldTransform,
                                               const SphereVolume& volume, RayCollision& collision) {
    return false;
}

// Section "Ray / AABB Intersection Code": the box test (boxSize is the half size).
bool CollisionDetection::RayBoxIntersection(const Ray& r, const Vector3& boxPos, const Vector3& boxSize,
                                            RayCollision& collision) {
    return false;
}

// Section "Ray / AABB Intersection Code": the AABB's pass-through to RayBoxIntersection.
bool CollisionDetection::RayAABBIntersection(const Ray& r, const Transform& worldTransform,
                                             const AABBVolume& volume, RayCollision& collision) {
    return false;
}

// Section "Ray / AABB Intersection Code" (its RayOBBIntersection listing) and "OBB intersection".
bool CollisionDetection::RayOBBIntersection(const Ray& r, const Transform& worldTransform,
                                            const OBBVolume& volume, RayCollision& collision) {
    return false;
}

// From the theory, section "Ray / Plane Intersections".
bool CollisionDetection::RayPlaneIntersection(const Ray& r, const Plane& p, RayCollision& collision) {
    return false;
}

// From the theory, section "Ray / Triangles".
bool CollisionDetection::RayTriangleIntersection(const Ray& r, const Vector3& a, const Vector3& b,
                                                 const Vector3& c, RayCollision& collision) {
    return false;
}

}  // namespace NCL::CSC8503::Exercise
