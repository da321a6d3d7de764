#include "GameWorld.h"

#include "CollisionDetection.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <thread>

using namespace NCL::CSC8503;

GameWorld::~GameWorld() {
    Clear();
}

void GameWorld::Clear() {
    accel.Clear();
    for (const auto& o : gameObjects) {
        o->SetObserver(nullptr, 0);
    }
    gameObjects.clear();
    freeHandles.clear();
    nextHandle = 0;
}

GameObject* GameWorld::AddGameObject(std::unique_ptr<GameObject> o) {
    if (!o) {
        return nullptr;
    }
    o->SetWorldID(worldIDCounter++);
    uint32_t handle = nextHandle;
    if (!freeHandles.empty()) {
        handle = freeHandles.back();
        freeHandles.pop_back();
    } else {
        ++nextHandle;
    }
    o->SetObserver(this, handle);
    gameObjects.push_back(std::move(o));
    accel.Add(*gameObjects.back());
    return gameObjects.back().get();
}

GameObject* GameWorld::AddGameObject(GameObject* o) {
    return AddGameObject(std::unique_ptr<GameObject>(o));
}

std::unique_ptr<GameObject> GameWorld::RemoveGameObject(GameObject* o) {
    // Erase keeps the order, so gameObjects stays sorted by world ID (GetObjectByID and the
    // queries' tie-breaking rely on it).
    auto it = std::find_if(gameObjects.begin(), gameObjects.end(), [o](const auto& p) { return p.get() == o; });
    if (!o || it == gameObjects.end()) {
        return nullptr;
    }
    accel.Remove(**it);
    std::unique_ptr<GameObject> removed = std::move(*it);
    gameObjects.erase(it);
    freeHandles.push_back(removed->GetWorldHandle());
    removed->SetObserver(nullptr, 0);
    removed->SetWorldID(-1);
    return removed;
}

void GameWorld::OperateOnContents(const GameObjectFunc& f) const {
    for (const auto& o : gameObjects) {
        f(o.get());
    }
}

GameObject* GameWorld::GetObjectByID(int worldID) const {
    auto it = std::lower_bound(gameObjects.begin(), gameObjects.end(), worldID,
                               [](const auto& p, int id) { return p->GetWorldID() < id; });
    return (it != gameObjects.end() && (*it)->GetWorldID() == worldID) ? it->get() : nullptr;
}

bool GameWorld::Raycast(const Ray& r, RayCollision& closestCollision, bool closestObject, GameObject* ignore) const {
    RaycastSettings settings;
    settings.maxDistance = closestCollision.rayDistance;
    settings.layerMask = AllLayers;
    if (ignore) {
        settings.ignore.push_back(ignore);
    }
    return closestObject ? RaycastClosest(r, closestCollision, settings) : RaycastAny(r, closestCollision, settings);
}

void GameWorld::EnsureAccelerationStructure() const {
    // Double-checked: the flag is only raised by non-const calls, which must not overlap queries.
    if (accel.NeedsUpdate()) {
        std::lock_guard<std::mutex> lock(accelMutex);
        if (accel.NeedsUpdate()) {
            accel.Update(gameObjects);
        }
    }
}

WorldBVH::Stats GameWorld::GetAccelerationStats() const {
    EnsureAccelerationStructure();
    return accel.GetStats();
}

bool GameWorld::RaycastClosest(const Ray& r, RayCollision& closest, const RaycastSettings& settings) const {
    if (!r.IsValid() || !(settings.maxDistance >= 0.0f)) {
        return false;
    }
    EnsureAccelerationStructure();
    return accel.Closest(r, settings, closest);
}

bool GameWorld::RaycastAny(const Ray& r, RayCollision& hit, const RaycastSettings& settings) const {
    if (!r.IsValid() || !(settings.maxDistance >= 0.0f)) {
        return false;
    }
    EnsureAccelerationStructure();
    return accel.Any(r, settings, hit);
}

size_t GameWorld::RaycastAll(const Ray& r, std::vector<RayCollision>& hits, const RaycastSettings& settings) const {
    hits.clear();
    if (!r.IsValid() || !(settings.maxDistance >= 0.0f)) {
        return 0;
    }
    EnsureAccelerationStructure();
    accel.All(r, settings, hits);
    return hits.size();
}

void GameWorld::RaycastClosestBatch(std::span<const Ray> rays, std::span<RayCollision> out, std::span<uint8_t> hit,
                                    const RaycastSettings& settings, int threads) const {
    assert(out.size() >= rays.size() && hit.size() >= rays.size());
    const size_t n = std::min({rays.size(), out.size(), hit.size()});
    EnsureAccelerationStructure();
    auto run = [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            hit[i] = RaycastClosest(rays[i], out[i], settings) ? 1 : 0;
        }
    };
    constexpr size_t Chunk = 256;
    size_t workers = threads > 0 ? static_cast<size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
    workers = std::min(workers, (n + Chunk - 1) / Chunk);
    if (n < 1024 || workers <= 1) {
        run(0, n);
        return;
    }
    // Chunks handed out from one counter (dynamic scheduling); the calling thread works too.
    std::atomic<size_t> next{0};
    auto work = [&]() {
        for (;;) {
            const size_t begin = next.fetch_add(Chunk, std::memory_order_relaxed);
            if (begin >= n) {
                return;
            }
            run(begin, std::min(n, begin + Chunk));
        }
    };
    std::vector<std::jthread> pool;
    pool.reserve(workers - 1);
    for (size_t w = 1; w < workers; ++w) {
        pool.emplace_back(work);
    }
    work();
}

size_t GameWorld::RaycastExhaustive(const Ray& r, const RaycastSettings& settings, RaycastMode mode,
                                    std::vector<RayCollision>& hits) const {
    hits.clear();
    if (!r.IsValid() || !(settings.maxDistance >= 0.0f)) {
        return 0;
    }
    RayCollision best;
    bool found = false;
    for (const auto& object : gameObjects) {
        // The filters, as the tutorial would write them: active, has a volume, layer in the mask,
        // not ignored.
        if (!object->IsActive() || !object->GetBoundingVolume()) {
            continue;
        }
        if ((LayerBit(object->GetLayer()) & settings.layerMask) == 0) {
            continue;
        }
        bool ignored = false;
        for (const GameObject* skip : settings.ignore) {
            ignored = ignored || skip == object.get();
        }
        if (ignored) {
            continue;
        }
        // Closest: seeding with the best so far lets each test reject farther hits itself; objects
        // are visited in world-ID order, so keeping only strictly nearer hits breaks ties by ID.
        RayCollision thisCollision;
        thisCollision.rayDistance = (mode == RaycastMode::Closest && found) ? best.rayDistance : settings.maxDistance;
        if (!CollisionDetection::RayIntersection(r, *object, thisCollision, settings.hitFromInside)) {
            continue;
        }
        switch (mode) {
            case RaycastMode::Any:
                hits.push_back(thisCollision);
                return 1;
            case RaycastMode::Closest:
                if (!found || thisCollision.rayDistance < best.rayDistance) {
                    best = thisCollision;
                    found = true;
                }
                break;
            case RaycastMode::All:
                hits.push_back(thisCollision);
                break;
        }
    }
    if (mode == RaycastMode::Closest && found) {
        hits.push_back(best);
    }
    if (mode == RaycastMode::All) {
        // Stable: equal distances keep world-ID order.
        std::stable_sort(hits.begin(), hits.end(),
                         [](const RayCollision& a, const RayCollision& b) { return a.rayDistance < b.rayDistance; });
    }
    return hits.size();
}
