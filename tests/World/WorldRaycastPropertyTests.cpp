// Brute force as the oracle: for thousands of random rays over random worlds (spheres, AABBs,
// rotated OBBs, capsules, exact duplicates, inactive objects, objects without volumes, random
// layers, gaps in the IDs), every world query must agree with the individual shape tests
// CollisionDetection::RayIntersection run one object at a time and filtered by hand.
#include "WorldRaycastPropertySupport.h"

#include <gtest/gtest.h>

namespace WorldRaycastPropertyTests {
    using namespace WorldRaycastPropertySupport;

    TEST(WorldRaycastProperty, ClosestEqualsMinimumOverIndividualTests) {
        // Random rays through random worlds: the nearest admitted individual hit, ties by world ID.
        int hits = 0;
        int ties = 0;        // the two nearest at exactly the same distance
        int atLimit = 0;     // an admitted hit exactly at maxDistance
        int fromInside = 0;  // nearest hit at 0 from inside a volume
        ForEachCase(4001, 5, 1500, [&](const RandomWorld& w, const Case& c) {
            RayCollision got;
            const bool found = w.world.RaycastClosest(c.ray, got, c.settings);
            ASSERT_EQ(found, !c.expected.empty());
            if (found) {
                ++hits;
                EXPECT_TRUE(SameHit(got, c.expected.front()));
                ties += c.expected.size() > 1 &&
                        c.expected[0].collision.rayDistance == c.expected[1].collision.rayDistance;
                atLimit += c.expected.back().collision.rayDistance == c.settings.maxDistance;
                fromInside += c.expected.front().collision.rayDistance == 0.0f;
            }
        });
        // The generator must exercise hits (about half the rays aim at an object) and the edges.
        EXPECT_GT(hits, 1000);
        EXPECT_GT(ties, 10);
        EXPECT_GT(atLimit, 50);
        EXPECT_GT(fromInside, 50);
        RecordProperty("hits", hits);
        RecordProperty("ties", ties);
        RecordProperty("at_limit", atLimit);
        RecordProperty("from_inside", fromInside);
    }

    TEST(WorldRaycastProperty, AnyHitsExactlyWhenClosestDoesWithAGenuineHit) {
        // Random rays: RaycastAny agrees with RaycastClosest on hit / miss and reports a real hit
        // of an admitted object within range.
        ForEachCase(4002, 5, 1500, [&](const RandomWorld& w, const Case& c) {
            RayCollision closest;
            RayCollision any;
            const bool foundClosest = w.world.RaycastClosest(c.ray, closest, c.settings);
            const bool foundAny = w.world.RaycastAny(c.ray, any, c.settings);
            ASSERT_EQ(foundAny, foundClosest);
            ASSERT_EQ(foundAny, !c.expected.empty());
            if (foundAny) {
                const auto it = std::find_if(c.expected.begin(), c.expected.end(),
                                             [&](const Hit& h) { return h.object == any.node; });
                ASSERT_NE(it, c.expected.end()) << "RaycastAny reported an object that is not an admitted hit";
                EXPECT_TRUE(SameHit(any, *it));
                EXPECT_LE(any.rayDistance, c.settings.maxDistance);
                EXPECT_GE(any.rayDistance, closest.rayDistance);
            }
        });
    }

    TEST(WorldRaycastProperty, AllIsSortedCompleteAndOneEntryPerObject) {
        // Random rays: RaycastAll is exactly the admitted individual hits, sorted by (distance, ID).
        size_t longest = 0;
        ForEachCase(4003, 5, 1500, [&](const RandomWorld& w, const Case& c) {
            std::vector<RayCollision> all(2);  // stale contents must be replaced
            const size_t n = w.world.RaycastAll(c.ray, all, c.settings);
            ASSERT_EQ(n, all.size());
            ASSERT_EQ(n, c.expected.size());
            longest = std::max(longest, n);
            std::set<const void*> nodes;
            for (size_t i = 0; i < n; ++i) {
                EXPECT_TRUE(SameHit(all[i], c.expected[i])) << "entry " << i;
                EXPECT_TRUE(nodes.insert(all[i].node).second) << "object listed twice";
                if (i > 0) {
                    const auto* prev = static_cast<GameObject*>(all[i - 1].node);
                    const auto* cur = static_cast<GameObject*>(all[i].node);
                    EXPECT_TRUE(all[i - 1].rayDistance < all[i].rayDistance ||
                                (all[i - 1].rayDistance == all[i].rayDistance && prev->GetWorldID() < cur->GetWorldID()))
                        << "entries " << i - 1 << " and " << i << " out of order";
                }
            }
        });
        EXPECT_GE(longest, 4u);  // some rays pass through several objects
    }

    TEST(WorldRaycastProperty, ExhaustiveAgreesWithClosestAnyAndAll) {
        // Random rays: the reference loop in each mode gives what the three queries give.
        ForEachCase(4004, 4, 1000, [&](const RandomWorld& w, const Case& c) {
            std::vector<RayCollision> ref;
            ASSERT_EQ(w.world.RaycastExhaustive(c.ray, c.settings, RaycastMode::Closest, ref), c.expected.empty() ? 0u : 1u);
            ASSERT_EQ(ref.size(), c.expected.empty() ? 0u : 1u);
            RayCollision closest;
            ASSERT_EQ(w.world.RaycastClosest(c.ray, closest, c.settings), !ref.empty());
            if (!ref.empty()) {
                EXPECT_TRUE(SameHit(ref[0], c.expected.front()));
                EXPECT_EQ(ref[0].node, closest.node);
                EXPECT_EQ(ref[0].rayDistance, closest.rayDistance);
            }

            ASSERT_EQ(w.world.RaycastExhaustive(c.ray, c.settings, RaycastMode::Any, ref), c.expected.empty() ? 0u : 1u);
            if (!ref.empty()) {
                const Hit* own = FindIndividual(c, ref[0].node);
                ASSERT_NE(own, nullptr);
                EXPECT_TRUE(Passes(*own->object, c.settings));
                EXPECT_TRUE(SameHit(ref[0], *own));
                EXPECT_LE(ref[0].rayDistance, c.settings.maxDistance);
            }

            std::vector<RayCollision> all;
            w.world.RaycastAll(c.ray, all, c.settings);
            ASSERT_EQ(w.world.RaycastExhaustive(c.ray, c.settings, RaycastMode::All, ref), c.expected.size());
            ASSERT_EQ(ref.size(), all.size());
            for (size_t i = 0; i < ref.size(); ++i) {
                EXPECT_EQ(ref[i].node, all[i].node) << "entry " << i;
                EXPECT_EQ(ref[i].rayDistance, all[i].rayDistance) << "entry " << i;
                EXPECT_TRUE(SameHit(ref[i], c.expected[i])) << "entry " << i;
            }
        });
    }

}
