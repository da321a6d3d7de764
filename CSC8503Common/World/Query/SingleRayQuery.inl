// WorldBVH's single-ray queries (Closest, Any, All) and the slot tests every walk shares, part of
// one query path (QueryPathUnit.inl), in the path's namespace after `Lanes` and BVHTraverse.inl.
// No include guard. Names used unqualified: WorldBVHDetail's SlotShape and QueryData, the collectors.

// As CollisionDetection::RayIntersection(r, object, ...) on the object the copy was taken from.
inline bool TestSlot(const Ray& r, const WorldBVHDetail::SlotShape& s, RayCollision& c, bool hitFromInside) {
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

// An object of the `always` list as a slot: tested live, by its own volume.
inline WorldBVHDetail::SlotShape AlwaysSlot(GameObject& o) {
    WorldBVHDetail::SlotShape s;
    s.shape.kind = PlainShape::Live;
    s.object = &o;
    WorldBVHDetail::CopyFilters(o, s);
    return s;
}

// Offers slot s to the collector for ray r, as the exhaustive loop tests an object: the filters,
// then the shape test seeded with t, the distance still wanted; on a hit the collector takes it
// and t becomes its new reach. True on a hit.
template <class Collector>
bool Offer(const RayQueryFilter& filter, const Ray& r, const WorldBVHDetail::SlotShape& s, bool hitFromInside,
           Collector& collector, float& t) {
    RayCollision c;
    c.rayDistance = t;
    if (!filter.Passes(s.filterBits, s.object) || !TestSlot(r, s, c, hitFromInside)) {
        return false;
    }
    collector.AddHit(c, s.worldID);
    t = collector.EarlyOutDistance();
    return true;
}

// Walks every slot the ray may hit, calling visit(slot, tmax) (returns true to stop). With Count,
// adds the walk's nodes, leaf blocks and passed slots to *counters.
template <bool Count = false, class VisitFn>
bool Visit(const WorldBVHDetail::QueryData& d, const Ray& r, float& tmax, VisitFn&& visit,
           BVH8::TraversalCounters* counters = nullptr) {
    for (GameObject* o : d.always) {
        if (visit(AlwaysSlot(*o), tmax)) {
            return true;
        }
    }
    const BVHRay br = PrepareWorldRay(r);
    auto onSlot = [&](const WorldBVHDetail::SlotShape* slots) {
        return [&visit, slots](uint32_t slot, float& t) {
            const WorldBVHDetail::SlotShape& s = slots[slot];
            return s.shape.kind != PlainShape::None && visit(s, t);
        };
    };
    auto pre = [prefetch = d.prefetchShapes](const WorldBVHDetail::SlotShape* slots) {
        return [slots, prefetch](uint32_t first, uint32_t count) {
#if NCL_BVH_SSE2
            for (uint32_t i = 0; prefetch && i < count; ++i) {
                _mm_prefetch(reinterpret_cast<const char*>(&slots[first + i]), _MM_HINT_T0);
            }
#else
            (void)slots, (void)first, (void)count, (void)prefetch;
#endif
        };
    };
    // Parenthesised: argument-dependent lookup would also find NCL::CSC8503's copy (BVH.h), which
    // is compiled for the baseline; this must be the copy of the enclosing namespace.
    // The delta tree is empty in a world that has not changed since its last full rebuild: one
    // test instead of a call that would set up a walk.
    if (!d.deltaTree->IsEmpty() &&
        (TraverseBVH8<Lanes, Count>)(*d.deltaTree, br, tmax, onSlot(d.deltaShapes), pre(d.deltaShapes), counters)) {
        return true;
    }
    if constexpr (Lanes::QuantisedNodes) {
        if (d.mainQuantised) {
            return (TraverseNodes<Lanes, Count>)(*d.mainTree, d.mainQuantised, br, tmax, onSlot(d.mainShapes),
                                                 pre(d.mainShapes), counters);
        }
    }
    return (TraverseBVH8<Lanes, Count>)(*d.mainTree, br, tmax, onSlot(d.mainShapes), pre(d.mainShapes), counters);
}

// The one traversal of every query: filters, tests and hands hits to the collector.
template <class Collector>
void Collect(const WorldBVHDetail::QueryData& d, const Ray& r, const RaycastSettings& settings, Collector& collector) {
    const RayQueryFilter filter(settings);
    float tmax = collector.EarlyOutDistance();
    Visit(d, r, tmax, [&](const WorldBVHDetail::SlotShape& s, float& t) {
        return Offer(filter, r, s, settings.hitFromInside, collector, t) && collector.ShouldEarlyOut();
    });
}

bool Closest(const WorldBVHDetail::QueryData& d, const Ray& r, const RaycastSettings& settings, RayCollision& closest) {
    ClosestHitCollector collector(settings.maxDistance);
    Collect(d, r, settings, collector);
    if (collector.HadHit()) {
        closest = collector.Hit();
    }
    return collector.HadHit();
}

// Closest, adding to `counters` what its walk did and the shape tests it ran (slots past the filter).
bool ClosestCounted(const WorldBVHDetail::QueryData& d, const Ray& r, const RaycastSettings& settings,
                    RayCollision& closest, WorldBVHDetail::QueryCounters& counters) {
    ClosestHitCollector collector(settings.maxDistance);
    const RayQueryFilter filter(settings);
    float tmax = collector.EarlyOutDistance();
    Visit<true>(
        d, r, tmax,
        [&](const WorldBVHDetail::SlotShape& s, float& t) {
            counters.shapeTests += filter.Passes(s.filterBits, s.object) ? 1u : 0u;
            return Offer(filter, r, s, settings.hitFromInside, collector, t) && collector.ShouldEarlyOut();
        },
        &counters.walk);
    if (collector.HadHit()) {
        closest = collector.Hit();
    }
    return collector.HadHit();
}

bool Any(const WorldBVHDetail::QueryData& d, const Ray& r, const RaycastSettings& settings, RayCollision& hit) {
    AnyHitCollector collector(settings.maxDistance);
    Collect(d, r, settings, collector);
    if (collector.HadHit()) {
        hit = collector.Hit();
    }
    return collector.HadHit();
}

void All(const WorldBVHDetail::QueryData& d, const Ray& r, const RaycastSettings& settings, std::vector<RayCollision>& hits) {
    AllHitCollector collector(settings.maxDistance);
    Collect(d, r, settings, collector);
    collector.AppendSorted(hits);
}
