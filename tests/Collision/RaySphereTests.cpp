// Rays against spheres: RaySphereIntersection.
//   O ---->   ( c, r )      a sphere of radius r centred on the object's position
// Hits square-on and off-centre, the tutorial's two inside bugs, tangent rays, the closest-hit
// rules, then random rays against the quadratic solved in double.
#include "ShapeTestUtils.h"
#include "Sampler.h"

namespace RaySphereTestsHelpers {
    using namespace ShapeTestUtils;

    // Coordinates below 16 near the origin: 1e-5 is about ten float ULPs there.
    constexpr float kTol = 1e-5f;

    bool CastSphere(const Ray& r, const Vector3& centre, float radius, RayCollision& c, bool inside = false) {
        const SphereVolume vol(radius);
        return CD::RaySphereIntersection(r, MakeTransform(centre), vol, c, inside);
    }

    TEST(RaySphere, HitsSquareOnAlongEachAxis) {
        const Vector3 centre(1, -2, 3);
        for (int axis = 0; axis < 3; ++axis) {
            for (const float side : {-1.0f, 1.0f}) {
                Vector3 n;
                n[axis] = side;
                SCOPED_TRACE(Str(n));
                RayCollision c = Sentinel();
                ExpectHit(CastSphere(Ray(centre + n * 7.0f, -n), centre, 2.0f, c), c, 5.0f, centre + n * 2.0f, n, kTol,
                          kTol);
                EXPECT_EQ(c.node, &sentinelTarget) << "shape tests never write node";
            }
        }
    }

    // A ray 0.6 off the centre of a radius-1 sphere enters 0.8 before the closest approach, at the
    // point (-0.8, 0.6, 0) from the centre: a 3-4-5 triangle.
    TEST(RaySphere, HitsOffCentre_NormalFromCentre) {
        RayCollision c = Sentinel();
        ExpectHit(CastSphere(Ray({-5, 0.6f, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c), c, 4.2f, {-0.8f, 0.6f, 0},
                  {-0.8f, 0.6f, 0}, kTol, kTol);
    }

    TEST(RaySphere, PassesBeside_Misses) {
        RayCollision c = Sentinel();
        EXPECT_FALSE(CastSphere(Ray({-5, 1.0001f, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c));
        EXPECT_FALSE(CastSphere(Ray({-5, 0, 0}, {0, 1, 0}), {0, 0, 0}, 1.0f, c));
        EXPECT_TRUE(Untouched(c));
    }

    // Tangent rays count (y = r exactly: the discriminant is exactly 0).
    TEST(RaySphere, TangentRay_Grazes) {
        RayCollision c = Sentinel();
        ExpectHit(CastSphere(Ray({-3, 1, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c), c, 3.0f, {0, 1, 0}, {0, 1, 0}, kTol,
                  kTol);
        c = Sentinel();
        ExpectHit(CastSphere(Ray({2, 5, -2}, {0, 0, 1}), {0, 5, 0}, 2.0f, c), c, 2.0f, {2, 5, 0}, {1, 0, 0}, kTol,
                  kTol);
    }

    TEST(RaySphere, SphereBehindOrigin_Misses) {
        RayCollision c = Sentinel();
        EXPECT_FALSE(CastSphere(Ray({5, 0, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c, true));
        EXPECT_FALSE(CastSphere(Ray({5, 0, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c, false));
        EXPECT_TRUE(Untouched(c));
    }

    // ---- The tutorial's inside bugs -------------------------------------------------------------

    // From the centre the tutorial reported distance -r. Ours: no hit by default; with
    // hitFromInside distance 0 (never negative) at the origin, normal -direction.
    TEST(RaySphereTutorialBugs, FromCentre_NoNegativeDistance) {
        std::mt19937 rng(6101);
        for (int i = 0; i < 50; ++i) {
            const Ray ray({1, 2, 3}, RandomUnitVector(rng));
            RayCollision c = Sentinel();
            EXPECT_FALSE(CastSphere(ray, {1, 2, 3}, 2.0f, c));
            EXPECT_TRUE(Untouched(c));
            c = Sentinel();
            ExpectHit(CastSphere(ray, {1, 2, 3}, 2.0f, c, true), c, 0.0f, {1, 2, 3}, -ray.GetDirection(), 0.0f, 0.0f);
            EXPECT_FALSE(std::signbit(c.rayDistance)) << "distance must not be -0 or negative";
        }
    }

    // Inside with the centre behind the origin: the tutorial missed. Ours follows the same inside rule
    // as every other origin inside.
    TEST(RaySphereTutorialBugs, InsideWithCentreBehind_FollowsInsideRule) {
        const Ray ray({1.5f, 0, 0}, {1, 0, 0});  // inside radius 2, moving away from the centre
        RayCollision c = Sentinel();
        EXPECT_FALSE(CastSphere(ray, {0, 0, 0}, 2.0f, c));
        EXPECT_TRUE(Untouched(c));
        c = Sentinel();
        ExpectHit(CastSphere(ray, {0, 0, 0}, 2.0f, c, true), c, 0.0f, {1.5f, 0, 0}, {-1, 0, 0}, 0.0f, 0.0f);
        // Inside with the centre ahead: the same rule, not the far-side exit.
        c = Sentinel();
        const Ray towards({-1.5f, 0, 0}, {1, 0, 0});
        EXPECT_FALSE(CastSphere(towards, {0, 0, 0}, 2.0f, c));
        ExpectHit(CastSphere(towards, {0, 0, 0}, 2.0f, c, true), c, 0.0f, {-1.5f, 0, 0}, {-1, 0, 0}, 0.0f, 0.0f);
    }

    // On the surface is not inside: moving inward it hits at 0 with the outward normal; moving
    // outward it misses.
    TEST(RaySphere, StartsOnSurface_HitsAtZeroOnlyMovingInward) {
        for (const bool inside : {false, true}) {
            SCOPED_TRACE(inside);
            RayCollision c = Sentinel();
            ExpectHit(CastSphere(Ray({-2, 0, 0}, Vector3(1, 1, 0)), {0, 0, 0}, 2.0f, c, inside), c, 0.0f, {-2, 0, 0},
                      {-1, 0, 0}, kTol, kTol);
            c = Sentinel();
            EXPECT_FALSE(CastSphere(Ray({-2, 0, 0}, Vector3(-1, 1, 0)), {0, 0, 0}, 2.0f, c, inside));
            EXPECT_TRUE(Untouched(c));
        }
    }

    // ---- Closest hit in/out -----------------------------------------------------------------------

    TEST(RaySphereClosestHit, HitBeyondSeededDistance_IsMissAndUntouched) {
        const float justShort = std::nextafter(2.0f, 0.0f);  // the hit is at exactly 2
        RayCollision c = Sentinel(justShort);
        EXPECT_FALSE(CastSphere(Ray({-3, 0, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c));
        EXPECT_TRUE(Untouched(c, justShort));
        c = Sentinel(0.0f);
        EXPECT_FALSE(CastSphere(Ray({-3, 0, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c));
        EXPECT_TRUE(Untouched(c, 0.0f));
    }
    TEST(RaySphereClosestHit, HitExactlyAtSeededDistance_Counts) {
        RayCollision c = Sentinel(2.0f);
        ExpectHit(CastSphere(Ray({-3, 0, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c), c, 2.0f, {-1, 0, 0}, {-1, 0, 0}, 0.0f,
                  0.0f);
    }
    TEST(RaySphereClosestHit, InsideHitWithZeroLimit_Counts_NegativeLimit_DoesNot) {
        RayCollision c = Sentinel(0.0f);
        EXPECT_TRUE(CastSphere(Ray({0, 0, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c, true));
        c = Sentinel(-1.0f);
        EXPECT_FALSE(CastSphere(Ray({0, 0, 0}, {1, 0, 0}), {0, 0, 0}, 1.0f, c, true));
        EXPECT_TRUE(Untouched(c, -1.0f));
    }

    // ---- Against the quadratic in double --------------------------------------------------------

    // Random spheres and rays from outside aimed near them. The reference is the near root of
    // |o + t d - c|^2 = r^2 in double. Left out: rays passing within 1e-5 of tangent (relative), where
    // float and double may honestly disagree about hit or miss.
    TEST(RaySphere, RandomRays_AgreeWithDoubleQuadratic) {
        std::mt19937 rng(6102);
        NCL::Maths::FloatDistribution radiusDist(0.1f, 5.0f), pos(-10.0f, 10.0f);
        int hits = 0, misses = 0, skipped = 0;
        for (int i = 0; i < 4000; ++i) {
            const float radius = radiusDist(rng);
            const Vector3 centre(pos(rng), pos(rng), pos(rng));
            const Vector3 origin = centre + RandomUnitVector(rng) * (radius + 10.0f);
            const Vector3 target = centre + RandomInBox(rng, Vector3(1, 1, 1) * (1.3f * radius));
            const Ray ray(origin, target - origin);
            // The float direction is unit only to a few ULPs; the quadratic below assumes |d| = 1 exactly.
            const D3 o = D3(origin) - D3(centre), d = Normalised(D3(ray.GetDirection()));
            const double b = Dot(o, d), disc = b * b - (Dot(o, o) - double(radius) * radius);
            if (std::fabs(disc) < 1e-5 * radius * radius) {
                ++skipped;
                continue;
            }
            const bool refHit = disc > 0 && b < 0;
            RayCollision c = Sentinel();
            const bool hit = CastSphere(ray, centre, radius, c);
            ASSERT_EQ(hit, refHit) << i;
            if (!hit) {
                EXPECT_TRUE(Untouched(c)) << i;
                ++misses;
                continue;
            }
            ++hits;
            const double tRef = -b - std::sqrt(disc);
            const double cosine = std::sqrt(disc) / radius;  // of the angle between ray and normal
            // The surface allowance (1e-4 of the radius) seen along the ray at that angle.
            EXPECT_NEAR(c.rayDistance, tRef, 1e-4 * radius / cosine) << i;
            const RefShape shape(SphereDesc(radius), MakeTransform(centre));
            EXPECT_LT(std::fabs(shape.SignedDistance(D3(c.collidedAt))), 1e-4 * radius) << i;
            EXPECT_NEAR(c.normal.Length(), 1.0f, 1e-5f) << i;
            EXPECT_LT(Vector3::Dot(c.normal, ray.GetDirection()), 0.0f) << i;
            // The gradient at the engine's own point; its float error over a radius >= 0.1.
            EXPECT_TRUE(Near(c.normal, shape.Gradient(D3(c.collidedAt)).ToFloat(), 1e-4f)) << i;
        }
        EXPECT_GT(hits, 1500);
        EXPECT_GT(misses, 500);
        EXPECT_LT(skipped, 40);
    }

    // Volume sizes are world units: the transform's scale changes nothing.
    TEST(RaySphere, TransformScale_IsIgnored) {
        Transform t = MakeTransform({0, 0, 0});
        t.SetScale({5, 5, 5});
        const SphereVolume vol(1.0f);
        RayCollision c = Sentinel();
        ExpectHit(CD::RaySphereIntersection(Ray({-3, 0, 0}, {1, 0, 0}), t, vol, c), c, 2.0f, {-1, 0, 0}, {-1, 0, 0},
                  kTol, kTol);
    }
}  // namespace RaySphereTestsHelpers
