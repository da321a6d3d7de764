#pragma once
// The tutorial's CollisionDetection as the student writes it (CSC8503/Exercise): its signatures
// and types, in namespace NCL::CSC8503::Exercise so that it links beside the reference
// (NCL::CSC8503::CollisionDetection). A student's file wraps its definitions in
// `namespace NCL::CSC8503::Exercise { ... }`, where CollisionDetection names this namespace.
// The tutorial's convention: a test that hits overwrites collision.collidedAt and rayDistance
// (it does not compare them with what came in); a miss leaves `collision` untouched.
#include "AABBVolume.h"
#include "Camera.h"
#include "CapsuleVolume.h"
#include "GameObject.h"
#include "Matrix3.h"
#include "Matrix4.h"
#include "MeshVolume.h"
#include "OBBVolume.h"
#include "Plane.h"
#include "Quaternion.h"
#include "Ray.h"
#include "SphereVolume.h"
#include "Transform.h"
#include "Vector2.h"
#include "Vector3.h"
#include "Vector4.h"

#include <cmath>

namespace NCL::CSC8503::Exercise::CollisionDetection {
    // The student's, in CollisionDetection.cpp. Each names its tutorial section.
    // "CollisionDetection::RayIntersection": the object's volume tested at its transform.
    bool RayIntersection(const Ray& r, GameObject& object, RayCollision& collision);
    // "Ray / Sphere Intersection Code".
    bool RaySphereIntersection(const Ray& r, const Transform& worldTransform, const SphereVolume& volume,
                               RayCollision& collision);
    // "Ray / AABB Intersection Code": boxSize is the HALF size; the box is axis-aligned at boxPos.
    bool RayBoxIntersection(const Ray& r, const Maths::Vector3& boxPos, const Maths::Vector3& boxSize,
                            RayCollision& collision);
    bool RayAABBIntersection(const Ray& r, const Transform& worldTransform, const AABBVolume& volume,
                             RayCollision& collision);
    // "Ray / AABB Intersection Code" (its RayOBBIntersection listing) and "OBB intersection".
    bool RayOBBIntersection(const Ray& r, const Transform& worldTransform, const OBBVolume& volume,
                            RayCollision& collision);
    // From the theory: "Ray / Plane Intersections".
    bool RayPlaneIntersection(const Ray& r, const Maths::Plane& p, RayCollision& collision);
    // From the theory: "Ray / Triangles".
    bool RayTriangleIntersection(const Ray& r, const Maths::Vector3& a, const Maths::Vector3& b,
                                 const Maths::Vector3& c, RayCollision& collision);

    // Provided, in the student's CameraRays.cpp ("Calculating an inverse view matrix", "...
    // projection matrix", "Rays from the mouse pointer"). Window pixels with a top-left origin;
    // screenPos.z is a depth in [0, 1]; the mouse ray starts on the near plane, unit direction.
    Maths::Matrix4 GenerateInverseView(const Camera& c);
    Maths::Matrix4 GenerateInverseProjection(float aspect, float fov, float nearPlane, float farPlane);
    Maths::Vector3 Unproject(const Maths::Vector3& screenPos, const Camera& cam, const Maths::Vector2& screenSize);
    Ray BuildRayFromMouse(const Camera& cam, const Maths::Vector2& mousePos, const Maths::Vector2& screenSize);

    // Further Work 2 (sight), in FurtherWork.cpp: the ray from the model matrix's translation
    // along its forward (-Z) column, normalised. The demo's K key casts it from the selection.
    Ray BuildRayFromModelMatrix(const Maths::Matrix4& modelMatrix);
    // Further Work 3 (debug lines), in FurtherWork.cpp: one Debug::DrawLine from the ray's origin
    // to collision.collidedAt when `hit`, else to `missLength` along the ray, in `colour`, for
    // `seconds`.
    void DrawRay(const Ray& r, bool hit, const RayCollision& collision, float missLength,
                 const Maths::Vector4& colour, float seconds);

    // Provided by the framework (CSC8503/Exercise/Support), for the volumes the tutorial does not
    // cover; RayIntersection may dispatch to them (the demo's world has capsules and a torus).
    bool RayCapsuleIntersection(const Ray& r, const Transform& worldTransform, const CapsuleVolume& volume,
                                RayCollision& collision);
    bool RayMeshIntersection(const Ray& r, const Transform& worldTransform, const MeshVolume& volume,
                             RayCollision& collision);
}
