// The world queries against brute force (WorldRaycastPropertySupport.h): the tutorial's Raycast over
// every layer, distance ties to the lower world ID, and what is never reported.
#include "WorldRaycastPropertySupport.h"

#include <gtest/gtest.h>

namespace WorldRaycastTieTests {
    using namespace WorldRaycastPropertySupport;

    TEST(WorldRaycastProperty, TutorialRaycastMatchesBruteForceOverAllLayers) {
        // Random rays through the tutorial's entry point: every layer, no hits from inside; the
        // closest mode is the brute-force minimum, the first-hit mode a genuine hit.
        ForEachCase(4005, 4, 1000, [&](const RandomWorld& w, const Case& c) {
            RaycastSettings tutorial;
            tutorial.layerMask = AllLayers;
            const std::vector<Hit> expected = Expected(IndividualHits(w.world, c.ray, false), tutorial);
            RayCollision closest;
            ASSERT_EQ(w.world.Raycast(c.ray, closest, true), !expected.empty());
            if (!expected.empty()) {
                EXPECT_TRUE(NearestUpToTies(closest, expected, expected.front()));
            }
            RayCollision first;
            ASSERT_EQ(w.world.Raycast(c.ray, first, false), !expected.empty());
            if (!expected.empty()) {
                const auto it = std::find_if(expected.begin(), expected.end(),
                                             [&](const Hit& h) { return h.object == first.node; });
                ASSERT_NE(it, expected.end());
                EXPECT_TRUE(SameHit(first, *it));
            }
            // The same ray ignoring the object it hit: the nearest of the rest (or nothing).
            if (!expected.empty()) {
                std::vector<Hit> rest;
                for (const Hit& h : expected) {
                    if (h.object != closest.node) {
                        rest.push_back(h);
                    }
                }
                RayCollision next;
                ASSERT_EQ(w.world.Raycast(c.ray, next, true, static_cast<GameObject*>(closest.node)), !rest.empty());
                if (!rest.empty()) {
                    EXPECT_TRUE(NearestUpToTies(next, rest, rest.front()));
                }
            }
        });
    }

    TEST(WorldRaycastProperty, DistanceTiesGoToLowerWorldID) {
        // Exact copies stacked on one spot, added in a shuffled order after removals: Closest
        // and All[0] name the lowest ID, All lists the copies in increasing ID.
        std::mt19937 rng(4006);
        for (int trial = 0; trial < 50; ++trial) {
            GameWorld world;
            Recipe r = RandomRecipe(rng);
            r.kind = RandomScene::RandomKind(rng, RandomScene::kAnalyticKinds);
            if (r.kind == VolumeKind::Capsule) {
                r.size = Vector3(2.0f, 1.0f, 0.0f);
            } else {
                r.size = Vector3(1.5f, 1.0f, 2.0f);
            }
            std::vector<GameObject*> copies;
            for (int i = 0; i < 5; ++i) {
                copies.push_back(world.AddGameObject(Make(r)));
            }
            // Shuffle IDs against storage order: remove some and add them back.
            for (int i = 0; i < 3; ++i) {
                GameObject* o = copies[size_t(UniformInt(rng, 0, 4))];
                world.AddGameObject(world.RemoveGameObject(o));
            }
            int lowest = std::numeric_limits<int>::max();
            for (GameObject* o : copies) {
                lowest = std::min(lowest, o->GetWorldID());
            }
            const Vector3 from = r.position + RandomUnitVector(rng) * 15.0f;
            const Ray ray(from, r.position - from);
            RayCollision hit;
            ASSERT_TRUE(world.RaycastClosest(ray, hit));
            EXPECT_EQ(static_cast<GameObject*>(hit.node)->GetWorldID(), lowest);
            std::vector<RayCollision> all;
            ASSERT_EQ(world.RaycastAll(ray, all), 5u);
            for (size_t i = 1; i < all.size(); ++i) {
                EXPECT_EQ(all[i].rayDistance, all[0].rayDistance);
                EXPECT_LT(static_cast<GameObject*>(all[i - 1].node)->GetWorldID(),
                          static_cast<GameObject*>(all[i].node)->GetWorldID());
            }
            std::vector<RayCollision> ref;
            ASSERT_EQ(world.RaycastExhaustive(ray, RaycastSettings{}, RaycastMode::Closest, ref), 1u);
            EXPECT_EQ(static_cast<GameObject*>(ref[0].node)->GetWorldID(), lowest);
        }
    }

    TEST(WorldRaycastProperty, InactiveAndVolumelessObjectsAreNeverReported) {
        // Random rays with every filter open: nothing inactive or without a volume ever comes back.
        ForEachCase(4007, 3, 800, [&](const RandomWorld& w, const Case& c) {
            RaycastSettings open;
            open.layerMask = AllLayers;
            open.hitFromInside = c.settings.hitFromInside;
            std::vector<RayCollision> all;
            w.world.RaycastAll(c.ray, all, open);
            for (const RayCollision& h : all) {
                const auto* o = static_cast<const GameObject*>(h.node);
                EXPECT_TRUE(o->IsActive());
                EXPECT_NE(o->GetBoundingVolume(), nullptr);
            }
            RayCollision any;
            if (w.world.RaycastAny(c.ray, any, open)) {
                EXPECT_TRUE(static_cast<const GameObject*>(any.node)->IsActive());
            }
        });
    }
}
