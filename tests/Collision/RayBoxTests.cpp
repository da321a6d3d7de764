// Rays against axis-aligned boxes: RayBoxIntersection (the primitive) and RayAABBIntersection.
//   O ---->  [ box ]        a box centred at c with half sizes h, rays mostly along the axes
// First Box2D v3's fourteen AABB cases (test/test_collision.c, AABBRayCastTest), moved to 3D;
// then the tutorial's box bugs and the closest-hit in/out rules.
#include "ShapeTestUtils.h"
#include "Sampler.h"

namespace RayBoxTestsHelpers {
    using namespace ShapeTestUtils;

    // Box2D compares fractions to FLT_EPSILON; our distances are up to 6 world units, where a few
    // float ULPs are about 1e-6.
    constexpr float kTol = 1e-6f;

    struct BoxCast {
        bool hit = false;
        RayCollision c;
    };

    // Casts through both the primitive and the AABB volume, checks they agree, returns the AABB's.
    BoxCast CastBoth(const Ray& r, const Vector3& centre, const Vector3& half, float maxDistance, bool hitFromInside) {
        RayCollision primitive = Sentinel(maxDistance);
        const bool primitiveHit = CD::RayBoxIntersection(r, centre, half, primitive, hitFromInside);

        BoxCast out;
        out.c = Sentinel(maxDistance);
        const AABBVolume vol(half);
        out.hit = CD::RayAABBIntersection(r, MakeTransform(centre), vol, out.c, hitFromInside);

        EXPECT_EQ(primitiveHit, out.hit) << "RayBoxIntersection and RayAABBIntersection disagree";
        if (primitiveHit && out.hit) {
            EXPECT_FLOAT_EQ(primitive.rayDistance, out.c.rayDistance);
            EXPECT_TRUE(Near(primitive.collidedAt, out.c.collidedAt, kTol));
            EXPECT_TRUE(Near(primitive.normal, out.c.normal, kTol));
        }
        if (!out.hit) {
            EXPECT_TRUE(Untouched(out.c, maxDistance));
        }
        if (!primitiveHit) {
            EXPECT_TRUE(Untouched(primitive, maxDistance));
        }
        if (out.hit) {
            EXPECT_EQ(out.c.node, &sentinelTarget) << "shape tests never write node";
        }
        return out;
    }

    // Box2D's segment p1 -> p2 becomes the ray from p1 towards p2 with rayDistance = |p2 - p1|, so
    // Box2D's fraction f is our distance f |p2 - p1|.
    BoxCast Segment(const Vector3& p1, const Vector3& p2, const Vector3& centre = {}, const Vector3& half = {1, 1, 1},
                    bool hitFromInside = false) {
        return CastBoth(Ray(p1, p2 - p1), centre, half, (p2 - p1).Length(), hitFromInside);
    }

    // The 2D cases are run in the XY plane (z = 0, z direction 0) and again with the axes cycled
    // (x, y, z) -> (y, z, x) -> (z, x, y), so that each case also covers the z slab.
    Vector3 Cycle(const Vector3& v, int k) {
        Vector3 out = v;
        for (int i = 0; i < k; ++i) out = Vector3(out.z, out.x, out.y);
        return out;
    }
    Vector3 P(float x, float y, int k) { return Cycle(Vector3(x, y, 0), k); }

    void ExpectBoxHit(const BoxCast& b, float distance, const Vector3& point, const Vector3& normal) {
        ExpectHit(b.hit, b.c, distance, point, normal, kTol, kTol);
    }

    // ---- Box2D's fourteen cases; the box is [-1, 1]^3 unless a case says otherwise ----------------

    TEST(RayBoxBox2D, Case01_HitsFromLeft) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            ExpectBoxHit(Segment(P(-3, 0, k), P(3, 0, k)), 2.0f, P(-1, 0, k), P(-1, 0, k));  // fraction 1/3 of 6
        }
    }
    TEST(RayBoxBox2D, Case02_HitsFromRight) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            ExpectBoxHit(Segment(P(3, 0, k), P(-3, 0, k)), 2.0f, P(1, 0, k), P(1, 0, k));
        }
    }
    TEST(RayBoxBox2D, Case03_HitsFromBottom) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            ExpectBoxHit(Segment(P(0, -3, k), P(0, 3, k)), 2.0f, P(0, -1, k), P(0, -1, k));
        }
    }
    TEST(RayBoxBox2D, Case04_HitsFromTop) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            ExpectBoxHit(Segment(P(0, 3, k), P(0, -3, k)), 2.0f, P(0, 1, k), P(0, 1, k));
        }
    }
    TEST(RayBoxBox2D, Case05_ParallelToXOutside_Misses) {
        for (int k = 0; k < 3; ++k) EXPECT_FALSE(Segment(P(-3, 2, k), P(3, 2, k)).hit) << k;
    }
    TEST(RayBoxBox2D, Case06_ParallelToYOutside_Misses) {
        for (int k = 0; k < 3; ++k) EXPECT_FALSE(Segment(P(2, -3, k), P(2, 3, k)).hit) << k;
    }
    // Box2D reports no hit for a segment starting inside. Our default agrees; with hitFromInside our
    // contract reports distance 0 at the origin with normal -direction (Jolt's solid convention).
    TEST(RayBoxBox2D, Case07_StartsInside_NotHitByDefault_HitAtZeroWhenAsked) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            EXPECT_FALSE(Segment(P(0, 0, k), P(2, 0, k)).hit);
            ExpectBoxHit(Segment(P(0, 0, k), P(2, 0, k), {}, {1, 1, 1}, true), 0.0f, P(0, 0, k), P(-1, 0, k));
        }
    }
    // The corner (-1, -1): the entry planes x = -1 and y = -1 tie, so either face normal is right.
    TEST(RayBoxBox2D, Case08_HitsCornerDiagonally) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            const BoxCast b = Segment(P(-2, -2, k), P(2, 2, k));
            ASSERT_TRUE(b.hit);
            EXPECT_NEAR(b.c.rayDistance, std::sqrt(2.0f), kTol);  // fraction 1/4 of sqrt(32)
            EXPECT_TRUE(Near(b.c.collidedAt, P(-1, -1, k), kTol));
            EXPECT_TRUE(Near(b.c.normal, P(-1, 0, k), kTol) || Near(b.c.normal, P(0, -1, k), kTol)) << Str(b.c.normal);
        }
    }
    TEST(RayBoxBox2D, Case09_ParallelToEdgeOutside_Misses) {
        for (int k = 0; k < 3; ++k) EXPECT_FALSE(Segment(P(-2, 1.5f, k), P(2, 1.5f, k)).hit) << k;
    }
    // A ray lying in the plane of the top face grazes it: hit where it meets the side face.
    TEST(RayBoxBox2D, Case10_ParallelOnBoundary_Grazes) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            ExpectBoxHit(Segment(P(-2, 1, k), P(2, 1, k)), 1.0f, P(-1, 1, k), P(-1, 0, k));  // fraction 1/4 of 4
        }
    }
    TEST(RayBoxBox2D, Case11_ShortRayNotReaching_Misses) {
        for (int k = 0; k < 3; ++k) EXPECT_FALSE(Segment(P(-3, 0, k), P(-2.5f, 0, k)).hit) << k;
    }
    // Box2D's zero-length segment has no direction; our Ray with a zero direction is invalid and
    // hits nothing. Our own zero-length ray is a direction with rayDistance 0: from inside it is the
    // inside rule (no hit by default, distance 0 when asked).
    TEST(RayBoxBox2D, Case12_ZeroLength_Misses_OursFollowsInsideRule) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            const Ray noDirection(P(0, 0, k), Vector3(0, 0, 0));
            EXPECT_FALSE(noDirection.IsValid());
            EXPECT_FALSE(CastBoth(noDirection, {}, {1, 1, 1}, 0.0f, false).hit);
            EXPECT_FALSE(CastBoth(noDirection, {}, {1, 1, 1}, 0.0f, true).hit);

            const Ray zeroLength(P(0, 0, k), P(1, 0, k));
            EXPECT_FALSE(CastBoth(zeroLength, {}, {1, 1, 1}, 0.0f, false).hit);
            ExpectBoxHit(CastBoth(zeroLength, {}, {1, 1, 1}, 0.0f, true), 0.0f, P(0, 0, k), P(-1, 0, k));
        }
    }
    // The segment ends exactly on the face: a hit at exactly the limit counts.
    TEST(RayBoxBox2D, Case13_HitExactlyAtEndOfRay_Counts) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            ExpectBoxHit(Segment(P(-2, 0, k), P(-1, 0, k)), 1.0f, P(-1, 0, k), P(-1, 0, k));
        }
    }
    // The box [2, 4] x [3, 5] (x [-1, 1] in z).
    TEST(RayBoxBox2D, Case14_BoxAwayFromOrigin) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE(k);
            ExpectBoxHit(Segment(P(0, 4, k), P(6, 4, k), P(3, 4, k)), 2.0f, P(2, 4, k), P(-1, 0, k));
        }
    }

    // ---- Faces, frames and sizes ----------------------------------------------------------------

    // Non-cubic box away from the origin, hit square-on through the centre of each of its six faces.
    TEST(RayBox, EachFaceFromOutside_HitsWithOutwardNormal) {
        const Vector3 centre(1.5f, -2.0f, 0.5f), half(0.5f, 1.0f, 2.0f);
        for (int axis = 0; axis < 3; ++axis) {
            for (const float side : {-1.0f, 1.0f}) {
                Vector3 n;
                n[axis] = side;
                SCOPED_TRACE(Str(n));
                const Vector3 facePoint = centre + n * half[axis];
                const BoxCast b = CastBoth(Ray(facePoint + n * 3.0f, -n), centre, half, kFloatMax, false);
                ExpectBoxHit(b, 3.0f, facePoint, n);
            }
        }
    }

    // An AABB never rotates: the transform's orientation is ignored, and so is its scale.
    TEST(RayBox, AABB_IgnoresOrientationAndScale) {
        const AABBVolume vol({1, 2, 3});
        Transform t = MakeTransform({0, 0, 0}, Quaternion::AxisAngleToQuaternion({0, 1, 1}, 45.0f));
        t.SetScale({10, 10, 10});
        RayCollision c = Sentinel();
        ExpectHit(CD::RayAABBIntersection(Ray({-5, 0.5f, 2.5f}, {1, 0, 0}), t, vol, c), c, 4.0f, {-1, 0.5f, 2.5f},
                  {-1, 0, 0}, kTol, kTol);
        c = Sentinel();
        EXPECT_FALSE(CD::RayAABBIntersection(Ray({-5, 2.5f, 0}, {1, 0, 0}), t, vol, c));  // above y = 2
    }

    // A box of zero thickness in z is a plate: still hit square-on, and grazed edge-on.
    TEST(RayBox, ZeroThicknessBox_HitAsPlate) {
        const BoxCast b = CastBoth(Ray({0.25f, 0.5f, 4}, {0, 0, -1}), {}, {1, 1, 0}, kFloatMax, false);
        ExpectBoxHit(b, 4.0f, {0.25f, 0.5f, 0}, {0, 0, 1});
        const BoxCast edgeOn = CastBoth(Ray({-4, 0.5f, 0}, {1, 0, 0}), {}, {1, 1, 0}, kFloatMax, false);
        ExpectBoxHit(edgeOn, 3.0f, {-1, 0.5f, 0}, {-1, 0, 0});
    }

    TEST(RayBox, BoxBehindOrigin_Misses) {
        EXPECT_FALSE(CastBoth(Ray({3, 0, 0}, {1, 0, 0}), {}, {1, 1, 1}, kFloatMax, false).hit);
        EXPECT_FALSE(CastBoth(Ray({3, 0, 0}, {1, 0, 0}), {}, {1, 1, 1}, kFloatMax, true).hit);
        EXPECT_FALSE(CastBoth(Ray({3, 3, 3}, Vector3(1, 1, 1)), {}, {1, 1, 1}, kFloatMax, true).hit);
    }

    // ---- The tutorial's box bugs ----------------------------------------------------------------

    // The tutorial accepted entry points up to 0.0001 outside the box. A ray passing 0.00005 outside
    // a face must miss; one 0.00005 inside must hit.
    TEST(RayBoxTutorialBugs, PassesJustOutsideFace_Misses) {
        for (int axis = 0; axis < 3; ++axis) {
            for (const float side : {-1.0f, 1.0f}) {
                SCOPED_TRACE(::testing::Message() << "axis " << axis << " side " << side);
                const int along = (axis + 1) % 3;
                Vector3 origin, dir;
                origin[axis] = side * 1.00005f;
                origin[along] = -5.0f;
                dir[along] = 1.0f;
                EXPECT_FALSE(CastBoth(Ray(origin, dir), {}, {1, 1, 1}, kFloatMax, false).hit);
                EXPECT_FALSE(CastBoth(Ray(origin, dir), {}, {1, 1, 1}, kFloatMax, true).hit);

                origin[axis] = side * 0.99995f;
                Vector3 entry = origin;
                entry[along] = -1.0f;
                Vector3 n;
                n[along] = -1.0f;
                ExpectBoxHit(CastBoth(Ray(origin, dir), {}, {1, 1, 1}, kFloatMax, false), 4.0f, entry, n);
            }
        }
    }

    // An oblique ray that leaves the y slab just before it reaches the x = -1 face: its "entry"
    // on that face is 0.00005 above the box, which the tutorial's epsilon accepted.
    TEST(RayBoxTutorialBugs, ObliqueRayMissingEdgeByTinyMargin_Misses) {
        // y = 1.00005 at x = -1 and rising with slope 0.001: the ray is above the box from x = -1.05.
        const Vector3 dir = Vector3(1, 0.001f, 0).Normalised();
        const Vector3 origin(-5, 1.00005f - 4 * 0.001f, 0);
        EXPECT_FALSE(CastBoth(Ray(origin, dir), {}, {1, 1, 1}, kFloatMax, false).hit);
        // The mirror image, grazing under the bottom face, also misses.
        const Vector3 dirDown = Vector3(1, -0.001f, 0).Normalised();
        EXPECT_FALSE(
            CastBoth(Ray(Vector3(-5, -1.00005f + 4 * 0.001f, 0), dirDown), {}, {1, 1, 1}, kFloatMax, false).hit);
    }

    // An axis whose direction is exactly 0: the origin must lie within that slab, or the ray misses
    // at once (the tutorial left this to a final bounds check with its epsilon).
    TEST(RayBoxTutorialBugs, ZeroDirectionAxis_OriginOutsideSlab_Misses) {
        EXPECT_FALSE(CastBoth(Ray({-5, 2, 0}, {1, 0, 0}), {}, {1, 1, 1}, kFloatMax, false).hit);
        EXPECT_FALSE(CastBoth(Ray({-5, 1.00005f, 0}, {1, 0, 0}), {}, {1, 1, 1}, kFloatMax, false).hit);
        EXPECT_FALSE(CastBoth(Ray({-5, 0, -1.00005f}, {1, 0, 0}), {}, {1, 1, 1}, kFloatMax, false).hit);
        // Two zero axes, outside one of them.
        EXPECT_FALSE(CastBoth(Ray({0, -5, 3}, {0, 1, 0}), {}, {1, 1, 1}, kFloatMax, false).hit);
        // Negative zero is still zero.
        EXPECT_FALSE(CastBoth(Ray({-5, 2, 0}, {1, -0.0f, -0.0f}), {}, {1, 1, 1}, kFloatMax, false).hit);
    }
    TEST(RayBoxTutorialBugs, ZeroDirectionAxis_OriginInsideSlab_Hits) {
        ExpectBoxHit(CastBoth(Ray({-5, 0.5f, 0}, {1, 0, 0}), {}, {1, 1, 1}, kFloatMax, false), 4.0f, {-1, 0.5f, 0},
                     {-1, 0, 0});
        ExpectBoxHit(CastBoth(Ray({-5, 0.5f, 0}, {1, -0.0f, -0.0f}), {}, {1, 1, 1}, kFloatMax, false), 4.0f,
                     {-1, 0.5f, 0}, {-1, 0, 0});
        ExpectBoxHit(CastBoth(Ray({0.25f, 7, -0.5f}, {0, -1, 0}), {}, {1, 1, 1}, kFloatMax, false), 6.0f,
                     {0.25f, 1, -0.5f}, {0, 1, 0});
    }
    // On the slab's boundary (where 0 * infinity would give NaN in a naive slab test) the ray grazes
    // the face and counts.
    TEST(RayBoxTutorialBugs, ZeroDirectionAxis_OriginOnSlabBoundary_Grazes) {
        ExpectBoxHit(CastBoth(Ray({-5, 1, 0}, {1, 0, 0}), {}, {1, 1, 1}, kFloatMax, false), 4.0f, {-1, 1, 0},
                     {-1, 0, 0});
        ExpectBoxHit(CastBoth(Ray({-5, -1, 0}, {1, -0.0f, 0}), {}, {1, 1, 1}, kFloatMax, false), 4.0f, {-1, -1, 0},
                     {-1, 0, 0});
        // Along an edge of the box: two zero axes, both on their boundaries.
        ExpectBoxHit(CastBoth(Ray({-3, 1, 1}, {1, 0, 0}), {}, {1, 1, 1}, kFloatMax, false), 2.0f, {-1, 1, 1},
                     {-1, 0, 0});
        ExpectBoxHit(CastBoth(Ray({1, -1, 9}, {0, 0, -1}), {}, {1, 1, 1}, kFloatMax, false), 8.0f, {1, -1, 1},
                     {0, 0, 1});
    }

    // The tutorial's box test never hit from inside. Our rule: no hit by default; with hitFromInside,
    // distance 0 at the origin with normal -direction, wherever inside the ray starts and whichever
    // way it points.
    TEST(RayBoxTutorialBugs, StartsInside_NotHitByDefault) {
        std::mt19937 rng(3101);
        for (int i = 0; i < 200; ++i) {
            const Vector3 origin = RandomInBox(rng, {0.99f, 1.99f, 0.49f}) + Vector3(4, 5, 6);
            const Vector3 dir = RandomUnitVector(rng);
            EXPECT_FALSE(CastBoth(Ray(origin, dir), {4, 5, 6}, {1, 2, 0.5f}, kFloatMax, false).hit) << Str(origin);
        }
    }
    TEST(RayBoxTutorialBugs, StartsInside_HitAtZeroWithHitFromInside) {
        std::mt19937 rng(3102);
        for (int i = 0; i < 200; ++i) {
            const Vector3 origin = RandomInBox(rng, {0.99f, 1.99f, 0.49f}) + Vector3(4, 5, 6);
            const Vector3 dir = RandomUnitVector(rng);
            const Ray ray(origin, dir);
            SCOPED_TRACE(Str(origin));
            ExpectBoxHit(CastBoth(ray, {4, 5, 6}, {1, 2, 0.5f}, kFloatMax, true), 0.0f, origin, -ray.GetDirection());
            // Also with a zero limit: distance 0 <= 0.
            ExpectBoxHit(CastBoth(ray, {4, 5, 6}, {1, 2, 0.5f}, 0.0f, true), 0.0f, origin, -ray.GetDirection());
        }
    }
    // On the surface is not inside: moving inward it hits at 0 with the face normal; moving outward
    // or along the face it misses, hitFromInside or not.
    TEST(RayBoxTutorialBugs, StartsOnSurface_HitsAtZeroOnlyMovingInward) {
        for (const bool inside : {false, true}) {
            SCOPED_TRACE(inside);
            ExpectBoxHit(CastBoth(Ray({-1, 0.5f, 0}, {1, 0.5f, 0}), {}, {1, 1, 1}, kFloatMax, inside), 0.0f,
                         {-1, 0.5f, 0}, {-1, 0, 0});
            EXPECT_FALSE(CastBoth(Ray({-1, 0.5f, 0}, {-1, 0, 0}), {}, {1, 1, 1}, kFloatMax, inside).hit);
            EXPECT_FALSE(CastBoth(Ray({-1, 0.5f, 0}, {-1, 0.5f, 0}), {}, {1, 1, 1}, kFloatMax, inside).hit);
        }
    }

    // ---- Closest hit in/out -----------------------------------------------------------------------

    TEST(RayBoxClosestHit, HitBeyondSeededDistance_IsMissAndUntouched) {
        // The hit is at 2; anything less than 2 excludes it. CastBoth checks the sentinel survives.
        EXPECT_FALSE(CastBoth(Ray({-3, 0, 0}, {1, 0, 0}), {}, {1, 1, 1}, 1.9999f, false).hit);
        EXPECT_FALSE(CastBoth(Ray({-3, 0, 0}, {1, 0, 0}), {}, {1, 1, 1}, std::nextafter(2.0f, 0.0f), false).hit);
        EXPECT_FALSE(CastBoth(Ray({-3, 0, 0}, {1, 0, 0}), {}, {1, 1, 1}, 0.0f, false).hit);
    }
    TEST(RayBoxClosestHit, HitExactlyAtSeededDistance_Counts) {
        ExpectBoxHit(CastBoth(Ray({-3, 0, 0}, {1, 0, 0}), {}, {1, 1, 1}, 2.0f, false), 2.0f, {-1, 0, 0}, {-1, 0, 0});
    }
    TEST(RayBoxClosestHit, NegativeSeededDistance_NeverHits) {
        EXPECT_FALSE(CastBoth(Ray({-3, 0, 0}, {1, 0, 0}), {}, {1, 1, 1}, -1.0f, false).hit);
        EXPECT_FALSE(CastBoth(Ray({0, 0, 0}, {1, 0, 0}), {}, {1, 1, 1}, -1.0f, true).hit);
    }
    // Two boxes through the same collision: the nearer one found second replaces the first, the
    // farther one found second leaves the nearer one in place.
    TEST(RayBoxClosestHit, SecondTestKeepsNearest) {
        const Ray ray({-10, 0, 0}, {1, 0, 0});
        RayCollision c = Sentinel();
        ASSERT_TRUE(CD::RayBoxIntersection(ray, {5, 0, 0}, {1, 1, 1}, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 14.0f);
        ASSERT_TRUE(CD::RayBoxIntersection(ray, {0, 0, 0}, {1, 1, 1}, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 9.0f);
        const RayCollision nearest = c;
        EXPECT_FALSE(CD::RayBoxIntersection(ray, {5, 0, 0}, {1, 1, 1}, c));
        EXPECT_EQ(c.rayDistance, nearest.rayDistance);
        EXPECT_EQ(c.collidedAt, nearest.collidedAt);
        EXPECT_EQ(c.normal, nearest.normal);
    }

    // ---- Against an independent slab test ----------------------------------------------------

    // Random boxes and rays aimed near them; hits agree with a double-precision slab test, except
    // rays that pass within 1e-5 of an edge (in the slab overlap), where float may honestly differ.
    TEST(RayBox, RandomRays_AgreeWithDoubleSlabTest) {
        std::mt19937 rng(3103);
        NCL::Maths::FloatDistribution size(0.1f, 4.0f), pos(-20.0f, 20.0f);
        int hits = 0, misses = 0, skipped = 0;
        for (int i = 0; i < 4000; ++i) {
            const Vector3 centre(pos(rng), pos(rng), pos(rng));
            const Vector3 half(size(rng), size(rng), size(rng));
            const Vector3 origin = centre + RandomUnitVector(rng) * 12.0f;
            const Vector3 target = centre + RandomInBox(rng, half * 1.5f);
            const Ray ray(origin, target - origin);
            const SlabResult ref =
                SlabTest(DFrame{D3(centre)}, D3(half), D3(origin), Normalised(D3(ray.GetDirection())));
            const double overlap = ref.tExit - ref.tEnter;
            if (std::fabs(overlap) < 1e-5 || ref.tEnter < 1e-5) {
                ++skipped;
                continue;
            }
            const BoxCast b = CastBoth(ray, centre, half, kFloatMax, false);
            const bool refHit = ref.lineHits && ref.tExit >= 0.0;
            ASSERT_EQ(b.hit, refHit) << "ray " << i << " from " << Str(origin) << " to " << Str(target);
            if (!refHit) {
                ++misses;
                continue;
            }
            ++hits;
            // 2e-5: a few float ULPs of the distances (up to ~16) and of the point's coordinates (~30).
            EXPECT_NEAR(b.c.rayDistance, ref.tEnter, 2e-5) << i;
            const RefShape shape(AABBDesc(half), MakeTransform(centre));
            EXPECT_LT(std::fabs(shape.SignedDistance(D3(b.c.collidedAt))), 1e-4 * shape.Size()) << i;
            EXPECT_LT(Vector3::Dot(b.c.normal, ray.GetDirection()), 0.0f) << i;
        }
        EXPECT_GT(hits, 1000);
        EXPECT_GT(misses, 500);
        EXPECT_LT(skipped, 40);
    }
}  // namespace RayBoxTestsHelpers
