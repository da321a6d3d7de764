#pragma once
// Shared by the world-query property tests (WorldRaycastPropertyTests.cpp, WorldRaycastTieTests.cpp):
// random worlds and cases, and brute force as the oracle: every object's own shape test, filtered
// by hand.
#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "Layers.h"
#include "OBBVolume.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "SphereVolume.h"
#include "Support/RandomScene.h"
#include "WorldTestNames.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace WorldRaycastPropertySupport {
    using namespace WorldTestNames;

    constexpr float FMax = std::numeric_limits<float>::max();

    using RandomScene::Chance;
    using RandomScene::RandomOrientation;
    using RandomScene::RandomPoint;
    using RandomScene::RandomUnitVector;
    using RandomScene::VolumeKind;

    // What one object was made of, so that an exact duplicate can be made.
    struct Recipe {
        VolumeKind kind = VolumeKind::Sphere;  // an analytic solid or None
        Vector3 position;
        Quaternion orientation;
        Vector3 size;  // sphere: x = r; boxes: half sizes; capsule: x = half height, y = radius
    };

    inline std::unique_ptr<GameObject> Make(const Recipe& r) {
        auto o = std::make_unique<GameObject>(RandomScene::KindName(r.kind));
        o->GetTransform().SetPosition(r.position).SetOrientation(r.orientation);
        switch (r.kind) {
            case VolumeKind::Sphere: o->SetBoundingVolume(std::make_unique<SphereVolume>(r.size.x)); break;
            case VolumeKind::AABB: o->SetBoundingVolume(std::make_unique<AABBVolume>(r.size)); break;
            case VolumeKind::OBB: o->SetBoundingVolume(std::make_unique<OBBVolume>(r.size)); break;
            case VolumeKind::Capsule: o->SetBoundingVolume(std::make_unique<CapsuleVolume>(r.size.x, r.size.y)); break;
            default: break;
        }
        return o;
    }

    inline Recipe RandomRecipe(std::mt19937& rng) {
        Recipe r;
        r.kind = Chance(rng, 0.05f) ? VolumeKind::None : RandomScene::RandomKind(rng, RandomScene::kAnalyticKinds);
        r.position = RandomPoint(rng, 20.0f);
        r.orientation = RandomOrientation(rng);
        switch (r.kind) {
            case VolumeKind::Sphere: r.size = Vector3(Uniform(rng, 0.3f, 4.0f), 0, 0); break;
            case VolumeKind::Capsule: {
                const float radius = Uniform(rng, 0.3f, 2.0f);
                r.size = Vector3(radius + Uniform(rng, 0.0f, 3.0f), radius, 0);
                break;
            }
            default: r.size = RandomScene::RandomVector(rng, 0.3f, 4.0f);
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

    // The settings the batch and tile tests run under, by variant: 0 the defaults; 1 a reach of
    // 50 with hits from inside; 2 the Default layer only, object 5 of `world` ignored.
    inline RaycastSettings SettingsVariant(int variant, const GameWorld& world) {
        RaycastSettings settings;
        if (variant == 1) {
            settings.maxDistance = 50.0f;
            settings.hitFromInside = true;
        } else if (variant == 2) {
            settings.layerMask = LayerBit(Layer::Default);
            settings.ignore.push_back(world.GetObjects()[5].get());
        }
        return settings;
    }

    struct Hit {
        GameObject* object;
        RayCollision collision;
    };

    inline bool ByDistanceThenID(const Hit& a, const Hit& b) {
        if (a.collision.rayDistance != b.collision.rayDistance) {
            return a.collision.rayDistance < b.collision.rayDistance;
        }
        return a.object->GetWorldID() < b.object->GetWorldID();
    }

    // Every object's own hit, by the shape test alone, with nothing filtered.
    inline std::vector<Hit> IndividualHits(const GameWorld& world, const Ray& r, bool hitFromInside) {
        std::vector<Hit> hits;
        for (const auto& o : world.GetObjects()) {
            RayCollision c;
            if (CD::RayIntersection(r, *o, c, hitFromInside)) {
                hits.push_back({o.get(), c});
            }
        }
        return hits;
    }

    inline bool Passes(const GameObject& o, const RaycastSettings& s) {
        return o.IsActive() && o.GetBoundingVolume() != nullptr && (LayerBit(o.GetLayer()) & s.layerMask) != 0 &&
               std::find(s.ignore.begin(), s.ignore.end(), &o) == s.ignore.end();
    }

    // The expected answer for RaycastAll: individual hits that pass the filters and lie within
    // maxDistance (inclusive; NaN and negative admit nothing), sorted by distance then world ID.
    inline std::vector<Hit> Expected(const std::vector<Hit>& individual, const RaycastSettings& s) {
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
    inline Case RandomCase(const RandomWorld& w, std::mt19937& rng) {
        const auto& objects = w.world.GetObjects();
        const auto pick = [&]() { return UniformInt(rng, 0, int(objects.size()) - 1); };
        Vector3 origin;
        const float o = Uniform(rng, 0.0f, 1.0f);
        if (o < 0.4f) {
            origin = RandomPoint(rng, 30.0f);
        } else if (o < 0.7f) {
            origin = w.centres[size_t(pick())] + RandomPoint(rng, 0.2f);
        } else {
            origin = RandomUnitVector(rng) * Uniform(rng, 30.0f, 60.0f);
        }
        Vector3 dir;
        const float d = Uniform(rng, 0.0f, 1.0f);
        if (d < 0.5f) {
            dir = (w.centres[size_t(pick())] + RandomPoint(rng, 1.0f)) - origin;
            if (dir.Length() < 1e-3f) {
                dir = RandomUnitVector(rng);
            }
        } else if (d < 0.9f) {
            dir = RandomUnitVector(rng);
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
    inline const Hit* FindIndividual(const Case& c, const void* object) {
        for (const Hit& h : c.individual) {
            if (h.object == object) {
                return &h;
            }
        }
        return nullptr;
    }

    // Same node, and the same distance, point and normal bit for bit.
    inline bool IdenticalBits(const RayCollision& a, const RayCollision& b) {
        return a.node == b.node && std::memcmp(&a.rayDistance, &b.rayDistance, sizeof(float)) == 0 &&
               std::memcmp(&a.collidedAt, &b.collidedAt, sizeof(a.collidedAt)) == 0 &&
               std::memcmp(&a.normal, &b.normal, sizeof(a.normal)) == 0;
    }

    // Same node, exactly the same distance, and the same point and normal (1e-5 of the point's
    // magnitude: allowed to differ only if the world query rounds differently).
    inline testing::AssertionResult SameHit(const RayCollision& got, const Hit& want) {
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
    inline testing::AssertionResult NearestUpToTies(const RayCollision& got, const std::vector<Hit>& expected,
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
    inline void ForEachCase(unsigned seed, int worlds, int rays, const std::function<void(const RandomWorld&, const Case&)>& check) {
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

}
