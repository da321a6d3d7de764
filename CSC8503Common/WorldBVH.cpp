#include "WorldBVH.h"

#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameObject.h"
#include "Maths/Matrix3.h"
#include "MeshVolume.h"
#include "OBBVolume.h"
#include "SphereVolume.h"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace {
    enum class BoundsKind { Empty, Finite, Unbounded };

    constexpr float Eps = std::numeric_limits<float>::epsilon();
    // Growth of every box, relative to the magnitude of its coordinates, and of every ray's margin,
    // relative to its origin's. The shape tests round at most a few ulps of those magnitudes per
    // operation (the ray moved into the body frame, products and square roots on the way); 16 ulps
    // on each side covers them with room to spare, and an absolute floor covers boxes at 0.
    constexpr float BoxGrowth = 16.0f * Eps;
    constexpr float AbsoluteFloor = 1e-30f;

    bool Finite(const Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
    bool NonNegativeFinite(const Vector3& v) { return Finite(v) && v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f; }
    bool NonNegativeFinite(float x) { return std::isfinite(x) && x >= 0.0f; }

    // The world box of the object's volume: sphere c +- r; AABB p +- h; OBB p +- |R| h (the
    // extent of a rotated box along each world axis, Real-Time Collision Detection 4.2.6); capsule
    // p +- (|R e_y| h_seg + r); mesh: its local vertex box, rotated as an OBB. Grown by BoxGrowth
    // so that no hit of the shape test lies outside.
    BoundsKind WorldBounds(const GameObject& o, BVHBox& box) {
        const CollisionVolume* v = o.GetBoundingVolume();
        if (!v) {
            return BoundsKind::Empty;
        }
        const Transform& t = o.GetConstTransform();
        Vector3 c = t.GetWorldPosition();
        Vector3 e;
        switch (v->type) {
            case VolumeType::Sphere: {
                const float r = static_cast<const SphereVolume*>(v)->GetRadius();
                if (!NonNegativeFinite(r)) {
                    return BoundsKind::Unbounded;
                }
                e = Vector3(r, r, r);
                break;
            }
            case VolumeType::AABB:
                e = static_cast<const AABBVolume*>(v)->GetHalfDimensions();
                if (!NonNegativeFinite(e)) {
                    return BoundsKind::Unbounded;
                }
                break;
            case VolumeType::OBB: {
                const Vector3 h = static_cast<const OBBVolume*>(v)->GetHalfDimensions();
                if (!NonNegativeFinite(h)) {
                    return BoundsKind::Unbounded;
                }
                const Matrix3 m(t.GetWorldOrientation());
                for (int row = 0; row < 3; ++row) {
                    e[row] = std::fabs(m(row, 0)) * h.x + std::fabs(m(row, 1)) * h.y + std::fabs(m(row, 2)) * h.z;
                }
                break;
            }
            case VolumeType::Capsule: {
                const auto* cap = static_cast<const CapsuleVolume*>(v);
                const float r = cap->GetRadius();
                const float h = cap->GetSegmentHalfLength();
                if (!NonNegativeFinite(r) || !NonNegativeFinite(cap->GetHalfHeight())) {
                    return BoundsKind::Unbounded;
                }
                const Matrix3 m(t.GetWorldOrientation());
                for (int row = 0; row < 3; ++row) {
                    e[row] = std::fabs(m(row, 1)) * h + r;
                }
                break;
            }
            case VolumeType::Mesh: {
                // The local vertex box, rotated: centre moved, half size |R| h as for an OBB.
                const TriangleMesh& mesh = static_cast<const MeshVolume*>(v)->GetMesh();
                const Vector3 h = (mesh.BoundsMax() - mesh.BoundsMin()) * 0.5f;
                const Matrix3 m(t.GetWorldOrientation());
                c = c + m * ((mesh.BoundsMin() + mesh.BoundsMax()) * 0.5f);
                for (int row = 0; row < 3; ++row) {
                    e[row] = std::fabs(m(row, 0)) * h.x + std::fabs(m(row, 1)) * h.y + std::fabs(m(row, 2)) * h.z;
                }
                break;
            }
            default:
                return BoundsKind::Unbounded;  // no bound known here: tested by every ray
        }
        if (!Finite(c) || !Finite(e)) {
            return BoundsKind::Unbounded;
        }
        const float magnitude = std::max({std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)}) +
                                std::max({e.x, e.y, e.z});
        const float grow = BoxGrowth * magnitude + AbsoluteFloor;
        for (int a = 0; a < 3; ++a) {
            box.min[a] = (c[a] - e[a]) - grow;
            box.max[a] = (c[a] + e[a]) + grow;
        }
        if (!std::isfinite(box.min[0] + box.min[1] + box.min[2] + box.max[0] + box.max[1] + box.max[2])) {
            return BoundsKind::Unbounded;
        }
        return BoundsKind::Finite;
    }

    BVHRay PrepareRay(const Ray& r) {
        const Vector3& p = r.GetPosition();
        const Vector3& d = r.GetDirection();
        const float origin[3] = {p.x, p.y, p.z};
        const float dir[3] = {d.x, d.y, d.z};
        const float margin = BoxGrowth * std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}) + AbsoluteFloor;
        return BVHRay::Make(origin, dir, margin);
    }
}

bool WorldBVH::PassesFilters(const GameObject& o, const RaycastSettings& settings) {
    return o.IsActive() && o.GetBoundingVolume() != nullptr && (LayerBit(o.GetLayer()) & settings.layerMask) != 0 &&
           std::find(settings.ignore.begin(), settings.ignore.end(), &o) == settings.ignore.end();
}

WorldBVH::~WorldBVH() {
    for (const SlotShape& s : mainSlots) {
        if (s.object) {
            s.object->accelOwner = nullptr;
        }
    }
    for (GameObject* o : deltaSlots) {
        if (o) {
            o->accelOwner = nullptr;
        }
    }
    for (GameObject* o : always) {
        o->accelOwner = nullptr;
    }
}

// ---- Bookkeeping ------------------------------------------------------------------------------

void WorldBVH::Place(GameObject& o, Where w, uint32_t index) {
    o.accelOwner = this;
    o.accelWhere = w;
    o.accelIndex = index;
    o.accelDirty = false;
}

void WorldBVH::PushDelta(GameObject& o) {
    Place(o, Delta, static_cast<uint32_t>(deltaSlots.size()));
    deltaSlots.push_back(&o);
    ++deltaLive;
    deltaChanged = true;
}

void WorldBVH::PushAlways(GameObject& o) {
    Place(o, Always, static_cast<uint32_t>(always.size()));
    always.push_back(&o);
}

void WorldBVH::Detach(GameObject& o) {
    switch (o.accelWhere) {
        case Main:
            mainSlots[o.accelIndex] = SlotShape{};
            mainTree.SetPrimitiveBox(o.accelIndex, BVHBox::Empty());
            --mainLive;
            ++mainRemoved;
            break;
        case Delta:
            deltaSlots[o.accelIndex] = nullptr;
            if (o.accelIndex < deltaShapes.size()) {
                deltaShapes[o.accelIndex] = SlotShape{};
            }
            --deltaLive;
            deltaChanged = true;
            break;
        case Always: {
            GameObject* last = always.back();
            always[o.accelIndex] = last;
            last->accelIndex = o.accelIndex;
            always.pop_back();
            break;
        }
        default:
            break;
    }
    o.accelWhere = None;
    o.accelDirty = false;
}

void WorldBVH::Add(GameObject& o) {
    if (o.accelOwner && o.accelOwner != this) {
        o.accelOwner->Remove(o);
    }
    if (o.accelOwner == this) {
        Detach(o);
    }
    PushDelta(o);
    needsUpdate.store(true, std::memory_order_release);
}

void WorldBVH::Remove(GameObject& o) {
    if (o.accelOwner != this) {
        return;
    }
    Detach(o);
    o.accelOwner = nullptr;
    needsUpdate.store(true, std::memory_order_release);
}

void WorldBVH::Clear(std::span<const std::unique_ptr<GameObject>> objects) {
    for (const auto& o : objects) {
        if (o->accelOwner == this) {
            o->accelOwner = nullptr;
            o->accelWhere = None;
        }
    }
    mainTree.Clear();
    deltaTree.Clear();
    mainSlots.clear();
    deltaSlots.clear();
    deltaShapes.clear();
    always.clear();
    dirtyMain.clear();
    mainLive = mainRemoved = deltaLive = refitsSinceCheck = 0;
    deltaChanged = false;
    needsUpdate.store(false, std::memory_order_release);
}

void WorldBVH::MarkDirty(GameObject& o) {
    switch (o.accelWhere) {
        case Main:
            if (!o.accelDirty) {
                o.accelDirty = true;
                dirtyMain.push_back(o.accelIndex);
            }
            break;
        case Delta:
            deltaChanged = true;
            break;
        case Always:
        case Parked: {
            BVHBox box;
            const BoundsKind kind = WorldBounds(o, box);
            if ((o.accelWhere == Always && kind == BoundsKind::Unbounded) ||
                (o.accelWhere == Parked && kind == BoundsKind::Empty)) {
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
    scratchBoxes.clear();
    scratchObjects.clear();
    scratchShapes.clear();
    scratchBoxes.reserve(objects.size());
    scratchObjects.reserve(objects.size());
    scratchShapes.reserve(objects.size());
    always.clear();
    for (const auto& p : objects) {
        GameObject& o = *p;
        BVHBox box;
        switch (WorldBounds(o, box)) {
            case BoundsKind::Finite:
                scratchBoxes.push_back(box);
                scratchObjects.push_back(&o);
                scratchShapes.push_back(MakeShape(o));
                break;
            case BoundsKind::Unbounded:
                PushAlways(o);
                break;
            case BoundsKind::Empty:
                Place(o, Parked, 0);
                break;
        }
    }
    mainTree.Build(scratchBoxes, scratchOrder);
    // The objects are read and written in input (world-ID, usually allocation) order, the copies
    // permuted into slot order from the scratch array: no pass chases objects in slot order.
    mainSlots.resize(scratchOrder.size());
    scratchSlotOf.resize(scratchObjects.size());
    for (size_t s = 0; s < scratchOrder.size(); ++s) {
        const uint32_t i = scratchOrder[s];
        if (i != BVH4::NoPrimitive) {
            mainSlots[s] = scratchShapes[i];
            scratchSlotOf[i] = static_cast<uint32_t>(s);
        } else {
            mainSlots[s] = SlotShape{};
        }
    }
    for (size_t i = 0; i < scratchObjects.size(); ++i) {
        Place(*scratchObjects[i], Main, scratchSlotOf[i]);
    }
    mainLive = scratchObjects.size();
    // The scratch arrays are only needed again at the next rebuild.
    std::vector<SlotShape>().swap(scratchShapes);
    std::vector<uint32_t>().swap(scratchSlotOf);
    std::vector<BVHBox>().swap(scratchBoxes);
    std::vector<GameObject*>().swap(scratchObjects);
    std::vector<uint32_t>().swap(scratchOrder);
    mainRemoved = 0;
    deltaTree.Clear();
    std::vector<GameObject*>().swap(deltaSlots);  // may have held every object added since the last build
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
    for (GameObject* o : deltaSlots) {
        if (!o) {
            continue;
        }
        BVHBox box;
        switch (WorldBounds(*o, box)) {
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
    deltaTree.Build(scratchBoxes, scratchOrder);
    deltaSlots.assign(scratchOrder.size(), nullptr);
    deltaShapes.assign(scratchOrder.size(), SlotShape{});
    for (size_t s = 0; s < scratchOrder.size(); ++s) {
        if (scratchOrder[s] != BVH4::NoPrimitive) {
            GameObject* o = scratchObjects[scratchOrder[s]];
            deltaSlots[s] = o;
            deltaShapes[s] = MakeShape(*o);
            Place(*o, Delta, static_cast<uint32_t>(s));
        }
    }
    deltaLive = scratchObjects.size();
    deltaChanged = false;
}

void WorldBVH::Update(std::span<const std::unique_ptr<GameObject>> objects) {
    for (const uint32_t slot : dirtyMain) {
        GameObject* o = mainSlots[slot].object;
        if (!o) {
            continue;  // removed since
        }
        o->accelDirty = false;
        BVHBox box;
        switch (WorldBounds(*o, box)) {
            case BoundsKind::Finite:
                mainTree.SetPrimitiveBox(slot, box);
                mainSlots[slot] = MakeShape(*o);
                break;
            case BoundsKind::Empty:
                mainTree.SetPrimitiveBox(slot, BVHBox::Empty());  // stays, unhittable, until a rebuild
                mainSlots[slot] = MakeShape(*o);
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
    needsUpdate.store(false, std::memory_order_release);
}

// ---- Queries ---------------------------------------------------------------------------------

void WorldBVH::CopyFilters(const GameObject& o, SlotShape& s) {
    s.filterBits = o.IsActive() ? LayerBit(o.GetLayer()) : 0u;
    s.worldID = o.GetWorldID();
}

void WorldBVH::RefreshFilters(GameObject& o) {
    if (o.accelWhere == Main) {
        CopyFilters(o, mainSlots[o.accelIndex]);
    } else if (o.accelWhere == Delta && o.accelIndex < deltaShapes.size() && deltaShapes[o.accelIndex].object == &o) {
        CopyFilters(o, deltaShapes[o.accelIndex]);
    }
}

WorldBVH::SlotShape WorldBVH::MakeShape(GameObject& o) {
    SlotShape s;
    s.object = &o;
    CopyFilters(o, s);
    const CollisionVolume* v = o.GetBoundingVolume();
    const Transform& t = o.GetConstTransform();
    if (!v) {
        s.kind = NoShape;
        return s;
    }
    s.position = t.GetWorldPosition();
    switch (v->type) {
        case VolumeType::Sphere:
            s.kind = SphereShape;
            s.radius = static_cast<const SphereVolume*>(v)->GetRadius();
            break;
        case VolumeType::AABB:
            s.kind = AABBShape;
            s.halfSizes = static_cast<const AABBVolume*>(v)->GetHalfDimensions();
            break;
        case VolumeType::OBB:
            s.kind = OBBShape;
            s.halfSizes = static_cast<const OBBVolume*>(v)->GetHalfDimensions();
            s.orientation = t.GetWorldOrientation();
            break;
        default:
            s.kind = LiveShape;
            break;
    }
    return s;
}

// As CollisionDetection::RayIntersection(r, object, ...) on the object the copy was taken from.
bool WorldBVH::TestShape(const Ray& r, const SlotShape& s, RayCollision& c, bool hitFromInside) {
    bool hit = false;
    switch (s.kind) {
        case SphereShape:
            hit = CollisionDetection::RaySphereIntersection(r, s.position, s.radius, c, hitFromInside);
            break;
        case AABBShape:
            hit = CollisionDetection::RayBoxIntersection(r, s.position, s.halfSizes, c, hitFromInside);
            break;
        case OBBShape:
            hit = CollisionDetection::RayOBBIntersection(r, s.position, s.orientation, s.halfSizes, c, hitFromInside);
            break;
        case LiveShape:
            return CollisionDetection::RayIntersection(r, *s.object, c, hitFromInside);
        default:
            return false;
    }
    if (hit) {
        c.node = s.object;
    }
    return hit;
}

template <class VisitFn>
bool WorldBVH::Visit(const Ray& r, float& tmax, VisitFn&& visit) const {
    for (GameObject* o : always) {
        SlotShape s;
        s.kind = LiveShape;
        s.object = o;
        CopyFilters(*o, s);
        if (visit(s, tmax)) {
            return true;
        }
    }
    const BVHRay br = PrepareRay(r);
    auto onSlot = [&](const auto& slots) {
        return [&](uint32_t slot, float& t) {
            const SlotShape& s = slots[slot];
            return s.kind != NoShape && visit(s, t);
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

namespace {
    // PassesFilters on a slot's copies (a slot with a shape has a volume).
    template <class S>
    bool SlotPasses(const S& s, const RaycastSettings& settings) {
        return (s.filterBits & settings.layerMask) != 0 &&
               (settings.ignore.empty() ||
                std::find(settings.ignore.begin(), settings.ignore.end(), s.object) == settings.ignore.end());
    }
}

bool WorldBVH::Closest(const Ray& r, const RaycastSettings& settings, RayCollision& closest) const {
    RayCollision best;
    int bestID = 0;
    bool found = false;
    float tmax = settings.maxDistance;
    Visit(r, tmax, [&](const SlotShape& s, float& t) {
        // Seeded with the best so far, as the exhaustive loop; equal distances go to the lower ID.
        RayCollision c;
        c.rayDistance = t;
        if (!SlotPasses(s, settings) || !TestShape(r, s, c, settings.hitFromInside)) {
            return false;
        }
        const int id = s.worldID;
        if (!found || c.rayDistance < best.rayDistance || (c.rayDistance == best.rayDistance && id < bestID)) {
            best = c;
            bestID = id;
            found = true;
            t = c.rayDistance;
        }
        return false;
    });
    if (found) {
        closest = best;
    }
    return found;
}

bool WorldBVH::Any(const Ray& r, const RaycastSettings& settings, RayCollision& hit) const {
    float tmax = settings.maxDistance;
    return Visit(r, tmax, [&](const SlotShape& s, float& t) {
        RayCollision c;
        c.rayDistance = t;
        if (!SlotPasses(s, settings) || !TestShape(r, s, c, settings.hitFromInside)) {
            return false;
        }
        hit = c;
        return true;
    });
}

void WorldBVH::All(const Ray& r, const RaycastSettings& settings, std::vector<RayCollision>& hits) const {
    float tmax = settings.maxDistance;
    Visit(r, tmax, [&](const SlotShape& s, float& t) {
        RayCollision c;
        c.rayDistance = t;
        if (SlotPasses(s, settings) && TestShape(r, s, c, settings.hitFromInside)) {
            hits.push_back(c);
        }
        return false;
    });
    std::sort(hits.begin(), hits.end(), [](const RayCollision& a, const RayCollision& b) {
        if (a.rayDistance != b.rayDistance) {
            return a.rayDistance < b.rayDistance;
        }
        return static_cast<const GameObject*>(a.node)->GetWorldID() < static_cast<const GameObject*>(b.node)->GetWorldID();
    });
}

WorldBVH::Stats WorldBVH::GetStats() const {
    Stats s;
    s.mainObjects = mainLive;
    s.deltaObjects = deltaLive;
    s.alwaysObjects = always.size();
    s.nodes = mainTree.NodeCount() + deltaTree.NodeCount();
    s.treeBytes = mainTree.MemoryBytes() + deltaTree.MemoryBytes() + dirtyMain.capacity() * sizeof(uint32_t);
    s.slotBytes = (mainSlots.capacity() + deltaShapes.capacity()) * sizeof(SlotShape) +
                  (deltaSlots.capacity() + always.capacity()) * sizeof(GameObject*);
    s.bytes = s.treeBytes + s.slotBytes;
    s.sahCost = mainTree.SAHCost();
    s.builtSahCost = mainTree.BuiltSAHCost();
    s.fullBuilds = fullBuilds;
    s.refits = refitCount;
    return s;
}
