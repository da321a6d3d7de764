#include "WorldBVH.h"

#include "CollisionVolume.h"
#include "GameObject.h"
#include "RayCollectors.h"
#include "RayPrimitives.h"
#include "WorldBounds.h"

#if NCL_BVH_SSE2
#include <xmmintrin.h>
#endif

using namespace NCL::CSC8503;

void WorldBVH::CopyFilters(const GameObject& o, SlotShape& s) {
    s.filterBits = o.IsActive() ? LayerBit(o.GetLayer()) : 0u;
    s.worldID = o.GetWorldID();
}

WorldBVH::SlotShape WorldBVH::MakeSlot(const GameObject& o) {
    SlotShape s;
    s.object = const_cast<GameObject*>(&o);
    CopyFilters(o, s);
    if (const CollisionVolume* v = o.GetBoundingVolume()) {
        s.shape = v->MakePlainShape(o.GetConstTransform());
    }
    return s;
}

// As CollisionDetection::RayIntersection(r, object, ...) on the object the copy was taken from.
bool WorldBVH::TestSlot(const Ray& r, const SlotShape& s, RayCollision& c, bool hitFromInside) {
    if (s.shape.kind == PlainShape::Live) {
        const CollisionVolume* v = s.object->GetBoundingVolume();
        if (!v || !v->Raycast(r, s.object->GetConstTransform(), c, hitFromInside)) {
            return false;
        }
    } else if (!CollisionDetection::RayPlainShapeIntersection(r, s.shape, c, hitFromInside)) {
        return false;
    }
    c.node = s.object;
    return true;
}

template <class VisitFn>
bool WorldBVH::Visit(const Ray& r, float& tmax, VisitFn&& visit) const {
    for (GameObject* o : always) {
        SlotShape s;
        s.shape.kind = PlainShape::Live;
        s.object = o;
        CopyFilters(*o, s);
        if (visit(s, tmax)) {
            return true;
        }
    }
    const BVHRay br = PrepareWorldRay(r);
    auto onSlot = [&](const auto& slots) {
        return [&](uint32_t slot, float& t) {
            const SlotShape& s = slots[slot];
            return s.shape.kind != PlainShape::None && visit(s, t);
        };
    };
    auto pre = [&](const auto& slots) {
        return [&](uint32_t first, uint32_t count) {
#if NCL_BVH_SSE2
            for (uint32_t i = 0; i < count; ++i) {
                _mm_prefetch(reinterpret_cast<const char*>(&slots[first + i]), _MM_HINT_T0);
            }
#else
            (void)slots, (void)first, (void)count;
#endif
        };
    };
    return deltaTree.Traverse(br, tmax, onSlot(deltaShapes), pre(deltaShapes)) ||
           mainTree.Traverse(br, tmax, onSlot(mainSlots), pre(mainSlots));
}

template <class Collector>
void WorldBVH::Collect(const Ray& r, const RaycastSettings& settings, Collector& collector) const {
    const RayQueryFilter filter(settings);
    float tmax = collector.EarlyOutDistance();
    Visit(r, tmax, [&](const SlotShape& s, float& t) {
        RayCollision c;
        c.rayDistance = t;  // seeded with the distance still wanted, as the exhaustive loop
        if (!filter.Passes(s.filterBits, s.object) || !TestSlot(r, s, c, settings.hitFromInside)) {
            return false;
        }
        collector.AddHit(c, s.worldID);
        t = collector.EarlyOutDistance();
        return collector.ShouldEarlyOut();
    });
}

bool WorldBVH::Closest(const Ray& r, const RaycastSettings& settings, RayCollision& closest) const {
    ClosestHitCollector collector(settings.maxDistance);
    Collect(r, settings, collector);
    if (collector.HadHit()) {
        closest = collector.Hit();
    }
    return collector.HadHit();
}

bool WorldBVH::Any(const Ray& r, const RaycastSettings& settings, RayCollision& hit) const {
    AnyHitCollector collector(settings.maxDistance);
    Collect(r, settings, collector);
    if (collector.HadHit()) {
        hit = collector.Hit();
    }
    return collector.HadHit();
}

void WorldBVH::All(const Ray& r, const RaycastSettings& settings, std::vector<RayCollision>& hits) const {
    AllHitCollector collector(settings.maxDistance);
    Collect(r, settings, collector);
    collector.AppendSorted(hits);
}
