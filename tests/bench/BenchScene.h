#pragma once
// The benchmark's inputs: a deterministic scene of N objects and the rays cast into it, in plain
// numbers that every engine converts to its own form, plus an independent point-inside oracle.
#include "CollisionVolume.h"
#include "Quaternion.h"
#include "Vector3.h"
#include "Ray.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace RaycastBench {
    using NCL::CSC8503::Ray;
    using NCL::CSC8503::VolumeType;
    using NCL::Maths::Quaternion;
    using NCL::Maths::Vector3;

    // The scene volume: x in [0, 1000], y in [0, 100], z in [0, 1000].
    inline constexpr Vector3 SceneMin{0.0f, 0.0f, 0.0f};
    inline constexpr Vector3 SceneMax{1000.0f, 100.0f, 1000.0f};
    // Every ray is cast this far (RaycastSettings::maxDistance, Bullet's to-point, Embree's tfar).
    inline constexpr float RayLength = 2000.0f;

    struct SceneObject {
        VolumeType type = VolumeType::Sphere;  // Sphere, AABB or OBB
        Vector3 centre;
        Vector3 half;                          // half dimensions; a sphere's radius in all three
        Quaternion orientation;                // identity except for OBBs
    };

    // Object i is a sphere, AABB or OBB for i % 3 == 0, 1, 2; centres uniform in the scene volume;
    // half sizes (each axis) and radii uniform in [0.5, 2.5]; OBB orientations uniform rotations.
    // The same (count, seed) gives the same scene on every platform (own generator and float
    // conversion, no <random> distributions).
    std::vector<SceneObject> MakeScene(std::size_t count, std::uint64_t seed);

    // Origins uniform in the scene volume, directions uniform on the unit sphere.
    std::vector<Ray> MakeIncoherentRays(std::size_t count, std::uint64_t seed);

    // The camera used for coherent primary rays: at (500, 60, 1010), just outside the +Z face,
    // pitched 4 degrees down, looking along -Z across the whole depth of the volume; fov 45,
    // near 0.5, far 2000.
    struct CameraRays {
        std::vector<Ray> rays;  // row-major, top row first: rays[y * width + x]
        int width = 0;
        int height = 0;
    };
    // CollisionDetection::BuildRayFromMouse through the centre of every pixel of a width x height
    // window (pixel (x, y) at (x + 0.5, y + 0.5)).
    CameraRays MakeCameraRays(int width, int height);

    // A set of rays chosen from a larger one, with the index of each in the larger set.
    struct RaySubset {
        std::vector<Ray> rays;
        std::vector<std::uint32_t> index;
    };
    // The first `count` rays (incoherent rays are in random order, so any prefix is a fair sample).
    RaySubset Prefix(std::span<const Ray> rays, std::size_t count);
    // Every `stride`-th row of a camera image, whole rows, so rays stay coherent along each row.
    RaySubset EveryNthRow(const CameraRays& camera, int stride);

    // Whether a point is strictly inside any object (on the surface is not inside, as in
    // CollisionDetection.h), by its own point tests over a uniform grid, independent of every
    // engine measured. Used to leave rays that start inside an object out of the agreement count.
    class InsideOracle {
    public:
        explicit InsideOracle(std::span<const SceneObject> objects);
        bool Inside(const Vector3& p) const;

    private:
        static constexpr float CellSize = 10.0f;
        static constexpr int CellsX = 100;
        static constexpr int CellsZ = 100;
        std::span<const SceneObject> objects;
        std::vector<std::uint32_t> cellStart;  // CellsX * CellsZ + 1 offsets into cellObjects
        std::vector<std::uint32_t> cellObjects;
    };

    // Signed distance from p to the object's surface (negative inside).
    float SignedDistance(const SceneObject& o, const Vector3& p);
    // The least signed distance from the object to the points of the ray in [0, tmax]: how far a
    // ray that misses passes from it (negative when it goes through). Golden-section search, as the
    // distance to a convex solid is convex along a line.
    float ClosestApproach(const SceneObject& o, const Ray& r, float tmax);

    // For a box, how far the point at distance t along the ray lies from the nearest edge of the box
    // (in its own frame: the two smallest distances to the face planes, combined); for a sphere,
    // +infinity. A hit this close to an edge is where triangle tests without watertightness can
    // slip between the box's faces.
    float EdgeDistance(const SceneObject& o, const Ray& r, float t);

    // "1k", "10k", "100k", "1M", "2500" -> the count; 0 when not understood.
    std::size_t ParseCount(const std::string& text);
    // 1000 -> "1k", 1000000 -> "1M", 2500 -> "2500".
    std::string CountName(std::size_t n);
}
