#pragma once
// Random scenes for every test area, drawn only through the project sampler (Sampler.h), so the
// cases are the same on every standard library: points, unit vectors, orientations, volumes of
// one kind numbering, exact copies of volumes, and the ray-count scale NCL_BVH_TEST_RAYS.
#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "CollisionVolume.h"
#include "MeshVolume.h"
#include "OBBVolume.h"
#include "Quaternion.h"
#include "Sampler.h"
#include "SphereVolume.h"
#include "TriangleMesh.h"
#include "Vector3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace RandomScene {
    using NCL::Maths::Quaternion;
    using NCL::Maths::Uniform;
    using NCL::Maths::UniformInt;
    using NCL::Maths::Vector3;

    // n times NCL_BVH_TEST_RAYS (a positive number, default 1), at least 1.
    inline double RayScale() {
        const char* s = std::getenv("NCL_BVH_TEST_RAYS");
        const double v = s ? std::atof(s) : 1.0;
        return v > 0.0 ? v : 1.0;
    }
    inline int Scaled(int n) { return std::max(1, static_cast<int>(n * RayScale())); }

    // True with probability p (one float draw).
    inline bool Chance(std::mt19937& rng, float p) { return Uniform(rng, 0.0f, 1.0f) < p; }

    // Each component uniform in [lo, hi), drawn x, then y, then z.
    inline Vector3 RandomVector(std::mt19937& rng, float lo, float hi) {
        const float x = Uniform(rng, lo, hi);
        const float y = Uniform(rng, lo, hi);
        const float z = Uniform(rng, lo, hi);
        return {x, y, z};
    }
    // A point uniform in the cube [-half, half)^3.
    inline Vector3 RandomPoint(std::mt19937& rng, float half) { return RandomVector(rng, -half, half); }

    // A direction uniform on the unit sphere: a point uniform in the unit ball (rejection from the
    // cube [-1, 1)^3, which keeps pi/6 of the draws), normalised.
    inline Vector3 RandomUnitVector(std::mt19937& rng) {
        for (;;) {
            const Vector3 v = RandomVector(rng, -1.0f, 1.0f);
            const float lengthSquared = Vector3::Dot(v, v);
            if (lengthSquared <= 1.0f && lengthSquared > 1e-6f) {
                return v.Normalised();
            }
        }
    }

    // A unit quaternion uniform over the rotations (Shoemake, "Uniform Random Rotations",
    // Graphics Gems III): three doubles u1, u2, u3 in [0, 1).
    inline Quaternion RandomOrientation(std::mt19937& rng) {
        const double u1 = Uniform(rng, 0.0, 1.0), u2 = Uniform(rng, 0.0, 1.0), u3 = Uniform(rng, 0.0, 1.0);
        const double twoPi = 2.0 * 3.14159265358979323846;
        const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        return Quaternion(float(a * std::sin(twoPi * u2)), float(a * std::cos(twoPi * u2)),
                          float(b * std::sin(twoPi * u3)), float(b * std::cos(twoPi * u3)));
    }

    // The one numbering of volume kinds in the tests: the first kAnalyticKinds are the analytic
    // solids, the first kSolidKinds every kind with a volume, and None an object without one.
    enum class VolumeKind { Sphere, AABB, OBB, Capsule, Mesh, None };
    constexpr int kAnalyticKinds = 4;
    constexpr int kSolidKinds = 5;
    constexpr int kAllKinds = 6;

    // A kind uniform over the first `count` of the numbering (1 <= count <= kAllKinds).
    inline VolumeKind RandomKind(std::mt19937& rng, int count) {
        return static_cast<VolumeKind>(UniformInt(rng, 0, count - 1));
    }

    // The kind's name ("Sphere", "AABB", "OBB", "Capsule", "Mesh", "None").
    inline const char* KindName(VolumeKind k) {
        switch (k) {
            case VolumeKind::Sphere: return "Sphere";
            case VolumeKind::AABB: return "AABB";
            case VolumeKind::OBB: return "OBB";
            case VolumeKind::Capsule: return "Capsule";
            case VolumeKind::Mesh: return "Mesh";
            case VolumeKind::None: return "None";
        }
        return "?";
    }

    // A closed tetrahedron (4 outward triangles) with vertices within about 1.3 `size` of its origin.
    inline std::shared_ptr<const NCL::CSC8503::TriangleMesh> RandomTetrahedron(std::mt19937& rng, float size) {
        std::vector<Vector3> v = {{size, 0, 0}, {0, size, 0}, {0, 0, size}, {-size, -size, -size}};
        for (Vector3& p : v) {
            p += RandomVector(rng, -0.3f, 0.3f) * size;
        }
        auto mesh = std::make_shared<NCL::CSC8503::TriangleMesh>();
        std::string error;
        EXPECT_TRUE(NCL::CSC8503::TriangleMesh::Create(std::move(v), {0, 1, 2, 0, 3, 1, 1, 3, 2, 2, 3, 0}, *mesh, error))
            << error;
        return mesh;
    }

    // A volume of `kind` with sizes in [lo, hi): a sphere's radius; a box's three half sizes; a
    // capsule's radius r and half height r + [0, hi); a mesh's tetrahedron size, culling back faces
    // three times in ten. nullptr (and no draw) for None.
    inline std::unique_ptr<NCL::CSC8503::CollisionVolume> RandomVolume(std::mt19937& rng, VolumeKind kind, float lo,
                                                                       float hi) {
        switch (kind) {
            case VolumeKind::Sphere: return std::make_unique<NCL::CSC8503::SphereVolume>(Uniform(rng, lo, hi));
            case VolumeKind::AABB: return std::make_unique<NCL::CSC8503::AABBVolume>(RandomVector(rng, lo, hi));
            case VolumeKind::OBB: return std::make_unique<NCL::CSC8503::OBBVolume>(RandomVector(rng, lo, hi));
            case VolumeKind::Capsule: {
                const float r = Uniform(rng, lo, hi);
                return std::make_unique<NCL::CSC8503::CapsuleVolume>(r + Uniform(rng, 0.0f, hi), r);
            }
            case VolumeKind::Mesh: {
                auto mesh = RandomTetrahedron(rng, Uniform(rng, lo, hi));
                return std::make_unique<NCL::CSC8503::MeshVolume>(std::move(mesh), Chance(rng, 0.3f));
            }
            case VolumeKind::None: return nullptr;
        }
        return nullptr;
    }

    // An exact copy of `v` (same type and sizes; a mesh shares its triangles); nullptr for nullptr.
    inline std::unique_ptr<NCL::CSC8503::CollisionVolume> CopyVolume(const NCL::CSC8503::CollisionVolume* v) {
        namespace C = NCL::CSC8503;
        if (!v) {
            return nullptr;
        }
        switch (v->type) {
            case C::VolumeType::Sphere:
                return std::make_unique<C::SphereVolume>(static_cast<const C::SphereVolume*>(v)->GetRadius());
            case C::VolumeType::AABB:
                return std::make_unique<C::AABBVolume>(static_cast<const C::AABBVolume*>(v)->GetHalfDimensions());
            case C::VolumeType::OBB:
                return std::make_unique<C::OBBVolume>(static_cast<const C::OBBVolume*>(v)->GetHalfDimensions());
            case C::VolumeType::Capsule: {
                const auto* c = static_cast<const C::CapsuleVolume*>(v);
                return std::make_unique<C::CapsuleVolume>(c->GetHalfHeight(), c->GetRadius());
            }
            case C::VolumeType::Mesh: {
                const auto* m = static_cast<const C::MeshVolume*>(v);
                return std::make_unique<C::MeshVolume>(m->GetSharedMesh(), m->CullsBackFaces());
            }
            default: ADD_FAILURE() << "CopyVolume: no copy for volume type " << C::VolumeTypeName(v->type); return nullptr;
        }
    }
}
