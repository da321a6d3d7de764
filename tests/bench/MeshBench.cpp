#include "MeshBench.h"

#include "AllocationCounter.h"
#include "BenchReport.h"
#include "BenchTiming.h"
#include "Engines.h"

#include "OBJLoader.h"
#include "TriangleMesh.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace RaycastBench {
    namespace {
        using NCL::CSC8503::RayCollision;
        using NCL::CSC8503::TriangleMesh;

        // ---- The meshes and their rays ----------------------------------------------------------

        // A torus (ring radius 2, tube radius 0.7, as torus.obj) whose tube radius is modulated by
        // a few waves, u x v quads as 2 triangles each, closed and without degenerate triangles.
        void BumpyTorus(std::size_t triangles, std::vector<Vector3>& vertices, std::vector<std::uint32_t>& indices) {
            const std::uint32_t v = std::max<std::uint32_t>(4, static_cast<std::uint32_t>(std::sqrt(static_cast<double>(triangles) / 4.0)));
            const std::uint32_t u = 2 * v;
            const double tau = 2.0 * std::numbers::pi;
            for (std::uint32_t i = 0; i < u; ++i) {
                for (std::uint32_t j = 0; j < v; ++j) {
                    const double a = tau * i / u, b = tau * j / v;
                    const double r = 0.7 * (1.0 + 0.12 * std::sin(9 * a) * std::sin(5 * b) + 0.04 * std::sin(31 * a + 17 * b));
                    vertices.emplace_back(static_cast<float>((2.0 + r * std::cos(b)) * std::cos(a)),
                                          static_cast<float>((2.0 + r * std::cos(b)) * std::sin(a)),
                                          static_cast<float>(r * std::sin(b)));
                }
            }
            for (std::uint32_t i = 0; i < u; ++i) {
                for (std::uint32_t j = 0; j < v; ++j) {
                    const std::uint32_t a = i * v + j, b = ((i + 1) % u) * v + j;
                    const std::uint32_t c = ((i + 1) % u) * v + (j + 1) % v, d = i * v + (j + 1) % v;
                    indices.insert(indices.end(), {a, b, c, a, c, d});
                }
            }
        }

        std::uint64_t SplitMix(std::uint64_t& s) {
            std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            return z ^ (z >> 31);
        }
        float Uniform(std::uint64_t& s) { return static_cast<float>(SplitMix(s) >> 40) / 16777216.0f; }

        // Origins uniform in the mesh's box grown by half its size on each side, directions uniform.
        std::vector<Ray> IncoherentRays(const TriangleMesh& m, std::size_t count, std::uint64_t seed) {
            const Vector3 lo = m.BoundsMin(), size = m.BoundsMax() - m.BoundsMin();
            std::vector<Ray> rays;
            rays.reserve(count);
            while (rays.size() < count) {
                const Vector3 p(lo.x + size.x * (2.0f * Uniform(seed) - 0.5f), lo.y + size.y * (2.0f * Uniform(seed) - 0.5f),
                                lo.z + size.z * (2.0f * Uniform(seed) - 0.5f));
                const Vector3 d(2.0f * Uniform(seed) - 1.0f, 2.0f * Uniform(seed) - 1.0f, 2.0f * Uniform(seed) - 1.0f);
                const float l2 = Vector3::Dot(d, d);
                if (l2 > 1e-4f && l2 <= 1.0f) {
                    rays.emplace_back(p, d);
                }
            }
            return rays;
        }

        // A pinhole camera (vertical fov 45) 2.2 bounding radii from the mesh's centre, seen from
        // above one side, one ray through the centre of each pixel, rows top first.
        CameraRays MeshCamera(const TriangleMesh& m, int width, int height) {
            const Vector3 centre = (m.BoundsMin() + m.BoundsMax()) * 0.5f;
            const float radius = (m.BoundsMax() - m.BoundsMin()).Length() * 0.5f;
            const Vector3 forward = Vector3(-0.3f, -0.8f, -0.5f).Normalised();
            const Vector3 eye = centre - forward * (2.2f * radius);
            const Vector3 right = Vector3::Cross(forward, Vector3(0.0f, 0.0f, 1.0f)).Normalised();
            const Vector3 up = Vector3::Cross(right, forward);
            const float h = std::tan(22.5f * std::numbers::pi_v<float> / 180.0f);
            const float w = h * static_cast<float>(width) / static_cast<float>(height);
            CameraRays c;
            c.width = width;
            c.height = height;
            c.rays.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
            for (int y = 0; y < height; ++y) {
                for (int x = 0; x < width; ++x) {
                    const float sx = (2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(width) - 1.0f) * w;
                    const float sy = (1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(height)) * h;
                    c.rays.emplace_back(eye, forward + right * sx + up * sy);
                }
            }
            return c;
        }

        // ---- The engines --------------------------------------------------------------------------

        // Ours: the mesh's own BVH (TriangleMesh::Create builds it), or its exhaustive triangle loop.
        class OursMesh : public Engine {
        public:
            OursMesh(const TriangleMesh& m, bool exhaustive) : mesh(m), exhaustive(exhaustive) {}
            BuildStats Build(std::span<const SceneObject>) override { return {}; }
            void Cast(std::span<const Ray> rays, std::span<RawHit> out) override {
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    RayCollision c;
                    c.rayDistance = RayLength;
                    const bool hit = exhaustive ? mesh.RaycastLocalExhaustive(rays[i], c, false)
                                                : mesh.RaycastLocal(rays[i], c, false);
                    out[i] = hit ? RawHit{1, c.rayDistance} : RawHit{};
                }
            }
            int Resolve(std::uintptr_t handle) const override { return handle ? 0 : -1; }

        private:
            const TriangleMesh& mesh;
            bool exhaustive;
        };

        // ---- Agreement ------------------------------------------------------------------------------

        enum Row { MeshOurs, MeshExhaustive, Medium1, High1, Medium8, High8, Medium16, High16, RowCount };
        const char* const rowNames[RowCount] = {
            "ours TriangleMesh::RaycastLocal (the mesh BVH)", "exhaustive loop (RaycastLocalExhaustive)",
            "Embree triangles, medium, rtcIntersect1", "Embree triangles, high, rtcIntersect1",
            "Embree triangles, medium, rtcIntersect8", "Embree triangles, high, rtcIntersect8",
            "Embree triangles, medium, rtcIntersect16", "Embree triangles, high, rtcIntersect16"};
        bool IsEmbreeRow(int r) { return r >= Medium1; }

        struct MeshAgreement {
            std::size_t compared = 0, same = 0, identical = 0, nearTies = 0, edges = 0;
            std::size_t Differ() const { return compared - same; }
            std::size_t Unexplained() const { return Differ() - edges; }
        };

        // Whether p lies within tol of an edge of a triangle whose plane passes within tol of it:
        // where a ray may slip between two triangles of one engine and not of another.
        bool NearEdge(const TriangleMesh& m, const Vector3& p, float tol) {
            const auto v = m.Vertices();
            const auto ix = m.Indices();
            auto segment = [&](const Vector3& a, const Vector3& b) {
                const Vector3 ab = b - a;
                const float l2 = Vector3::Dot(ab, ab);
                const float s = l2 > 0.0f ? std::clamp(Vector3::Dot(p - a, ab) / l2, 0.0f, 1.0f) : 0.0f;
                return (p - (a + ab * s)).Length();
            };
            for (std::size_t i = 0; i + 2 < ix.size(); i += 3) {
                const Vector3 &a = v[ix[i]], &b = v[ix[i + 1]], &c = v[ix[i + 2]];
                const Vector3 n = Vector3::Cross(b - a, c - a);
                const float len = n.Length();
                if (len == 0.0f || std::fabs(Vector3::Dot(n, p - a)) > tol * len) {
                    continue;
                }
                if (std::min({segment(a, b), segment(b, c), segment(c, a)}) <= tol) {
                    return true;
                }
            }
            return false;
        }

        // Same answer: both miss, or both hit within 1e-4 + 1e-5 t of each other (near tie when not
        // bit-equal). A difference is an edge when the nearer hit lies within 1e-4 of the mesh's
        // diagonal of a triangle edge.
        MeshAgreement CompareMesh(const Answers& a, const Answers& b, std::span<const Ray> rays, const TriangleMesh& m) {
            MeshAgreement g;
            const float tol = 1e-4f * (m.BoundsMax() - m.BoundsMin()).Length();
            for (std::size_t i = 0; i < a.object.size(); ++i) {
                if (a.object[i] == -2 || b.object[i] == -2) {
                    continue;
                }
                ++g.compared;
                const bool ha = a.object[i] >= 0, hb = b.object[i] >= 0;
                if (!ha && !hb) {
                    ++g.same, ++g.identical;
                    continue;
                }
                if (ha && hb && std::fabs(a.t[i] - b.t[i]) <= 1e-4f + 1e-5f * std::max(a.t[i], b.t[i])) {
                    ++g.same;
                    g.identical += a.t[i] == b.t[i] ? 1 : 0;
                    g.nearTies += a.t[i] == b.t[i] ? 0 : 1;
                    continue;
                }
                const float tNear = !hb ? a.t[i] : !ha ? b.t[i] : std::min(a.t[i], b.t[i]);
                g.edges += NearEdge(m, rays[i].PointAt(tNear), tol) ? 1 : 0;
            }
            return g;
        }

        RaySubset EveryKth(std::span<const Ray> rays, std::size_t k) {
            RaySubset s;
            for (std::size_t i = 0; i < rays.size(); i += k) {
                s.rays.push_back(rays[i]);
                s.index.push_back(static_cast<std::uint32_t>(i));
            }
            return s;
        }

        // ---- One mesh -------------------------------------------------------------------------------

        bool RunMesh(const std::string& name, std::vector<Vector3> vertices, std::vector<std::uint32_t> indices,
                     const Options& o, bool avx512) {
            const std::size_t vertexCount = vertices.size();
            TriangleMesh mesh;
            std::string error;
            BuildStats oursBuild;
            {
                const HeapDelta heap;
                const double t0 = WallSeconds();
                if (!TriangleMesh::Create(std::move(vertices), std::move(indices), mesh, error)) {
                    std::printf("\n%s: cannot make the mesh: %s\n", name.c_str(), error.c_str());
                    return false;
                }
                oursBuild.buildMs = (WallSeconds() - t0) * 1e3;
                oursBuild.accelBytes = heap.Bytes() - static_cast<std::int64_t>(vertexCount * sizeof(Vector3) +
                                                                                mesh.Indices().size() * sizeof(std::uint32_t));
            }
            const std::size_t triangles = mesh.TriangleCount();
            const std::vector<Ray> incoherent = IncoherentRays(mesh, o.incoherentRays, o.seed ^ 0x3E5Full);
            const CameraRays camera = MeshCamera(mesh, o.width, o.height);
            std::span<const Ray> sets[2] = {incoherent, camera.rays};

            std::unique_ptr<Engine> engines[RowCount];
            BuildStats builds[RowCount];
            builds[MeshOurs] = oursBuild;
            engines[MeshOurs] = std::make_unique<OursMesh>(mesh, false);
            engines[MeshExhaustive] = std::make_unique<OursMesh>(mesh, true);
            for (int q = 0; q < 2; ++q) {
                auto e = MakeEmbreeMeshEngine(mesh, q == 0 ? EmbreeQuality::Medium : EmbreeQuality::High);
                builds[Medium1 + q] = e->Build({});
                engines[Medium1 + q] = std::move(e);
            }
            auto embree = [&](int row) { return static_cast<EmbreeMeshEngine*>(engines[Medium1 + (row - Medium1) % 2].get()); };
            const bool runs[RowCount] = {true, true, true, true, true, true, avx512, avx512};

            // The exhaustive loop on every k-th ray, at most about 3e7 triangle tests per set (4e6 with --quick).
            RaySubset subsets[RowCount][2];
            for (int s = 0; s < 2; ++s) {
                const std::size_t k = std::max<std::size_t>(1, sets[s].size() * triangles / (o.quick ? 4000000 : 30000000));
                subsets[MeshExhaustive][s] = EveryKth(sets[s], k);
                for (int r = 0; r < RowCount; ++r) {
                    if (r != MeshExhaustive) {
                        subsets[r][s] = Prefix(sets[s], sets[s].size());
                    }
                }
            }
            auto configure = [&](int r, int s) -> Engine* {
                if (IsEmbreeRow(r)) {
                    embree(r)->SetCast(r >= Medium16 ? 16 : r >= Medium8 ? 8 : 1, s == 1 ? camera.width : 0);
                }
                return engines[IsEmbreeRow(r) ? Medium1 + (r - Medium1) % 2 : r].get();
            };
            Passes passes[RowCount][2];
            Answers answers[RowCount][2];
            std::vector<RawHit> out;
            for (int rep = -1; rep < o.repeats; ++rep) {  // -1: the warm-up pass, up to 20k rays
                std::fprintf(stderr, "[%s] mesh pass %d of %d ...\n", name.c_str(), rep + 1, o.repeats);
                for (int r = 0; r < RowCount; ++r) {
                    for (int s = 0; s < 2 && runs[r]; ++s) {
                        Engine* e = configure(r, s);
                        const RaySubset& sub = subsets[r][s];
                        if (rep < 0) {
                            const std::size_t warm = std::min<std::size_t>(sub.rays.size(), 20000);
                            out.resize(warm);
                            configure(r, 0)->Cast(std::span<const Ray>(sub.rays.data(), warm), out);
                            continue;
                        }
                        passes[r][s].Time(*e, sub, out);
                        if (rep + 1 == o.repeats) {
                            answers[r][s].object.assign(sets[s].size(), -2);
                            answers[r][s].t.assign(sets[s].size(), 0.0f);
                            for (std::size_t i = 0; i < sub.rays.size(); ++i) {
                                answers[r][s].object[sub.index[i]] = e->Resolve(out[i].handle);
                                answers[r][s].t[sub.index[i]] = out[i].t;
                            }
                        }
                    }
                }
            }
            Timing timing[RowCount][2];
            for (int r = 0; r < RowCount; ++r) {
                for (int s = 0; s < 2 && runs[r]; ++s) {
                    timing[r][s] = passes[r][s].Result(subsets[r][s].rays.size(), false);
                }
            }
            std::size_t hits[2] = {0, 0};
            for (int s = 0; s < 2; ++s) {
                for (const int object : answers[MeshOurs][s].object) {
                    hits[s] += object >= 0 ? 1 : 0;
                }
            }

            std::printf("\n### %s: %s triangles, %s vertices\n\n", name.c_str(), Thousands(triangles).c_str(),
                        Thousands(vertexCount).c_str());
            std::printf("Rays: %s incoherent (origins uniform in the mesh's box grown by half its size on each side, "
                        "directions uniform; %.1f%% hit), %dx%d camera rays (pinhole, vertical fov 45, 2.2 bounding radii "
                        "away; %.1f%% hit), length %.0f. Both sides of every triangle are hit (no culling).\n\n",
                        Thousands(incoherent.size()).c_str(), 100.0 * static_cast<double>(hits[0]) / static_cast<double>(incoherent.size()),
                        camera.width, camera.height, 100.0 * static_cast<double>(hits[1]) / static_cast<double>(camera.rays.size()),
                        static_cast<double>(RayLength));
            std::printf("| engine | build ms | index B/triangle | incoherent ns/ray | camera ns/ray |\n|---|--:|--:|--:|--:|\n");
            for (int r = 0; r < RowCount; ++r) {
                const bool buildRow = r == MeshOurs || r == Medium1 || r == High1;
                std::printf("| %s | %s | %s | %s | %s |\n", rowNames[r], buildRow ? Fixed(builds[r].buildMs, 1).c_str() : "",
                            buildRow ? Fixed(static_cast<double>(builds[r].accelBytes) / static_cast<double>(triangles), 1).c_str() : "",
                            NsCell(timing[r][0], incoherent.size()).c_str(), NsCell(timing[r][1], camera.rays.size()).c_str());
            }
            for (int s = 0; s < 2; ++s) {
                int best = -1;
                for (int r = Medium1; r < RowCount; ++r) {
                    if (runs[r] && (best < 0 || timing[r][s].nsPerRay < timing[best][s].nsPerRay)) {
                        best = r;
                    }
                }
                std::printf("%sOurs / fastest Embree row, %s rays (times faster): %sx (%s).\n", s == 0 ? "\n" : "",
                            s == 0 ? "incoherent" : "camera", Fixed(timing[best][s].nsPerRay / timing[MeshOurs][s].nsPerRay, 2).c_str(),
                            rowNames[best]);
            }
            std::printf("\nAgreement (same: both miss, or both hit within 1e-4 + 1e-5 t; a difference is an edge when the "
                        "nearer hit is within 1e-4 of the mesh's diagonal of a triangle's edge):\n\n| pair | incoherent | camera |\n|---|--:|--:|\n");
            bool ok = true;
            for (int r = MeshExhaustive; r < RowCount; ++r) {
                if (!runs[r]) {
                    continue;
                }
                std::string cells[2];
                for (int s = 0; s < 2; ++s) {
                    const MeshAgreement g = CompareMesh(answers[MeshOurs][s], answers[r][s], sets[s], mesh);
                    const double pct = g.compared ? 100.0 * static_cast<double>(g.same) / static_cast<double>(g.compared) : 0.0;
                    cells[s] = Fixed(pct, 3) + "% of " + Thousands(g.compared);
                    if (g.Differ()) {
                        cells[s] += " (" + Thousands(g.Differ()) + " differ: " + Thousands(g.edges) + " edge, " +
                                    Thousands(g.Unexplained()) + " unexplained)";
                    }
                    cells[s] += "; identical distance " +
                                Fixed(g.compared ? 100.0 * static_cast<double>(g.identical) / static_cast<double>(g.compared) : 0.0, 3) + "%";
                    ok = ok && (r == MeshExhaustive ? g.identical == g.compared : g.Unexplained() == 0);
                }
                std::printf("| ours vs %s | %s | %s |\n", r == MeshExhaustive ? "exhaustive loop" : rowNames[r],
                            cells[0].c_str(), cells[1].c_str());
            }
            std::fflush(stdout);
            return ok;
        }
    }

    bool RunMeshBench(const Options& o, bool avx512) {
        std::printf("\n## Triangle meshes (one mesh at the identity pose; one thread)\n\n"
                    "Ours: TriangleMesh::RaycastLocal, the mesh's own BVH that MeshVolume::Raycast calls (build: "
                    "TriangleMesh::Create, which checks the mesh and builds it). Embree: one RTC_GEOMETRY_TYPE_TRIANGLE "
                    "geometry, threads=1 device, RTC_SCENE_FLAG_NONE, build quality medium and high, rtcIntersect1 and "
                    "8/16-ray packets (coherent flag; camera rays in 4x2/4x4 pixel tiles, incoherent rays 8/16 consecutive "
                    "ones). Index bytes: ours the heap across Create less the vertex and index arrays; Embree its "
                    "memory monitor and counted heap across rtcCommitScene (its copy of the buffers made before). The "
                    "exhaustive loop runs on every k-th ray, as the reference for ours.\n");
        bool ok = true;
        std::shared_ptr<const TriangleMesh> torus;
        std::string error;
        std::ifstream torusFile(std::string(NCL_ASSET_DIR) + "Meshes/torus.obj", std::ios::binary);
        const std::string torusText((std::istreambuf_iterator<char>(torusFile)), std::istreambuf_iterator<char>());
        if (LoadOBJFromText(torusText, "Assets/Meshes/torus.obj", torus, error)) {
            ok = RunMesh("torus (Assets/Meshes/torus.obj)", {torus->Vertices().begin(), torus->Vertices().end()},
                         {torus->Indices().begin(), torus->Indices().end()}, o, avx512) && ok;
        } else {
            std::printf("\ntorus: %s\n", error.c_str());
            ok = false;
        }
        std::vector<Vector3> vertices;
        std::vector<std::uint32_t> indices;
        BumpyTorus(o.meshTriangles, vertices, indices);
        ok = RunMesh("generated bumpy torus", std::move(vertices), std::move(indices), o, avx512) && ok;
        return ok;
    }
}
