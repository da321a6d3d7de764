// No stale answer: objects move, rotate, change volume, are added, removed and cleared between
// queries, and after every change the accelerated queries still equal RaycastExhaustive exactly.
// Also: the batch query equals one-at-a-time calls, on 1, 2 and 4 threads.
#include "WorldBVHTestSupport.h"

#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "SphereVolume.h"
#include "WorldTestNames.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

namespace WorldBVHUpdateTests {
    using namespace WorldBVHTestSupport;
    using namespace WorldTestNames;

    std::vector<GameObject*> Objects(const GameWorld& world) {
        std::vector<GameObject*> out;
        for (const auto& o : world.GetObjects()) {
            out.push_back(o.get());
        }
        return out;
    }

    // One sphere, queried, then moved away: the ray that hit it must now miss.
    TEST(WorldBVHUpdate, MovedObject_IsFoundWhereItIsNow) {
        GameWorld world;
        auto o = std::make_unique<GameObject>();
        o->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        o->GetTransform().SetPosition(Vector3(0, 0, -10));
        GameObject* s = world.AddGameObject(std::move(o));
        for (int i = 0; i < 100; ++i) {  // others, so that the sphere lives in a real tree
            auto other = std::make_unique<GameObject>();
            other->SetBoundingVolume(std::make_unique<SphereVolume>(0.5f));
            other->GetTransform().SetPosition(Vector3(50.0f + float(i), 0, 0));
            world.AddGameObject(std::move(other));
        }
        const Ray r(Vector3(0, 0, 0), Vector3(0, 0, -1));
        RayCollision c;
        ASSERT_TRUE(world.RaycastClosest(r, c));
        EXPECT_EQ(c.node, s);
        s->GetTransform().SetPosition(Vector3(0, 10, -10));
        EXPECT_FALSE(world.RaycastClosest(r, c));
        s->GetTransform() = Transform(s->GetTransform()).SetPosition(Vector3(0, 0, -20));  // assignment notifies
        ASSERT_TRUE(world.RaycastClosest(r, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 19.0f);
        s->SetBoundingVolume(std::make_unique<SphereVolume>(5.0f));  // a new volume too
        ASSERT_TRUE(world.RaycastClosest(r, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 15.0f);
        s->SetBoundingVolume(nullptr);
        EXPECT_FALSE(world.RaycastClosest(r, c));
        s->SetBoundingVolume(std::make_unique<AABBVolume>(Vector3(1, 1, 1)));
        ASSERT_TRUE(world.RaycastClosest(r, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 19.0f);
        // An OBB rotated after the query: its bounds grow with the rotation.
        s->SetBoundingVolume(std::make_unique<OBBVolume>(Vector3(0.1f, 0.1f, 3.0f)));
        s->GetTransform().SetPosition(Vector3(0, 2.5f, -20));
        EXPECT_FALSE(world.RaycastClosest(r, c));
        s->GetTransform().SetOrientation(Quaternion::AxisAngleToQuaternion(Vector3(1, 0, 0), 90.0f));
        ASSERT_TRUE(world.RaycastClosest(r, c));
        EXPECT_EQ(c.node, s);
    }

    // Many random edits interleaved with queries, over worlds small and large: after every edit
    // batch, the queries equal the reference.
    TEST(WorldBVHUpdate, RandomEditsInterleavedWithQueries_NeverStale) {
        std::mt19937 rng(21);
        for (const int start : {0, 10, 300, 3000}) {
            GameWorld world;
            const float extent = 10.0f + std::cbrt(float(start)) * 4.0f;
            for (int i = 0; i < start; ++i) {
                AddRandom(world, rng, extent);
            }
            std::vector<std::unique_ptr<GameObject>> removed;
            int bad = 0;
            const int rounds = start >= 3000 ? 40 : 120;
            for (int round = 0; round < rounds; ++round) {
                const int edits = UniformInt(rng, 1, round % 10 == 0 ? 400 : 12);
                for (int e = 0; e < edits; ++e) {
                    std::vector<GameObject*> objs = Objects(world);
                    GameObject* o = objs.empty() ? nullptr : objs[size_t(UniformInt(rng, 0, int(objs.size()) - 1))];
                    switch (UniformInt(rng, 0, 9)) {
                        case 0: AddRandom(world, rng, extent); break;
                        case 1:
                            if (o) removed.push_back(world.RemoveGameObject(o));
                            break;
                        case 2:
                            if (!removed.empty()) {  // back in, with a new ID
                                world.AddGameObject(std::move(removed.back()));
                                removed.pop_back();
                            }
                            break;
                        case 3:
                            if (o) o->SetBoundingVolume(RandomVolume(rng));
                            break;
                        case 4:
                            if (o) o->GetTransform().SetOrientation(RandomOrientation(rng));
                            break;
                        case 5:
                            if (o) o->SetActive(!o->IsActive());
                            break;
                        case 6:
                            if (o) o->SetLayer(UniformInt(rng, 0, 31));
                            break;
                        case 7:  // far away, then maybe back (the tree degrades, then is rebuilt)
                            if (o) o->GetTransform().SetPosition(RandomPoint(rng, extent * 4.0f));
                            break;
                        default:
                            if (o) o->GetTransform().SetPosition(o->GetTransform().GetPosition() + RandomUnitVector(rng) * 0.5f);
                    }
                }
                if (round == rounds / 2 && start < 3000) {
                    world.Clear();
                    for (int i = 0; i < start / 2; ++i) {
                        AddRandom(world, rng, extent);
                    }
                }
                if (round % 7 == 0) {
                    world.UpdateAccelerationStructure();
                }
                bad += Mismatches(world, rng, extent, Scaled(start >= 3000 ? 15 : 40));
            }
            EXPECT_EQ(bad, 0) << "world starting with " << start << " objects";
        }
    }

    // Every object moves every frame (the whole tree refits), for many frames.
    TEST(WorldBVHUpdate, EverythingMovesEveryFrame_RefitsAndRebuilds) {
        std::mt19937 rng(22);
        GameWorld world;
        for (int i = 0; i < 1000; ++i) {
            AddRandom(world, rng, 40.0f);
        }
        std::vector<Vector3> velocity;
        for (size_t i = 0; i < world.GetObjectCount(); ++i) {
            velocity.push_back(RandomUnitVector(rng) * Uniform(rng, 0.0f, 3.0f));
        }
        int bad = 0;
        for (int frame = 0; frame < 30; ++frame) {
            size_t i = 0;
            for (GameObject* o : Objects(world)) {
                o->GetTransform().SetPosition(o->GetTransform().GetPosition() + velocity[i++]);
            }
            bad += Mismatches(world, rng, 40.0f + frame * 3.0f, Scaled(30));
        }
        EXPECT_EQ(bad, 0);
        EXPECT_GE(world.GetAccelerationStats().fullBuilds, 2u);  // the spreading degraded the tree
    }

    // Many adds, then the first query builds the tree once, lazily.
    TEST(WorldBVHUpdate, ManyAdds_BuildOnceOnFirstQuery) {
        std::mt19937 rng(23);
        GameWorld world;
        for (int i = 0; i < 2000; ++i) {
            AddRandom(world, rng, 60.0f);
        }
        EXPECT_EQ(Mismatches(world, rng, 60.0f, Scaled(50)), 0);
        const auto stats = world.GetAccelerationStats();
        EXPECT_EQ(stats.fullBuilds, 1u);
        EXPECT_EQ(stats.deltaObjects, 0u);
        EXPECT_GT(stats.mainObjects, 1400u);  // a fifth have no volume (parked)
        // A few more go to the small delta tree without a full rebuild.
        for (int i = 0; i < 20; ++i) {
            AddRandom(world, rng, 60.0f);
        }
        EXPECT_EQ(Mismatches(world, rng, 60.0f, Scaled(50)), 0);
        EXPECT_EQ(world.GetAccelerationStats().fullBuilds, 1u);
        EXPECT_GT(world.GetAccelerationStats().deltaObjects, 0u);
    }

    // Removing an object, discarding it (deleted) and clearing the world never leaves a pointer
    // to a deleted object behind.
    TEST(WorldBVHUpdate, RemoveAndClear_LeaveNothingBehind) {
        std::mt19937 rng(24);
        GameWorld world;
        for (int i = 0; i < 500; ++i) {
            AddRandom(world, rng, 20.0f);
        }
        EXPECT_EQ(Mismatches(world, rng, 20.0f, 20), 0);
        for (GameObject* o : Objects(world)) {
            if (UniformInt(rng, 0, 2) == 0) {
                world.RemoveGameObject(o);  // discarded: deleted now
            }
        }
        EXPECT_EQ(Mismatches(world, rng, 20.0f, Scaled(100)), 0);
        world.Clear();
        EXPECT_EQ(Mismatches(world, rng, 20.0f, 20), 0);
        RayCollision c;
        EXPECT_FALSE(world.RaycastClosest(Ray(Vector3(0, 0, 0), Vector3(1, 0, 0)), c));
        // A removed object keeps no link to the world: moving it changes nothing there.
        GameObject* kept = AddRandom(world, rng, 20.0f);
        std::unique_ptr<GameObject> out = world.RemoveGameObject(kept);
        out->GetTransform().SetPosition(Vector3(1, 2, 3));
        out->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        EXPECT_EQ(Mismatches(world, rng, 20.0f, 20), 0);
    }

    // The batch call gives, ray by ray, what RaycastClosest gives, on any number of threads.
    TEST(WorldBVHUpdate, Batch_EqualsOneAtATime) {
        std::mt19937 rng(25);
        GameWorld world;
        for (int i = 0; i < 3000; ++i) {
            AddRandom(world, rng, 80.0f);
        }
        std::vector<Ray> rays;
        for (int i = 0; i < Scaled(20000); ++i) {
            rays.emplace_back(RandomPoint(rng, 90.0f), RandomUnitVector(rng));
        }
        rays.emplace_back();  // an invalid ray among them
        RaycastSettings s;
        s.maxDistance = 150.0f;
        std::vector<RayCollision> expected(rays.size());
        std::vector<uint8_t> expectedHit(rays.size());
        for (size_t i = 0; i < rays.size(); ++i) {
            expectedHit[i] = world.RaycastClosest(rays[i], expected[i], s) ? 1 : 0;
        }
        for (const int threads : {1, 2, 4, 0}) {
            std::vector<RayCollision> out(rays.size());
            std::vector<uint8_t> hit(rays.size(), 7);
            world.RaycastClosestBatch(rays, out, hit, s, threads);
            int bad = 0;
            for (size_t i = 0; i < rays.size(); ++i) {
                bad += (hit[i] != expectedHit[i] || (hit[i] && !Identical(out[i], expected[i]))) ? 1 : 0;
            }
            EXPECT_EQ(bad, 0) << threads << " threads";
        }
        // Dirty before the batch: it updates first, and agrees with the reference.
        for (GameObject* o : Objects(world)) {
            o->GetTransform().SetPosition(o->GetTransform().GetPosition() + Vector3(0, 1, 0));
        }
        std::vector<RayCollision> out(rays.size());
        std::vector<uint8_t> hit(rays.size());
        world.RaycastClosestBatch(rays, out, hit, s, 2);
        int bad = 0;
        for (size_t i = 0; i < rays.size(); i += 7) {
            std::vector<RayCollision> ref;
            world.RaycastExhaustive(rays[i], s, RaycastMode::Closest, ref);
            bad += (hit[i] != (ref.empty() ? 0 : 1) || (hit[i] && !Identical(out[i], ref[0]))) ? 1 : 0;
        }
        EXPECT_EQ(bad, 0);
    }
}
