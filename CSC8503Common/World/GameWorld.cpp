#include "GameWorld.h"

#include <algorithm>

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
    if (gameObjects.size() == gameObjects.capacity()) {
        // Doubled as push_back would, the new block's pages mapped in one call instead of a page
        // fault per 4 KiB as the list fills (PrepareForFirstWrite, BVH.h).
        gameObjects.reserve(std::max<size_t>(16, 2 * gameObjects.capacity()));
        PrepareForFirstWrite(gameObjects.data(), sizeof(gameObjects[0]) * gameObjects.capacity());
    }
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
