#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameObject.h"
#include "Maths/Matrix3.h"
#include "MeshVolume.h"
#include "OBBVolume.h"
#include "RayHitRecord.h"
#include "SphereVolume.h"
#include "Transform.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace {
    // Entry distance of a unit-direction ray into a sphere it starts outside of (or on).
    // `f` is origin - centre. Returns false when the ray misses or the sphere is behind it.
    // Ray Tracing Gems, ch. 7 ("Precision improvements for ray/sphere intersection"): the
    // discriminant from the closest-approach vector, the near root as c / q.
    bool SphereEntry(const Vector3& f, const Vector3& d, float radius, float& t) {
        const float c = Vector3::Dot(f, f) - radius * radius;
        const float b = -Vector3::Dot(f, d);  // distance along the ray to the closest approach
        if (b < 0.0f) {
            return false;  // moving away from the centre
        }
        const Vector3 v = f + d * b;  // centre to the closest point
        const float disc = radius * radius - Vector3::Dot(v, v);
        if (disc < 0.0f) {
            return false;
        }
        const float q = b + std::sqrt(disc);  // the far root
        t = q > 0.0f ? (c > 0.0f ? c / q : 0.0f) : 0.0f;
        return true;
    }

    Vector3 NormalOr(const Vector3& v, const Vector3& fallback) {
        const Vector3 n = v.Normalised();
        return n.LengthSquared() > 0.5f ? n : fallback;
    }

    // A ray moved into a body's frame, as the tutorial's RayOBBIntersection does it: origin
    // relative to the body position, both rotated by the conjugate orientation. Rotation keeps
    // lengths, so distances along the local ray are world distances.
    struct LocalRay {
        Matrix3 toWorld;
        Vector3 origin;
        Vector3 direction;

        LocalRay(const Ray& r, const Vector3& position, const Quaternion& orientation) : toWorld(orientation) {
            const Matrix3 toLocal(orientation.Conjugate());
            origin = toLocal * (r.GetPosition() - position);
            direction = (toLocal * r.GetDirection()).Normalised();
        }
        LocalRay(const Ray& r, const Transform& t) : LocalRay(r, t.GetWorldPosition(), t.GetWorldOrientation()) {}
    };
}

bool CollisionDetection::RaySphereIntersection(const Ray& r, const Vector3& spherePos, float radius,
                                               RayCollision& collision, bool hitFromInside) {
    if (!r.IsValid()) {
        return false;
    }
    const Vector3 f = r.GetPosition() - spherePos;
    if (Vector3::Dot(f, f) < radius * radius) {
        return hitFromInside && RayHitRecord::RecordInside(collision, r);
    }
    float t;
    if (!SphereEntry(f, r.GetDirection(), radius, t) || !RayHitRecord::Wanted(t, collision)) {
        return false;
    }
    const Vector3 normal = NormalOr(f + r.GetDirection() * t, -r.GetDirection());
    return RayHitRecord::Record(collision, t, r.PointAt(t), normal);
}

bool CollisionDetection::RaySphereIntersection(const Ray& r, const Transform& worldTransform,
                                               const SphereVolume& volume, RayCollision& collision,
                                               bool hitFromInside) {
    return RaySphereIntersection(r, worldTransform.GetWorldPosition(), volume.GetRadius(), collision, hitFromInside);
}

bool CollisionDetection::RayAABBIntersection(const Ray& r, const Transform& worldTransform,
                                             const AABBVolume& volume, RayCollision& collision,
                                             bool hitFromInside) {
    return RayBoxIntersection(r, worldTransform.GetWorldPosition(), volume.GetHalfDimensions(), collision,
                              hitFromInside);
}

bool CollisionDetection::RayOBBIntersection(const Ray& r, const Vector3& boxPos, const Quaternion& orientation,
                                            const Vector3& halfDims, RayCollision& collision, bool hitFromInside) {
    if (!r.IsValid()) {
        return false;
    }
    const LocalRay local(r, boxPos, orientation);
    RayCollision localHit;
    localHit.rayDistance = collision.rayDistance;
    if (!RayBoxIntersection(Ray(local.origin, local.direction), Vector3(), halfDims, localHit, hitFromInside)) {
        return false;
    }
    const Vector3 normal = localHit.rayDistance == 0.0f && localHit.normal == -local.direction
                               ? -r.GetDirection()  // the inside rule, exactly in world space
                               : local.toWorld * localHit.normal;
    return RayHitRecord::Record(collision, localHit.rayDistance, local.toWorld * localHit.collidedAt + boxPos, normal);
}

bool CollisionDetection::RayOBBIntersection(const Ray& r, const Transform& worldTransform,
                                            const OBBVolume& volume, RayCollision& collision,
                                            bool hitFromInside) {
    return RayOBBIntersection(r, worldTransform.GetWorldPosition(), worldTransform.GetWorldOrientation(),
                              volume.GetHalfDimensions(), collision, hitFromInside);
}

bool CollisionDetection::RayCapsuleIntersection(const Ray& r, const Transform& worldTransform,
                                                const CapsuleVolume& volume, RayCollision& collision,
                                                bool hitFromInside) {
    if (!r.IsValid()) {
        return false;
    }
    const LocalRay local(r, worldTransform);
    const Vector3& o = local.origin;
    const Vector3& d = local.direction;
    const float radius = volume.GetRadius();
    const float h = volume.GetSegmentHalfLength();
    const float r2 = radius * radius;

    const Vector3 nearestOnAxis(0.0f, Clamp(o.y, -h, h), 0.0f);
    if ((o - nearestOnAxis).LengthSquared() < r2) {
        return hitFromInside && RayHitRecord::RecordInside(collision, r);
    }

    // Union of the lateral cylinder (|y| <= h) and the two end spheres: the earliest entry wins
    // (the cylinder's flat ends lie inside the spheres, so they are never the first surface hit).
    float best = std::numeric_limits<float>::infinity();
    const float a = d.x * d.x + d.z * d.z;
    const float b = o.x * d.x + o.z * d.z;
    const float c = o.x * o.x + o.z * o.z - r2;
    if (a > 0.0f && b < 0.0f && c >= 0.0f) {
        // |o + t d|^2 = r^2 in the XZ plane, in the closest-approach form used for spheres: the
        // discriminant from the distance of the line to the axis, the near root as c / (a t_far).
        const float tClosest = -b / a;
        const float vx = o.x + d.x * tClosest;
        const float vz = o.z + d.z * tClosest;
        const float disc = r2 - (vx * vx + vz * vz);
        if (disc >= 0.0f) {
            const float tFar = tClosest + std::sqrt(disc / a);
            const float t = c / (a * tFar);
            if (std::fabs(o.y + d.y * t) <= h) {
                best = t;
            }
        }
    }
    for (const float capY : {-h, h}) {
        float t;
        if (SphereEntry(o - Vector3(0.0f, capY, 0.0f), d, radius, t) && t < best) {
            best = t;
        }
    }
    if (!RayHitRecord::Wanted(best, collision)) {
        return false;
    }
    const Vector3 p = o + d * best;
    const Vector3 normal = NormalOr(p - Vector3(0.0f, Clamp(p.y, -h, h), 0.0f), -d);
    return RayHitRecord::Record(collision, best, r.PointAt(best), local.toWorld * normal);
}

bool CollisionDetection::RayMeshIntersection(const Ray& r, const Transform& worldTransform,
                                             const MeshVolume& volume, RayCollision& collision) {
    if (!r.IsValid()) {
        return false;
    }
    const LocalRay local(r, worldTransform);
    RayCollision localHit;
    localHit.rayDistance = collision.rayDistance;
    if (!volume.GetMesh().RaycastLocal(Ray(local.origin, local.direction), localHit, volume.CullsBackFaces())) {
        return false;
    }
    return RayHitRecord::Record(collision, localHit.rayDistance, r.PointAt(localHit.rayDistance),
                                local.toWorld * localHit.normal);
}

bool CollisionDetection::RayIntersection(const Ray& r, const Transform& worldTransform, const CollisionVolume& volume,
                                         RayCollision& collision, bool hitFromInside) {
    switch (volume.type) {
        case VolumeType::AABB:
            return RayAABBIntersection(r, worldTransform, static_cast<const AABBVolume&>(volume), collision, hitFromInside);
        case VolumeType::OBB:
            return RayOBBIntersection(r, worldTransform, static_cast<const OBBVolume&>(volume), collision, hitFromInside);
        case VolumeType::Sphere:
            return RaySphereIntersection(r, worldTransform, static_cast<const SphereVolume&>(volume), collision,
                                         hitFromInside);
        case VolumeType::Capsule:
            return RayCapsuleIntersection(r, worldTransform, static_cast<const CapsuleVolume&>(volume), collision,
                                          hitFromInside);
        case VolumeType::Mesh:
            return RayMeshIntersection(r, worldTransform, static_cast<const MeshVolume&>(volume), collision);
        case VolumeType::Compound:
        case VolumeType::Invalid:
            return false;
    }
    return false;
}

bool CollisionDetection::RayIntersection(const Ray& r, GameObject& object, RayCollision& collision, bool hitFromInside) {
    const CollisionVolume* volume = object.GetBoundingVolume();
    if (!volume || !RayIntersection(r, object.GetConstTransform(), *volume, collision, hitFromInside)) {
        return false;
    }
    collision.node = &object;
    return true;
}
