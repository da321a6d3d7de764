#include "CapsuleVolume.h"

#include "RayShapes.h"
#include "RayTestSupport.h"

#include <limits>

using namespace NCL::CSC8503;
using namespace NCL::Maths;
using RayTestSupport::LocalRay;

bool CollisionDetection::RayCapsuleIntersection(const Ray& r, const Pose& worldPose, const CapsuleVolume& volume,
                                                RayCollision& collision, bool hitFromInside) {
    if (!r.IsValid()) {
        return false;
    }
    const LocalRay local(r, worldPose);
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
        if (RayTestSupport::SphereEntry(o - Vector3(0.0f, capY, 0.0f), d, radius, t) && t < best) {
            best = t;
        }
    }
    if (!RayHitRecord::Wanted(best, collision)) {
        return false;
    }
    const Vector3 p = o + d * best;
    const Vector3 normal = RayTestSupport::NormalOr(p - Vector3(0.0f, Clamp(p.y, -h, h), 0.0f), -d);
    return RayHitRecord::Record(collision, best, r.PointAt(best), local.ToWorld() * normal);
}

bool CapsuleVolume::Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside) const {
    return CollisionDetection::RayCapsuleIntersection(r, pose, *this, collision, hitFromInside);
}

bool CapsuleVolume::LocalBounds(VolumeBounds& out) const {
    const float h = GetSegmentHalfLength();
    out = {Vector3(), Vector3(radius, h + radius, radius)};
    return IsValidSize(radius) && IsValidSize(halfHeight);
}

bool CapsuleVolume::WorldBounds(const Pose& pose, VolumeBounds& out) const {
    const Matrix3 m(pose.orientation);
    const float h = GetSegmentHalfLength();
    out.centre = pose.position;
    for (int row = 0; row < 3; ++row) {
        out.halfExtents[row] = std::fabs(m(row, 1)) * h + radius;
    }
    return IsValidSize(radius) && IsValidSize(halfHeight);
}

void CapsuleVolume::Describe(VolumeWriter& out) const {
    out.Number("halfHeight", halfHeight);
    out.Number("radius", radius);
}

VolumeDrawing CapsuleVolume::Drawing() const {
    VolumeDrawing d;
    d.shape = VolumeDrawing::Shape::Capsule;
    d.capsuleHalfHeight = halfHeight;
    d.capsuleRadius = radius;
    return d;
}
