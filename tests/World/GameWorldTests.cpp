// GameWorld as an owner: IDs, adding, removing, clearing, lookup and iteration, and that objects
// no longer in the world are never hit.
#include "CollisionVolume.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "Ray.h"
#include "SphereVolume.h"
#include "WorldTestNames.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <vector>

namespace GameWorldTests {
    using namespace WorldTestNames;
    using NCL::CSC8503::Layer::Default;

    // Counts how many of its kind have been destroyed.
    class CountedObject : public GameObject {
    public:
        explicit CountedObject(int& deaths) : GameObject("counted"), deaths(deaths) {}
        ~CountedObject() override { ++deaths; }

    private:
        int& deaths;
    };

    // A volume that records its destruction; deleted through CollisionVolume*.
    class CountedVolume : public CollisionVolume {
    public:
        explicit CountedVolume(int& deaths) : CollisionVolume(VolumeType::Invalid), deaths(deaths) {}
        ~CountedVolume() override { ++deaths; }

    private:
        int& deaths;
    };

    // A unit sphere at `pos`.
    std::unique_ptr<GameObject> SphereAt(const Vector3& pos, const char* name = "sphere") {
        auto o = std::make_unique<GameObject>(name);
        o->GetTransform().SetPosition(pos);
        o->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        return o;
    }

    // The ray along +X from the origin, through every sphere placed on the X axis.
    Ray AlongX() { return Ray(Vector3(0, 0, 0), Vector3(1, 0, 0)); }

    TEST(GameWorldOwnership, AddAssignsIncreasingUniqueIDs) {
        // Ten objects added one after another: each ID larger than the one before.
        GameWorld world;
        int last = -1;
        std::set<int> seen;
        for (int i = 0; i < 10; ++i) {
            auto o = std::make_unique<GameObject>();
            GameObject* raw = o.get();
            EXPECT_EQ(raw->GetWorldID(), -1);
            GameObject* added = world.AddGameObject(std::move(o));
            EXPECT_EQ(added, raw);
            EXPECT_GT(added->GetWorldID(), last);
            EXPECT_GE(added->GetWorldID(), 0);
            last = added->GetWorldID();
            EXPECT_TRUE(seen.insert(last).second);
        }
        EXPECT_EQ(world.GetObjectCount(), 10u);
        EXPECT_EQ(world.GetObjects().size(), 10u);
    }

    TEST(GameWorldOwnership, TutorialRawPointerAddTakesOwnership) {
        // The tutorial's AddGameObject(new GameObject()): the world deletes it.
        int deaths = 0;
        {
            GameWorld world;
            GameObject* added = world.AddGameObject(new CountedObject(deaths));
            ASSERT_NE(added, nullptr);
            EXPECT_GE(added->GetWorldID(), 0);
            EXPECT_EQ(deaths, 0);
        }
        EXPECT_EQ(deaths, 1);
    }

    TEST(GameWorldOwnership, AddingNullIsIgnored) {
        // A null object: nothing added, nullptr returned.
        GameWorld world;
        EXPECT_EQ(world.AddGameObject(std::unique_ptr<GameObject>()), nullptr);
        EXPECT_EQ(world.AddGameObject(static_cast<GameObject*>(nullptr)), nullptr);
        EXPECT_EQ(world.GetObjectCount(), 0u);
    }

    TEST(GameWorldOwnership, RemoveReturnsOwnershipAndResetsID) {
        // Three objects; the middle one taken out keeps living in the caller's hands.
        int deaths = 0;
        GameWorld world;
        world.AddGameObject(std::make_unique<GameObject>("a"));
        GameObject* b = world.AddGameObject(std::make_unique<CountedObject>(deaths));
        world.AddGameObject(std::make_unique<GameObject>("c"));
        const int bID = b->GetWorldID();

        std::unique_ptr<GameObject> back = world.RemoveGameObject(b);
        ASSERT_EQ(back.get(), b);
        EXPECT_EQ(back->GetWorldID(), -1);
        EXPECT_EQ(deaths, 0);
        EXPECT_EQ(world.GetObjectCount(), 2u);
        EXPECT_EQ(world.GetObjectByID(bID), nullptr);
        for (const auto& o : world.GetObjects()) {
            EXPECT_NE(o.get(), b);
        }
        back.reset();
        EXPECT_EQ(deaths, 1);
    }

    TEST(GameWorldOwnership, RemoveOfObjectNotInWorldReturnsNull) {
        // An object that was never added, one removed already, one in another world, and nullptr.
        GameWorld world;
        GameWorld other;
        GameObject stranger;
        GameObject* mine = world.AddGameObject(std::make_unique<GameObject>());
        GameObject* theirs = other.AddGameObject(std::make_unique<GameObject>());
        EXPECT_EQ(world.RemoveGameObject(&stranger), nullptr);
        EXPECT_EQ(world.RemoveGameObject(nullptr), nullptr);
        EXPECT_EQ(world.RemoveGameObject(theirs), nullptr);
        EXPECT_EQ(other.GetObjectCount(), 1u);
        auto once = world.RemoveGameObject(mine);
        EXPECT_NE(once, nullptr);
        EXPECT_EQ(world.RemoveGameObject(mine), nullptr);
    }

    TEST(GameWorldOwnership, DiscardedRemoveResultDeletesObject) {
        // RemoveGameObject's result thrown away: the object is gone.
        int deaths = 0;
        GameWorld world;
        GameObject* o = world.AddGameObject(std::make_unique<CountedObject>(deaths));
        (void)world.RemoveGameObject(o);
        EXPECT_EQ(deaths, 1);
        EXPECT_EQ(world.GetObjectCount(), 0u);
    }

    TEST(GameWorldOwnership, ReAddedObjectGetsAFreshID) {
        // Removed and added again: a new ID, larger than every one handed out before.
        GameWorld world;
        GameObject* a = world.AddGameObject(std::make_unique<GameObject>("a"));
        GameObject* b = world.AddGameObject(std::make_unique<GameObject>("b"));
        const int aID = a->GetWorldID();
        const int bID = b->GetWorldID();
        GameObject* again = world.AddGameObject(world.RemoveGameObject(a));
        ASSERT_EQ(again, a);
        EXPECT_NE(a->GetWorldID(), aID);
        EXPECT_GT(a->GetWorldID(), bID);
        EXPECT_EQ(world.GetObjectByID(aID), nullptr);
        EXPECT_EQ(world.GetObjectByID(a->GetWorldID()), a);
    }

    TEST(GameWorldOwnership, ClearDeletesEverythingAndNeverReusesIDs) {
        // Five objects, cleared, five more: the new IDs are all above the old ones.
        int deaths = 0;
        GameWorld world;
        int highest = -1;
        for (int i = 0; i < 5; ++i) {
            highest = world.AddGameObject(std::make_unique<CountedObject>(deaths))->GetWorldID();
        }
        world.Clear();
        EXPECT_EQ(deaths, 5);
        EXPECT_EQ(world.GetObjectCount(), 0u);
        for (int id = 0; id <= highest; ++id) {
            EXPECT_EQ(world.GetObjectByID(id), nullptr);
        }
        for (int i = 0; i < 5; ++i) {
            const int id = world.AddGameObject(std::make_unique<GameObject>())->GetWorldID();
            EXPECT_GT(id, highest);
            highest = id;
        }
    }

    TEST(GameWorldOwnership, DestroyingWorldDeletesObjectsAndTheirVolumes) {
        // Objects and volumes are deleted through their base pointers (virtual destructors).
        int objectDeaths = 0;
        int volumeDeaths = 0;
        {
            GameWorld world;
            for (int i = 0; i < 3; ++i) {
                auto o = std::make_unique<CountedObject>(objectDeaths);
                o->SetBoundingVolume(std::make_unique<CountedVolume>(volumeDeaths));
                world.AddGameObject(std::move(o));
            }
        }
        EXPECT_EQ(objectDeaths, 3);
        EXPECT_EQ(volumeDeaths, 3);
    }

    TEST(GameWorldOwnership, ReplacingOrClearingVolumeDeletesTheOldOne) {
        // SetBoundingVolume takes ownership; a new volume or nullptr frees the old one.
        int deaths = 0;
        GameObject o;
        o.SetBoundingVolume(new CountedVolume(deaths));
        o.SetBoundingVolume(std::make_unique<CountedVolume>(deaths));
        EXPECT_EQ(deaths, 1);
        o.SetBoundingVolume(std::unique_ptr<CollisionVolume>());
        EXPECT_EQ(deaths, 2);
        EXPECT_EQ(o.GetBoundingVolume(), nullptr);
    }

    TEST(GameWorldLookup, GetObjectByIDFindsEachObjectAndNothingElse) {
        // Twenty objects; every ID maps back to its object, other IDs to nullptr.
        GameWorld world;
        std::vector<GameObject*> added;
        for (int i = 0; i < 20; ++i) {
            added.push_back(world.AddGameObject(std::make_unique<GameObject>()));
        }
        for (GameObject* o : added) {
            EXPECT_EQ(world.GetObjectByID(o->GetWorldID()), o);
        }
        EXPECT_EQ(world.GetObjectByID(-1), nullptr);
        EXPECT_EQ(world.GetObjectByID(added.back()->GetWorldID() + 1), nullptr);
        EXPECT_EQ(world.GetObjectByID(1 << 30), nullptr);
    }

    TEST(GameWorldLookup, OperateOnContentsVisitsEveryObjectOnce) {
        // Twelve objects, four removed: the eight left are each visited exactly once.
        GameWorld world;
        std::vector<GameObject*> added;
        for (int i = 0; i < 12; ++i) {
            added.push_back(world.AddGameObject(std::make_unique<GameObject>()));
        }
        for (int i = 0; i < 12; i += 3) {
            (void)world.RemoveGameObject(added[i]);
        }
        std::multiset<GameObject*> visited;
        world.OperateOnContents([&](GameObject* o) { visited.insert(o); });
        EXPECT_EQ(visited.size(), 8u);
        for (int i = 0; i < 12; ++i) {
            EXPECT_EQ(visited.count(added[i]), i % 3 == 0 ? 0u : 1u);
        }
        int visits = 0;
        GameWorld empty;
        empty.OperateOnContents([&](GameObject*) { ++visits; });
        EXPECT_EQ(visits, 0);
    }

    TEST(GameWorldQueries, RemovedObjectIsNeverHit) {
        // Spheres at x = 5 and x = 10 on the +X ray; the near one removed, then the far one too.
        GameWorld world;
        GameObject* nearSphere = world.AddGameObject(SphereAt(Vector3(5, 0, 0), "near"));
        GameObject* farSphere = world.AddGameObject(SphereAt(Vector3(10, 0, 0), "far"));
        auto removed = world.RemoveGameObject(nearSphere);

        RayCollision hit;
        ASSERT_TRUE(world.Raycast(AlongX(), hit, true));
        EXPECT_EQ(hit.node, farSphere);
        std::vector<RayCollision> all;
        EXPECT_EQ(world.RaycastAll(AlongX(), all), 1u);

        (void)world.RemoveGameObject(farSphere);
        RayCollision none;
        EXPECT_FALSE(world.Raycast(AlongX(), none, true));
        EXPECT_FALSE(world.Raycast(AlongX(), none, false));
        EXPECT_FALSE(world.RaycastClosest(AlongX(), none));
        EXPECT_FALSE(world.RaycastAny(AlongX(), none));
        EXPECT_EQ(world.RaycastAll(AlongX(), all), 0u);
        EXPECT_TRUE(all.empty());
    }

    TEST(GameWorldQueries, ClearedObjectsAreNeverHit) {
        // A row of spheres on the +X ray, cleared; then one new sphere behind the ray's origin.
        GameWorld world;
        for (int i = 1; i <= 5; ++i) {
            world.AddGameObject(SphereAt(Vector3(float(i) * 4.0f, 0, 0)));
        }
        RayCollision hit;
        ASSERT_TRUE(world.Raycast(AlongX(), hit, true));
        world.Clear();
        world.AddGameObject(SphereAt(Vector3(-5, 0, 0)));
        RayCollision none;
        EXPECT_FALSE(world.Raycast(AlongX(), none, true));
        EXPECT_FALSE(world.RaycastClosest(AlongX(), none));
        std::vector<RayCollision> all(3);  // replaced, not appended to
        EXPECT_EQ(world.RaycastAll(AlongX(), all), 0u);
        EXPECT_TRUE(all.empty());
    }

    TEST(GameObjectLayer, SetLayerClampsIntoRange) {
        // Layers are indices 0-31; values outside clamp to the nearest end.
        GameObject o;
        EXPECT_EQ(o.GetLayer(), Default);
        o.SetLayer(7);
        EXPECT_EQ(o.GetLayer(), 7);
        o.SetLayer(-4);
        EXPECT_EQ(o.GetLayer(), 0);
        o.SetLayer(MaxLayers);
        EXPECT_EQ(o.GetLayer(), MaxLayers - 1);
        o.SetLayer(1000);
        EXPECT_EQ(o.GetLayer(), MaxLayers - 1);
    }

    TEST(GameWorldCamera, MainCameraStartsWithTutorialDefaults) {
        // The tutorial's camera: origin, pitch 0, yaw 0, fov 45, near 1, far 100.
        GameWorld world;
        const NCL::CSC8503::Camera& c = world.GetMainCamera();
        EXPECT_EQ(c.GetPosition(), Vector3(0, 0, 0));
        EXPECT_EQ(c.GetPitch(), 0.0f);
        EXPECT_EQ(c.GetYaw(), 0.0f);
        EXPECT_EQ(c.GetFieldOfVision(), 45.0f);
        EXPECT_EQ(c.GetNearPlane(), 1.0f);
        EXPECT_EQ(c.GetFarPlane(), 100.0f);
        world.GetMainCamera().SetPitch(-20.0f);
        EXPECT_EQ(world.GetMainCamera().GetPitch(), -20.0f);
    }
}
