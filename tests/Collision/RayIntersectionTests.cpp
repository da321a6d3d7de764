// The dispatcher RayIntersection, and invalid rays against every ray test.
//   O ---->  [object: transform + volume]      one shape per volume type on the ray's path
// Each volume type reaches its own test (same answer as calling it directly); types without a ray
// test, and objects without a volume, never hit; the GameObject form alone writes `node`. Rays
// with a zero, NaN or infinite direction or origin hit nothing and change nothing.
#include "ShapeTestUtils.h"

namespace RayIntersectionTestsHelpers {
    using namespace ShapeTestUtils;

    // A volume of a type without a ray test (Compound, Invalid).
    class OtherVolume : public CollisionVolume {
    public:
        explicit OtherVolume(VolumeType t) : CollisionVolume(t) {}
    };

    const ShapeDesc kShapes[] = {SphereDesc(1.5f), AABBDesc({1, 2, 0.5f}), OBBDesc({1, 2, 0.5f}),
                                 CapsuleDesc(2.0f, 0.75f)};

    // The shape at (0, 0, -6) turned 30 degrees about (1, 1, 0); the ray from the origin along -Z.
    Transform Placement() { return MakeTransform({0, 0, -6}, Quaternion::AxisAngleToQuaternion({1, 1, 0}, 30.0f)); }

    TEST(RayIntersectionDispatch, EachVolumeType_ReachesItsOwnTest) {
        const Ray ray({0.1f, 0.2f, 0}, {0, 0, -1});
        for (const ShapeDesc& desc : kShapes) {
            SCOPED_TRACE(KindName(desc.kind));
            const std::unique_ptr<CollisionVolume> vol = MakeVolume(desc);
            const Transform t = Placement();
            RayCollision viaDispatch = Sentinel(), direct = Sentinel();
            const bool dispatchHit = CD::RayIntersection(ray, t, *vol, viaDispatch);
            const bool directHit = CastShape(desc, *vol, t, ray, direct, false);
            ASSERT_TRUE(directHit);
            ASSERT_TRUE(dispatchHit);
            EXPECT_EQ(viaDispatch.rayDistance, direct.rayDistance);
            EXPECT_EQ(viaDispatch.collidedAt, direct.collidedAt);
            EXPECT_EQ(viaDispatch.normal, direct.normal);
            EXPECT_EQ(viaDispatch.node, &sentinelTarget) << "the Transform form never writes node";
        }
    }

    // The shapes differ where the ray enters them; each answer must be its own shape's. A ray along
    // -Z from (0, 0, 0) to a shape at (0, 0, -6), unrotated: sphere 4.5, box 5.5, capsule 5.25.
    TEST(RayIntersectionDispatch, EachVolumeType_GivesItsOwnShapesDistance) {
        const Ray ray({0, 0, 0}, {0, 0, -1});
        const Transform t = MakeTransform({0, 0, -6});
        const float expected[] = {4.5f, 5.5f, 5.5f, 5.25f};
        for (size_t i = 0; i < std::size(kShapes); ++i) {
            SCOPED_TRACE(KindName(kShapes[i].kind));
            const std::unique_ptr<CollisionVolume> vol = MakeVolume(kShapes[i]);
            RayCollision c = Sentinel();
            ASSERT_TRUE(CD::RayIntersection(ray, t, *vol, c));
            EXPECT_NEAR(c.rayDistance, expected[i], 1e-5f);  // a few ULPs at 6
        }
    }

    // hitFromInside is passed through to the shape test.
    TEST(RayIntersectionDispatch, HitFromInside_IsPassedThrough) {
        const Ray ray({0, 0, -6}, {0, 0, -1});  // from each shape's centre
        for (const ShapeDesc& desc : kShapes) {
            SCOPED_TRACE(KindName(desc.kind));
            const std::unique_ptr<CollisionVolume> vol = MakeVolume(desc);
            RayCollision c = Sentinel();
            EXPECT_FALSE(CD::RayIntersection(ray, Placement(), *vol, c));
            EXPECT_TRUE(Untouched(c));
            ExpectHit(CD::RayIntersection(ray, Placement(), *vol, c, true), c, 0.0f, {0, 0, -6}, {0, 0, 1}, 1e-6f,
                      1e-6f);
        }
    }

    TEST(RayIntersectionDispatch, TypesWithoutRayTest_NeverHit) {
        const Ray ray({0, 0, 0}, {0, 0, -1});
        for (const VolumeType type : {VolumeType::Compound, VolumeType::Invalid}) {
            SCOPED_TRACE(NCL::CSC8503::VolumeTypeName(type));
            const OtherVolume vol(type);
            RayCollision c = Sentinel();
            EXPECT_FALSE(CD::RayIntersection(ray, MakeTransform({0, 0, -6}), vol, c, true));
            EXPECT_TRUE(Untouched(c));

            GameObject object("other");
            object.GetTransform().SetPosition({0, 0, -6});
            object.SetBoundingVolume(std::make_unique<OtherVolume>(type));
            EXPECT_FALSE(CD::RayIntersection(ray, object, c, true));
            EXPECT_TRUE(Untouched(c));
        }
    }

    TEST(RayIntersectionObject, ObjectWithoutVolume_Misses) {
        GameObject object("no volume");
        object.GetTransform().SetPosition({0, 0, -6});
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayIntersection(Ray({0, 0, 0}, {0, 0, -1}), object, c));
        EXPECT_FALSE(CD::RayIntersection(Ray({0, 0, -6}, {0, 0, -1}), object, c, true));
        EXPECT_TRUE(Untouched(c));
        // Removing a volume makes an object unhittable again.
        object.SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        EXPECT_TRUE(CD::RayIntersection(Ray({0, 0, 0}, {0, 0, -1}), object, c));
        object.SetBoundingVolume(std::unique_ptr<CollisionVolume>());
        c = Sentinel();
        EXPECT_FALSE(CD::RayIntersection(Ray({0, 0, 0}, {0, 0, -1}), object, c));
        EXPECT_TRUE(Untouched(c));
    }

    TEST(RayIntersectionObject, Hit_SetsNodeToObject_MissLeavesNode) {
        for (const ShapeDesc& desc : kShapes) {
            SCOPED_TRACE(KindName(desc.kind));
            GameObject object(KindName(desc.kind));
            object.GetTransform() = Placement();
            object.SetBoundingVolume(MakeVolume(desc));
            RayCollision c = Sentinel();
            ASSERT_TRUE(CD::RayIntersection(Ray({0.1f, 0.2f, 0}, {0, 0, -1}), object, c));
            EXPECT_EQ(c.node, static_cast<void*>(&object));
            // Same numbers as the Transform form.
            RayCollision viaTransform = Sentinel();
            ASSERT_TRUE(CD::RayIntersection(Ray({0.1f, 0.2f, 0}, {0, 0, -1}), object.GetConstTransform(),
                                            *object.GetBoundingVolume(), viaTransform));
            EXPECT_EQ(c.rayDistance, viaTransform.rayDistance);
            EXPECT_EQ(c.collidedAt, viaTransform.collidedAt);
            // A miss (pointing away) leaves node and everything else alone.
            c = Sentinel();
            EXPECT_FALSE(CD::RayIntersection(Ray({0.1f, 0.2f, 0}, {0, 0, 1}), object, c));
            EXPECT_TRUE(Untouched(c));
            // A hit beyond the seeded distance is a miss, node included.
            c = Sentinel(1.0f);
            EXPECT_FALSE(CD::RayIntersection(Ray({0.1f, 0.2f, 0}, {0, 0, -1}), object, c));
            EXPECT_TRUE(Untouched(c, 1.0f));
        }
    }

    // ---- Invalid rays ------------------------------------------------------------------------------

    struct NamedRay {
        const char* name;
        Ray ray;
    };
    std::vector<NamedRay> InvalidRays() {
        return {
            {"default", Ray()},
            {"zero direction", Ray({0, 0, 0}, {0, 0, 0})},
            {"NaN direction", Ray({0, 0, 0}, {0, 0, kNaN})},
            {"all-NaN direction", Ray({0, 0, 0}, {kNaN, kNaN, kNaN})},
            {"infinite direction", Ray({0, 0, 0}, {0, 0, -kInf})},
            {"infinite direction, two axes", Ray({0, 0, 0}, {kInf, 0, -kInf})},
            {"NaN origin", Ray({kNaN, 0, 0}, {0, 0, -1})},
            {"infinite origin", Ray({0, 0, kInf}, {0, 0, -1})},
            {"negative infinite origin", Ray({-kInf, 0, 0}, {1, 0, 0})},
        };
    }

    // Every invalid ray the header names is invalid, and hits none of the shapes (one at the origin,
    // around the ray's origin, and one ahead of it), with hitFromInside on or off.
    TEST(RayIntersectionInvalidRays, NeverHitAnyShape_NeverWrite) {
        for (const NamedRay& nr : InvalidRays()) {
            SCOPED_TRACE(nr.name);
            EXPECT_FALSE(nr.ray.IsValid());
            for (const bool inside : {false, true}) {
                for (const Vector3& at : {Vector3(0, 0, 0), Vector3(0, 0, -6)}) {
                    for (const ShapeDesc& desc : kShapes) {
                        SCOPED_TRACE(KindName(desc.kind));
                        const std::unique_ptr<CollisionVolume> vol = MakeVolume(desc);
                        const Transform t = MakeTransform(at);
                        RayCollision c = Sentinel();
                        EXPECT_FALSE(CastShape(desc, *vol, t, nr.ray, c, inside));
                        EXPECT_FALSE(CD::RayIntersection(nr.ray, t, *vol, c, inside));
                        GameObject object;
                        object.GetTransform().SetPosition(at);
                        object.SetBoundingVolume(MakeVolume(desc));
                        EXPECT_FALSE(CD::RayIntersection(nr.ray, object, c, inside));
                        EXPECT_TRUE(Untouched(c));
                    }
                    RayCollision c = Sentinel();
                    EXPECT_FALSE(CD::RayBoxIntersection(nr.ray, at, {1, 1, 1}, c, inside));
                    EXPECT_TRUE(Untouched(c));
                }
            }
            RayCollision c = Sentinel();
            EXPECT_FALSE(CD::RayPlaneIntersection(nr.ray, Plane({0, 0, 1}, 3.0f), c));
            EXPECT_FALSE(CD::RayPlaneIntersection(nr.ray, Plane({1, 0, 0}, 0.0f), c));
            EXPECT_FALSE(CD::RayTriangleIntersection(nr.ray, {-5, -5, -3}, {5, -5, -3}, {0, 5, -3}, c));
            EXPECT_FALSE(CD::RayTriangleIntersection(nr.ray, {-5, -5, -3}, {5, -5, -3}, {0, 5, -3}, c, true));
            EXPECT_TRUE(Untouched(c));
        }
    }

    // Directions of extreme but finite, non-zero length are still directions: if Ray accepts them
    // they are unit length and hit as the unit ray would; if it rejects them they hit nothing.
    TEST(RayIntersectionInvalidRays, ExtremeFiniteDirections_HitAsUnitRayOrNothing) {
        const SphereVolume vol(1.5f);
        const Transform t = MakeTransform({0, 0, -6});
        for (const float dz : {-1e-45f, -1e-30f, -1e30f, -kFloatMax}) {
            SCOPED_TRACE(dz);
            const Ray ray({0, 0, 0}, {0, 0, dz});
            RayCollision c = Sentinel();
            const bool hit = CD::RaySphereIntersection(ray, t, vol, c);
            if (!ray.IsValid()) {
                EXPECT_FALSE(hit);
                EXPECT_TRUE(Untouched(c));
                continue;
            }
            EXPECT_TRUE(Near(ray.GetDirection(), {0, 0, -1}, 1e-6f));
            ExpectHit(hit, c, 4.5f, {0, 0, -4.5f}, {0, 0, 1}, 1e-5f, 1e-5f);
        }
    }

    TEST(RayIntersectionInvalidRays, NeverHitThroughWorld) {
        GameWorld world;
        for (const ShapeDesc& desc : kShapes) {
            GameObject* o = world.AddGameObject(std::make_unique<GameObject>(KindName(desc.kind)));
            o->SetBoundingVolume(MakeVolume(desc));
            o->GetTransform().SetPosition({0, 0, -6});
        }
        GameObject* around = world.AddGameObject(std::make_unique<GameObject>("around the origin"));
        around->SetBoundingVolume(std::make_unique<SphereVolume>(2.0f));
        for (const NamedRay& nr : InvalidRays()) {
            if (nr.ray.IsValid()) continue;
            SCOPED_TRACE(nr.name);
            for (const bool inside : {false, true}) {
                RaycastSettings settings;
                settings.hitFromInside = inside;
                RayCollision c = Sentinel();
                EXPECT_FALSE(world.RaycastClosest(nr.ray, c, settings));
                EXPECT_FALSE(world.RaycastAny(nr.ray, c, settings));
                std::vector<RayCollision> hits(3);
                EXPECT_EQ(world.RaycastAll(nr.ray, hits, settings), 0u);
                EXPECT_TRUE(hits.empty());
                EXPECT_FALSE(world.Raycast(nr.ray, c, true));
                EXPECT_FALSE(world.Raycast(nr.ray, c, false));
                EXPECT_TRUE(Untouched(c));
            }
        }
    }
}  // namespace RayIntersectionTestsHelpers
