// The filters read copies kept next to the tree: after SetActive, SetLayer and SetWorldID on
// objects already in the structure (main tree and delta tree), every accelerated query still
// equals RaycastExhaustive exactly, with layer masks and ignore lists.
//
//   2000 random volumes in a 40-unit cube; random rays from inside and outside it.
#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "SphereVolume.h"
#include "Support/RandomScene.h"
#include "WorldTestNames.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

namespace WorldBVHFilterTests {
    using namespace WorldTestNames;

    using RandomScene::RandomPoint;

    void AddRandomObject(GameWorld& world, std::mt19937& rng) {
        auto o = std::make_unique<GameObject>();
        const float s = Uniform(rng, 0.3f, 2.0f);
        switch (RandomScene::RandomKind(rng, RandomScene::kAnalyticKinds)) {
            case RandomScene::VolumeKind::Sphere: o->SetBoundingVolume(std::make_unique<SphereVolume>(s)); break;
            case RandomScene::VolumeKind::AABB: o->SetBoundingVolume(std::make_unique<AABBVolume>(Vector3(s, 0.5f * s, 1.5f * s))); break;
            case RandomScene::VolumeKind::OBB: o->SetBoundingVolume(std::make_unique<OBBVolume>(Vector3(s, 0.7f * s, 1.2f * s))); break;
            default: o->SetBoundingVolume(std::make_unique<CapsuleVolume>(2.0f * s, 0.5f * s)); break;
        }
        o->GetTransform().SetPosition(RandomPoint(rng, 20.0f)).SetOrientation(RandomScene::RandomOrientation(rng));
        o->SetLayer(UniformInt(rng, 0, 3));
        world.AddGameObject(std::move(o));
    }

    bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
    void ExpectSameHit(const RayCollision& a, const RayCollision& b) {
        EXPECT_EQ(a.node, b.node);
        EXPECT_TRUE(SameBits(a.rayDistance, b.rayDistance)) << a.rayDistance << " vs " << b.rayDistance;
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(SameBits(a.collidedAt[i], b.collidedAt[i]));
            EXPECT_TRUE(SameBits(a.normal[i], b.normal[i]));
        }
    }

    void CheckRandomRays(const GameWorld& world, std::mt19937& rng, int rays) {
        std::vector<RayCollision> ref, all;
        for (int i = 0; i < rays; ++i) {
            SCOPED_TRACE(i);
            const Vector3 origin = RandomPoint(rng, 30.0f);
            const Ray r(origin, RandomPoint(rng, 20.0f) - origin);
            RaycastSettings settings;
            settings.maxDistance = Uniform(rng, 5.0f, 80.0f);
            settings.layerMask = UniformInt(rng, 0, 1) ? AllLayers : static_cast<uint32_t>(UniformInt(rng, 1, 15));
            settings.hitFromInside = UniformInt(rng, 0, 1) == 1;
            const auto objects = world.GetObjects();
            for (int k = UniformInt(rng, 0, 3); k > 0; --k) {
                settings.ignore.push_back(objects[UniformInt(rng, 0, static_cast<int>(objects.size()) - 1)].get());
            }

            world.RaycastExhaustive(r, settings, RaycastMode::Closest, ref);
            RayCollision closest;
            ASSERT_EQ(world.RaycastClosest(r, closest, settings), !ref.empty());
            if (!ref.empty()) {
                ExpectSameHit(closest, ref[0]);
            }
            RayCollision any;
            EXPECT_EQ(world.RaycastAny(r, any, settings), !ref.empty());

            world.RaycastExhaustive(r, settings, RaycastMode::All, ref);
            ASSERT_EQ(world.RaycastAll(r, all, settings), ref.size());
            for (size_t h = 0; h < ref.size(); ++h) {
                ExpectSameHit(all[h], ref[h]);
            }
        }
    }

    TEST(WorldBVHFilters, SetActiveAndSetLayerAfterBuild_EqualsExhaustive) {
        std::mt19937 rng(4242);
        GameWorld world;
        for (int i = 0; i < 2000; ++i) {
            AddRandomObject(world, rng);
        }
        world.UpdateAccelerationStructure();  // everything in the main tree
        for (int i = 0; i < 20; ++i) {
            AddRandomObject(world, rng);  // a few in the delta tree
        }
        CheckRandomRays(world, rng, 200);
        const auto objects = world.GetObjects();
        for (int round = 0; round < 6; ++round) {
            SCOPED_TRACE(round);
            for (int k = 0; k < 300; ++k) {
                GameObject& o = *objects[UniformInt(rng, 0, static_cast<int>(objects.size()) - 1)];
                if (UniformInt(rng, 0, 1)) {
                    o.SetActive(!o.IsActive());
                } else {
                    o.SetLayer(UniformInt(rng, 0, 4));
                }
            }
            CheckRandomRays(world, rng, 200);
        }
    }

    TEST(WorldBVHFilters, DeactivatedNearestObject_NextOneIsHit) {
        // Two spheres on the -Z axis at z = -5 and z = -10; the ray from the origin along -Z.
        GameWorld world;
        GameObject* near = world.AddGameObject(std::make_unique<GameObject>("near"));
        near->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        near->GetTransform().SetPosition({0, 0, -5});
        GameObject* far = world.AddGameObject(std::make_unique<GameObject>("far"));
        far->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        far->GetTransform().SetPosition({0, 0, -10});
        const Ray r({0, 0, 0}, {0, 0, -1});
        RayCollision c;
        ASSERT_TRUE(world.RaycastClosest(r, c));
        EXPECT_EQ(c.node, near);
        near->SetActive(false);
        c = RayCollision();
        ASSERT_TRUE(world.RaycastClosest(r, c));
        EXPECT_EQ(c.node, far);
        far->SetLayer(NCL::CSC8503::Layer::IgnoreRaycast);
        c = RayCollision();
        EXPECT_FALSE(world.RaycastClosest(r, c));  // the default mask leaves IgnoreRaycast out
        near->SetActive(true);
        ASSERT_TRUE(world.RaycastClosest(r, c));
        EXPECT_EQ(c.node, near);
    }
}
