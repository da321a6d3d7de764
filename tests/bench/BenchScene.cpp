#include "BenchScene.h"

#include "Camera.h"
#include "CollisionDetection.h"
#include "Vector2.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace RaycastBench {
    namespace {
        // SplitMix64 (Steele, Lea, Flood 2014): small, fast and fully specified.
        class Random {
        public:
            explicit Random(std::uint64_t seed) : state(seed) {}
            std::uint64_t Next() {
                std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
                z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
                z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
                return z ^ (z >> 31);
            }
            // Uniform in [0, 1): the top 24 bits, exactly representable in a float.
            float Unit() { return static_cast<float>(Next() >> 40) * (1.0f / 16777216.0f); }
            float Range(float lo, float hi) { return lo + (hi - lo) * Unit(); }

        private:
            std::uint64_t state;
        };

        Vector3 PointInScene(Random& rng) {
            return {rng.Range(SceneMin.x, SceneMax.x), rng.Range(SceneMin.y, SceneMax.y),
                    rng.Range(SceneMin.z, SceneMax.z)};
        }

        // Uniform random rotation, Shoemake, "Uniform random rotations", Graphics Gems III.
        Quaternion RandomRotation(Random& rng) {
            const double u1 = rng.Unit(), u2 = rng.Unit(), u3 = rng.Unit();
            const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
            const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
            return Quaternion(static_cast<float>(a * std::sin(t2)), static_cast<float>(a * std::cos(t2)),
                              static_cast<float>(b * std::sin(t3)), static_cast<float>(b * std::cos(t3)))
                .Normalised();
        }

        // Half extents of the world-space box around an object.
        Vector3 WorldHalfExtents(const SceneObject& o) {
            if (o.type != VolumeType::OBB) {
                return o.half;
            }
            const Vector3 ax = o.orientation * Vector3(1, 0, 0);
            const Vector3 ay = o.orientation * Vector3(0, 1, 0);
            const Vector3 az = o.orientation * Vector3(0, 0, 1);
            return {std::abs(ax.x) * o.half.x + std::abs(ay.x) * o.half.y + std::abs(az.x) * o.half.z,
                    std::abs(ax.y) * o.half.x + std::abs(ay.y) * o.half.y + std::abs(az.y) * o.half.z,
                    std::abs(ax.z) * o.half.x + std::abs(ay.z) * o.half.y + std::abs(az.z) * o.half.z};
        }

        bool PointInside(const SceneObject& o, const Vector3& p) {
            const Vector3 d = p - o.centre;
            switch (o.type) {
                case VolumeType::Sphere:
                    return d.LengthSquared() < o.half.x * o.half.x;
                case VolumeType::AABB:
                    return std::abs(d.x) < o.half.x && std::abs(d.y) < o.half.y && std::abs(d.z) < o.half.z;
                case VolumeType::OBB: {
                    const Vector3 l = o.orientation.Conjugate() * d;
                    return std::abs(l.x) < o.half.x && std::abs(l.y) < o.half.y && std::abs(l.z) < o.half.z;
                }
                default:
                    return false;
            }
        }

        int CellOf(float v, int cells, float cellSize) {
            return std::clamp(static_cast<int>(std::floor(v / cellSize)), 0, cells - 1);
        }
    }

    std::vector<SceneObject> MakeScene(std::size_t count, std::uint64_t seed) {
        Random rng(seed);
        std::vector<SceneObject> objects(count);
        for (std::size_t i = 0; i < count; ++i) {
            SceneObject& o = objects[i];
            o.centre = PointInScene(rng);
            switch (i % 3) {
                case 0: {
                    o.type = VolumeType::Sphere;
                    const float r = rng.Range(0.5f, 2.5f);
                    o.half = {r, r, r};
                    break;
                }
                case 1:
                    o.type = VolumeType::AABB;
                    o.half = {rng.Range(0.5f, 2.5f), rng.Range(0.5f, 2.5f), rng.Range(0.5f, 2.5f)};
                    break;
                default:
                    o.type = VolumeType::OBB;
                    o.half = {rng.Range(0.5f, 2.5f), rng.Range(0.5f, 2.5f), rng.Range(0.5f, 2.5f)};
                    o.orientation = RandomRotation(rng);
                    break;
            }
        }
        return objects;
    }

    std::vector<Ray> MakeIncoherentRays(std::size_t count, std::uint64_t seed) {
        Random rng(seed);
        std::vector<Ray> rays;
        rays.reserve(count);
        while (rays.size() < count) {
            const Vector3 origin = PointInScene(rng);
            // Archimedes: z uniform in [-1, 1] and the azimuth uniform give a uniform direction.
            const float z = rng.Range(-1.0f, 1.0f);
            const float phi = rng.Range(0.0f, 2.0f * std::numbers::pi_v<float>);
            const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
            rays.emplace_back(origin, Vector3(s * std::cos(phi), s * std::sin(phi), z));
        }
        return rays;
    }

    CameraRays MakeCameraRays(int width, int height) {
        NCL::CSC8503::Camera camera(-4.0f, 0.0f, Vector3(500.0f, 60.0f, 1010.0f));
        camera.SetFieldOfVision(45.0f).SetNearPlane(0.5f).SetFarPlane(2000.0f);
        const NCL::Maths::Vector2 screen(static_cast<float>(width), static_cast<float>(height));
        CameraRays out;
        out.width = width;
        out.height = height;
        out.rays.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const NCL::Maths::Vector2 pixel(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
                out.rays.push_back(NCL::CSC8503::CollisionDetection::BuildRayFromMouse(camera, pixel, screen));
            }
        }
        return out;
    }

    RaySubset Prefix(std::span<const Ray> rays, std::size_t count) {
        RaySubset s;
        count = std::min(count, rays.size());
        s.rays.assign(rays.begin(), rays.begin() + static_cast<std::ptrdiff_t>(count));
        s.index.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            s.index[i] = static_cast<std::uint32_t>(i);
        }
        return s;
    }

    RaySubset EveryNthRow(const CameraRays& camera, int stride) {
        RaySubset s;
        stride = std::max(stride, 1);
        for (int y = 0; y < camera.height; y += stride) {
            for (int x = 0; x < camera.width; ++x) {
                const auto i = static_cast<std::uint32_t>(y * camera.width + x);
                s.rays.push_back(camera.rays[i]);
                s.index.push_back(i);
            }
        }
        return s;
    }

    InsideOracle::InsideOracle(std::span<const SceneObject> objs) : objects(objs) {
        // Two passes (count, then fill) over the cells each object's world box overlaps.
        std::vector<std::uint32_t> counts(CellsX * CellsZ + 1, 0);
        auto forCells = [&](const SceneObject& o, auto&& f) {
            const Vector3 h = WorldHalfExtents(o);
            const int x0 = CellOf(o.centre.x - h.x, CellsX, CellSize), x1 = CellOf(o.centre.x + h.x, CellsX, CellSize);
            const int z0 = CellOf(o.centre.z - h.z, CellsZ, CellSize), z1 = CellOf(o.centre.z + h.z, CellsZ, CellSize);
            for (int z = z0; z <= z1; ++z) {
                for (int x = x0; x <= x1; ++x) {
                    f(z * CellsX + x);
                }
            }
        };
        for (const SceneObject& o : objects) {
            forCells(o, [&](int c) { ++counts[static_cast<std::size_t>(c) + 1]; });
        }
        for (std::size_t c = 1; c < counts.size(); ++c) {
            counts[c] += counts[c - 1];
        }
        cellStart = counts;
        cellObjects.resize(counts.back());
        for (std::size_t i = 0; i < objects.size(); ++i) {
            forCells(objects[i], [&](int c) { cellObjects[counts[static_cast<std::size_t>(c)]++] = static_cast<std::uint32_t>(i); });
        }
    }

    bool InsideOracle::Inside(const Vector3& p) const {
        if (!(p.x >= SceneMin.x - 5.0f && p.x <= SceneMax.x + 5.0f && p.z >= SceneMin.z - 5.0f && p.z <= SceneMax.z + 5.0f)) {
            return false;  // no object reaches further than 5 units out of the volume
        }
        const int c = CellOf(p.z, CellsZ, CellSize) * CellsX + CellOf(p.x, CellsX, CellSize);
        for (std::uint32_t k = cellStart[static_cast<std::size_t>(c)]; k < cellStart[static_cast<std::size_t>(c) + 1]; ++k) {
            if (PointInside(objects[cellObjects[k]], p)) {
                return true;
            }
        }
        return false;
    }

    float SignedDistance(const SceneObject& o, const Vector3& p) {
        Vector3 d = p - o.centre;
        if (o.type == VolumeType::Sphere) {
            return d.Length() - o.half.x;
        }
        if (o.type == VolumeType::OBB) {
            d = o.orientation.Conjugate() * d;
        }
        // Box: Quilez's exact signed distance.
        const Vector3 q(std::abs(d.x) - o.half.x, std::abs(d.y) - o.half.y, std::abs(d.z) - o.half.z);
        const Vector3 outside(std::max(q.x, 0.0f), std::max(q.y, 0.0f), std::max(q.z, 0.0f));
        return outside.Length() + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f);
    }

    float ClosestApproach(const SceneObject& o, const Ray& r, float tmax) {
        constexpr double phi = 0.6180339887498949;
        double a = 0.0, b = tmax;
        auto f = [&](double t) { return SignedDistance(o, r.PointAt(static_cast<float>(t))); };
        double c = b - phi * (b - a), d = a + phi * (b - a);
        float fc = f(c), fd = f(d);
        for (int i = 0; i < 80; ++i) {
            if (fc < fd) {
                b = d, d = c, fd = fc, c = b - phi * (b - a), fc = f(c);
            } else {
                a = c, c = d, fc = fd, d = a + phi * (b - a), fd = f(d);
            }
        }
        return std::min({fc, fd, f(0.0), f(tmax)});
    }

    float EdgeDistance(const SceneObject& o, const Ray& r, float t) {
        if (o.type == VolumeType::Sphere) {
            return std::numeric_limits<float>::infinity();
        }
        Vector3 d = r.PointAt(t) - o.centre;
        if (o.type == VolumeType::OBB) {
            d = o.orientation.Conjugate() * d;
        }
        float g[3] = {std::abs(o.half.x - std::abs(d.x)), std::abs(o.half.y - std::abs(d.y)), std::abs(o.half.z - std::abs(d.z))};
        std::sort(g, g + 3);
        return std::sqrt(g[0] * g[0] + g[1] * g[1]);
    }

    std::size_t ParseCount(const std::string& text) {
        if (text.empty()) {
            return 0;
        }
        std::size_t scale = 1;
        std::string digits = text;
        const char last = digits.back();
        if (last == 'k' || last == 'K') {
            scale = 1000;
            digits.pop_back();
        } else if (last == 'm' || last == 'M') {
            scale = 1000000;
            digits.pop_back();
        }
        if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
            return 0;
        }
        return static_cast<std::size_t>(std::stoull(digits)) * scale;
    }

    std::string CountName(std::size_t n) {
        if (n >= 1000000 && n % 1000000 == 0) {
            return std::to_string(n / 1000000) + "M";
        }
        if (n >= 1000 && n % 1000 == 0) {
            return std::to_string(n / 1000) + "k";
        }
        return std::to_string(n);
    }
}
