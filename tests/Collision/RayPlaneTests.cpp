// Rays against planes: RayPlaneIntersection.
//   O ---->  |  n        the two-sided plane Dot(n, p) + d = 0, hit where the ray crosses it
// The tutorial's listing never set rayDistance and accepted planes behind the ray.
#include "ShapeTestUtils.h"

namespace RayPlaneTestsHelpers {
    using namespace ShapeTestUtils;

    // Distances below 16: 1e-5 is about ten float ULPs there.
    constexpr float kTol = 1e-5f;

    TEST(RayPlane, HitsInFront_SetsDistancePointAndNormal) {
        const Plane floor({0, 1, 0}, 0.0f);  // y = 0
        RayCollision c = Sentinel();
        ExpectHit(CD::RayPlaneIntersection(Ray({1, 5, 2}, {0, -1, 0}), floor, c), c, 5.0f, {1, 0, 2}, {0, 1, 0}, kTol,
                  kTol);
        EXPECT_EQ(c.node, &sentinelTarget) << "plane tests never write node";
    }

    // Oblique: the plane x = 2 (normal +X, d = -2) met at 60 degrees from its normal: t = 3 / cos 60.
    TEST(RayPlane, ObliqueRay_DistanceAlongRay) {
        const Plane wall({1, 0, 0}, -2.0f);
        const Vector3 dir(0.5f, std::sqrt(0.75f), 0);
        RayCollision c = Sentinel();
        ExpectHit(CD::RayPlaneIntersection(Ray({-1, 0, 0}, dir), wall, c), c, 6.0f, {2, 6 * std::sqrt(0.75f), 0},
                  {-1, 0, 0}, kTol, kTol);
    }

    // The tutorial hit planes behind the ray (negative t). Nothing behind the origin is ever hit.
    TEST(RayPlaneTutorialBugs, PlaneBehindRay_Misses) {
        const Plane floor({0, 1, 0}, 0.0f);
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayPlaneIntersection(Ray({0, 5, 0}, {0, 1, 0}), floor, c));
        EXPECT_FALSE(CD::RayPlaneIntersection(Ray({0, -5, 0}, Vector3(1, -1, 0)), floor, c));
        EXPECT_TRUE(Untouched(c));
    }

    // The tutorial never wrote rayDistance. It must be the distance along the ray, and it must act
    // as the limit for the next test.
    TEST(RayPlaneTutorialBugs, SetsRayDistance_AndRespectsIt) {
        const Plane nearPlane({0, 0, 1}, -1.0f);  // z = 1
        const Plane farPlane({0, 0, 1}, -4.0f);   // z = 4
        const Ray ray({0, 0, -2}, {0, 0, 1});
        RayCollision c = Sentinel();
        ASSERT_TRUE(CD::RayPlaneIntersection(ray, farPlane, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 6.0f);
        ASSERT_TRUE(CD::RayPlaneIntersection(ray, nearPlane, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 3.0f);
        const RayCollision nearest = c;
        EXPECT_FALSE(CD::RayPlaneIntersection(ray, farPlane, c));
        EXPECT_EQ(c.rayDistance, nearest.rayDistance);
        EXPECT_EQ(c.collidedAt, nearest.collidedAt);
    }

    TEST(RayPlaneTutorialBugs, ParallelRay_Misses) {
        const Plane floor({0, 1, 0}, 0.0f);
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayPlaneIntersection(Ray({0, 1, 0}, {1, 0, 0}), floor, c));  // above it
        EXPECT_FALSE(CD::RayPlaneIntersection(Ray({0, 0, 0}, {1, 0, 1}), floor, c));  // lying in it
        EXPECT_TRUE(Untouched(c));
    }

    // A plane is two-sided: hit from either side, the normal returned faces the ray's origin.
    TEST(RayPlane, NormalFacesTheRay_FromBothSides) {
        const Plane p(Vector3(1, 1, 0), 0.0f);  // normalised to (s, s, 0)
        const float s = std::sqrt(0.5f);
        RayCollision c = Sentinel();
        ASSERT_TRUE(CD::RayPlaneIntersection(Ray({3, 3, 0}, {-1, -1, 0}), p, c));
        EXPECT_TRUE(Near(c.normal, {s, s, 0}, 1e-6f));
        EXPECT_NEAR(c.rayDistance, 3.0f * std::sqrt(2.0f), kTol);
        c = Sentinel();
        ASSERT_TRUE(CD::RayPlaneIntersection(Ray({-3, -3, 0}, {1, 1, 0}), p, c));
        EXPECT_TRUE(Near(c.normal, {-s, -s, 0}, 1e-6f));
        EXPECT_LT(Vector3::Dot(c.normal, Vector3(1, 1, 0)), 0.0f);
    }

    // A non-unit normal is normalised by Plane, so distances stay world units.
    TEST(RayPlane, UnnormalisedPlane_DistanceInWorldUnits) {
        const Plane p({0, 4, 0}, -8.0f);  // y = 2
        RayCollision c = Sentinel();
        ExpectHit(CD::RayPlaneIntersection(Ray({0, 7, 0}, {0, -1, 0}), p, c), c, 5.0f, {0, 2, 0}, {0, 1, 0}, kTol,
                  kTol);
    }

    TEST(RayPlaneClosestHit, LimitJustShortMisses_ExactlyAtLimitHits) {
        const Plane floor({0, 1, 0}, 0.0f);
        const float justShort = std::nextafter(5.0f, 0.0f);
        RayCollision c = Sentinel(justShort);
        EXPECT_FALSE(CD::RayPlaneIntersection(Ray({0, 5, 0}, {0, -1, 0}), floor, c));
        EXPECT_TRUE(Untouched(c, justShort));
        c = Sentinel(5.0f);
        ExpectHit(CD::RayPlaneIntersection(Ray({0, 5, 0}, {0, -1, 0}), floor, c), c, 5.0f, {0, 0, 0}, {0, 1, 0}, 0.0f,
                  0.0f);
    }

    // Starting on the plane and leaving it: the crossing is at distance 0.
    TEST(RayPlane, OriginOnPlane_HitsAtZero) {
        const Plane floor({0, 1, 0}, 0.0f);
        RayCollision c = Sentinel();
        ASSERT_TRUE(CD::RayPlaneIntersection(Ray({3, 0, 1}, Vector3(0, 1, 1)), floor, c));
        EXPECT_EQ(c.rayDistance, 0.0f);
        EXPECT_TRUE(Near(c.collidedAt, {3, 0, 1}, 0.0f));
    }

    // An invalid plane (zero normal) is never hit.
    TEST(RayPlane, InvalidPlane_Misses) {
        const Plane bad({0, 0, 0}, 1.0f);
        ASSERT_FALSE(bad.IsValid());
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayPlaneIntersection(Ray({0, 5, 0}, {0, -1, 0}), bad, c));
        EXPECT_TRUE(Untouched(c));
    }
}  // namespace RayPlaneTestsHelpers
