#pragma once
// How a world query keeps hits, one collector per mode with the same interface (Jolt's
// CollisionCollectorImpl.h), so that one traversal serves every mode; ties go to the lower world
// ID. EarlyOutDistance() is the furthest distance still wanted (tests are seeded with it, the
// traversal prunes beyond it); AddHit(hit, worldID) offers a hit within it; ShouldEarlyOut() says
// the query is answered. GameWorld::RaycastExhaustive, their oracle, does not use them.
#include "Ray.h"
#include "RaycastSettings.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace NCL::CSC8503 {
    class GameObject;

    // The filters of every fast-path query, on the values a slot copies from its object: active
    // and layer as one bit mask (0 when inactive), and the ignore list by object pointer.
    class RayQueryFilter {
    public:
        explicit RayQueryFilter(const RaycastSettings& settings) : settings(settings) {}
        bool Passes(uint32_t filterBits, const GameObject* object) const {
            return (filterBits & settings.layerMask) != 0 &&
                   (settings.ignore.empty() ||
                    std::find(settings.ignore.begin(), settings.ignore.end(), object) == settings.ignore.end());
        }

    private:
        const RaycastSettings& settings;
    };

    // The nearest hit; equal distances go to the lower world ID.
    class ClosestHitCollector {
    public:
        explicit ClosestHitCollector(float maxDistance) : limit(maxDistance) {}
        float EarlyOutDistance() const { return limit; }
        void AddHit(const RayCollision& c, int worldID) {
            if (!found || c.rayDistance < best.rayDistance || (c.rayDistance == best.rayDistance && worldID < bestID)) {
                best = c;
                bestID = worldID;
                found = true;
                limit = c.rayDistance;
            }
        }
        static constexpr bool ShouldEarlyOut() { return false; }
        bool HadHit() const { return found; }
        const RayCollision& Hit() const { return best; }

    private:
        RayCollision best;
        float limit;
        int bestID = 0;
        bool found = false;
    };

    // Some hit within range, with an early out at the first.
    class AnyHitCollector {
    public:
        explicit AnyHitCollector(float maxDistance) : limit(maxDistance) {}
        float EarlyOutDistance() const { return limit; }
        void AddHit(const RayCollision& c, int /*worldID*/) {
            hit = c;
            found = true;
        }
        bool ShouldEarlyOut() const { return found; }
        bool HadHit() const { return found; }
        const RayCollision& Hit() const { return hit; }

    private:
        RayCollision hit;
        float limit;
        bool found = false;
    };

    // Every hit within range; AppendSorted() hands them out by distance, then world ID.
    class AllHitCollector {
    public:
        explicit AllHitCollector(float maxDistance) : limit(maxDistance) {}
        float EarlyOutDistance() const { return limit; }
        void AddHit(const RayCollision& c, int worldID) { hits.push_back({c, worldID}); }
        static constexpr bool ShouldEarlyOut() { return false; }
        // Appends the hits to `out`, sorted by distance, then world ID.
        void AppendSorted(std::vector<RayCollision>& out) {
            std::sort(hits.begin(), hits.end(), [](const Entry& a, const Entry& b) {
                return a.hit.rayDistance != b.hit.rayDistance ? a.hit.rayDistance < b.hit.rayDistance : a.id < b.id;
            });
            for (const Entry& e : hits) {
                out.push_back(e.hit);
            }
        }

    private:
        struct Entry {
            RayCollision hit;
            int id;
        };
        std::vector<Entry> hits;
        float limit;
    };
}
