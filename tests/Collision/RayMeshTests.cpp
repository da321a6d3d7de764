// Ray against triangle-mesh volumes, and OBJ loading.
//   O ---->  [mesh: 12-triangle box | torus]     a mesh box must answer as the OBB of that size
// A mesh is a surface: the nearest triangle is hit, there is no inside, back faces per setting.
#include "ShapeTestUtils.h"
#include "Sampler.h"

#include "MeshVolume.h"
#include "OBJLoader.h"
#include "RayQueryPathChoice.h"

#include <array>
#include <bit>
#include <cstdio>
#include <random>

namespace RayMeshTestsHelpers {
    using namespace ShapeTestUtils;
    using NCL::CSC8503::LoadOBJFromText;
    using NCL::CSC8503::MeshVolume;
    using NCL::CSC8503::TriangleMesh;

    // The box [-h, h] as 12 counter-clockwise (outward-facing) triangles.
    std::shared_ptr<const TriangleMesh> BoxMesh(const Vector3& h) {
        std::vector<Vector3> v;
        for (int i = 0; i < 8; ++i) {
            v.emplace_back((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
        }
        const std::vector<std::uint32_t> faces = {
            0, 4, 6, 0, 6, 2,  // -X
            1, 3, 7, 1, 7, 5,  // +X
            0, 1, 5, 0, 5, 4,  // -Y
            2, 6, 7, 2, 7, 3,  // +Y
            0, 2, 3, 0, 3, 1,  // -Z
            4, 5, 7, 4, 7, 6,  // +Z
        };
        auto mesh = std::make_shared<TriangleMesh>();
        std::string error;
        EXPECT_TRUE(TriangleMesh::Create(v, faces, *mesh, error)) << error;
        return mesh;
    }

    TEST(RayMesh, BoxMesh_AgreesWithOBBOfTheSameSize) {
        // 3000 random rays at a rotated box: the mesh and the OBB report the same hit.
        const Vector3 half(1.0f, 0.5f, 2.0f);
        const MeshVolume mesh(BoxMesh(half));
        const OBBVolume obb(half);
        std::mt19937 rng(7);
        NCL::Maths::FloatDistribution u(-1.0f, 1.0f);
        const Transform t = MakeTransform({3, -2, 5}, Quaternion::EulerAnglesToQuaternion(20, 35, -10));
        int hits = 0;
        for (int i = 0; i < 3000; ++i) {
            const Vector3 origin = Vector3(3, -2, 5) + Vector3(u(rng), u(rng), u(rng)) * 6.0f;
            const Vector3 target = Vector3(3, -2, 5) + Vector3(u(rng), u(rng), u(rng)) * 1.5f;
            const Ray ray(origin, target - origin);
            RayCollision a, b;
            const bool meshHit = CD::RayMeshIntersection(ray, t, mesh, a);
            const bool obbHit = CD::RayOBBIntersection(ray, t, obb, b, true);
            if (obbHit && b.rayDistance == 0.0f) {
                continue;  // origin inside: the OBB is solid, the mesh only a surface
            }
            ASSERT_EQ(meshHit, obbHit) << "ray " << i << " from " << Str(origin) << " dir " << Str(ray.GetDirection()) << " mesh t " << a.rayDistance << " at " << Str(a.collidedAt);
            if (meshHit) {
                ++hits;
                // Both are float computations of the same face; 1e-4 allows for their roundings.
                EXPECT_NEAR(a.rayDistance, b.rayDistance, 1e-4f) << "ray " << i;
                EXPECT_TRUE(Near(a.collidedAt, b.collidedAt, 1e-4f)) << "ray " << i;
                EXPECT_TRUE(Near(a.normal, b.normal, 1e-4f)) << "ray " << i;
            }
        }
        EXPECT_GT(hits, 1000);
    }

    TEST(RayMesh, StartsInside_HitsTheFarWallFacingTheRay) {
        // O inside the box, looking +X: a surface has no inside, so the +X wall is hit at 1.
        const MeshVolume mesh(BoxMesh({1, 1, 1}));
        RayCollision c = Sentinel();
        ASSERT_TRUE(CD::RayMeshIntersection(Ray({0, 0, 0}, {1, 0, 0}), MakeTransform({0, 0, 0}), mesh, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 1.0f);
        EXPECT_TRUE(Near(c.normal, {-1, 0, 0}, 1e-6f));  // facing the ray, i.e. inward
    }

    TEST(RayMesh, CullBackFaces_MissesFromInsideButHitsFromOutside) {
        // O inside: every wall is seen from behind and culled. O outside: the front face is hit.
        const MeshVolume mesh(BoxMesh({1, 1, 1}), true);
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayMeshIntersection(Ray({0, 0, 0}, {1, 0, 0}), MakeTransform({0, 0, 0}), mesh, c));
        EXPECT_TRUE(Untouched(c));
        ASSERT_TRUE(CD::RayMeshIntersection(Ray({-5, 0, 0}, {1, 0, 0}), MakeTransform({0, 0, 0}), mesh, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 4.0f);
        EXPECT_TRUE(Near(c.normal, {-1, 0, 0}, 1e-6f));
    }

    TEST(RayMesh, HitFromInsideSetting_HasNoEffect) {
        // A surface has no inside: the flag changes nothing.
        const MeshVolume mesh(BoxMesh({1, 1, 1}));
        RayCollision a, b;
        ASSERT_TRUE(CD::RayIntersection(Ray({0, 0, 0}, {0, 1, 0}), MakeTransform({0, 0, 0}), mesh, a, false));
        ASSERT_TRUE(CD::RayIntersection(Ray({0, 0, 0}, {0, 1, 0}), MakeTransform({0, 0, 0}), mesh, b, true));
        EXPECT_EQ(a.rayDistance, b.rayDistance);
        EXPECT_FLOAT_EQ(a.rayDistance, 1.0f);
    }

    TEST(RayMesh, Miss_LeavesCollisionUntouched_AndRespectsRayDistance) {
        // A box 10 ahead: missed sideways, and missed when only 5 is wanted; hit at exactly 9.
        const MeshVolume mesh(BoxMesh({1, 1, 1}));
        const Transform t = MakeTransform({0, 0, -10});
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayMeshIntersection(Ray({5, 0, 0}, {0, 0, -1}), t, mesh, c));
        EXPECT_TRUE(Untouched(c));
        c = Sentinel(5.0f);
        EXPECT_FALSE(CD::RayMeshIntersection(Ray({0, 0, 0}, {0, 0, -1}), t, mesh, c));
        EXPECT_TRUE(Untouched(c, 5.0f));
        c = Sentinel(9.0f);
        EXPECT_TRUE(CD::RayMeshIntersection(Ray({0, 0, 0}, {0, 0, -1}), t, mesh, c));
        EXPECT_FLOAT_EQ(c.rayDistance, 9.0f);
    }

    TEST(RayMesh, InvalidRay_HitsNothing) {
        const MeshVolume mesh(BoxMesh({1, 1, 1}));
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayMeshIntersection(Ray({0, 0, 5}, {0, 0, 0}), MakeTransform({0, 0, 0}), mesh, c));
        EXPECT_FALSE(CD::RayMeshIntersection(Ray({0, 0, 5}, {kNaN, 0, -1}), MakeTransform({0, 0, 0}), mesh, c));
        EXPECT_TRUE(Untouched(c));
    }

    TEST(RayMesh, ThroughAGameWorld_NodeIsTheObject) {
        // The mesh object at an offset of 1e4, found by RaycastClosest.
        GameWorld world;
        auto o = std::make_unique<GameObject>("mesh");
        o->GetTransform().SetPosition({1e4f, 0, -10});
        o->SetBoundingVolume(std::make_unique<MeshVolume>(BoxMesh({1, 1, 1})));
        GameObject* added = world.AddGameObject(std::move(o));
        RayCollision c;
        ASSERT_TRUE(world.RaycastClosest(Ray({1e4f, 0, 0}, {0, 0, -1}), c));
        EXPECT_EQ(c.node, added);
        EXPECT_NEAR(c.rayDistance, 9.0f, 2e-3f);  // a few ulps of 1e4
    }

    TEST(RayMesh, MeshBVH_EqualsEveryTriangleTested) {
        // A soup of 2000 random triangles in a 20-unit cube, 10000 random rays (from outside and

        std::mt19937 rng(11);
        NCL::Maths::FloatDistribution u(-10.0f, 10.0f);
        NCL::Maths::FloatDistribution small(-1.5f, 1.5f);
        std::vector<Vector3> v;
        std::vector<std::uint32_t> idx;
        for (std::uint32_t t = 0; t < 2000; ++t) {
            const Vector3 centre(u(rng), u(rng), u(rng));
            for (int k = 0; k < 3; ++k) {
                v.push_back(centre + Vector3(small(rng), small(rng), small(rng)));
                idx.push_back(3 * t + static_cast<std::uint32_t>(k));
            }
        }
        TriangleMesh mesh;
        std::string error;
        ASSERT_TRUE(TriangleMesh::Create(v, idx, mesh, error)) << error;
        int hits = 0;
        for (int i = 0; i < 10000; ++i) {
            const Vector3 origin = Vector3(u(rng), u(rng), u(rng)) * (i % 2 ? 1.0f : 3.0f);
            const Ray ray(origin, Vector3(u(rng), u(rng), u(rng)));
            const bool cull = i % 3 == 0;
            RayCollision fast = Sentinel(i % 5 == 0 ? 8.0f : kFloatMax);
            RayCollision slow = fast;
            const bool a = mesh.RaycastLocal(ray, fast, cull);
            const bool b = mesh.RaycastLocalExhaustive(ray, slow, cull);
            ASSERT_EQ(a, b) << "ray " << i;
            if (a) {
                ++hits;
                ASSERT_EQ(fast.rayDistance, slow.rayDistance) << "ray " << i;
            }
        }
        EXPECT_GT(hits, 2500);
    }

    // Bit patterns of a hit, so that -0 and +0, or two NaNs, are told apart.
    std::array<std::uint32_t, 7> Bits(const RayCollision& c) {
        return {std::bit_cast<std::uint32_t>(c.rayDistance), std::bit_cast<std::uint32_t>(c.collidedAt.x),
                std::bit_cast<std::uint32_t>(c.collidedAt.y), std::bit_cast<std::uint32_t>(c.collidedAt.z),
                std::bit_cast<std::uint32_t>(c.normal.x), std::bit_cast<std::uint32_t>(c.normal.y),
                std::bit_cast<std::uint32_t>(c.normal.z)};
    }

    TEST(RayMesh, EveryInstructionSetPath_GivesTheExhaustiveLoopsBits) {
        // A 24 x 24 height field of unit quads (two triangles each, shared edges) at integer x, y,
        // and a soup of 500 random triangles over it; rays from above through the grid's vertices
        // and edge midpoints (where neighbours meet, ties among them resolved to the highest
        // triangle index) and random rays. On every path this CPU runs, RaycastLocal's return and
        // every field equal the exhaustive loop's bit for bit.
        using NCL::CSC8503::RayQueryPath;
        std::mt19937 rng(5);
        NCL::Maths::FloatDistribution height(0.0f, 2.0f), u(-2.0f, 26.0f), small(-1.0f, 1.0f);
        std::vector<Vector3> v;
        std::vector<std::uint32_t> idx;
        constexpr std::uint32_t N = 25;  // vertices per side
        for (std::uint32_t y = 0; y < N; ++y) {
            for (std::uint32_t x = 0; x < N; ++x) {
                v.emplace_back(static_cast<float>(x), static_cast<float>(y), height(rng));
            }
        }
        for (std::uint32_t y = 0; y + 1 < N; ++y) {
            for (std::uint32_t x = 0; x + 1 < N; ++x) {
                const std::uint32_t a = y * N + x;
                idx.insert(idx.end(), {a, a + 1, a + N + 1, a, a + N + 1, a + N});
            }
        }
        for (int t = 0; t < 500; ++t) {
            const Vector3 centre(u(rng), u(rng), height(rng) * 3.0f);
            for (int k = 0; k < 3; ++k) {
                idx.push_back(static_cast<std::uint32_t>(v.size()));
                v.push_back(centre + Vector3(small(rng), small(rng), small(rng)));
            }
        }
        TriangleMesh mesh;
        std::string error;
        ASSERT_TRUE(TriangleMesh::Create(v, idx, mesh, error)) << error;

        std::vector<Ray> rays;
        for (std::uint32_t y = 0; y < 2 * N - 1; ++y) {
            for (std::uint32_t x = 0; x < 2 * N - 1; ++x) {
                rays.emplace_back(Vector3(0.5f * static_cast<float>(x), 0.5f * static_cast<float>(y), 10.0f),
                                  Vector3(0.0f, 0.0f, -1.0f));
            }
        }
        for (int i = 0; i < 4000; ++i) {
            rays.emplace_back(Vector3(u(rng), u(rng), 8.0f + height(rng)), Vector3(small(rng), small(rng), -1.0f));
        }

        struct RestorePath {
            RayQueryPath initial = NCL::CSC8503::ActiveRayQueryPath();
            ~RestorePath() { NCL::CSC8503::SetRayQueryPath(initial); }
        } restore;
        int hits = 0, paths = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            const bool cull = i % 3 == 0;
            RayCollision exhaustive = Sentinel(i % 7 == 0 ? 9.0f : kFloatMax);
            const RayCollision seed = exhaustive;
            const bool expected = mesh.RaycastLocalExhaustive(rays[i], exhaustive, cull);
            hits += expected ? 1 : 0;
            paths = 0;
            for (RayQueryPath p : {RayQueryPath::Baseline, RayQueryPath::AVX2, RayQueryPath::AVX512}) {
                if (!NCL::CSC8503::SetRayQueryPath(p)) {
                    continue;
                }
                ++paths;
                RayCollision c = seed;
                ASSERT_EQ(mesh.RaycastLocal(rays[i], c, cull), expected) << NCL::CSC8503::RayQueryPathName(p) << " ray " << i;
                const auto got = Bits(c), want = Bits(exhaustive);
                ASSERT_EQ(got, want) << NCL::CSC8503::RayQueryPathName(p) << " ray " << i << ": t " << c.rayDistance
                                     << " vs " << exhaustive.rayDistance;
            }
        }
        EXPECT_GT(hits, 3000);
        EXPECT_GE(paths, 1);
    }

    TEST(TriangleMeshCreate, RejectsBadInput_WithAReason) {
        TriangleMesh m;
        std::string error;
        EXPECT_FALSE(TriangleMesh::Create({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1}, m, error));
        EXPECT_NE(error.find("whole number of triangles"), std::string::npos) << error;
        EXPECT_FALSE(TriangleMesh::Create({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 3}, m, error));
        EXPECT_EQ(error, "index 2 of triangle 0 is 3, but there are 3 vertices");
        EXPECT_FALSE(TriangleMesh::Create({{0, 0, 0}, {1, kNaN, 0}, {0, 1, 0}}, {0, 1, 2}, m, error));
        EXPECT_EQ(error, "vertex 1 is not finite");
        EXPECT_TRUE(TriangleMesh::Create({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, m, error));
        EXPECT_EQ(m.TriangleCount(), 1u);
        EXPECT_TRUE(Near(m.BoundsMax(), {1, 1, 0}, 0.0f));
    }

    TEST(OBJLoader, QuadFile_IsTriangulated) {
        // A unit quad in the XY plane written as one 4-sided face: two triangles.
        std::shared_ptr<const TriangleMesh> mesh;
        std::string error;
        ASSERT_TRUE(LoadOBJFromText("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "quad.obj", mesh, error)) << error;
        EXPECT_EQ(mesh->TriangleCount(), 2u);
        RayCollision c;
        EXPECT_TRUE(mesh->RaycastLocal(Ray({0.75f, 0.25f, 5}, {0, 0, -1}), c, false));
        EXPECT_FLOAT_EQ(c.rayDistance, 5.0f);
    }

    TEST(OBJLoader, VertexThatIsNotANumber_NamesTheLine) {
        // tinyobjloader alone reads "nan" and "abc" as 0: the loader refuses them with the line.
        std::shared_ptr<const TriangleMesh> mesh;
        std::string error;
        EXPECT_FALSE(LoadOBJFromText("v 0 0 0\nv nan nan nan\nv 0 1 0\nf 1 2 3\n", "m.obj", mesh, error));
        EXPECT_EQ(error, "m.obj:2: vertex x 'nan' is not a finite number");
        EXPECT_FALSE(LoadOBJFromText("v 0 0 0\nv 1 0 0\n  v 0 abc 0\nf 1 2 3\n", "m.obj", mesh, error));
        EXPECT_EQ(error, "m.obj:3: vertex y 'abc' is not a finite number");
        EXPECT_FALSE(LoadOBJFromText("v 0 0 1e39\n", "m.obj", mesh, error));
        EXPECT_EQ(error, "m.obj:1: vertex z '1e39' is not a finite number");
        EXPECT_FALSE(LoadOBJFromText("v 0 0\n", "m.obj", mesh, error));
        EXPECT_EQ(error, "m.obj:1: vertex z is missing");
        EXPECT_EQ(mesh, nullptr);
    }

    TEST(OBJLoader, FaceIndexOutOfRange_IsAnError) {
        std::shared_ptr<const TriangleMesh> mesh;
        std::string error;
        EXPECT_FALSE(LoadOBJFromText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "bad-index.obj", mesh, error));
        EXPECT_EQ(error.rfind("bad-index.obj: ", 0), 0u) << error;
        EXPECT_EQ(mesh, nullptr);
    }

    TEST(OBJLoader, NoFaces_IsAnError) {
        std::shared_ptr<const TriangleMesh> mesh;
        std::string error;
        EXPECT_FALSE(LoadOBJFromText("# nothing but a comment\nv 0 0 0\n", "no-faces.obj", mesh, error));
        EXPECT_NE(error.find("whole number of triangles"), std::string::npos) << error;
    }
}
