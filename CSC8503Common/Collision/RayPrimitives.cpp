#include "RayPrimitives.h"

#include "RayTestSupport.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;
using RayTestSupport::LocalRay;

bool CollisionDetection::RayBoxIntersection(const Ray& r, const Vector3& boxPos, const Vector3& boxHalfSize,
                                            RayCollision& collision, bool hitFromInside) {
    if (!r.IsValid()) {
        return false;
    }
    // Work relative to the box centre: far from the world origin this keeps the bounds checks
    // exact to the box's own scale.
    const Vector3 rayPos = r.GetPosition() - boxPos;
    const Vector3& rayDir = r.GetDirection();

    if (std::fabs(rayPos.x) < boxHalfSize.x && std::fabs(rayPos.y) < boxHalfSize.y && std::fabs(rayPos.z) < boxHalfSize.z) {
        return hitFromInside && RayHitRecord::RecordInside(collision, r);
    }

    // Reduced test: per axis, the face the ray approaches; the furthest of these is the entry.
    float bestT = -1.0f;
    int bestAxis = -1;
    for (int i = 0; i < 3; ++i) {
        float t;
        if (rayDir[i] > 0.0f) {
            t = (-boxHalfSize[i] - rayPos[i]) / rayDir[i];
        } else if (rayDir[i] < 0.0f) {
            t = (boxHalfSize[i] - rayPos[i]) / rayDir[i];
        } else {
            if (rayPos[i] < -boxHalfSize[i] || rayPos[i] > boxHalfSize[i]) {
                return false;  // parallel to this slab and outside it: can never enter
            }
            continue;
        }
        if (t > bestT) {
            bestT = t;
            bestAxis = i;
        }
    }
    if (bestAxis < 0 || bestT < 0.0f || !RayHitRecord::Wanted(bestT, collision)) {
        return false;  // the box is behind the ray, or beyond the distance still wanted
    }

    // The entry point lies on face bestAxis by construction; it must lie within the other two
    // slabs, exactly.
    Vector3 local = rayPos + rayDir * bestT;
    for (int i = 0; i < 3; ++i) {
        if (i != bestAxis && (local[i] < -boxHalfSize[i] || local[i] > boxHalfSize[i])) {
            return false;
        }
    }
    Vector3 normal;
    normal[bestAxis] = rayDir[bestAxis] > 0.0f ? -1.0f : 1.0f;
    local[bestAxis] = normal[bestAxis] * boxHalfSize[bestAxis];
    return RayHitRecord::Record(collision, bestT, boxPos + local, normal);
}

bool CollisionDetection::RayPlaneIntersection(const Ray& r, const Plane& p, RayCollision& collision) {
    if (!r.IsValid() || !p.IsValid()) {
        return false;
    }
    const Vector3& n = p.GetNormal();
    const float denom = Vector3::Dot(r.GetDirection(), n);
    if (denom == 0.0f) {
        return false;
    }
    // t = -(Ray_pos . Plane_abc + Plane_d) / (Ray_dir . Plane_abc)
    const float t = -p.DistanceFromPlane(r.GetPosition()) / denom;
    return RayHitRecord::Record(collision, t, r.PointAt(t), denom < 0.0f ? n : -n);
}

bool CollisionDetection::RayTriangleIntersection(const Ray& r, const Vector3& a, const Vector3& b, const Vector3& c,
                                                 RayCollision& collision, bool cullBackFaces) {
    if (!r.IsValid()) {
        return false;
    }
    // Everything relative to vertex a, for precision far from the origin.
    const Vector3 ab = b - a;
    const Vector3 ac = c - a;
    const Vector3 n = Vector3::Cross(ab, ac).Normalised();
    if (!(n.LengthSquared() > 0.5f)) {
        return false;  // degenerate: no plane
    }
    const Vector3 origin = r.GetPosition() - a;
    const Vector3& dir = r.GetDirection();
    const float denom = Vector3::Dot(dir, n);
    if (denom == 0.0f || (cullBackFaces && denom > 0.0f)) {
        return false;
    }
    const float t = -Vector3::Dot(origin, n) / denom;
    if (!RayHitRecord::Wanted(t, collision)) {
        return false;
    }
    // Inside the three planes that contain an edge and the triangle normal (inward normals
    // Cross(n, edge) for counter-clockwise edges).
    const Vector3 p = origin + dir * t;
    const Vector3 bc = c - b;
    if (Vector3::Dot(Vector3::Cross(n, ab), p) < 0.0f ||
        Vector3::Dot(Vector3::Cross(n, bc), p - ab) < 0.0f ||
        Vector3::Dot(Vector3::Cross(n, -ac), p - ac) < 0.0f) {
        return false;
    }
    return RayHitRecord::Record(collision, t, r.PointAt(t), denom < 0.0f ? n : -n);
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
    if (!RayTestSupport::SphereEntry(f, r.GetDirection(), radius, t) || !RayHitRecord::Wanted(t, collision)) {
        return false;
    }
    const Vector3 normal = RayTestSupport::NormalOr(f + r.GetDirection() * t, -r.GetDirection());
    return RayHitRecord::Record(collision, t, r.PointAt(t), normal);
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
    const Matrix3 toWorld = local.ToWorld();
    const Vector3 normal = localHit.rayDistance == 0.0f && localHit.normal == -local.direction
                               ? -r.GetDirection()  // the inside rule, exactly in world space
                               : toWorld * localHit.normal;
    return RayHitRecord::Record(collision, localHit.rayDistance, toWorld * localHit.collidedAt + boxPos, normal);
}
