#include "AllocationCounter.h"
#include "Engines.h"
#include "PacketOrder.h"

#include "AABBVolume.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "SphereVolume.h"

#include <chrono>
#include <vector>

namespace RaycastBench {
    using namespace NCL::CSC8503;
    using namespace NCL::Maths;
    using NCL::CSC8503::RayCollision;

    namespace {
        using Clock = std::chrono::steady_clock;
        double MsSince(Clock::time_point t0) {
            return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }

        // Reads the size of the object list the world keeps whatever its query structure, so that
        // it can be taken out of the structure's memory.
        class BenchWorld : public GameWorld {
        public:
            std::int64_t ObjectListBytes() const {
                return static_cast<std::int64_t>(gameObjects.capacity() * sizeof(gameObjects[0]));
            }
            const WorldBVH& Structure() const { return accel; }
        };

        // Optional parts of GameWorld's API, detected so that the benchmark measures whichever
        // implementation it is built with.
        //  - the batch call: every ray's closest hit, results in input order, hit flags per ray;
        template <class W>
        concept HasBatch = requires(const W& w, std::span<const NCL::CSC8503::Ray> rays, std::span<RayCollision> out,
                                    std::span<std::uint8_t> hit, const RaycastSettings& s) {
            w.RaycastClosestBatch(rays, out, hit, s, 1);
        };
        //  - an explicit build (else the first query builds whatever is built lazily);
        template <class W>
        concept HasExplicitUpdate = requires(W& w) { w.UpdateAccelerationStructure(); };
        //  - the structure's own count of its bytes.
        template <class W>
        concept HasStructureBytes = requires(const W& w) { static_cast<std::size_t>(w.GetAccelerationStats().bytes); };

        constexpr bool batchAvailable = HasBatch<GameWorld>;

        // Templates, so that each call is only compiled where it exists.
        // The batch's answers go to out[k], or to out[order[k]] when an order is given (rays in
        // tile order; one pass, as the Embree packet rows write theirs).
        template <class W>
        void CastBatch(const W& world, std::span<const NCL::CSC8503::Ray> rays, const RaycastSettings& settings, int threads,
                       std::vector<RayCollision>& hits, std::vector<std::uint8_t>& found, std::span<RawHit> out,
                       const std::vector<std::uint32_t>* order = nullptr) {
            if constexpr (HasBatch<W>) {
                hits.resize(rays.size());
                found.assign(rays.size(), 0);
                world.RaycastClosestBatch(rays, std::span<RayCollision>(hits), std::span<std::uint8_t>(found), settings,
                                          threads);
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    out[order ? (*order)[i] : i] =
                        found[i] ? RawHit{reinterpret_cast<std::uintptr_t>(hits[i].node), hits[i].rayDistance} : RawHit{};
                }
            } else {
                (void)world, (void)rays, (void)settings, (void)threads, (void)hits, (void)found, (void)out, (void)order;
            }
        }

        template <class W>
        const char* UpdateStructure(W& world, const RaycastSettings& settings) {
            if constexpr (HasExplicitUpdate<W>) {
                world.UpdateAccelerationStructure();
                return "AddGameObject x N + UpdateAccelerationStructure()";
            } else {
                RayCollision first;
                world.RaycastClosest(NCL::CSC8503::Ray(Vector3(-1.0f, -1.0f, -1.0f), Vector3(1.0f, 1.0f, 1.0f)), first, settings);
                return "AddGameObject x N + first query";
            }
        }

        template <class W>
        std::int64_t StructureBytes(const W& world, bool treeOnly = false) {
            if constexpr (HasStructureBytes<W>) {
                const auto stats = world.GetAccelerationStats();
                return static_cast<std::int64_t>(treeOnly ? stats.treeBytes : stats.bytes);
            } else {
                (void)world, (void)treeOnly;
                return -1;
            }
        }
    }

    namespace {
        RayCounts ToRayCounts(const WorldBVHDetail::QueryCounters& c, std::size_t rays) {
            RayCounts out;
            out.rays = rays;
            out.nodes = c.walk.nodes;
            out.leaves = c.walk.leaves;
            out.boxPassed = c.walk.primitives;
            out.shapeTests = c.shapeTests;
            return out;
        }
    }

    struct OursEngine::Impl {
        BenchWorld world;
        std::vector<std::unique_ptr<GameObject>> staged;
        RaycastSettings settings;
        std::vector<RayCollision> exhaustiveHits;
        std::vector<RayCollision> batchHits;
        std::vector<std::uint8_t> batchFound;
        std::vector<std::uint32_t> tileOrder;  // SetImage: the position of each tiled ray in the span
        std::vector<Ray> tiledRays;
        const Ray* tiledFrom = nullptr;  // the span tiledRays was made from
        int tiledWidth = 0;
    };

    OursEngine::OursEngine() : impl(std::make_unique<Impl>()) {
        impl->settings.maxDistance = RayLength;
    }
    OursEngine::~OursEngine() = default;

    bool OursEngine::HasBatch() { return batchAvailable; }
    const char* OursEngine::BatchDescription() {
        return batchAvailable ? "GameWorld::RaycastClosestBatch" : "GameWorld has no RaycastClosestBatch";
    }

    BuildStats OursEngine::Build(std::span<const SceneObject> objects) {
        BuildStats stats;
        {
            const HeapDelta heap;
            const auto t0 = Clock::now();
            impl->staged.reserve(objects.size());
            for (const SceneObject& s : objects) {
                auto o = std::make_unique<GameObject>();
                o->GetTransform().SetPosition(s.centre).SetOrientation(s.orientation);
                switch (s.type) {
                    case NCL::CSC8503::VolumeType::Sphere: o->SetBoundingVolume(std::make_unique<NCL::CSC8503::SphereVolume>(s.half.x)); break;
                    case NCL::CSC8503::VolumeType::AABB: o->SetBoundingVolume(std::make_unique<NCL::CSC8503::AABBVolume>(s.half)); break;
                    default: o->SetBoundingVolume(std::make_unique<NCL::CSC8503::OBBVolume>(s.half)); break;
                }
                impl->staged.push_back(std::move(o));
            }
            stats.sceneMs = MsSince(t0);
            stats.sceneBytes = heap.Bytes();
        }
        // The structure: every AddGameObject and the explicit update (or the first query, which
        // builds a lazily built index); the world's own list of objects is subtracted from the bytes.
        const HeapDelta heap;
        ResetHeapPeak();
        const std::int64_t peakBase = ReadHeap().peakBytes;
        const auto t0 = Clock::now();
        for (auto& o : impl->staged) {
            impl->world.AddGameObject(std::move(o));
        }
        const char* how = UpdateStructure(impl->world, impl->settings);
        stats.buildMs = MsSince(t0);
        stats.accelBytes = heap.Bytes() - impl->world.ObjectListBytes();
        stats.sceneBytes += impl->world.ObjectListBytes();
        stats.buildPeakBytes = ReadHeap().peakBytes - peakBase;
        stats.reportedBytes = StructureBytes(impl->world);
        stats.reportedTreeBytes = StructureBytes(impl->world, true);
        stats.accelSource = std::string("counted heap across ") + how + ", minus the object list";
        impl->staged.clear();
        impl->staged.shrink_to_fit();
        return stats;
    }

    void OursEngine::Cast(std::span<const Ray> rays, std::span<RawHit> out) {
        const GameWorld& world = impl->world;
        const RaycastSettings& settings = impl->settings;
        switch (mode) {
            case OursMode::Closest:
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    RayCollision c;
                    out[i] = world.RaycastClosest(rays[i], c, settings)
                                 ? RawHit{reinterpret_cast<std::uintptr_t>(c.node), c.rayDistance}
                                 : RawHit{};
                }
                break;
            case OursMode::Exhaustive:
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    auto& hits = impl->exhaustiveHits;
                    out[i] = world.RaycastExhaustive(rays[i], settings, RaycastMode::Closest, hits) > 0
                                 ? RawHit{reinterpret_cast<std::uintptr_t>(hits[0].node), hits[0].rayDistance}
                                 : RawHit{};
                }
                break;
            case OursMode::Batch1:
            case OursMode::Batch2: {
                const int threads = mode == OursMode::Batch1 ? 1 : 2;
                if (imageWidth <= 0 || rays.size() % static_cast<std::size_t>(imageWidth) != 0) {
                    CastBatch(world, rays, settings, threads, impl->batchHits, impl->batchFound, out);
                    break;
                }
                std::vector<std::uint32_t>& order = impl->tileOrder;
                std::vector<Ray>& tiled = impl->tiledRays;
                if (impl->tiledFrom != rays.data() || tiled.size() != rays.size() || impl->tiledWidth != imageWidth) {
                    order.clear();
                    tiled.clear();
                    ForEachTiledPixel(static_cast<long>(rays.size()), imageWidth, [&](long i) {
                        order.push_back(static_cast<std::uint32_t>(i));
                        tiled.push_back(rays[static_cast<std::size_t>(i)]);
                    });
                    impl->tiledFrom = rays.data();
                    impl->tiledWidth = imageWidth;
                }
                CastBatch(world, std::span<const Ray>(tiled), settings, threads, impl->batchHits, impl->batchFound, out,
                          &order);
                break;
            }
        }
    }

    RayCounts OursEngine::Count(std::span<const Ray> rays) const {
        WorldBVHDetail::QueryCounters c;
        for (const Ray& r : rays) {
            RayCollision hit;
            impl->world.Structure().ClosestCounted(r, impl->settings, hit, c);
        }
        return ToRayCounts(c, rays.size());
    }

    RayCounts OursEngine::CountBatch(std::span<const Ray> rays) const {
        if (imageWidth <= 0 || rays.size() % static_cast<std::size_t>(imageWidth) != 0) {
            return Count(rays);
        }
        std::vector<Ray> tiled;
        tiled.reserve(rays.size());
        ForEachTiledPixel(static_cast<long>(rays.size()), imageWidth,
                          [&](long i) { tiled.push_back(rays[static_cast<std::size_t>(i)]); });
        WorldBVHDetail::QueryCounters c;
        RayCollision out[WorldBVH::TileRays];
        std::uint8_t hit[WorldBVH::TileRays];
        std::size_t i = 0;
        for (; i + WorldBVH::TileRays <= tiled.size(); i += WorldBVH::TileRays) {
            impl->world.Structure().ClosestTileCounted(std::span<const Ray>(tiled).subspan(i, WorldBVH::TileRays),
                                                       impl->settings, out, hit, c);
        }
        for (; i < tiled.size(); ++i) {
            impl->world.Structure().ClosestCounted(tiled[i], impl->settings, out[0], c);
        }
        return ToRayCounts(c, rays.size());
    }

    int OursEngine::Resolve(std::uintptr_t handle) const {
        return handle ? reinterpret_cast<const GameObject*>(handle)->GetWorldID() : -1;
    }
}
