// The tutorial's ray tests, solved by the project's contract where the tutorial's listings are
// wrong: a ray starting inside a sphere or box does not hit it; no leeway outside a box; a ray
// parallel to a slab it is outside of misses; a plane or triangle behind the ray is not hit and
// every hit sets rayDistance. A hit overwrites collidedAt, rayDistance and normal (world, unit,
// facing the ray); a miss leaves `collision` untouched.
#include "ExerciseCollisionDetection.h"

namespace NCL::CSC8503::Exercise {
using namespace NCL::Maths;

namespace {
    bool Record(RayCollision& collision, const Ray& r, float t, const Vector3& normal) {
        collision.rayDistance = t;
        collision.collidedAt = r.GetPosition() + r.GetDirection() * t;
        collision.normal = normal;
        return true;
    }
}

// Section "CollisionDetection::RayIntersection", with the framework's capsule and mesh tests.
bool CollisionDetection::RayIntersection(const Ray& r, GameObject& object, RayCollision& collision) {
    const Transform& transform = object.GetConstTransform();
    const CollisionVolume* volume = object.GetBoundingVolume();
    if (!volume) {
        return false;
    }
    bool hit = false;
    switch (volume->type) {
        case VolumeType::AABB:
            hit = RayAABBIntersection(r, transform, static_cast<const AABBVolume&>(*volume), collision);
            break;
        case VolumeType::OBB:
            hit = RayOBBIntersection(r, transform, static_cast<const OBBVolume&>(*volume), collision);
            break;
        case VolumeType::Sphere:
            hit = RaySphereIntersection(r, transform, static_cast<const SphereVolume&>(*volume), collision);
            break;
        case VolumeType::Capsule:
            hit = RayCapsuleIntersection(r, transform, static_cast<const CapsuleVolume&>(*volume), collision);
            break;
        case VolumeType::Mesh:
            hit = RayMeshIntersection(r, transform, static_cast<const MeshVolume&>(*volume), collision);
            break;
        default:
            break;
    }
    if (hit) {
        collision.node = &object;
    }
    return hit;
}

// Section "Ray / Sphere Intersection Code": the closest approach along the ray, then back by
// sqrt(r^2 - d^2) to the surface.
bool CollisionDetection::RaySphereIntersection(const Ray& r, const Transform& worldTransform,
                                               const SphereVolume& volume, RayCollision& collision) {
    if (!r.IsValid()) {
        return false;
    }
    const Vector3 spherePos = worldTransform.GetWorldPosition();
    const float radius = volume.GetRadius();
    const Vector3 dir = spherePos - r.GetPosition();
    if (Vector3::Dot(dir, dir) < radius * radius) {
        return false;  // starts inside: not hit
    }
    const float sphereProj = Vector3::Dot(dir, r.GetDirection());
    if (sphereProj < 0.0f) {
        return false;  // behind the ray
    }
    const Vector3 point = r.GetPosition() + r.GetDirection() * sphereProj;
    const float distSq = (point - spherePos).LengthSquared();
    if (distSq > radius * radius) {
        return false;
    }
    const float t = std::max(0.0f, sphereProj - std::sqrt(radius * radius - distSq));
    const Vector3 surface = r.GetPosition() + r.GetDirection() * t;
    const Vector3 outward = surface - spherePos;
    const Vector3 normal = outward.Length() > 0.0f ? outward.Normalised() : -r.GetDirection();
    return Record(collision, r, t, normal);
}

// Section "Ray / AABB Intersection Code": the reduced test over the three approached faces; the
// furthest entry must lie on the box exactly.
bool CollisionDetection::RayBoxIntersection(const Ray& r, const Vector3& boxPos, const Vector3& boxSize,
                                            RayCollision& collision) {
    if (!r.IsValid()) {
        return false;
    }
    const Vector3 rayPos = r.GetPosition() - boxPos;  // relative to the centre
    const Vector3 rayDir = r.GetDirection();
    if (std::fabs(rayPos.x) < boxSize.x && std::fabs(rayPos.y) < boxSize.y && std::fabs(rayPos.z) < boxSize.z) {
        return false;  // starts inside: not hit
    }
    float bestT = -1.0f;
    int bestAxis = -1;
    for (int i = 0; i < 3; ++i) {
        float t = 0.0f;
        if (rayDir[i] > 0.0f) {
            t = (-boxSize[i] - rayPos[i]) / rayDir[i];
        } else if (rayDir[i] < 0.0f) {
            t = (boxSize[i] - rayPos[i]) / rayDir[i];
        } else if (rayPos[i] < -boxSize[i] || rayPos[i] > boxSize[i]) {
            return false;  // parallel to this slab and outside it
        } else {
            continue;
        }
        if (t > bestT) {
            bestT = t;
            bestAxis = i;
        }
    }
    if (bestAxis < 0 || bestT < 0.0f) {
        return false;  // behind the ray
    }
    Vector3 local = rayPos + rayDir * bestT;
    for (int i = 0; i < 3; ++i) {
        if (i != bestAxis && (local[i] < -boxSize[i] || local[i] > boxSize[i])) {
            return false;
        }
    }
    Vector3 normal;
    normal[bestAxis] = rayDir[bestAxis] > 0.0f ? -1.0f : 1.0f;
    return Record(collision, r, bestT, normal);
}

// Section "Ray / AABB Intersection Code": the box at the object's position, never rotated.
bool CollisionDetection::RayAABBIntersection(const Ray& r, const Transform& worldTransform,
                                             const AABBVolume& volume, RayCollision& collision) {
    return RayBoxIntersection(r, worldTransform.GetWorldPosition(), volume.GetHalfDimensions(), collision);
}

// The RayOBBIntersection listing: the ray into the box's frame (subtract the position, rotate by
// the conjugate orientation), the box test at the origin, the point and normal back to world.
bool CollisionDetection::RayOBBIntersection(const Ray& r, const Transform& worldTransform,
                                            const OBBVolume& volume, RayCollision& collision) {
    if (!r.IsValid()) {
        return false;
    }
    const Quaternion orientation = worldTransform.GetWorldOrientation();
    const Vector3 position = worldTransform.GetWorldPosition();
    const Matrix3 transform(orientation);
    const Matrix3 invTransform(orientation.Conjugate());
    const Ray tempRay(invTransform * (r.GetPosition() - position), invTransform * r.GetDirection());
    RayCollision local;
    if (!RayBoxIntersection(tempRay, Vector3(), volume.GetHalfDimensions(), local)) {
        return false;
    }
    collision.rayDistance = local.rayDistance;
    collision.collidedAt = r.GetPosition() + r.GetDirection() * local.rayDistance;
    collision.normal = transform * local.normal;
    return true;
}

// From the theory, "Ray / Plane Intersections": t = -(pos . n + d) / (dir . n); two-sided.
bool CollisionDetection::RayPlaneIntersection(const Ray& r, const Plane& p, RayCollision& collision) {
    if (!r.IsValid() || !p.IsValid()) {
        return false;
    }
    const float ln = Vector3::Dot(r.GetDirection(), p.GetNormal());
    if (ln == 0.0f) {
        return false;  // parallel
    }
    const float t = -(Vector3::Dot(r.GetPosition(), p.GetNormal()) + p.GetDistance()) / ln;
    if (t < 0.0f) {
        return false;  // behind the ray
    }
    return Record(collision, r, t, ln < 0.0f ? p.GetNormal() : -p.GetNormal());
}

// From the theory, "Ray / Triangles": the triangle's plane, then the point inside the three
// planes through each edge along the normal (boundary included). Two-sided.
bool CollisionDetection::RayTriangleIntersection(const Ray& r, const Vector3& a, const Vector3& b,
                                                 const Vector3& c, RayCollision& collision) {
    if (!r.IsValid()) {
        return false;
    }
    const Vector3 ab = b - a;
    const Vector3 bc = c - b;
    const Vector3 ca = a - c;
    const Vector3 cross = Vector3::Cross(ab, c - a);
    if (!(cross.Length() > 0.0f)) {
        return false;  // degenerate
    }
    const Vector3 n = cross.Normalised();
    const float ln = Vector3::Dot(r.GetDirection(), n);
    if (ln == 0.0f) {
        return false;
    }
    const float t = Vector3::Dot(a - r.GetPosition(), n) / ln;
    if (t < 0.0f) {
        return false;
    }
    const Vector3 p = r.GetPosition() + r.GetDirection() * t;
    if (Vector3::Dot(Vector3::Cross(n, ab), p - a) < 0.0f ||
        Vector3::Dot(Vector3::Cross(n, bc), p - b) < 0.0f ||
        Vector3::Dot(Vector3::Cross(n, ca), p - c) < 0.0f) {
        return false;
    }
    return Record(collision, r, t, ln < 0.0f ? n : -n);
}

}  // namespace NCL::CSC8503::Exercise
