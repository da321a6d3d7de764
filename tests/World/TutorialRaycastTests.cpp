// GameWorld::Raycast in the tutorial's form (closestObject, ignore) and the world-level policies:
// hit from inside, max distance, inactive objects, objects without volumes and invalid rays.
#include "AABBVolume.h"
#include "CollisionDetection.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "SphereVolume.h"
#include "WorldTestNames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace TutorialRaycastTests {
    using namespace WorldTestNames;

    constexpr float FMax = std::numeric_limits<float>::max();
    constexpr float NaN = std::numeric_limits<float>::quiet_NaN();
    constexpr float Inf = std::numeric_limits<float>::infinity();

    GameObject* AddSphere(GameWorld& world, const Vector3& pos, float radius, const char* name = "sphere") {
        auto o = std::make_unique<GameObject>(name);
        o->GetTransform().SetPosition(pos);
        o->SetBoundingVolume(std::make_unique<SphereVolume>(radius));
        return world.AddGameObject(std::move(o));
    }

    // Three unit spheres on the +X axis at x = 30, 10, 20, added far-first so that the first
    // object the loop meets is not the nearest.
    struct Row {
        GameWorld world;
        GameObject* at10 = nullptr;
        GameObject* at20 = nullptr;
        GameObject* at30 = nullptr;
        Row() {
            at30 = AddSphere(world, Vector3(30, 0, 0), 1.0f, "at30");
            at10 = AddSphere(world, Vector3(10, 0, 0), 1.0f, "at10");
            at20 = AddSphere(world, Vector3(20, 0, 0), 1.0f, "at20");
        }
    };
    Ray AlongX() { return Ray(Vector3(0, 0, 0), Vector3(1, 0, 0)); }

    // Sentinel contents that a query must not overwrite on a miss.
    RayCollision Sentinel(void* node) {
        RayCollision c(node, Vector3(1, 2, 3));
        c.normal = Vector3(0, 0, 1);
        c.rayDistance = 123.0f;
        return c;
    }
    void ExpectSentinel(const RayCollision& c, void* node) {
        EXPECT_EQ(c.node, node);
        EXPECT_EQ(c.collidedAt, Vector3(1, 2, 3));
        EXPECT_EQ(c.normal, Vector3(0, 0, 1));
        EXPECT_EQ(c.rayDistance, 123.0f);
    }

    // The object's own hit for this ray, by the shape test alone.
    RayCollision Individual(const Ray& r, GameObject& o, bool hitFromInside = false) {
        RayCollision c;
        EXPECT_TRUE(CD::RayIntersection(r, o, c, hitFromInside));
        return c;
    }

    TEST(TutorialRaycast, ClosestObjectTrueGivesNearest) {
        // o-->  (30) (10) (20) on the X axis: the sphere at 10 is hit at x = 9.
        Row row;
        RayCollision hit;
        ASSERT_TRUE(row.world.Raycast(AlongX(), hit, true));
        EXPECT_EQ(hit.node, row.at10);
        // 1e-5: float sphere arithmetic around exact values.
        EXPECT_NEAR(hit.rayDistance, 9.0f, 1e-5f);
        EXPECT_NEAR(hit.collidedAt.x, 9.0f, 1e-5f);
        EXPECT_NEAR(hit.collidedAt.y, 0.0f, 1e-5f);
        EXPECT_NEAR(hit.collidedAt.z, 0.0f, 1e-5f);
        EXPECT_NEAR(hit.normal.x, -1.0f, 1e-5f);
    }

    TEST(TutorialRaycast, FirstHitModeGivesRealHitPointAndDistance) {
        // Same row, closestObject = false: any sphere may come back, but with its own hit point
        // and distance (the tutorial returned (0,0,0) and FLT_MAX here).
        Row row;
        RayCollision hit;
        ASSERT_TRUE(row.world.Raycast(AlongX(), hit, false));
        ASSERT_TRUE(hit.node == row.at10 || hit.node == row.at20 || hit.node == row.at30);
        GameObject& o = *static_cast<GameObject*>(hit.node);
        const RayCollision own = Individual(AlongX(), o);
        EXPECT_EQ(hit.rayDistance, own.rayDistance);
        EXPECT_EQ(hit.collidedAt, own.collidedAt);
        EXPECT_EQ(hit.normal, own.normal);
        EXPECT_LT(hit.rayDistance, FMax);
        EXPECT_NE(hit.collidedAt, Vector3(0, 0, 0));
        // The point is on the sphere's surface (1e-5: float).
        EXPECT_NEAR((hit.collidedAt - o.GetTransform().GetPosition()).Length(), 1.0f, 1e-5f);
        EXPECT_NEAR(hit.collidedAt.x, hit.rayDistance, 1e-5f);
    }

    TEST(TutorialRaycast, FirstHitModeWithSingleObjectGivesItsExactHit) {
        // o-->  (10) alone: first hit and closest hit are the same hit.
        GameWorld world;
        GameObject* s = AddSphere(world, Vector3(10, 0, 0), 2.0f);
        RayCollision first;
        RayCollision closest;
        ASSERT_TRUE(world.Raycast(AlongX(), first, false));
        ASSERT_TRUE(world.Raycast(AlongX(), closest, true));
        EXPECT_EQ(first.node, s);
        EXPECT_EQ(first.rayDistance, closest.rayDistance);
        EXPECT_EQ(first.collidedAt, closest.collidedAt);
        // 1e-5: float.
        EXPECT_NEAR(first.rayDistance, 8.0f, 1e-5f);
    }

    TEST(TutorialRaycast, IgnoreSkipsThatObject) {
        // Ignoring the sphere at 10 reveals the one at 20; ignoring the only sphere misses.
        Row row;
        RayCollision hit;
        ASSERT_TRUE(row.world.Raycast(AlongX(), hit, true, row.at10));
        EXPECT_EQ(hit.node, row.at20);
        // 1e-5: float.
        EXPECT_NEAR(hit.rayDistance, 19.0f, 1e-5f);

        RayCollision any;
        ASSERT_TRUE(row.world.Raycast(AlongX(), any, false, row.at10));
        EXPECT_NE(any.node, row.at10);

        GameWorld single;
        GameObject* only = AddSphere(single, Vector3(10, 0, 0), 1.0f);
        RayCollision none = Sentinel(nullptr);
        EXPECT_FALSE(single.Raycast(AlongX(), none, true, only));
        EXPECT_FALSE(single.Raycast(AlongX(), none, false, only));
        ExpectSentinel(none, nullptr);
    }

    TEST(TutorialRaycast, MissLeavesCollisionUntouched) {
        // Spheres on the X axis, the ray going up the Y axis past them all.
        Row row;
        int marker = 0;
        const Ray up(Vector3(0, 0, 0), Vector3(0, 1, 0));
        for (bool closest : {true, false}) {
            RayCollision c = Sentinel(&marker);
            c.rayDistance = 123.0f;
            EXPECT_FALSE(row.world.Raycast(up, c, closest));
            ExpectSentinel(c, &marker);
        }
        GameWorld empty;
        RayCollision c = Sentinel(&marker);
        EXPECT_FALSE(empty.Raycast(AlongX(), c, true));
        ExpectSentinel(c, &marker);
    }

    TEST(TutorialRaycast, IncomingRayDistanceLimitsTheSearch) {
        // o-->  (10) (20) (30): RayCollision's rayDistance is the furthest distance still wanted
        // (Ray.h), so 5 finds nothing and leaves it untouched, 9 (exactly the first hit) finds
        // the sphere at 10, and 15 in first-hit mode can only find that one.
        Row row;
        RayCollision tooShort = Sentinel(nullptr);
        tooShort.rayDistance = 5.0f;
        EXPECT_FALSE(row.world.Raycast(AlongX(), tooShort, true));
        EXPECT_FALSE(row.world.Raycast(AlongX(), tooShort, false));
        EXPECT_EQ(tooShort.rayDistance, 5.0f);
        EXPECT_EQ(tooShort.node, nullptr);

        RayCollision exact;
        exact.rayDistance = Individual(AlongX(), *row.at10).rayDistance;
        ASSERT_TRUE(row.world.Raycast(AlongX(), exact, true));
        EXPECT_EQ(exact.node, row.at10);

        RayCollision limited;
        limited.rayDistance = 15.0f;
        ASSERT_TRUE(row.world.Raycast(AlongX(), limited, false));
        EXPECT_EQ(limited.node, row.at10);
    }

    TEST(TutorialRaycast, UsesEveryLayerIncludingIgnoreRaycast) {
        // One sphere on Layer::IgnoreRaycast: the tutorial form (no layers) hits it, the
        // default settings do not.
        GameWorld world;
        GameObject* s = AddSphere(world, Vector3(10, 0, 0), 1.0f);
        s->SetLayer(Layer::IgnoreRaycast);
        RayCollision hit;
        ASSERT_TRUE(world.Raycast(AlongX(), hit, true));
        EXPECT_EQ(hit.node, s);
        RayCollision closest;
        EXPECT_FALSE(world.RaycastClosest(AlongX(), closest));
    }

    TEST(TutorialRaycast, NeverHitsFromInside) {
        // o inside a sphere at the origin, a second sphere at x = 10: the inner one is skipped.
        GameWorld world;
        AddSphere(world, Vector3(0, 0, 0), 2.0f, "around");
        GameObject* ahead = AddSphere(world, Vector3(10, 0, 0), 1.0f, "ahead");
        RayCollision hit;
        ASSERT_TRUE(world.Raycast(AlongX(), hit, true));
        EXPECT_EQ(hit.node, ahead);
    }

    TEST(WorldRaycastPolicy, HitFromInsideSettingThroughTheWorld) {
        // o at the centre of a sphere (r 2) and of a box (half 1.5), ray along +X towards a sphere
        // at 10. Off: only the sphere ahead, at 9. On: the nearest is an enclosing volume at 0,
        // at the origin, normal -direction; All lists both enclosing volumes at 0 then the far one.
        GameWorld world;
        GameObject* around = AddSphere(world, Vector3(0, 0, 0), 2.0f, "around");
        auto box = std::make_unique<GameObject>("box");
        box->SetBoundingVolume(std::make_unique<AABBVolume>(Vector3(1.5f, 1.5f, 1.5f)));
        GameObject* boxObj = world.AddGameObject(std::move(box));
        GameObject* ahead = AddSphere(world, Vector3(10, 0, 0), 1.0f, "ahead");
        const Ray r(Vector3(0, 0, 0), Vector3(1, 0, 0));

        RaycastSettings off;
        RayCollision hit;
        ASSERT_TRUE(world.RaycastClosest(r, hit, off));
        EXPECT_EQ(hit.node, ahead);
        std::vector<RayCollision> all;
        EXPECT_EQ(world.RaycastAll(r, all, off), 1u);

        RaycastSettings on;
        on.hitFromInside = true;
        RayCollision inside;
        ASSERT_TRUE(world.RaycastClosest(r, inside, on));
        EXPECT_EQ(inside.node, around);  // distance tie at 0: the lower world ID
        EXPECT_EQ(inside.rayDistance, 0.0f);
        EXPECT_EQ(inside.collidedAt, Vector3(0, 0, 0));
        EXPECT_EQ(inside.normal, Vector3(-1, 0, 0));
        ASSERT_EQ(world.RaycastAll(r, all, on), 3u);
        EXPECT_EQ(all[0].node, around);
        EXPECT_EQ(all[1].node, boxObj);
        EXPECT_EQ(all[2].node, ahead);
        EXPECT_EQ(all[1].rayDistance, 0.0f);
        RayCollision any;
        EXPECT_TRUE(world.RaycastAny(r, any, on));
    }

    TEST(WorldRaycastPolicy, MaxDistanceIsInclusive) {
        // o-->  (10, r 1): the hit is at 9. maxDistance 9 finds it, the float just below 9 does not.
        GameWorld world;
        GameObject* s = AddSphere(world, Vector3(10, 0, 0), 1.0f);
        const float d = Individual(AlongX(), *s).rayDistance;

        RaycastSettings exact;
        exact.maxDistance = d;
        RayCollision hit;
        ASSERT_TRUE(world.RaycastClosest(AlongX(), hit, exact));
        EXPECT_EQ(hit.rayDistance, d);
        RayCollision any;
        EXPECT_TRUE(world.RaycastAny(AlongX(), any, exact));
        std::vector<RayCollision> all;
        EXPECT_EQ(world.RaycastAll(AlongX(), all, exact), 1u);
        std::vector<RayCollision> ref;
        EXPECT_EQ(world.RaycastExhaustive(AlongX(), exact, RaycastMode::Closest, ref), 1u);

        RaycastSettings shorter;
        shorter.maxDistance = std::nextafter(d, 0.0f);
        RayCollision none;
        EXPECT_FALSE(world.RaycastClosest(AlongX(), none, shorter));
        EXPECT_FALSE(world.RaycastAny(AlongX(), none, shorter));
        EXPECT_EQ(world.RaycastAll(AlongX(), all, shorter), 0u);
        EXPECT_EQ(world.RaycastExhaustive(AlongX(), shorter, RaycastMode::All, ref), 0u);
    }

    TEST(WorldRaycastPolicy, ZeroMaxDistanceStillCountsSurfaceHitAtZero) {
        // o on the surface of a sphere at x = 10 (r 1), moving inward: a hit at 0, inside a 0 range.
        GameWorld world;
        GameObject* s = AddSphere(world, Vector3(10, 0, 0), 1.0f);
        const Ray r(Vector3(9, 0, 0), Vector3(1, 0, 0));
        RaycastSettings zero;
        zero.maxDistance = 0.0f;
        RayCollision hit;
        ASSERT_TRUE(world.RaycastClosest(r, hit, zero));
        EXPECT_EQ(hit.node, s);
        EXPECT_EQ(hit.rayDistance, 0.0f);
    }

    TEST(WorldRaycastPolicy, NegativeOrNaNMaxDistanceFindsNothing) {
        // o inside nothing, on the surface of one sphere, in front of another: no range, no hits.
        GameWorld world;
        AddSphere(world, Vector3(10, 0, 0), 1.0f);
        AddSphere(world, Vector3(-1, 0, 0), 1.0f);  // the origin is on its surface, the ray leaves it
        for (float bad : {-1.0f, -1e-30f, -FMax, -Inf, NaN}) {
            RaycastSettings s;
            s.maxDistance = bad;
            s.hitFromInside = true;
            RayCollision hit;
            EXPECT_FALSE(world.RaycastClosest(AlongX(), hit, s)) << bad;
            EXPECT_FALSE(world.RaycastAny(AlongX(), hit, s)) << bad;
            std::vector<RayCollision> all(2);
            EXPECT_EQ(world.RaycastAll(AlongX(), all, s), 0u) << bad;
            EXPECT_TRUE(all.empty());
            for (RaycastMode mode : {RaycastMode::Closest, RaycastMode::Any, RaycastMode::All}) {
                EXPECT_EQ(world.RaycastExhaustive(AlongX(), s, mode, all), 0u) << bad;
            }
        }
    }

    TEST(WorldRaycastPolicy, InactiveObjectsAreNeverHit) {
        // Row of spheres with the nearest switched off: the next one is hit; all off: nothing.
        Row row;
        row.at10->SetActive(false);
        RayCollision hit;
        ASSERT_TRUE(row.world.Raycast(AlongX(), hit, true));
        EXPECT_EQ(hit.node, row.at20);
        row.at20->SetActive(false);
        row.at30->SetActive(false);
        RayCollision none = Sentinel(nullptr);
        EXPECT_FALSE(row.world.Raycast(AlongX(), none, false));
        ExpectSentinel(none, nullptr);
        EXPECT_FALSE(row.world.RaycastAny(AlongX(), hit));
        std::vector<RayCollision> all;
        EXPECT_EQ(row.world.RaycastAll(AlongX(), all), 0u);
        row.at20->SetActive(true);
        ASSERT_TRUE(row.world.RaycastClosest(AlongX(), hit));
        EXPECT_EQ(hit.node, row.at20);
    }

    TEST(WorldRaycastPolicy, ObjectsWithoutVolumesAreNeverHit) {
        // An object without a volume right on the ray at x = 5, a sphere beyond at 10.
        GameWorld world;
        auto bare = std::make_unique<GameObject>("bare");
        bare->GetTransform().SetPosition(Vector3(5, 0, 0));
        world.AddGameObject(std::move(bare));
        GameObject* s = AddSphere(world, Vector3(10, 0, 0), 1.0f);
        RayCollision hit;
        ASSERT_TRUE(world.Raycast(AlongX(), hit, false));
        EXPECT_EQ(hit.node, s);
        std::vector<RayCollision> all;
        EXPECT_EQ(world.RaycastAll(AlongX(), all), 1u);
        // The sphere's volume taken away: nothing left to hit.
        s->SetBoundingVolume(std::unique_ptr<NCL::CSC8503::CollisionVolume>());
        EXPECT_FALSE(world.RaycastClosest(AlongX(), hit));
    }

    TEST(WorldRaycastPolicy, InvalidRaysHitNothing) {
        // A sphere round the origin and one ahead: rays with zero, NaN or infinite parts find none.
        GameWorld world;
        AddSphere(world, Vector3(0, 0, 0), 2.0f);
        AddSphere(world, Vector3(10, 0, 0), 1.0f);
        const Ray bad[] = {
            Ray(),
            Ray(Vector3(0, 0, 0), Vector3(0, 0, 0)),
            Ray(Vector3(0, 0, 0), Vector3(NaN, 0, 0)),
            Ray(Vector3(0, 0, 0), Vector3(Inf, 0, 0)),
            Ray(Vector3(NaN, 0, 0), Vector3(1, 0, 0)),
            Ray(Vector3(-Inf, 0, 0), Vector3(1, 0, 0)),
        };
        int marker = 0;
        for (const Ray& r : bad) {
            EXPECT_FALSE(r.IsValid());
            for (bool closest : {true, false}) {
                RayCollision c = Sentinel(&marker);
                EXPECT_FALSE(world.Raycast(r, c, closest));
                ExpectSentinel(c, &marker);
            }
            for (bool inside : {false, true}) {
                RaycastSettings s;
                s.hitFromInside = inside;
                RayCollision c;
                EXPECT_FALSE(world.RaycastClosest(r, c, s));
                EXPECT_FALSE(world.RaycastAny(r, c, s));
                std::vector<RayCollision> all(1);
                EXPECT_EQ(world.RaycastAll(r, all, s), 0u);
                EXPECT_TRUE(all.empty());
                for (RaycastMode mode : {RaycastMode::Closest, RaycastMode::Any, RaycastMode::All}) {
                    EXPECT_EQ(world.RaycastExhaustive(r, s, mode, all), 0u);
                }
            }
        }
    }

    TEST(WorldRaycastPolicy, FarFromOriginStillPicksNearest) {
        // The row of spheres moved 1e4 along every axis: same answer as at the origin.
        GameWorld world;
        const Vector3 offset(1e4f, 1e4f, 1e4f);
        AddSphere(world, offset + Vector3(30, 0, 0), 1.0f);
        GameObject* nearest = AddSphere(world, offset + Vector3(10, 0, 0), 1.0f);
        AddSphere(world, offset + Vector3(20, 0, 0), 1.0f);
        const Ray r(offset, Vector3(1, 0, 0));
        RayCollision hit;
        ASSERT_TRUE(world.Raycast(r, hit, true));
        EXPECT_EQ(hit.node, nearest);
        // 1e-2: float spacing at 1e4 is about 1e-3.
        EXPECT_NEAR(hit.rayDistance, 9.0f, 1e-2f);
    }
}
