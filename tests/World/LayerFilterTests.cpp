// Layer masks and ignore lists in the world queries: exactly the objects whose layer bit is in the
// mask and that are not on the ignore list are reported, nothing else.
#include "GameObject.h"
#include "Sampler.h"
#include "GameWorld.h"
#include "Layers.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "SphereVolume.h"
#include "WorldTestNames.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace LayerFilterTests {
    using namespace WorldTestNames;

    static_assert(LayerBit(0) == 1u);
    static_assert(LayerBit(31) == 0x80000000u);
    static_assert(LayerBit(-1) == 0u && LayerBit(32) == 0u && LayerBit(1000) == 0u);
    static_assert(AllLayers == 0xFFFFFFFFu);
    static_assert(DefaultRaycastLayers == (AllLayers & ~(1u << Layer::IgnoreRaycast)));

    // One unit sphere per layer on the +X axis, the sphere of layer L at x = 3 (L + 1), so that
    // the +X ray from the origin meets them in layer order.
    struct LayeredRow {
        GameWorld world;
        std::vector<GameObject*> byLayer;
        LayeredRow() {
            for (int l = 0; l < MaxLayers; ++l) {
                auto o = std::make_unique<GameObject>("layer" + std::to_string(l));
                o->GetTransform().SetPosition(Vector3(3.0f * float(l + 1), 0, 0));
                o->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
                o->SetLayer(l);
                byLayer.push_back(world.AddGameObject(std::move(o)));
            }
        }
    };
    Ray AlongX() { return Ray(Vector3(0, 0, 0), Vector3(1, 0, 0)); }

    // The layers, in hit order, of every object RaycastAll reports.
    std::vector<int> LayersHit(const GameWorld& world, const RaycastSettings& s) {
        std::vector<RayCollision> hits;
        world.RaycastAll(AlongX(), hits, s);
        std::vector<int> layers;
        for (const RayCollision& h : hits) {
            layers.push_back(static_cast<const GameObject*>(h.node)->GetLayer());
        }
        return layers;
    }
    std::vector<int> LayersIn(LayerMask mask) {
        std::vector<int> layers;
        for (int l = 0; l < MaxLayers; ++l) {
            if (mask & LayerBit(l)) {
                layers.push_back(l);
            }
        }
        return layers;
    }

    TEST(LayerFilter, DefaultMaskExcludesOnlyIgnoreRaycast) {
        // 32 spheres in a row, one per layer: default settings see 31 of them, all but layer 2.
        LayeredRow row;
        std::vector<int> expected;
        for (int l = 0; l < MaxLayers; ++l) {
            if (l != Layer::IgnoreRaycast) {
                expected.push_back(l);
            }
        }
        EXPECT_EQ(LayersHit(row.world, RaycastSettings{}), expected);
        EXPECT_EQ(RaycastSettings{}.layerMask, DefaultRaycastLayers);

        RaycastSettings all;
        all.layerMask = AllLayers;
        EXPECT_EQ(LayersHit(row.world, all).size(), size_t(MaxLayers));
    }

    TEST(LayerFilter, IgnoreRaycastObjectInFrontDoesNotBlock) {
        // o--> (IgnoreRaycast at 5) (Default at 10): the closest hit by default is the one behind.
        GameWorld world;
        for (float x : {5.0f, 10.0f}) {
            auto o = std::make_unique<GameObject>();
            o->GetTransform().SetPosition(Vector3(x, 0, 0));
            o->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
            o->SetLayer(x < 7.0f ? Layer::IgnoreRaycast : Layer::Default);
            world.AddGameObject(std::move(o));
        }
        RayCollision hit;
        ASSERT_TRUE(world.RaycastClosest(AlongX(), hit));
        EXPECT_EQ(static_cast<GameObject*>(hit.node)->GetLayer(), Layer::Default);
        RayCollision any;
        ASSERT_TRUE(world.RaycastAny(AlongX(), any));
        EXPECT_EQ(static_cast<GameObject*>(any.node)->GetLayer(), Layer::Default);
    }

    TEST(LayerFilter, SingleLayerMaskFindsOnlyThatLayer) {
        // The row of 32; a mask of one bit picks exactly the sphere on that layer, in every query.
        LayeredRow row;
        for (int l = 0; l < MaxLayers; ++l) {
            RaycastSettings s;
            s.layerMask = LayerBit(l);
            EXPECT_EQ(LayersHit(row.world, s), std::vector<int>{l});
            RayCollision hit;
            ASSERT_TRUE(row.world.RaycastClosest(AlongX(), hit, s));
            EXPECT_EQ(hit.node, row.byLayer[size_t(l)]);
            RayCollision any;
            ASSERT_TRUE(row.world.RaycastAny(AlongX(), any, s));
            EXPECT_EQ(any.node, row.byLayer[size_t(l)]);
            std::vector<RayCollision> ref;
            ASSERT_EQ(row.world.RaycastExhaustive(AlongX(), s, RaycastMode::Closest, ref), 1u);
            EXPECT_EQ(ref[0].node, row.byLayer[size_t(l)]);
        }
    }

    TEST(LayerFilter, EmptyMaskFindsNothing) {
        // The row of 32 and a mask with no bits.
        LayeredRow row;
        RaycastSettings s;
        s.layerMask = 0;
        RayCollision hit;
        EXPECT_FALSE(row.world.RaycastClosest(AlongX(), hit, s));
        EXPECT_FALSE(row.world.RaycastAny(AlongX(), hit, s));
        EXPECT_TRUE(LayersHit(row.world, s).empty());
    }

    TEST(LayerFilter, RandomMasksExcludeExactlyUnmaskedLayers) {
        // The row of 32 under 500 random masks: the hits are exactly the set bits, nearest first.
        LayeredRow row;
        std::mt19937 rng(5001);
        for (int i = 0; i < 500; ++i) {
            RaycastSettings s;
            s.layerMask = LayerMask(rng()) & LayerMask(rng());  // sparser masks too
            const std::vector<int> expected = LayersIn(s.layerMask);
            ASSERT_EQ(LayersHit(row.world, s), expected) << "mask 0x" << std::hex << s.layerMask;
            RayCollision hit;
            ASSERT_EQ(row.world.RaycastClosest(AlongX(), hit, s), !expected.empty());
            if (!expected.empty()) {
                EXPECT_EQ(hit.node, row.byLayer[size_t(expected.front())]);
            }
        }
    }

    TEST(LayerFilter, ChangingLayerTakesEffectAtOnce) {
        // The row of 32; the sphere on layer 0 moved to IgnoreRaycast disappears from default queries.
        LayeredRow row;
        RayCollision hit;
        ASSERT_TRUE(row.world.RaycastClosest(AlongX(), hit));
        EXPECT_EQ(hit.node, row.byLayer[0]);
        row.byLayer[0]->SetLayer(Layer::IgnoreRaycast);
        ASSERT_TRUE(row.world.RaycastClosest(AlongX(), hit));
        EXPECT_EQ(hit.node, row.byLayer[1]);
    }

    TEST(IgnoreFilter, IgnoreListExcludesExactlyThoseObjects) {
        // The row of 32 (every layer admitted) with random ignore lists: the rest, in order.
        LayeredRow row;
        std::mt19937 rng(5002);
        for (int i = 0; i < 300; ++i) {
            RaycastSettings s;
            s.layerMask = AllLayers;
            std::vector<bool> ignored(size_t(MaxLayers), false);
            const int n = NCL::Maths::UniformInt(rng, 0, MaxLayers);
            for (int k = 0; k < n; ++k) {
                const int l = NCL::Maths::UniformInt(rng, 0, MaxLayers - 1);
                s.ignore.push_back(row.byLayer[size_t(l)]);  // repeats allowed
                ignored[size_t(l)] = true;
            }
            std::vector<int> expected;
            for (int l = 0; l < MaxLayers; ++l) {
                if (!ignored[size_t(l)]) {
                    expected.push_back(l);
                }
            }
            ASSERT_EQ(LayersHit(row.world, s), expected) << "trial " << i;
            RayCollision hit;
            ASSERT_EQ(row.world.RaycastClosest(AlongX(), hit, s), !expected.empty());
            if (!expected.empty()) {
                EXPECT_EQ(hit.node, row.byLayer[size_t(expected.front())]);
            }
            RayCollision any;
            ASSERT_EQ(row.world.RaycastAny(AlongX(), any, s), !expected.empty());
            if (!expected.empty()) {
                EXPECT_FALSE(ignored[size_t(static_cast<GameObject*>(any.node)->GetLayer())]);
            }
        }
    }

    TEST(IgnoreFilter, StrangersAndNullInIgnoreListChangeNothing) {
        // Ignoring nullptr and objects from no world or another world: every sphere still hit.
        LayeredRow row;
        GameObject stranger;
        GameWorld other;
        GameObject* elsewhere = other.AddGameObject(std::make_unique<GameObject>());
        RaycastSettings s;
        s.layerMask = AllLayers;
        s.ignore = {nullptr, &stranger, elsewhere};
        EXPECT_EQ(LayersHit(row.world, s).size(), size_t(MaxLayers));
    }

    TEST(IgnoreFilter, IgnoreAndLayerMaskCombine) {
        // The row of 32: mask of even layers, layers 0 and 4 ignored -> 2, 6, 8, ... 30.
        LayeredRow row;
        RaycastSettings s;
        s.layerMask = 0x55555555u;
        s.ignore = {row.byLayer[0], row.byLayer[4], row.byLayer[5]};
        std::vector<int> expected;
        for (int l = 2; l < MaxLayers; l += 2) {
            if (l != 4) {
                expected.push_back(l);
            }
        }
        EXPECT_EQ(LayersHit(row.world, s), expected);
        std::vector<RayCollision> ref;
        EXPECT_EQ(row.world.RaycastExhaustive(AlongX(), s, RaycastMode::All, ref), expected.size());
    }
}
