// Rays against oriented boxes: RayOBBIntersection.
//   O ---->  <rotated box>     half sizes along the object's local axes, turned by its orientation
// Square-on hits through each face of rotated boxes, then random non-uniform boxes in random
// orientations against an independent double-precision slab test in the box's frame.
#include "ShapeTestUtils.h"
#include "Sampler.h"

namespace RayOBBTestsHelpers {
    using namespace ShapeTestUtils;

    // Boxes of size up to 5 within 25 of the origin: a float ULP there is at most 2e-6, and the
    // rotations into and out of the box's frame add a few more; 2e-5 allows about ten.
    constexpr float kTol = 2e-5f;

    bool CastOBB(const Ray& r, const Transform& t, const Vector3& half, RayCollision& c, bool inside = false) {
        const OBBVolume vol(half);
        return CD::RayOBBIntersection(r, t, vol, c, inside);
    }

    // A cube turned 90 degrees about Z: local +Y points along world -X, local +X along world +Y.
    TEST(RayOBB, QuarterTurnAboutZ_SwapsExtents) {
        const Transform t = MakeTransform({1, 2, 3}, Quaternion::AxisAngleToQuaternion({0, 0, 1}, 90.0f));
        const Vector3 half(1, 2, 3);  // world extents become (2, 1, 3)
        RayCollision c = Sentinel();
        ExpectHit(CastOBB(Ray({-5, 2, 3}, {1, 0, 0}), t, half, c), c, 4.0f, {-1, 2, 3}, {-1, 0, 0}, kTol, kTol);
        c = Sentinel();
        ExpectHit(CastOBB(Ray({1, 8, 3}, {0, -1, 0}), t, half, c), c, 5.0f, {1, 3, 3}, {0, 1, 0}, kTol, kTol);
        c = Sentinel();
        ExpectHit(CastOBB(Ray({1, 2, -7}, {0, 0, 1}), t, half, c), c, 7.0f, {1, 2, 0}, {0, 0, -1}, kTol, kTol);
        c = Sentinel();
        // Inside the box's unrotated y extent (2) but outside its rotated one (1): misses.
        EXPECT_FALSE(CastOBB(Ray({-5, 3.5f, 3}, {1, 0, 0}), t, half, c));
        EXPECT_TRUE(Untouched(c));
    }

    // A cube turned 45 degrees about Y presents a vertical edge to a ray along X; the edge lies at
    // x = -sqrt(2). Either adjacent face normal is right there.
    TEST(RayOBB, EighthTurnAboutY_EdgeOnRayHitsEdge) {
        const Transform t = MakeTransform({0, 0, 0}, Quaternion::AxisAngleToQuaternion({0, 1, 0}, 45.0f));
        RayCollision c = Sentinel();
        ASSERT_TRUE(CastOBB(Ray({-5, 0.25f, 0}, {1, 0, 0}), t, {1, 1, 1}, c));
        EXPECT_NEAR(c.rayDistance, 5.0f - std::sqrt(2.0f), kTol);
        EXPECT_TRUE(Near(c.collidedAt, {-std::sqrt(2.0f), 0.25f, 0}, kTol));
        const float s = std::sqrt(0.5f);
        EXPECT_TRUE(Near(c.normal, {-s, 0, s}, 1e-5f) || Near(c.normal, {-s, 0, -s}, 1e-5f)) << Str(c.normal);
        // Just beside the edge, on the face turned towards -X,+Z: normal (-s, 0, s).
        c = Sentinel();
        ASSERT_TRUE(CastOBB(Ray({-5, 0.25f, 0.1f}, {1, 0, 0}), t, {1, 1, 1}, c));
        EXPECT_NEAR(c.rayDistance, 5.0f - (std::sqrt(2.0f) - 0.1f), kTol);
        EXPECT_TRUE(Near(c.normal, {-s, 0, s}, 1e-5f)) << Str(c.normal);
    }

    // For random orientations and non-uniform sizes: a ray square-on to each face's centre hits that
    // face at the expected distance, with the face's world normal.
    TEST(RayOBB, EachFaceOfRotatedBox_HitSquareOn) {
        std::mt19937 rng(4101);
        NCL::Maths::FloatDistribution size(0.2f, 5.0f), pos(-10.0f, 10.0f);
        for (int i = 0; i < 200; ++i) {
            const Vector3 centre(pos(rng), pos(rng), pos(rng));
            const Vector3 half(size(rng), size(rng), size(rng));
            const Transform t = MakeTransform(centre, RandomOrientation(rng));
            const DFrame frame = DFrame::From(t);
            for (int axis = 0; axis < 3; ++axis) {
                for (const double side : {-1.0, 1.0}) {
                    SCOPED_TRACE(::testing::Message() << "box " << i << " axis " << axis << " side " << side);
                    D3 localN;
                    localN[axis] = side;
                    const D3 n = frame.Rotate(localN);
                    const D3 facePoint = frame.ToWorld(localN * half[axis]);
                    const Ray ray((facePoint + n * 3.0).ToFloat(), (-n).ToFloat());
                    RayCollision c = Sentinel();
                    ExpectHit(CastOBB(ray, t, half, c), c, 3.0f, facePoint.ToFloat(), n.ToFloat(), kTol, 1e-5f);
                }
            }
        }
    }

    // Volume sizes are world units: the transform's scale changes nothing.
    TEST(RayOBB, TransformScale_IsIgnored) {
        Transform t = MakeTransform({0, 0, 0}, Quaternion::AxisAngleToQuaternion({0, 0, 1}, 90.0f));
        t.SetScale({3, 0.5f, 7});
        RayCollision c = Sentinel();
        ExpectHit(CastOBB(Ray({-5, 0, 0}, {1, 0, 0}), t, {1, 2, 3}, c), c, 3.0f, {-2, 0, 0}, {-1, 0, 0}, kTol, kTol);
    }

    // With the identity orientation an OBB is the AABB of the same size.
    TEST(RayOBB, IdentityOrientation_MatchesAABB) {
        std::mt19937 rng(4102);
        NCL::Maths::FloatDistribution size(0.2f, 3.0f);
        for (int i = 0; i < 500; ++i) {
            const Vector3 half(size(rng), size(rng), size(rng));
            const Vector3 centre = RandomInBox(rng, {5, 5, 5});
            const Vector3 origin = centre + RandomUnitVector(rng) * 8.0f;
            const Ray ray(origin, centre + RandomInBox(rng, half * 1.4f) - origin);
            const Transform t = MakeTransform(centre);
            RayCollision obb = Sentinel(), aabb = Sentinel();
            const bool obbHit = CastOBB(ray, t, half, obb);
            const AABBVolume vol(half);
            const bool aabbHit = CD::RayAABBIntersection(ray, t, vol, aabb);
            ASSERT_EQ(obbHit, aabbHit) << i;
            if (obbHit) {
                EXPECT_NEAR(obb.rayDistance, aabb.rayDistance, 1e-5f) << i;  // a few ULPs at distances < 16
                EXPECT_TRUE(Near(obb.collidedAt, aabb.collidedAt, 1e-5f)) << i;
                EXPECT_TRUE(Near(obb.normal, aabb.normal, 1e-6f)) << i;
            }
        }
    }

    TEST(RayOBB, StartsInside_NotHitByDefault_HitAtZeroWithHitFromInside) {
        std::mt19937 rng(4103);
        NCL::Maths::FloatDistribution size(0.2f, 5.0f);
        for (int i = 0; i < 300; ++i) {
            const Vector3 half(size(rng), size(rng), size(rng));
            const Transform t = MakeTransform(RandomInBox(rng, {10, 10, 10}), RandomOrientation(rng));
            const DFrame frame = DFrame::From(t);
            const Vector3 origin = frame.ToWorld(D3(RandomInBox(rng, half * 0.98f))).ToFloat();
            const Ray ray(origin, RandomUnitVector(rng));
            SCOPED_TRACE(i);
            RayCollision c = Sentinel();
            EXPECT_FALSE(CastOBB(ray, t, half, c, false));
            EXPECT_TRUE(Untouched(c));
            c = Sentinel();
            ExpectHit(CastOBB(ray, t, half, c, true), c, 0.0f, origin, -ray.GetDirection(), kTol, 1e-6f);
        }
    }

    TEST(RayOBB, BoxBehindOrigin_Misses) {
        const Transform t = MakeTransform({0, 0, 0}, Quaternion::AxisAngleToQuaternion({1, 1, 0}, 30.0f));
        RayCollision c = Sentinel();
        EXPECT_FALSE(CastOBB(Ray({0, 0, 5}, {0, 0, 1}), t, {1, 1, 1}, c, true));
        EXPECT_TRUE(Untouched(c));
    }

    // Closest hit in/out with a rotated box: the limit just short of the hit excludes it.
    TEST(RayOBB, HitBeyondSeededDistance_IsMissAndUntouched) {
        const Transform t = MakeTransform({0, 0, 0}, Quaternion::AxisAngleToQuaternion({0, 0, 1}, 90.0f));
        RayCollision c = Sentinel(2.9f);  // the hit is at 3
        EXPECT_FALSE(CastOBB(Ray({-5, 0, 0}, {1, 0, 0}), t, {1, 2, 3}, c));
        EXPECT_TRUE(Untouched(c, 2.9f));
        c = Sentinel(3.1f);
        EXPECT_TRUE(CastOBB(Ray({-5, 0, 0}, {1, 0, 0}), t, {1, 2, 3}, c));
        EXPECT_NEAR(c.rayDistance, 3.0f, kTol);
    }

    // Random rotated, non-uniform boxes against rays from outside aimed near them. Checked against a
    // double slab test in the box's frame: hit or miss; the distance; the hit point on the surface
    // (|signed distance| < 1e-4 of the box's size); the normal unit, facing the ray and equal to the
    // face normal (the signed distance's gradient). Left out: rays whose slab overlap is under 1e-4
    // (they pass within ~1e-4 of an edge, where float and double may honestly disagree), and the
    // normal check for hits within 1e-4 of an edge (where two faces' normals are both right).
    TEST(RayOBB, RandomRotatedBoxes_AgreeWithDoubleSlabTest) {
        std::mt19937 rng(4104);
        NCL::Maths::FloatDistribution size(0.2f, 5.0f), pos(-10.0f, 10.0f);
        int hits = 0, misses = 0, skipped = 0, edgeHits = 0;
        for (int i = 0; i < 4000; ++i) {
            const Vector3 half(size(rng), size(rng), size(rng));
            const Transform t = MakeTransform(Vector3(pos(rng), pos(rng), pos(rng)), RandomOrientation(rng));
            const RefShape shape(OBBDesc(half), t);
            const Vector3 origin = (shape.frame.centre + D3(RandomUnitVector(rng)) * 15.0).ToFloat();
            const Vector3 target = shape.frame.ToWorld(D3(RandomInBox(rng, half * 1.3f))).ToFloat();
            const Ray ray(origin, target - origin);
            const D3 dir = Normalised(D3(ray.GetDirection()));
            const SlabResult ref = SlabTest(shape.frame, D3(half), D3(origin), dir);
            if (std::fabs(ref.tExit - ref.tEnter) < 1e-4) {
                ++skipped;
                continue;
            }
            RayCollision c = Sentinel();
            const bool hit = CastOBB(ray, t, half, c);
            const bool refHit = ref.lineHits && ref.tEnter >= 0.0;
            ASSERT_EQ(hit, refHit) << "ray " << i << " entry " << ref.tEnter << " exit " << ref.tExit;
            if (!hit) {
                EXPECT_TRUE(Untouched(c)) << i;
                ++misses;
                continue;
            }
            ++hits;
            const double sizeScale = shape.Size();
            // Distances up to ~30: 1e-4 is about 50 float ULPs there, room for an oblique entry.
            EXPECT_NEAR(c.rayDistance, ref.tEnter, 1e-4) << i;
            EXPECT_LT(std::fabs(shape.SignedDistance(D3(c.collidedAt))), 1e-4 * sizeScale)
                << i << " " << Str(c.collidedAt);
            EXPECT_NEAR(c.normal.Length(), 1.0f, 1e-5f) << i;
            EXPECT_LT(Vector3::Dot(c.normal, ray.GetDirection()), 0.0f) << i;
            bool nearEdge = false;
            const D3 gradient = shape.Gradient(D3(c.collidedAt), &nearEdge, 1e-4 * sizeScale);
            if (nearEdge) {
                ++edgeHits;
                continue;
            }
            EXPECT_TRUE(Near(c.normal, gradient.ToFloat(), 1e-4f)) << i;  // float rotation of a unit axis
        }
        EXPECT_GT(hits, 1500);
        EXPECT_GT(misses, 500);
        EXPECT_LT(skipped, 40);
        EXPECT_LT(edgeHits, 40);
    }
}  // namespace RayOBBTestsHelpers
