#pragma once
// Shared by the acceleration-structure tests (WorldBVHUpdateTests.cpp, WorldBVHBuildTests.cpp):
// random objects of every volume kind (some without a volume), and the check that the accelerated
// queries equal RaycastExhaustive bit for bit on random rays.
#include "WorldRaycastPropertySupport.h"

namespace WorldBVHTestSupport {
    using namespace WorldRaycastPropertySupport;
    using NCL::CSC8503::RaycastMode;

    using RandomScene::Scaled;

    // A volume of any kind, None included (an object without one), sizes in [0.3, 3).
    inline std::unique_ptr<NCL::CSC8503::CollisionVolume> RandomVolume(std::mt19937& rng) {
        return RandomScene::RandomVolume(rng, RandomScene::RandomKind(rng, RandomScene::kAllKinds), 0.3f, 3.0f);
    }
    inline GameObject* AddRandom(GameWorld& world, std::mt19937& rng, float extent) {
        auto o = std::make_unique<GameObject>();
        o->SetBoundingVolume(RandomVolume(rng));
        o->GetTransform().SetPosition(RandomPoint(rng, extent)).SetOrientation(RandomOrientation(rng));
        return world.AddGameObject(std::move(o));
    }

    inline bool Identical(const RayCollision& a, const RayCollision& b) { return IdenticalBits(a, b); }

    // Closest, any and all for `count` random rays against the reference; returns the mismatches.
    inline int Mismatches(const GameWorld& world, std::mt19937& rng, float extent, int count) {
        int bad = 0;
        for (int i = 0; i < count; ++i) {
            const Ray r(RandomPoint(rng, extent * 1.2f), RandomUnitVector(rng));
            RaycastSettings s;
            s.hitFromInside = i % 3 == 0;
            s.layerMask = AllLayers;
            std::vector<RayCollision> ref, refAll;
            world.RaycastExhaustive(r, s, RaycastMode::Closest, ref);
            world.RaycastExhaustive(r, s, RaycastMode::All, refAll);
            RayCollision c, a;
            std::vector<RayCollision> all;
            const bool hit = world.RaycastClosest(r, c, s);
            const bool any = world.RaycastAny(r, a, s);
            world.RaycastAll(r, all, s);
            bool ok = hit == !ref.empty() && (!hit || Identical(c, ref[0])) && any == hit && all.size() == refAll.size();
            for (size_t k = 0; ok && k < all.size(); ++k) {
                ok = Identical(all[k], refAll[k]);
            }
            bad += ok ? 0 : 1;
        }
        return bad;
    }
}
