// Brute force as the oracle: for thousands of random rays over random worlds (spheres, AABBs,
// rotated OBBs, capsules, exact duplicates, inactive objects, objects without volumes, random
// layers, gaps in the IDs), every world query must agree with the individual shape tests
// CollisionDetection::RayIntersection run one object at a time and filtered by hand.
#include "AABBVolume.h"
#include "Sampler.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "Layers.h"
#include "OBBVolume.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "SphereVolume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace WorldRaycastPropertyTests {
    using NCL::CSC8503::AABBVolume;
    using NCL::CSC8503::CapsuleVolume;
    using NCL::CSC8503::OBBVolume;
    using NCL::CSC8503::Ray;
    using NCL::CSC8503::RayCollision;
    using NCL::CSC8503::SphereVolume;
    using NCL::CSC8503::AllLayers;
    using NCL::CSC8503::DefaultRaycastLayers;
    using NCL::CSC8503::GameObject;
    using NCL::CSC8503::GameWorld;
    using NCL::CSC8503::LayerBit;
    using NCL::CSC8503::LayerMask;
    using NCL::CSC8503::RaycastMode;
    using NCL::CSC8503::RaycastSettings;
    using NCL::Maths::Quaternion;
    using NCL::Maths::Vector3;
    namespace CD = NCL::CSC8503::CollisionDetection;
    namespace Layer = NCL::CSC8503::Layer;

    constexpr float FMax = std::numeric_limits<float>::max();

    using NCL::Maths::Uniform;
    using NCL::Maths::UniformInt;
    bool Chance(std::mt19937& rng, float p) { return Uniform(rng, 0.0f, 1.0f) < p; }

    Vector3 RandomUnit(std::mt19937& rng) {
        std::normal_distribution<float> g(0.0f, 1.0f);
        Vector3 v;
        do {
            v = Vector3(g(rng), g(rng), g(rng));
        } while (v.Length() < 1e-3f);
        return v.Normalised();
    }
    Quaternion RandomOrientation(std::mt19937& rng) {
        std::normal_distribution<float> g(0.0f, 1.0f);
        return Quaternion(g(rng), g(rng), g(rng), g(rng)).Normalised();
    }
    Vector3 RandomPoint(std::mt19937& rng, float half) {
        return {Uniform(rng, -half, half), Uniform(rng, -half, half), Uniform(rng, -half, half)};
    }

    // What one object was made of, so that an exact duplicate can be made.
    struct Recipe {
        int kind = 0;  // 0 sphere, 1 AABB, 2 OBB, 3 capsule, 4 no volume
        Vector3 position;
        Quaternion orientation;
        Vector3 size;  // sphere: x = r; boxes: half sizes; capsule: x = half height, y = radius
    };

    std::unique_ptr<GameObject> Make(const Recipe& r) {
        auto o = std::make_unique<GameObject>("k" + std::to_string(r.kind));
        o->GetTransform().SetPosition(r.position).SetOrientation(r.orientation);
        switch (r.kind) {
            case 0: o->SetBoundingVolume(std::make_unique<SphereVolume>(r.size.x)); break;
            case 1: o->SetBoundingVolume(std::make_unique<AABBVolume>(r.size)); break;
            case 2: o->SetBoundingVolume(std::make_unique<OBBVolume>(r.size)); break;
            case 3: o->SetBoundingVolume(std::make_unique<CapsuleVolume>(r.size.x, r.size.y)); break;
            default: break;
        }
        return o;
    }

    Recipe RandomRecipe(std::mt19937& rng) {
        Recipe r;
        r.kind = Chance(rng, 0.05f) ? 4 : UniformInt(rng, 0, 3);
        r.position = RandomPoint(rng, 20.0f);
        r.orientation = RandomOrientation(rng);
        switch (r.kind) {
            case 0: r.size = Vector3(Uniform(rng, 0.3f, 4.0f), 0, 0); break;
            case 3: {
                const float radius = Uniform(rng, 0.3f, 2.0f);
                r.size = Vector3(radius + Uniform(rng, 0.0f, 3.0f), radius, 0);
                break;
            }
            default: r.size = Vector3(Uniform(rng, 0.3f, 4.0f), Uniform(rng, 0.3f, 4.0f), Uniform(rng, 0.3f, 4.0f));
        }
        return r;
    }

    // A world of `count` objects: about 8% exact copies of an earlier one (distance ties), 10%
    // inactive, layers mostly Default with some IgnoreRaycast and some anywhere in 0-31; a few
    // removed (gaps in the IDs) and one removed and re-added (a fresh, larger ID).
    struct RandomWorld {
        GameWorld world;
        std::vector<std::unique_ptr<GameObject>> removed;  // kept alive so no pointer is reused
        std::vector<Vector3> centres;                      // of the objects in the world

        RandomWorld(unsigned seed, int count) {
            std::mt19937 rng(seed);
            std::vector<Recipe> recipes;
            for (int i = 0; i < count; ++i) {
                const Recipe r = (!recipes.empty() && Chance(rng, 0.08f))
                                     ? recipes[UniformInt(rng, 0, int(recipes.size()) - 1)]
                                     : RandomRecipe(rng);
                recipes.push_back(r);
                GameObject* o = world.AddGameObject(Make(r));
                o->SetActive(!Chance(rng, 0.1f));
                const float l = Uniform(rng, 0.0f, 1.0f);
                o->SetLayer(l < 0.7f ? Layer::Default : l < 0.8f ? Layer::IgnoreRaycast : UniformInt(rng, 0, 31));
            }
            std::vector<GameObject*> all;
            for (const auto& o : world.GetObjects()) {
                all.push_back(o.get());
            }
            for (int i = 0; i < 3; ++i) {
                removed.push_back(world.RemoveGameObject(all[size_t(i) * 7 + 1]));
            }
            world.AddGameObject(world.RemoveGameObject(all[4]));
            for (const auto& o : world.GetObjects()) {
                centres.push_back(o->GetTransform().GetPosition());
            }
        }
    };

    struct Hit {
        GameObject* object;
        RayCollision collision;
    };

    bool ByDistanceThenID(const Hit& a, const Hit& b) {
        if (a.collision.rayDistance != b.collision.rayDistance) {
            return a.collision.rayDistance < b.collision.rayDistance;
        }
        return a.object->GetWorldID() < b.object->GetWorldID();
    }

    // Every object's own hit, by the shape test alone, with nothing filtered.
    std::vector<Hit> IndividualHits(const GameWorld& world, const Ray& r, bool hitFromInside) {
        std::vector<Hit> hits;
        for (const auto& o : world.GetObjects()) {
            RayCollision c;
            if (CD::RayIntersection(r, *o, c, hitFromInside)) {
                hits.push_back({o.get(), c});
            }
        }
        return hits;
    }

    bool Passes(const GameObject& o, const RaycastSettings& s) {
        return o.IsActive() && o.GetBoundingVolume() != nullptr && (LayerBit(o.GetLayer()) & s.layerMask) != 0 &&
               std::find(s.ignore.begin(), s.ignore.end(), &o) == s.ignore.end();
    }

    // The expected answer for RaycastAll: individual hits that pass the filters and lie within
    // maxDistance (inclusive; NaN and negative admit nothing), sorted by distance then world ID.
    std::vector<Hit> Expected(const std::vector<Hit>& individual, const RaycastSettings& s) {
        std::vector<Hit> out;
        for (const Hit& h : individual) {
            if (Passes(*h.object, s) && h.collision.rayDistance <= s.maxDistance) {
                out.push_back(h);
            }
        }
        std::sort(out.begin(), out.end(), ByDistanceThenID);
        return out;
    }

    struct Case {
        Ray ray;
        RaycastSettings settings;
        std::vector<Hit> individual;  // unfiltered, with settings.hitFromInside
        std::vector<Hit> expected;

        std::string Describe() const {
            std::ostringstream s;
            s.precision(9);
            const Vector3& p = ray.GetPosition();
            const Vector3& d = ray.GetDirection();
            s << "ray (" << p.x << ", " << p.y << ", " << p.z << ") dir (" << d.x << ", " << d.y << ", " << d.z
              << ") maxDistance " << settings.maxDistance << " mask 0x" << std::hex << settings.layerMask << std::dec
              << " ignore " << settings.ignore.size() << " hitFromInside " << settings.hitFromInside
              << "; expected " << expected.size() << " hits";
            for (const Hit& h : expected) {
                s << " [id " << h.object->GetWorldID() << " at " << h.collision.rayDistance << "]";
            }
            return s.str();
        }
    };

    // A random ray: from anywhere, from inside an object, or from afar; aimed at an object, in a
    // random direction or along an axis (exact zeros in the direction). Random settings: any
    // maxDistance including exactly an individual hit's distance, 0, negative and NaN; default,
    // full, random and single-layer masks; random ignore lists; hitFromInside either way.
    Case RandomCase(const RandomWorld& w, std::mt19937& rng) {
        const auto& objects = w.world.GetObjects();
        const auto pick = [&]() { return UniformInt(rng, 0, int(objects.size()) - 1); };
        Vector3 origin;
        const float o = Uniform(rng, 0.0f, 1.0f);
        if (o < 0.4f) {
            origin = RandomPoint(rng, 30.0f);
        } else if (o < 0.7f) {
            origin = w.centres[size_t(pick())] + RandomPoint(rng, 0.2f);
        } else {
            origin = RandomUnit(rng) * Uniform(rng, 30.0f, 60.0f);
        }
        Vector3 dir;
        const float d = Uniform(rng, 0.0f, 1.0f);
        if (d < 0.5f) {
            dir = (w.centres[size_t(pick())] + RandomPoint(rng, 1.0f)) - origin;
            if (dir.Length() < 1e-3f) {
                dir = RandomUnit(rng);
            }
        } else if (d < 0.9f) {
            dir = RandomUnit(rng);
        } else {
            dir = Vector3();
            dir[UniformInt(rng, 0, 2)] = Chance(rng, 0.5f) ? 1.0f : -1.0f;
        }

        Case c{Ray(origin, dir), {}, {}, {}};
        RaycastSettings& s = c.settings;
        s.hitFromInside = Chance(rng, 0.5f);
        c.individual = IndividualHits(w.world, c.ray, s.hitFromInside);

        const float m = Uniform(rng, 0.0f, 1.0f);
        if (m < 0.4f) {
            s.maxDistance = FMax;
        } else if (m < 0.7f) {
            s.maxDistance = Uniform(rng, 0.0f, 60.0f);
        } else if (m < 0.85f && !c.individual.empty()) {
            s.maxDistance = c.individual[size_t(UniformInt(rng, 0, int(c.individual.size()) - 1))].collision.rayDistance;
        } else if (m < 0.9f) {
            s.maxDistance = 0.0f;
        } else if (m < 0.95f) {
            s.maxDistance = -Uniform(rng, 0.0f, 10.0f) - 1e-6f;
        } else {
            s.maxDistance = std::numeric_limits<float>::quiet_NaN();
        }

        const float l = Uniform(rng, 0.0f, 1.0f);
        s.layerMask = l < 0.4f ? DefaultRaycastLayers
                    : l < 0.6f ? AllLayers
                    : l < 0.9f ? LayerMask(rng())
                               : LayerBit(Chance(rng, 0.5f) ? Layer::Default : UniformInt(rng, 0, 31));

        if (Chance(rng, 0.5f)) {
            const int n = UniformInt(rng, 1, 5);
            for (int i = 0; i < n; ++i) {
                s.ignore.push_back(objects[size_t(pick())].get());
            }
            if (!c.individual.empty() && Chance(rng, 0.5f)) {
                s.ignore.push_back(c.individual[size_t(UniformInt(rng, 0, int(c.individual.size()) - 1))].object);
            }
        }
        c.expected = Expected(c.individual, s);
        return c;
    }

    // The hit recorded for `object` by its own shape test, or nullptr.
    const Hit* FindIndividual(const Case& c, const void* object) {
        for (const Hit& h : c.individual) {
            if (h.object == object) {
                return &h;
            }
        }
        return nullptr;
    }

    // Same node, exactly the same distance, and the same point and normal (1e-5 of the point's
    // magnitude: allowed to differ only if the world query rounds differently).
    testing::AssertionResult SameHit(const RayCollision& got, const Hit& want) {
        if (got.node != want.object) {
            return testing::AssertionFailure() << "node " << got.node << " (id "
                                               << (got.node ? static_cast<GameObject*>(got.node)->GetWorldID() : -2)
                                               << ") vs id " << want.object->GetWorldID();
        }
        if (got.rayDistance != want.collision.rayDistance) {
            return testing::AssertionFailure() << "distance " << got.rayDistance << " vs "
                                               << want.collision.rayDistance << " (id " << want.object->GetWorldID() << ")";
        }
        const float tol = 1e-5f * (1.0f + want.collision.collidedAt.Length());
        for (int i = 0; i < 3; ++i) {
            if (!(std::fabs(got.collidedAt[i] - want.collision.collidedAt[i]) <= tol) ||
                !(std::fabs(got.normal[i] - want.collision.normal[i]) <= 1e-5f)) {
                return testing::AssertionFailure() << "point or normal differs for id " << want.object->GetWorldID();
            }
        }
        return testing::AssertionSuccess();
    }

    // For the tutorial's Raycast, whose closest mode names no tie rule: `got` is the hit of some
    // object among `expected` whose distance equals `nearest`'s.
    testing::AssertionResult NearestUpToTies(const RayCollision& got, const std::vector<Hit>& expected,
                                             const Hit& nearest) {
        for (const Hit& h : expected) {
            if (h.object == got.node) {
                if (h.collision.rayDistance != nearest.collision.rayDistance) {
                    return testing::AssertionFailure() << "id " << h.object->GetWorldID() << " at "
                                                       << h.collision.rayDistance << " is not the nearest ("
                                                       << nearest.collision.rayDistance << ")";
                }
                return SameHit(got, h);
            }
        }
        return testing::AssertionFailure() << "reported object is not an admitted hit";
    }

    // Runs `rays` random cases over each of `worlds` random worlds, stopping at the first failure.
    void ForEachCase(unsigned seed, int worlds, int rays, const std::function<void(const RandomWorld&, const Case&)>& check) {
        for (int wi = 0; wi < worlds; ++wi) {
            const RandomWorld w(seed + unsigned(wi) * 101u, 48);
            std::mt19937 rng(seed * 7919u + unsigned(wi));
            for (int i = 0; i < rays; ++i) {
                const Case c = RandomCase(w, rng);
                SCOPED_TRACE("world " + std::to_string(wi) + " ray " + std::to_string(i) + ": " + c.Describe());
                check(w, c);
                if (testing::Test::HasFailure()) {
                    return;
                }
            }
        }
    }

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
            r.kind = UniformInt(rng, 0, 3);
            if (r.kind == 3) {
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
            const Vector3 from = r.position + RandomUnit(rng) * 15.0f;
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
