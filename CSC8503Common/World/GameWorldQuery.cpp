// GameWorld's ray queries: the acceleration structure (WorldBVH) answers them; RaycastExhaustive
// is the plain loop they are checked against. (The exercise build, CSC8503/Exercise, answers
// them with a student's code instead of this file.)
#include "GameWorld.h"

#include "CollisionDetection.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <thread>

using namespace NCL::CSC8503;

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
    // Runs of TileRays consecutive rays go to the tile query (one traversal when they are a
    // coherent screen tile; WorldBVH::ClosestTile), which hands a run that is not one to the packet
    // query in runs of PacketRays (one traversal when those are coherent; ClosestPacket); a run
    // holding an invalid ray, and the tail, go one ray at a time.
    const bool packets = settings.maxDistance >= 0.0f;
    const bool interleave = accel.InterleaveBatches();
    auto allValid = [](std::span<const Ray> group) {
        return std::all_of(group.begin(), group.end(), [](const Ray& r) { return r.IsValid(); });
    };
    auto run = [&](size_t begin, size_t end) {
        size_t i = begin;
        for (; packets && i + WorldBVH::TileRays <= end && allValid(rays.subspan(i, WorldBVH::TileRays));
             i += WorldBVH::TileRays) {
            accel.ClosestTile(rays.subspan(i, WorldBVH::TileRays), settings, interleave, &out[i], &hit[i]);
        }
        for (; packets && i + WorldBVH::PacketRays <= end; i += WorldBVH::PacketRays) {
            const std::span<const Ray> group = rays.subspan(i, WorldBVH::PacketRays);
            if (allValid(group)) {
                accel.ClosestPacket(group, settings, interleave, &out[i], &hit[i]);
            } else {
                for (size_t k = i; k < i + WorldBVH::PacketRays; ++k) {
                    hit[k] = RaycastClosest(rays[k], out[k], settings) ? 1 : 0;
                }
            }
        }
        for (; i < end; ++i) {
            hit[i] = RaycastClosest(rays[i], out[i], settings) ? 1 : 0;
        }
    };
    constexpr size_t Chunk = 256;  // a multiple of TileRays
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

void GameWorld::RaycastPixels(const Camera& camera, const NCL::Maths::Vector2& screenSize, int x0, int y0, int width, int height,
                              std::span<RayCollision> out, std::span<uint8_t> hit, const RaycastSettings& settings,
                              int threads) const {
    const size_t n = width > 0 && height > 0 ? static_cast<size_t>(width) * static_cast<size_t>(height) : 0;
    assert(out.size() >= n && hit.size() >= n);
    if (n == 0 || out.size() < n || hit.size() < n) {
        return;
    }
    // The rays in 8x8 tiles (TileRays), tile after tile, each tile as four 4x4 quads (PacketRays)
    // in row order, so that a tile the tile query hands on is still four coherent packets; tiles
    // and quads cut by the rectangle's right and bottom edges are padded with their first ray so
    // that every tile stays aligned in the batch. Answered as a batch, then put back in row order.
    static_assert(WorldBVH::TileRays == 64 && WorldBVH::PacketRays == 16, "8x8 tiles of 4x4 quads");
    const CollisionDetection::MouseRayBuilder build(camera, screenSize);
    constexpr size_t Padding = ~size_t{0};
    std::vector<Ray> rays;
    std::vector<size_t> index;  // row-major position of each ray, Padding for a copy
    const size_t tiles = static_cast<size_t>((width + 7) / 8) * static_cast<size_t>((height + 7) / 8);
    rays.reserve(tiles * WorldBVH::TileRays);
    index.reserve(tiles * WorldBVH::TileRays);
    for (int ty = 0; ty < height; ty += 8) {
        for (int tx = 0; tx < width; tx += 8) {
            for (int qy = ty; qy < std::min(height, ty + 8); qy += 4) {
                for (int qx = tx; qx < std::min(width, tx + 8); qx += 4) {
                    const size_t quad = rays.size();
                    for (int y = qy; y < std::min(height, qy + 4); ++y) {
                        for (int x = qx; x < std::min(width, qx + 4); ++x) {
                            const NCL::Maths::Vector2 pixel(static_cast<float>(x0 + x) + 0.5f, static_cast<float>(y0 + y) + 0.5f);
                            rays.push_back(build.Build(pixel));
                            index.push_back(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
                        }
                    }
                    while (rays.size() - quad < WorldBVH::PacketRays) {
                        rays.push_back(rays[quad]);
                        index.push_back(Padding);
                    }
                }
            }
            while (rays.size() % WorldBVH::TileRays != 0) {
                rays.push_back(rays[rays.size() - WorldBVH::PacketRays]);
                index.push_back(Padding);
            }
        }
    }
    std::vector<RayCollision> tiledOut(rays.size());
    std::vector<uint8_t> tiledHit(rays.size());
    RaycastClosestBatch(rays, tiledOut, tiledHit, settings, threads);
    for (size_t i = 0; i < rays.size(); ++i) {
        if (index[i] == Padding) {
            continue;
        }
        hit[index[i]] = tiledHit[i];
        if (tiledHit[i]) {
            out[index[i]] = tiledOut[i];
        }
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
