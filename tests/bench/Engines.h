#pragma once
// One interface over every engine the benchmark measures. Each engine builds its own form of the
// scene, then casts spans of rays and writes one RawHit per ray; turning a hit's handle into an
// object index (Resolve) happens outside the timed loop, so no engine pays for a lookup that is
// not part of its query.
#include "BenchScene.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace NCL::CSC8503 {
    class TriangleMesh;
}

namespace RaycastBench {
    struct RawHit {
        std::uintptr_t handle = 0;  // 0: miss; else engine-specific (object pointer, geometry ids)
        float t = 0.0f;             // world distance along the ray
    };

    struct BuildStats {
        double sceneMs = 0.0;            // creating the engine's own objects (not the index)
        double buildMs = 0.0;            // building the acceleration structure, ready to query
        std::int64_t sceneBytes = 0;     // heap held by the engine's objects
        std::int64_t accelBytes = 0;     // heap held by the acceleration structure
        std::int64_t buildPeakBytes = 0; // highest extra heap during the build
        std::int64_t reportedBytes = -1; // the structure's own count of its bytes, -1 if it has none
        std::int64_t reportedTreeBytes = -1;  // of which the tree (ours: nodes and leaf boxes, not the shape records)
        std::string accelSource;         // how accelBytes was obtained
    };

    // Work done by an engine on a set of rays (--counts), summed; per ray after dividing by rays.
    // A field is -1 where the engine exposes nothing to count it by.
    struct RayCounts {
        std::size_t rays = 0;
        double nodes = -1;       // inner nodes whose children were box-tested
        double leaves = -1;      // leaf blocks box-tested
        double boxPassed = -1;   // primitives whose own box the ray passed
        double shapeTests = 0;   // exact shape tests run (user-geometry callbacks, per ray)
    };

    class Engine {
    public:
        virtual ~Engine() = default;
        virtual BuildStats Build(std::span<const SceneObject> objects) = 0;
        // Closest hit of each ray within RayLength; out.size() == rays.size().
        virtual void Cast(std::span<const Ray> rays, std::span<RawHit> out) = 0;
        // The scene index (position in the objects span given to Build) of a hit; -1 for a miss.
        virtual int Resolve(std::uintptr_t handle) const = 0;
    };

    // This project's GameWorld. Modes share one world.
    enum class OursMode { Closest, Exhaustive, Batch1, Batch2 };
    class OursEngine : public Engine {
    public:
        OursEngine();
        ~OursEngine() override;
        BuildStats Build(std::span<const SceneObject> objects) override;
        void Cast(std::span<const Ray> rays, std::span<RawHit> out) override;
        int Resolve(std::uintptr_t handle) const override;

        void SetMode(OursMode m) { mode = m; }
        // Batch modes: a span of whole rows of a `width`-pixel image (width > 0) is handed to the
        // batch call in 4x4 tiles, the order of the batch's 16-ray packets, as a caller would
        // make camera rays (RaycastPixels does). The tiled copy is made at the first cast of a
        // span (the warm-up) and kept; putting the answers back in row order is timed. 0: the
        // rays in the order given.
        void SetImage(int width) { imageWidth = width; }
        // RaycastClosest's work on each ray (WorldBVH::ClosestCounted, the same path and walk), outside
        // the timed loops.
        RayCounts Count(std::span<const Ray> rays) const;
        // The batch's work on the same rays: with SetImage, in RaycastPixels' order, each run of 64
        // through WorldBVH::ClosestTileCounted (a tile's nodes and leaf blocks counted once for its
        // rays; a run that is no tile, and the tail, one ray at a time); else as Count.
        RayCounts CountBatch(std::span<const Ray> rays) const;
        // Whether GameWorld has a batch closest-hit call (detected at compile time).
        static bool HasBatch();
        // A description of the batch call used, or why there is none.
        static const char* BatchDescription();

    private:
        struct Impl;
        std::unique_ptr<Impl> impl;
        OursMode mode = OursMode::Closest;
        int imageWidth = 0;
    };

    // Routes Bullet's allocations through the counting malloc; call before anything of Bullet's.
    void InstallBulletAllocator();
    std::unique_ptr<Engine> MakeBulletEngine(bool optimiseTree, bool gjkRaytest);
    std::string BulletVersion();

    enum class EmbreeQuality { Medium, High };
    // Boxes as 12 triangles, spheres as point spheres, rtcIntersect1 (EmbreeEngine.cpp).
    std::unique_ptr<Engine> MakeEmbreeEngine(EmbreeQuality quality);
    std::string EmbreeVersion();

    // Embree with one RTC_GEOMETRY_TYPE_USER geometry, one primitive per object, whose intersect
    // callback calls our tier-1 shape tests (RayPrimitives.h) with our tie rule, so its answers
    // are meant to be bit-identical to GameWorld's (EmbreeUserEngine.cpp). Cast goes through
    // rtcIntersect1 per ray, or rtcIntersect8/16 on K consecutive rays or on screen tiles.
    enum class EmbreeCast { Single, Packet8, Packet16 };
    class EmbreeUserEngine : public Engine {
    public:
        virtual void SetCast(EmbreeCast c) = 0;
        // The rays of the next casts are whole rows of an image this wide (0: not an image); with
        // `tiles`, packets are 4x2 (8) or 4x4 (16) pixel tiles, else K consecutive rays.
        virtual void SetImage(int width, bool tiles) = 0;
        // The intersect callbacks the current cast makes on `rays` (as SetCast and SetImage say),
        // one per ray of a packet the callback is called for with that ray valid. The first call
        // re-registers a counting callback and recommits the scene (the same build, rebuilt), so
        // make it after every timed pass.
        virtual RayCounts Count(std::span<const Ray> rays) = 0;
        // Whether the Embree library has native K-wide packet kernels for this CPU (after Build).
        virtual bool NativePackets(int width) const = 0;
    };
    std::unique_ptr<EmbreeUserEngine> MakeEmbreeUserEngine(EmbreeQuality quality);
    // AVX-512F on this CPU (__builtin_cpu_supports): the condition for timing 16-ray packets.
    bool CpuHasAvx512();

    // Embree's own triangle path on one mesh (EmbreeMeshEngine.cpp): a threads=1 device, one
    // RTC_GEOMETRY_TYPE_TRIANGLE geometry of the mesh's buffers, RTC_SCENE_FLAG_NONE. Build() ignores
    // its argument (the mesh is given here). Cast: rtcIntersect1, or packets of K consecutive rays,
    // or 4x2 / 4x4 pixel tiles when the span is whole rows of an image imageWidth wide.
    class EmbreeMeshEngine : public Engine {
    public:
        virtual void SetCast(int packetWidth, int imageWidth) = 0;  // packetWidth 1, 8 or 16
    };
    std::unique_ptr<EmbreeMeshEngine> MakeEmbreeMeshEngine(const NCL::CSC8503::TriangleMesh& mesh, EmbreeQuality quality);
}
