#include "WorldBVH.h"

#include "GameObject.h"
#include "WorldBounds.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <thread>

using namespace NCL::CSC8503;

namespace {
    // The index of a Delta object added while the main tree was empty (PushDelta): beyond every
    // delta slot.
    constexpr uint32_t NoDeltaSlot = (1u << 28) - 1;

    // Threads for a build of n objects: the machine's, as the batch query's default, at most 8;
    // NCL_BVH_BUILD_THREADS=k (1 to 64) sets the count instead, for measuring one-thread builds.
    // The tree is the same whatever the count (BVH.h).
    unsigned BuildThreads(size_t n) {
        static const unsigned asked = []() {
            const char* s = std::getenv("NCL_BVH_BUILD_THREADS");
            const long k = s && *s ? std::strtol(s, nullptr, 10) : 0;
            return k >= 1 && k <= 64 ? static_cast<unsigned>(k) : 0u;
        }();
        if (n < 8192) {
            return 1u;
        }
        return asked > 0 ? asked : std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
    }

    // Writes a slot record, one whole cache line, past the caches where SSE2 allows (MOVNTDQ): the
    // build writes the slots in input order, scattered over the array, and a plain store would
    // first read each line in. FinishLineStores() orders them before anything the thread does next.
    void StoreLine(WorldBVHDetail::SlotShape& to, const WorldBVHDetail::SlotShape& from) {
#if NCL_BVH_SSE2
        static_assert(sizeof(WorldBVHDetail::SlotShape) == 64 && alignof(WorldBVHDetail::SlotShape) == 64);
        __m128i v[4];
        std::memcpy(v, &from, sizeof(v));
        __m128i* d = reinterpret_cast<__m128i*>(&to);
        for (int k = 0; k < 4; ++k) {
            _mm_stream_si128(d + k, v[k]);
        }
#else
        to = from;
#endif
    }
    void FinishLineStores() {
#if NCL_BVH_SSE2
        _mm_sfence();
#endif
    }

    // Runs fn(part) for part in [0, parts), part 0 on the calling thread.
    template <class Fn>
    void RunParts(unsigned parts, Fn&& fn) {
        std::vector<std::jthread> helpers;
        helpers.reserve(parts - 1);
        for (unsigned p = 1; p < parts; ++p) {
            helpers.emplace_back([&fn, p]() { fn(p); });
        }
        fn(0u);
    }
}

void WorldBVHDetail::CopyFilters(const GameObject& o, SlotShape& s) {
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

WorldBVH::Tracking& WorldBVH::Track(const GameObject& o) {
    const uint32_t h = o.GetWorldHandle();
    if (h >= tracking.size()) {
        if (h >= tracking.capacity()) {
            // Doubled as resize would, the new block's pages mapped in one call (BVH.h).
            tracking.reserve(std::max<size_t>(2 * tracking.capacity(), static_cast<size_t>(h) + 1));
            PrepareForFirstWrite(tracking.data(), sizeof(Tracking) * tracking.capacity());
        }
        tracking.resize(static_cast<size_t>(h) + 1);
    }
    return tracking[h];
}

// ---- Bookkeeping ------------------------------------------------------------------------------

void WorldBVH::Place(GameObject& o, Where w, uint32_t index) {
    Tracking& t = Track(o);
    t.where = w;
    t.index = index;
    t.dirty = false;
}

void WorldBVH::PushDelta(GameObject& o) {
    ++deltaLive;
    deltaChanged = true;
    if (mainLive == 0) {
        // The next Update() rebuilds everything from the world's list (mainLive only grows in a
        // full rebuild, and it rebuilds fully when mainLive is 0 and deltaLive is not), so the
        // object needs no delta slot: a world filled from empty keeps no list of what it added.
        Place(o, Delta, NoDeltaSlot);
        return;
    }
    Place(o, Delta, static_cast<uint32_t>(deltaObjects.size()));
    deltaObjects.push_back(&o);
}

void WorldBVH::PushAlways(GameObject& o) {
    Place(o, Always, static_cast<uint32_t>(always.size()));
    always.push_back(&o);
}

void WorldBVH::Detach(GameObject& o) {
    Tracking& t = Track(o);
    switch (t.where) {
        case Main:
            mainShapes[t.index] = SlotShape{};
            mainTree.SetPrimitiveBox(t.index, BVHBox::Empty());
            --mainLive;
            ++mainRemoved;
            break;
        case Delta:
            if (t.index < deltaObjects.size()) {
                deltaObjects[t.index] = nullptr;
            }
            if (t.index < deltaShapes.size()) {
                deltaShapes[t.index] = SlotShape{};
            }
            --deltaLive;
            deltaChanged = true;
            break;
        case Always: {
            GameObject* last = always.back();
            always[t.index] = last;
            Track(*last).index = t.index;
            always.pop_back();
            break;
        }
        default:
            break;
    }
    t.where = None;
    t.dirty = false;
}

void WorldBVH::Add(GameObject& o) {
    Detach(o);  // a no-op unless it was registered already
    PushDelta(o);
    needsUpdate.store(true, std::memory_order_release);
}

void WorldBVH::Remove(GameObject& o) {
    if (Track(o).where == None) {
        return;
    }
    Detach(o);
    needsUpdate.store(true, std::memory_order_release);
}

void WorldBVH::Clear() {
    tracking.clear();
    mainTree.Clear();
    deltaTree.Clear();
    mainShapes.clear();
    deltaObjects.clear();
    deltaShapes.clear();
    always.clear();
    dirtyMain.clear();
    mainLive = mainRemoved = deltaLive = refitsSinceCheck = 0;
    deltaChanged = false;
    PublishQueryData();
    needsUpdate.store(false, std::memory_order_release);
}

void WorldBVH::MarkDirty(GameObject& o) {
    Tracking& t = Track(o);
    switch (t.where) {
        case Main:
            if (!t.dirty) {
                t.dirty = true;
                dirtyMain.push_back(t.index);
            }
            break;
        case Delta:
            deltaChanged = true;
            break;
        case Always:
        case Parked: {
            BVHBox box;
            const BoundsKind kind = ObjectWorldBox(o, box);
            if ((t.where == Always && kind == BoundsKind::Unbounded) ||
                (t.where == Parked && kind == BoundsKind::Empty)) {
                return;  // still where it belongs
            }
            Detach(o);
            PushDelta(o);
            break;
        }
        default:
            return;
    }
    needsUpdate.store(true, std::memory_order_release);
}

// ---- Building and refitting ---------------------------------------------------------------------

void WorldBVH::FullRebuild(std::span<const std::unique_ptr<GameObject>> objects) {
    // The objects' boxes, on the build's threads: each part of the list writes its finite ones
    // from its own start, then the parts are moved together, in input order as one pass would.
    const size_t n = objects.size();
    const unsigned gatherThreads = BuildThreads(n);
    scratchBoxes.clear();
    scratchObjects.clear();
    scratchBoxes.reserve(n);
    scratchObjects.reserve(n);
    PrepareForFirstWrite(scratchBoxes.data(), sizeof(BVHBox) * n);
    PrepareForFirstWrite(scratchObjects.data(), sizeof(GameObject*) * n);
    scratchBoxes.resize(n);
    scratchObjects.resize(n);
    struct Part {
        size_t finite = 0;
        uint32_t handles = 0;
        std::vector<GameObject*> unbounded, empty;
    };
    std::vector<Part> parts(gatherThreads);
    RunParts(gatherThreads, [&](unsigned part) {
        Part& pt = parts[part];
        const size_t begin = n * part / gatherThreads, end = n * (part + 1) / gatherThreads;
        size_t k = begin;
        for (size_t i = begin; i < end; ++i) {
            GameObject& o = *objects[i];
            pt.handles = std::max(pt.handles, o.GetWorldHandle() + 1);
            BVHBox box;
            switch (ObjectWorldBox(o, box)) {
                case BoundsKind::Finite:
                    scratchBoxes[k] = box;
                    scratchObjects[k++] = &o;
                    break;
                case BoundsKind::Unbounded:
                    pt.unbounded.push_back(&o);
                    break;
                case BoundsKind::Empty:
                    pt.empty.push_back(&o);
                    break;
            }
        }
        pt.finite = k - begin;
    });
    size_t finite = 0;
    uint32_t handles = 0;
    for (unsigned part = 0; part < gatherThreads; ++part) {
        const size_t begin = n * part / gatherThreads;
        if (begin != finite) {  // forwards: the destination lies before the source
            std::copy_n(scratchBoxes.begin() + static_cast<ptrdiff_t>(begin), parts[part].finite,
                        scratchBoxes.begin() + static_cast<ptrdiff_t>(finite));
            std::copy_n(scratchObjects.begin() + static_cast<ptrdiff_t>(begin), parts[part].finite,
                        scratchObjects.begin() + static_cast<ptrdiff_t>(finite));
        }
        finite += parts[part].finite;
        handles = std::max(handles, parts[part].handles);
    }
    scratchBoxes.resize(finite);
    scratchObjects.resize(finite);
    // The tracking table is sized first, so that the threads below write disjoint entries.
    if (tracking.size() < handles) {
        tracking.resize(handles);
    }
    always.clear();
    for (const Part& pt : parts) {
        for (GameObject* o : pt.unbounded) {
            PushAlways(*o);
        }
        for (GameObject* o : pt.empty) {
            Place(*o, Parked, 0);
        }
    }
    const unsigned threads = BuildThreads(scratchObjects.size());
    mainTree.Build(scratchBoxes, scratchOrder, {threads});
    scratchSlotOf.reserve(scratchObjects.size());
    PrepareForFirstWrite(scratchSlotOf.data(), sizeof(uint32_t) * scratchObjects.size());
    scratchSlotOf.resize(scratchObjects.size());
    for (size_t s = 0; s < scratchOrder.size(); ++s) {
        if (scratchOrder[s] != BVH8::NoPrimitive) {
            scratchSlotOf[scratchOrder[s]] = static_cast<uint32_t>(s);
        }
    }
    // Padding slots stay empty; each object's copy is made from the object in input (world-ID,
    // usually allocation) order and stored at its slot, so that no pass chases objects in slot
    // order.
    mainShapes.clear();
    mainShapes.reserve(scratchOrder.size());
    PrepareForFirstWrite(mainShapes.data(), sizeof(SlotShape) * scratchOrder.size());
    mainShapes.resize(scratchOrder.size());
    RunParts(threads, [&](unsigned part) {
        const size_t begin = scratchObjects.size() * part / threads;
        const size_t end = scratchObjects.size() * (part + 1) / threads;
        for (size_t i = begin; i < end; ++i) {
            GameObject& o = *scratchObjects[i];
            StoreLine(mainShapes[scratchSlotOf[i]], MakeSlot(o));
            Place(o, Main, scratchSlotOf[i]);
        }
        FinishLineStores();
    });
    mainLive = scratchObjects.size();
    // The scratch arrays are only needed again at the next rebuild.
    std::vector<uint32_t>().swap(scratchSlotOf);
    std::vector<BVHBox>().swap(scratchBoxes);
    std::vector<GameObject*>().swap(scratchObjects);
    std::vector<uint32_t>().swap(scratchOrder);
    mainRemoved = 0;
    deltaTree.Clear();
    std::vector<GameObject*>().swap(deltaObjects);  // may have held every object added since the last build
    deltaShapes.clear();
    deltaLive = 0;
    deltaChanged = false;
    dirtyMain.clear();
    refitsSinceCheck = 0;
    ++fullBuilds;
}

void WorldBVH::RebuildDelta() {
    scratchBoxes.clear();
    scratchObjects.clear();
    for (GameObject* o : deltaObjects) {
        if (!o) {
            continue;
        }
        BVHBox box;
        switch (ObjectWorldBox(*o, box)) {
            case BoundsKind::Finite:
                scratchBoxes.push_back(box);
                scratchObjects.push_back(o);
                break;
            case BoundsKind::Unbounded:
                PushAlways(*o);
                break;
            case BoundsKind::Empty:
                Place(*o, Parked, 0);
                break;
        }
    }
    deltaTree.Build(scratchBoxes, scratchOrder, {BuildThreads(scratchBoxes.size())});
    deltaObjects.assign(scratchOrder.size(), nullptr);
    deltaShapes.assign(scratchOrder.size(), SlotShape{});
    for (size_t s = 0; s < scratchOrder.size(); ++s) {
        if (scratchOrder[s] != BVH8::NoPrimitive) {
            GameObject* o = scratchObjects[scratchOrder[s]];
            deltaObjects[s] = o;
            deltaShapes[s] = MakeSlot(*o);
            Place(*o, Delta, static_cast<uint32_t>(s));
        }
    }
    deltaLive = scratchObjects.size();
    deltaChanged = false;
}

void WorldBVH::Update(std::span<const std::unique_ptr<GameObject>> objects) {
    for (const uint32_t slot : dirtyMain) {
        GameObject* o = mainShapes[slot].object;
        if (!o) {
            continue;  // removed since
        }
        Track(*o).dirty = false;
        BVHBox box;
        switch (ObjectWorldBox(*o, box)) {
            case BoundsKind::Finite:
                mainTree.SetPrimitiveBox(slot, box);
                mainShapes[slot] = MakeSlot(*o);
                break;
            case BoundsKind::Empty:
                mainTree.SetPrimitiveBox(slot, BVHBox::Empty());  // stays, unhittable, until a rebuild
                mainShapes[slot] = MakeSlot(*o);
                break;
            case BoundsKind::Unbounded:
                Detach(*o);
                PushAlways(*o);
                break;
        }
        ++refitsSinceCheck;
        ++refitCount;
    }
    dirtyMain.clear();
    const std::span<const uint32_t> pending = mainTree.PendingRefitLeaves();
    refitAll = pending.size() > mainTree.LeafCount() / 8;
    refitLeaves.assign(pending.begin(), refitAll ? pending.begin() : pending.end());
    mainTree.Refit();

    const size_t live = mainLive + deltaLive;
    bool full = (mainLive == 0 && deltaLive > 0) || deltaLive > std::max<size_t>(64, live / 16) ||
                mainRemoved > std::max<size_t>(64, (mainLive + mainRemoved) / 4);
    if (!full && refitsSinceCheck >= std::max<size_t>(64, mainLive / 8)) {
        refitsSinceCheck = 0;
        full = mainTree.SAHCost() > 1.6f * mainTree.BuiltSAHCost();
    }
    if (full) {
        FullRebuild(objects);
    } else if (deltaChanged) {
        RebuildDelta();
    }
    PublishQueryData();
    needsUpdate.store(false, std::memory_order_release);
}

void WorldBVH::PublishQueryData() {
    mainBytes = mainTree.MemoryBytes() + mainShapes.size() * sizeof(SlotShape);
    const bool large = mainBytes > WorldBVHDetail::LargeStructureBytes;
    bool quantised = false;
    if (large && !refitAll && quantisedAtBuild == fullBuilds && mainQuantised.size() == mainTree.NodeCount()) {
        // Only the refit's chains changed: requantise them up to the root.
        quantised = true;
        const BVH8::Node* nodes = mainTree.NodeData();
        for (size_t i = 0; i < refitLeaves.size() && quantised; ++i) {
            for (uint32_t code = mainTree.LeafParentLink(refitLeaves[i]); code != BVH8::NoPrimitive && quantised;
                 code = nodes[code >> 3].parent) {
                quantised = QuantiseNode(nodes[code >> 3], mainQuantised[code >> 3]);
            }
        }
    } else if (large) {
        quantised = QuantiseNodes(mainTree, mainQuantised);
        quantisedAtBuild = fullBuilds;
    }
    if (!quantised) {
        std::vector<BVH8QuantisedNode>().swap(mainQuantised);
    }
    refitLeaves.clear();
    refitAll = false;
    queryData = {&mainTree, mainShapes.data(), mainQuantised.empty() ? nullptr : mainQuantised.data(),
                 &deltaTree, deltaShapes.data(), always, large};
}

void WorldBVH::RefreshFilters(GameObject& o) {
    const Tracking& t = Track(o);
    if (t.where == Main) {
        CopyFilters(o, mainShapes[t.index]);
    } else if (t.where == Delta && t.index < deltaShapes.size() && deltaShapes[t.index].object == &o) {
        CopyFilters(o, deltaShapes[t.index]);
    }
}

WorldBVH::Stats WorldBVH::GetStats() const {
    Stats s;
    s.mainObjects = mainLive;
    s.deltaObjects = deltaLive;
    s.alwaysObjects = always.size();
    s.nodes = mainTree.NodeCount() + deltaTree.NodeCount();
    s.quantisedNodes = mainQuantised.size();
    s.treeBytes = mainTree.MemoryBytes() + mainQuantised.capacity() * sizeof(BVH8QuantisedNode) +
                  deltaTree.MemoryBytes() + dirtyMain.capacity() * sizeof(uint32_t);
    s.slotBytes = (mainShapes.capacity() + deltaShapes.capacity()) * sizeof(SlotShape) +
                  (deltaObjects.capacity() + always.capacity()) * sizeof(GameObject*) +
                  tracking.capacity() * sizeof(Tracking);
    s.bytes = s.treeBytes + s.slotBytes;
    s.sahCost = mainTree.SAHCost();
    s.builtSahCost = mainTree.BuiltSAHCost();
    s.fullBuilds = fullBuilds;
    s.refits = refitCount;
    return s;
}
