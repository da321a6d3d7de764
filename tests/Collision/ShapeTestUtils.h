#pragma once
// Shared pieces of the collision tests: the sentinel collision that a miss must leave untouched,
// the four solid volumes behind one small description, and double-precision reference geometry
// (signed distances, surface gradients, a slab test and a sphere-tracing march) written here
// independently of the engine so that the engine's answers can be checked against it.
#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "SphereVolume.h"
#include "Transform.h"
#include "Support/RandomScene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>

namespace ShapeTestUtils {
    using NCL::CSC8503::AABBVolume;
    using NCL::CSC8503::CapsuleVolume;
    using NCL::CSC8503::CollisionVolume;
    using NCL::CSC8503::OBBVolume;
    using NCL::CSC8503::Ray;
    using NCL::CSC8503::RayCollision;
    using NCL::CSC8503::SphereVolume;
    using NCL::CSC8503::VolumeType;
    using NCL::CSC8503::GameObject;
    using NCL::CSC8503::GameWorld;
    using NCL::CSC8503::RaycastSettings;
    using NCL::CSC8503::Transform;
    using NCL::Maths::Plane;
    using NCL::Maths::Quaternion;
    using NCL::Maths::Vector3;
    namespace CD = NCL::CSC8503::CollisionDetection;

    constexpr float kFloatMax = std::numeric_limits<float>::max();
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    constexpr float kInf = std::numeric_limits<float>::infinity();

    // ---- Sentinel: what a miss must leave exactly as it was --------------------------------

    inline int sentinelTarget = 0;

    // A collision whose every field holds a value no test would write, with the given limit.
    inline RayCollision Sentinel(float rayDistance = kFloatMax) {
        RayCollision c;
        c.node = &sentinelTarget;
        c.collidedAt = Vector3(123.25f, -456.5f, 789.75f);
        c.normal = Vector3(7.0f, -8.0f, 9.0f);
        c.rayDistance = rayDistance;
        return c;
    }

    // Bitwise equality of every field (so a NaN written over a field is caught too).
    inline ::testing::AssertionResult Untouched(const RayCollision& c, float rayDistance = kFloatMax) {
        const RayCollision s = Sentinel(rayDistance);
        auto same = [](float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; };
        const bool ok = c.node == s.node && same(c.collidedAt.x, s.collidedAt.x) &&
                        same(c.collidedAt.y, s.collidedAt.y) && same(c.collidedAt.z, s.collidedAt.z) &&
                        same(c.normal.x, s.normal.x) && same(c.normal.y, s.normal.y) && same(c.normal.z, s.normal.z) &&
                        same(c.rayDistance, s.rayDistance);
        if (ok) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure()
               << "collision was written on a miss: node " << c.node << " point (" << c.collidedAt.x << ", "
               << c.collidedAt.y << ", " << c.collidedAt.z << ") normal (" << c.normal.x << ", " << c.normal.y << ", "
               << c.normal.z << ") distance " << c.rayDistance;
    }

    inline std::string Str(const Vector3& v) {
        return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
    }

    // Every component within `tol` of the expected value.
    inline ::testing::AssertionResult Near(const Vector3& actual, const Vector3& expected, float tol) {
        const Vector3 d = actual - expected;
        if (std::fabs(d.x) <= tol && std::fabs(d.y) <= tol && std::fabs(d.z) <= tol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << Str(actual) << " is not within " << tol << " of " << Str(expected);
    }

    // A hit whose every field is as expected: distance and point within `tol`, normal within
    // `normalTol` and unit length to 1e-5 (a few float ULPs of 1).
    inline void ExpectHit(bool returned, const RayCollision& c, float distance, const Vector3& point,
                          const Vector3& normal, float tol, float normalTol) {
        EXPECT_TRUE(returned) << "expected a hit at distance " << distance;
        if (!returned) return;
        EXPECT_NEAR(c.rayDistance, distance, tol);
        EXPECT_TRUE(Near(c.collidedAt, point, tol)) << "hit point";
        EXPECT_TRUE(Near(c.normal, normal, normalTol)) << "normal";
        EXPECT_NEAR(c.normal.Length(), 1.0f, 1e-5f) << "normal must be unit length";
    }

    // ---- The four solid volumes behind one description ---------------------------------------

    // Kinds in the tests' one numbering (RandomScene.h); a ShapeDesc holds one of the four solids.
    using Kind = RandomScene::VolumeKind;
    using RandomScene::KindName;

    struct ShapeDesc {
        Kind kind = Kind::Sphere;
        Vector3 halfDims{1, 1, 1};  // AABB, OBB
        float radius = 1.0f;        // Sphere, Capsule
        float halfHeight = 1.0f;    // Capsule, tip to centre
    };

    inline ShapeDesc SphereDesc(float r) { return {Kind::Sphere, {}, r, r}; }
    inline ShapeDesc AABBDesc(const Vector3& h) { return {Kind::AABB, h, 0, 0}; }
    inline ShapeDesc OBBDesc(const Vector3& h) { return {Kind::OBB, h, 0, 0}; }
    inline ShapeDesc CapsuleDesc(float halfHeight, float r) { return {Kind::Capsule, {}, r, halfHeight}; }

    inline std::unique_ptr<CollisionVolume> MakeVolume(const ShapeDesc& s) {
        switch (s.kind) {
            case Kind::Sphere:
                return std::make_unique<SphereVolume>(s.radius);
            case Kind::AABB:
                return std::make_unique<AABBVolume>(s.halfDims);
            case Kind::OBB:
                return std::make_unique<OBBVolume>(s.halfDims);
            case Kind::Capsule:
                return std::make_unique<CapsuleVolume>(s.halfHeight, s.radius);
            case Kind::Mesh:
            case Kind::None:
                break;
        }
        return nullptr;
    }

    inline Transform MakeTransform(const Vector3& position, const Quaternion& orientation = Quaternion()) {
        Transform t;
        t.SetPosition(position);
        t.SetOrientation(orientation);
        return t;
    }

    // The shape's own test function (not the dispatcher).
    inline bool CastShape(const ShapeDesc& s, const CollisionVolume& vol, const Transform& t, const Ray& r,
                          RayCollision& c, bool hitFromInside) {
        switch (s.kind) {
            case Kind::Sphere:
                return CD::RaySphereIntersection(r, t, static_cast<const SphereVolume&>(vol), c, hitFromInside);
            case Kind::AABB:
                return CD::RayAABBIntersection(r, t, static_cast<const AABBVolume&>(vol), c, hitFromInside);
            case Kind::OBB:
                return CD::RayOBBIntersection(r, t, static_cast<const OBBVolume&>(vol), c, hitFromInside);
            case Kind::Capsule:
                return CD::RayCapsuleIntersection(r, t, static_cast<const CapsuleVolume&>(vol), c, hitFromInside);
            case Kind::Mesh:
            case Kind::None:
                break;
        }
        return false;
    }

    // ---- Double-precision reference geometry ---------------------------------------------------

    struct D3 {
        double x = 0, y = 0, z = 0;
        D3() = default;
        D3(double x, double y, double z) : x(x), y(y), z(z) {}
        explicit D3(const Vector3& v) : x(v.x), y(v.y), z(v.z) {}
        D3 operator+(const D3& o) const { return {x + o.x, y + o.y, z + o.z}; }
        D3 operator-(const D3& o) const { return {x - o.x, y - o.y, z - o.z}; }
        D3 operator-() const { return {-x, -y, -z}; }
        D3 operator*(double s) const { return {x * s, y * s, z * s}; }
        double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
        double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
        Vector3 ToFloat() const { return {float(x), float(y), float(z)}; }
    };
    inline double Dot(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
    inline D3 Cross(const D3& a, const D3& b) {
        return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    }
    inline double Length(const D3& a) { return std::sqrt(Dot(a, a)); }
    inline D3 Normalised(const D3& a) { return a * (1.0 / Length(a)); }

    // A rigid frame in double: world = centre + R * local, with R from a unit quaternion.
    struct DFrame {
        D3 centre;
        double qx = 0, qy = 0, qz = 0, qw = 1;

        static DFrame From(const Transform& t) {
            const Quaternion& q = t.GetOrientation();
            DFrame f;
            f.centre = D3(t.GetPosition());
            const double len = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z + double(q.w) * q.w);
            f.qx = q.x / len;
            f.qy = q.y / len;
            f.qz = q.z / len;
            f.qw = q.w / len;
            return f;
        }
        // v' = v + 2 w (u x v) + 2 u x (u x v), u the vector part (Rodrigues form of q v q*).
        D3 Rotate(const D3& v) const {
            const D3 u(qx, qy, qz);
            const D3 uv = Cross(u, v);
            return v + uv * (2.0 * qw) + Cross(u, uv) * 2.0;
        }
        D3 InverseRotate(const D3& v) const {
            const D3 u(-qx, -qy, -qz);
            const D3 uv = Cross(u, v);
            return v + uv * (2.0 * qw) + Cross(u, uv) * 2.0;
        }
        D3 ToLocal(const D3& p) const { return InverseRotate(p - centre); }
        D3 ToWorld(const D3& p) const { return centre + Rotate(p); }
    };

    // Signed distance to a box of half sizes h centred at the origin (exact outside and inside).
    inline double SdBoxLocal(const D3& p, const D3& h) {
        const D3 q(std::fabs(p.x) - h.x, std::fabs(p.y) - h.y, std::fabs(p.z) - h.z);
        const D3 qo(std::max(q.x, 0.0), std::max(q.y, 0.0), std::max(q.z, 0.0));
        return Length(qo) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0);
    }

    // Closest point to p on the capsule's inner segment (0, -s, 0)..(0, s, 0).
    inline D3 CapsuleSegmentPoint(const D3& p, double segHalf) {
        return {0.0, std::clamp(p.y, -segHalf, segHalf), 0.0};
    }
    inline double SdCapsuleLocal(const D3& p, double segHalf, double r) {
        return Length(p - CapsuleSegmentPoint(p, segHalf)) - r;
    }

    // The shape in double, in its own frame; an AABB's frame never rotates.
    struct RefShape {
        ShapeDesc desc;
        DFrame frame;

        RefShape(const ShapeDesc& d, const Transform& t) : desc(d), frame(DFrame::From(t)) {
            if (d.kind == Kind::AABB || d.kind == Kind::Sphere) frame.qx = frame.qy = frame.qz = 0, frame.qw = 1;
        }
        double SegHalf() const { return std::max(0.0, double(desc.halfHeight) - double(desc.radius)); }
        // A length that sets the scale of the shape (largest extent from its centre).
        double Size() const {
            switch (desc.kind) {
                case Kind::Sphere:
                    return desc.radius;
                case Kind::Capsule:
                    return desc.halfHeight;
                default:
                    return std::max({double(desc.halfDims.x), double(desc.halfDims.y), double(desc.halfDims.z)});
            }
        }
        double SignedDistance(const D3& world) const {
            const D3 p = frame.ToLocal(world);
            switch (desc.kind) {
                case Kind::Sphere:
                    return Length(p) - desc.radius;
                case Kind::Capsule:
                    return SdCapsuleLocal(p, SegHalf(), desc.radius);
                default:
                    return SdBoxLocal(p, D3(desc.halfDims));
            }
        }
        // Outward unit gradient of the signed distance at a surface point (world). For a box, the
        // normal of the face the point is closest to; `ambiguous` is set when two faces are within
        // `edgeBand` of the point (an edge or corner, where the gradient is not defined).
        D3 Gradient(const D3& world, bool* ambiguous = nullptr, double edgeBand = 0.0) const {
            const D3 p = frame.ToLocal(world);
            D3 n;
            if (ambiguous) *ambiguous = false;
            switch (desc.kind) {
                case Kind::Sphere:
                    n = Normalised(p);
                    break;
                case Kind::Capsule:
                    n = Normalised(p - CapsuleSegmentPoint(p, SegHalf()));
                    break;
                default: {
                    const D3 h(desc.halfDims);
                    int best = 0;
                    double bestGap = 1e300;
                    double gaps[3];
                    for (int i = 0; i < 3; ++i) {
                        gaps[i] = std::fabs(std::fabs(p[i]) - h[i]);
                        if (gaps[i] < bestGap) bestGap = gaps[i], best = i;
                    }
                    int nearFaces = 0;
                    for (int i = 0; i < 3; ++i) nearFaces += gaps[i] <= edgeBand ? 1 : 0;
                    if (ambiguous) *ambiguous = nearFaces > 1;
                    n[best] = p[best] < 0 ? -1.0 : 1.0;
                }
            }
            return frame.Rotate(n);
        }
    };

    // Independent slab test (Real-Time Collision Detection 5.3.3, in double) of a world ray against a
    // box of half sizes h in `frame`. Returns entry and exit distances along the whole line; the
    // ray hits the box when tEnter <= tExit and tExit >= 0.
    struct SlabResult {
        bool lineHits = false;
        double tEnter = -1e300, tExit = 1e300;
    };
    inline SlabResult SlabTest(const DFrame& frame, const D3& h, const D3& worldOrigin, const D3& worldDir) {
        const D3 o = frame.ToLocal(worldOrigin);
        const D3 d = frame.InverseRotate(worldDir);
        SlabResult r;
        for (int i = 0; i < 3; ++i) {
            if (d[i] == 0.0) {
                if (o[i] < -h[i] || o[i] > h[i]) return r;
                continue;
            }
            double t1 = (-h[i] - o[i]) / d[i], t2 = (h[i] - o[i]) / d[i];
            if (t1 > t2) std::swap(t1, t2);
            r.tEnter = std::max(r.tEnter, t1);
            r.tExit = std::min(r.tExit, t2);
        }
        r.lineHits = r.tEnter <= r.tExit;
        return r;
    }

    // Sphere tracing in double along a ray that starts OUTSIDE the shape: steps by the signed
    // distance, which never overshoots the surface. Reports the first t where the distance falls
    // below `eps` and the smallest distance seen (to spot near-grazing rays, where float and double
    // may honestly disagree).
    struct MarchResult {
        bool hit = false;
        bool converged = true;
        double t = 0;
        double minDistance = 1e300;
    };
    inline MarchResult March(const RefShape& shape, const D3& origin, const D3& dir, double maxT, double eps = 1e-9) {
        MarchResult m;
        double t = 0;
        for (int i = 0; i < 200000; ++i) {
            const double d = shape.SignedDistance(origin + dir * t);
            m.minDistance = std::min(m.minDistance, d);
            if (d < eps) {
                m.hit = true;
                m.t = t;
                return m;
            }
            t += d;
            if (t > maxT) return m;
        }
        m.converged = false;
        return m;
    }

    using RandomScene::RandomOrientation;
    using RandomScene::RandomUnitVector;

    inline Vector3 RandomInBox(std::mt19937& rng, const Vector3& half) {
        NCL::Maths::FloatDistribution u(-1.0f, 1.0f);
        return Vector3(u(rng) * half.x, u(rng) * half.y, u(rng) * half.z);
    }
}  // namespace ShapeTestUtils
