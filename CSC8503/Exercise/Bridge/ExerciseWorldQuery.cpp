// The exercise build's world query (NCL_EXERCISE_DIR): GameWorld's queries answered by the
// student's code instead of the acceleration structure. The framework keeps the filters the
// tutorial's loop has no notion of (inactive objects, the ignore list, the distance limit, invalid
// rays); the student's Further Work 1 overload applies the layer mask, and each query is the
// student's loop over their own RayIntersection.
#include "ExerciseGameWorld.h"
#include "GameWorld.h"

#include <algorithm>

namespace NCL::CSC8503 {
    namespace {
        // The objects a query may report, in world-ID order.
        Exercise::GameWorld StudentView(const GameWorld& world, const RaycastSettings& settings) {
            std::vector<GameObject*> objects;
            objects.reserve(world.GetObjectCount());
            for (const auto& object : world.GetObjects()) {
                const bool ignored = std::find(settings.ignore.begin(), settings.ignore.end(), object.get()) !=
                                     settings.ignore.end();
                if (object->IsActive() && !ignored) {
                    objects.push_back(object.get());
                }
            }
            return Exercise::GameWorld(std::move(objects));
        }

        bool Queryable(const Ray& r, const RaycastSettings& settings) {
            return r.IsValid() && settings.maxDistance >= 0.0f;
        }

        // A student's answer is taken only when it names one of the objects offered and lies
        // within the limit; anything else is a miss (never a pointer the game would follow).
        bool Accept(const Exercise::GameWorld& view, const RayCollision& hit, const RaycastSettings& settings) {
            const auto& objects = view.GetGameObjects();
            return std::find(objects.begin(), objects.end(), static_cast<GameObject*>(hit.node)) != objects.end() &&
                   hit.rayDistance <= settings.maxDistance;
        }

        bool StudentRaycast(const GameWorld& world, const Ray& r, RayCollision& out, const RaycastSettings& settings,
                            bool closestObject) {
            if (!Queryable(r, settings)) {
                return false;
            }
            const Exercise::GameWorld view = StudentView(world, settings);
            Ray ray = r;
            RayCollision hit;
            if (!view.Raycast(ray, hit, closestObject, settings.layerMask) || !Accept(view, hit, settings)) {
                return false;
            }
            out = hit;
            return true;
        }
    }

    bool GameWorld::Raycast(const Ray& r, RayCollision& closestCollision, bool closestObject, GameObject* ignore) const {
        RaycastSettings settings;
        settings.maxDistance = closestCollision.rayDistance;
        settings.layerMask = AllLayers;
        if (ignore) {
            settings.ignore.push_back(ignore);
        }
        return StudentRaycast(*this, r, closestCollision, settings, closestObject);
    }

    bool GameWorld::RaycastClosest(const Ray& r, RayCollision& closest, const RaycastSettings& settings) const {
        return StudentRaycast(*this, r, closest, settings, true);
    }

    bool GameWorld::RaycastAny(const Ray& r, RayCollision& hit, const RaycastSettings& settings) const {
        return StudentRaycast(*this, r, hit, settings, false);
    }

    size_t GameWorld::RaycastAll(const Ray& r, std::vector<RayCollision>& hits, const RaycastSettings& settings) const {
        // The tutorial has no all-hits query: the framework loops over the student's
        // RayIntersection, filtering the mask itself.
        hits.clear();
        if (!Queryable(r, settings)) {
            return 0;
        }
        const Exercise::GameWorld view = StudentView(*this, settings);
        for (GameObject* object : view.GetGameObjects()) {
            if ((LayerBit(object->GetLayer()) & settings.layerMask) == 0 || !object->GetBoundingVolume()) {
                continue;
            }
            RayCollision hit;
            if (Exercise::CollisionDetection::RayIntersection(r, *object, hit) && hit.rayDistance <= settings.maxDistance) {
                hit.node = object;
                hits.push_back(hit);
            }
        }
        std::stable_sort(hits.begin(), hits.end(),
                         [](const RayCollision& a, const RayCollision& b) { return a.rayDistance < b.rayDistance; });
        return hits.size();
    }

    size_t GameWorld::RaycastExhaustive(const Ray& r, const RaycastSettings& settings, RaycastMode mode,
                                        std::vector<RayCollision>& hits) const {
        if (mode == RaycastMode::All) {
            return RaycastAll(r, hits, settings);
        }
        hits.clear();
        RayCollision hit;
        if (StudentRaycast(*this, r, hit, settings, mode == RaycastMode::Closest)) {
            hits.push_back(hit);
        }
        return hits.size();
    }

    void GameWorld::RaycastClosestBatch(std::span<const Ray> rays, std::span<RayCollision> out, std::span<uint8_t> hit,
                                        const RaycastSettings& settings, int /*threads*/) const {
        // One ray at a time on the calling thread: the student's code is not asked to be
        // thread-safe.
        const size_t n = std::min({rays.size(), out.size(), hit.size()});
        for (size_t i = 0; i < n; ++i) {
            hit[i] = RaycastClosest(rays[i], out[i], settings) ? 1 : 0;
        }
    }

    void GameWorld::RaycastPixels(const Camera& camera, const Maths::Vector2& screenSize, int x0, int y0, int width,
                                  int height, std::span<RayCollision> out, std::span<uint8_t> hit,
                                  const RaycastSettings& settings, int /*threads*/) const {
        const size_t n = width > 0 && height > 0 ? static_cast<size_t>(width) * static_cast<size_t>(height) : 0;
        if (n == 0 || out.size() < n || hit.size() < n) {
            return;
        }
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const Maths::Vector2 pixel(static_cast<float>(x0 + x) + 0.5f, static_cast<float>(y0 + y) + 0.5f);
                const Ray ray = Exercise::CollisionDetection::BuildRayFromMouse(camera, pixel, screenSize);
                const size_t i = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
                hit[i] = RaycastClosest(ray, out[i], settings) ? 1 : 0;
            }
        }
    }
}
