// Rays against capsules: RayCapsuleIntersection.
//   O ---->  (====)      every point within r of the segment (0, -h, 0)..(0, h, 0) in local space,
//                         h = halfHeight - r, turned by the object's orientation
// Hand-worked hits on the cylinder, the caps and the tips, tangent rays, the inside rule, then
// random rotated capsules against a double-precision sphere-tracing march of the signed distance.
#include "ShapeTestUtils.h"
#include "Sampler.h"

namespace RayCapsuleTestsHelpers {
    using namespace ShapeTestUtils;

    // Coordinates below 16 near the origin: 1e-5 is about ten float ULPs there.
    constexpr float kTol = 1e-5f;

    bool CastCapsule(const Ray& r, const Transform& t, float halfHeight, float radius, RayCollision& c,
                     bool inside = false) {
        const CapsuleVolume vol(halfHeight, radius);
        return CD::RayCapsuleIntersection(r, t, vol, c, inside);
    }

    // Upright capsule at (1, 2, 3), half height 2, radius 0.5: the segment runs y = 0.5 .. 3.5 and
    // the tips are at y = 0 and y = 4.
    const Vector3 kCentre(1, 2, 3);
    Transform Upright() { return MakeTransform(kCentre); }

    TEST(RayCapsule, HitsCylinderSide) {
        RayCollision c = Sentinel();
        ExpectHit(CastCapsule(Ray({-4, 2, 3}, {1, 0, 0}), Upright(), 2, 0.5f, c), c, 4.5f, {0.5f, 2, 3}, {-1, 0, 0},
                  kTol, kTol);
        c = Sentinel();
        // Level with the top of the segment, still the cylinder (or the cap: both agree there).
        ExpectHit(CastCapsule(Ray({1, 3.5f, 9}, {0, 0, -1}), Upright(), 2, 0.5f, c), c, 5.5f, {1, 3.5f, 3.5f},
                  {0, 0, 1}, kTol, kTol);
        EXPECT_EQ(c.node, &sentinelTarget) << "shape tests never write node";
    }

    TEST(RayCapsule, HitsTipsAlongAxis) {
        RayCollision c = Sentinel();
        ExpectHit(CastCapsule(Ray({1, 10, 3}, {0, -1, 0}), Upright(), 2, 0.5f, c), c, 6.0f, {1, 4, 3}, {0, 1, 0}, kTol,
                  kTol);
        c = Sentinel();
        ExpectHit(CastCapsule(Ray({1, -5, 3}, {0, 1, 0}), Upright(), 2, 0.5f, c), c, 5.0f, {1, 0, 3}, {0, -1, 0}, kTol,
                  kTol);
    }

    // Parallel to the axis 0.3 from it: the cap is hit at height 3.5 + sqrt(0.25 - 0.09) = 3.9, where
    // the normal is (0.3, 0.4, 0) / 0.5.
    TEST(RayCapsule, HitsCapOffAxis_NormalFromCapCentre) {
        RayCollision c = Sentinel();
        ExpectHit(CastCapsule(Ray({1.3f, 10, 3}, {0, -1, 0}), Upright(), 2, 0.5f, c), c, 6.1f, {1.3f, 3.9f, 3},
                  {0.6f, 0.8f, 0}, kTol, kTol);
    }

    TEST(RayCapsule, PassesBeside_Misses) {
        RayCollision c = Sentinel();
        EXPECT_FALSE(CastCapsule(Ray({-4, 2, 3.5001f}, {1, 0, 0}), Upright(), 2, 0.5f, c));
        EXPECT_FALSE(CastCapsule(Ray({-4, 4.0001f, 3}, {1, 0, 0}), Upright(), 2, 0.5f, c));   // over the tip
        EXPECT_FALSE(CastCapsule(Ray({1, 10, 3.5001f}, {0, -1, 0}), Upright(), 2, 0.5f, c));  // beside, along axis
        EXPECT_TRUE(Untouched(c));
    }

    // Tangent rays count: touching the side and touching the top tip.
    TEST(RayCapsule, TangentRays_Graze) {
        RayCollision c = Sentinel();
        ExpectHit(CastCapsule(Ray({-4, 2, 3.5f}, {1, 0, 0}), Upright(), 2, 0.5f, c), c, 5.0f, {1, 2, 3.5f}, {0, 0, 1},
                  kTol, kTol);
        c = Sentinel();
        ExpectHit(CastCapsule(Ray({-4, 4, 3}, {1, 0, 0}), Upright(), 2, 0.5f, c), c, 5.0f, {1, 4, 3}, {0, 1, 0}, kTol,
                  kTol);
        c = Sentinel();
        // The line x = 1.5 lies on the cylinder's side; from below it first touches at y = 0.5, where
        // the bottom cap meets the cylinder.
        ExpectHit(CastCapsule(Ray({1.5f, -5, 3}, {0, 1, 0}), Upright(), 2, 0.5f, c), c, 5.5f, {1.5f, 0.5f, 3},
                  {1, 0, 0}, kTol, kTol);
    }

    // Turned 90 degrees about Z, the capsule's axis lies along world X.
    TEST(RayCapsule, QuarterTurnAboutZ_AxisAlongX) {
        const Transform t = MakeTransform({0, 0, 0}, Quaternion::AxisAngleToQuaternion({0, 0, 1}, 90.0f));
        RayCollision c = Sentinel();
        ExpectHit(CastCapsule(Ray({-10, 0, 0}, {1, 0, 0}), t, 2, 0.5f, c), c, 8.0f, {-2, 0, 0}, {-1, 0, 0}, kTol, kTol);
        c = Sentinel();
        ExpectHit(CastCapsule(Ray({1.2f, 5, 0}, {0, -1, 0}), t, 2, 0.5f, c), c, 4.5f, {1.2f, 0.5f, 0}, {0, 1, 0}, kTol,
                  kTol);
        c = Sentinel();
        EXPECT_FALSE(CastCapsule(Ray({0, -10, 1.9f}, {0, 1, 0}), t, 2, 0.5f, c));  // would hit it upright
        EXPECT_TRUE(Untouched(c));
    }

    TEST(RayCapsule, TransformScale_IsIgnored) {
        Transform t = Upright();
        t.SetScale({4, 0.25f, 4});
        RayCollision c = Sentinel();
        ExpectHit(CastCapsule(Ray({1, 10, 3}, {0, -1, 0}), t, 2, 0.5f, c), c, 6.0f, {1, 4, 3}, {0, 1, 0}, kTol, kTol);
    }

    TEST(RayCapsule, StartsInside_NotHitByDefault_HitAtZeroWithHitFromInside) {
        // In the cylinder part, in the top cap, in the bottom cap, on the axis at the centre.
        const Vector3 origins[] = {{1.2f, 2, 3}, {1, 3.9f, 3.1f}, {0.8f, 0.2f, 3}, {1, 2, 3}};
        std::mt19937 rng(5101);
        for (const Vector3& origin : origins) {
            for (int i = 0; i < 20; ++i) {
                const Ray ray(origin, RandomUnitVector(rng));
                SCOPED_TRACE(Str(origin) + " towards " + Str(ray.GetDirection()));
                RayCollision c = Sentinel();
                EXPECT_FALSE(CastCapsule(ray, Upright(), 2, 0.5f, c, false));
                EXPECT_TRUE(Untouched(c));
                c = Sentinel();
                ExpectHit(CastCapsule(ray, Upright(), 2, 0.5f, c, true), c, 0.0f, origin, -ray.GetDirection(), kTol,
                          1e-6f);
            }
        }
    }

    // On the surface is not inside: moving inward it hits at 0 with the outward normal.
    TEST(RayCapsule, StartsOnSurface_HitsAtZeroOnlyMovingInward) {
        RayCollision c = Sentinel();
        ExpectHit(CastCapsule(Ray({0.5f, 2, 3}, Vector3(1, 0.5f, 0)), Upright(), 2, 0.5f, c), c, 0.0f, {0.5f, 2, 3},
                  {-1, 0, 0}, kTol, kTol);
        c = Sentinel();
        EXPECT_FALSE(CastCapsule(Ray({0.5f, 2, 3}, {-1, 0, 0}), Upright(), 2, 0.5f, c, true));
        EXPECT_TRUE(Untouched(c));
    }

    TEST(RayCapsule, CapsuleBehindOrigin_Misses) {
        RayCollision c = Sentinel();
        EXPECT_FALSE(CastCapsule(Ray({1, 6, 3}, {0, 1, 0}), Upright(), 2, 0.5f, c, true));
        EXPECT_FALSE(CastCapsule(Ray({4, 2, 3}, Vector3(1, 0.2f, 0)), Upright(), 2, 0.5f, c, true));
        EXPECT_TRUE(Untouched(c));
    }

    TEST(RayCapsule, ClosestHit_LimitJustShortMisses_ExactlyAtLimitHits) {
        RayCollision c = Sentinel(std::nextafter(4.5f, 0.0f));
        EXPECT_FALSE(CastCapsule(Ray({-4, 2, 3}, {1, 0, 0}), Upright(), 2, 0.5f, c));
        EXPECT_TRUE(Untouched(c, std::nextafter(4.5f, 0.0f)));
        c = Sentinel(4.5f);
        ExpectHit(CastCapsule(Ray({-4, 2, 3}, {1, 0, 0}), Upright(), 2, 0.5f, c), c, 4.5f, {0.5f, 2, 3}, {-1, 0, 0},
                  kTol, kTol);
    }

    // A capsule whose half height equals its radius is a sphere.
    TEST(RayCapsule, HalfHeightEqualsRadius_BehavesAsSphere) {
        std::mt19937 rng(5102);
        const Transform t = MakeTransform({1, 2, 3}, RandomOrientation(rng));
        const SphereVolume sphere(1.5f);
        for (int i = 0; i < 500; ++i) {
            const Vector3 origin = Vector3(1, 2, 3) + RandomUnitVector(rng) * 6.0f;
            const Ray ray(origin, Vector3(1, 2, 3) + RandomInBox(rng, {2, 2, 2}) - origin);
            RayCollision cap = Sentinel(), sph = Sentinel();
            const bool capHit = CastCapsule(ray, t, 1.5f, 1.5f, cap);
            const bool sphHit = CD::RaySphereIntersection(ray, t, sphere, sph);
            ASSERT_EQ(capHit, sphHit) << i;
            if (capHit) {
                // Rounding e across the surface moves the hit along the ray by e / cos(incidence).
                const float slack = 1.0f / std::max(-Vector3::Dot(sph.normal, ray.GetDirection()), 0.01f);
                EXPECT_NEAR(cap.rayDistance, sph.rayDistance, 1e-5f * slack) << i;
                EXPECT_TRUE(Near(cap.collidedAt, sph.collidedAt, 1e-5f * slack)) << i;
                EXPECT_TRUE(Near(cap.normal, sph.normal, 1e-4f)) << i;
            }
        }
    }

    // Random rotated capsules against rays from outside aimed near them, checked against a double
    // sphere-tracing march of the capsule's exact signed distance: hit or miss; the distance; the
    // point on the surface (|signed distance| < 1e-4 of the capsule's half height); the normal unit,
    // facing the ray and equal to the gradient (point minus nearest segment point, normalised). Left
    // out: misses passing within 1e-4 of the surface and hits within 1 degree of tangent, where float
    // and double may honestly disagree.
    TEST(RayCapsule, RandomRotatedCapsules_AgreeWithDoubleMarch) {
        std::mt19937 rng(5103);
        NCL::Maths::FloatDistribution radiusDist(0.25f, 2.0f), extra(0.0f, 5.0f), pos(-10.0f, 10.0f);
        int hits = 0, misses = 0, skipped = 0;
        for (int i = 0; i < 3000; ++i) {
            const float radius = radiusDist(rng);
            const float halfHeight = radius + extra(rng);
            const Transform t = MakeTransform(Vector3(pos(rng), pos(rng), pos(rng)), RandomOrientation(rng));
            const RefShape shape(CapsuleDesc(halfHeight, radius), t);
            const Vector3 origin = (shape.frame.centre + D3(RandomUnitVector(rng)) * 16.0).ToFloat();
            const Vector3 target =
                shape.frame.ToWorld(D3(RandomInBox(rng, Vector3(radius, halfHeight, radius) * 1.3f))).ToFloat();
            const Ray ray(origin, target - origin);
            const D3 dir = Normalised(D3(ray.GetDirection()));
            const MarchResult ref = March(shape, D3(origin), dir, 60.0);
            ASSERT_TRUE(ref.converged) << i;
            if (!ref.hit && ref.minDistance < 1e-4) {
                ++skipped;
                continue;
            }
            const double cosine = ref.hit ? std::fabs(Dot(shape.Gradient(D3(origin) + dir * ref.t), dir)) : 1.0;
            if (cosine < 0.0175) {
                ++skipped;
                continue;
            }
            RayCollision c = Sentinel();
            const bool hit = CastCapsule(ray, t, halfHeight, radius, c);
            ASSERT_EQ(hit, ref.hit) << "ray " << i << " march t " << ref.t << " closest " << ref.minDistance;
            if (!hit) {
                EXPECT_TRUE(Untouched(c)) << i;
                ++misses;
                continue;
            }
            ++hits;
            // The surface allowance (1e-4 of the size) seen along a ray that meets the surface at an
            // angle whose cosine is `cosine`.
            EXPECT_NEAR(c.rayDistance, ref.t, 1e-4 * shape.Size() / cosine) << i;
            EXPECT_LT(std::fabs(shape.SignedDistance(D3(c.collidedAt))), 1e-4 * shape.Size()) << i;
            EXPECT_NEAR(c.normal.Length(), 1.0f, 1e-5f) << i;
            EXPECT_LT(Vector3::Dot(c.normal, ray.GetDirection()), 0.0f) << i;
            // The gradient at the engine's own point; 1e-4 allows its float error over a radius >= 0.25.
            EXPECT_TRUE(Near(c.normal, shape.Gradient(D3(c.collidedAt)).ToFloat(), 1e-4f)) << i;
        }
        EXPECT_GT(hits, 1000);
        EXPECT_GT(misses, 500);
        EXPECT_LT(skipped, 60);
    }

    // The same capsules with rays starting inside them.
    TEST(RayCapsule, RandomRotatedCapsules_StartsInside_FollowsInsideRule) {
        std::mt19937 rng(5104);
        NCL::Maths::FloatDistribution radiusDist(0.25f, 2.0f), extra(0.0f, 5.0f), pos(-10.0f, 10.0f);
        int tested = 0;
        for (int i = 0; i < 1000; ++i) {
            const float radius = radiusDist(rng);
            const float halfHeight = radius + extra(rng);
            const Transform t = MakeTransform(Vector3(pos(rng), pos(rng), pos(rng)), RandomOrientation(rng));
            const RefShape shape(CapsuleDesc(halfHeight, radius), t);
            const Vector3 origin =
                shape.frame.ToWorld(D3(RandomInBox(rng, Vector3(radius, halfHeight, radius)))).ToFloat();
            if (shape.SignedDistance(D3(origin)) > -1e-4 * radius) continue;  // outside, or too close to tell
            ++tested;
            const Ray ray(origin, RandomUnitVector(rng));
            SCOPED_TRACE(i);
            RayCollision c = Sentinel();
            EXPECT_FALSE(CastCapsule(ray, t, halfHeight, radius, c, false));
            EXPECT_TRUE(Untouched(c));
            c = Sentinel();
            ExpectHit(CastCapsule(ray, t, halfHeight, radius, c, true), c, 0.0f, origin, -ray.GetDirection(), kTol,
                      1e-6f);
        }
        EXPECT_GT(tested, 300);
    }
}  // namespace RayCapsuleTestsHelpers
