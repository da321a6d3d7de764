#include "GameWorld.h"

#include "CollisionDetection.h"

#include <algorithm>

using namespace NCL;
using namespace NCL::CSC8503;

GameWorld::~GameWorld() = default;

void GameWorld::Clear() {
    gameObjects.clear();
}

GameObject* GameWorld::AddGameObject(std::unique_ptr<GameObject> o) {
    if (!o) {
        return nullptr;
    }
    o->SetWorldID(worldIDCounter++);
    gameObjects.push_back(std::move(o));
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
    std::unique_ptr<GameObject> removed = std::move(*it);
    gameObjects.erase(it);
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

bool GameWorld::RaycastClosest(const Ray& r, RayCollision& closest, const RaycastSettings& settings) const {
    std::vector<RayCollision> hits;
    if (RaycastExhaustive(r, settings, RaycastMode::Closest, hits) == 0) {
        return false;
    }
    closest = hits.front();
    return true;
}

bool GameWorld::RaycastAny(const Ray& r, RayCollision& hit, const RaycastSettings& settings) const {
    std::vector<RayCollision> hits;
    if (RaycastExhaustive(r, settings, RaycastMode::Any, hits) == 0) {
        return false;
    }
    hit = hits.front();
    return true;
}

size_t GameWorld::RaycastAll(const Ray& r, std::vector<RayCollision>& hits, const RaycastSettings& settings) const {
    return RaycastExhaustive(r, settings, RaycastMode::All, hits);
}

namespace {
    bool PassesFilters(const GameObject& o, const RaycastSettings& settings) {
        return o.IsActive() && o.GetBoundingVolume() != nullptr &&
               (LayerBit(o.GetLayer()) & settings.layerMask) != 0 &&
               std::find(settings.ignore.begin(), settings.ignore.end(), &o) == settings.ignore.end();
    }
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
        if (!PassesFilters(*object, settings)) {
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
