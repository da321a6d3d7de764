// Embree's own triangle path on one mesh, for the triangle-mesh scenes (MeshBench.cpp).
#include "AllocationCounter.h"
#include "EmbreeSupport.h"
#include "BenchMachine.h"
#include "Engines.h"

#include "TriangleMesh.h"

#include <embree3/rtcore.h>

#include <algorithm>

namespace RaycastBench {
    namespace {
        using NCL::CSC8503::TriangleMesh;

        // Embree's triangle geometry: one device with threads=1, one RTC_GEOMETRY_TYPE_TRIANGLE
        // geometry of the mesh's vertex and index buffers, RTC_SCENE_FLAG_NONE (its fast,
        // non-robust traversal), the given build quality; rays through rtcIntersect1, or packets of
        // K consecutive rays, or of 4x2 / 4x4 pixel tiles when the span is whole image rows.
        class EmbreeMesh : public EmbreeMeshEngine {
        public:
            EmbreeMesh(const TriangleMesh& m, EmbreeQuality q) : mesh(m), quality(q) {}
            ~EmbreeMesh() override {
                if (scene) {
                    rtcReleaseScene(scene);
                }
                if (device) {
                    rtcReleaseDevice(device);
                }
            }
            BuildStats Build(std::span<const SceneObject>) override {
                BuildStats stats;
                device = NewBenchDevice();
                scene = rtcNewScene(device);
                rtcSetSceneBuildQuality(scene, quality == EmbreeQuality::High ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
                rtcSetSceneFlags(scene, RTC_SCENE_FLAG_NONE);
                RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
                rtcSetGeometryBuildQuality(g, quality == EmbreeQuality::High ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
                const auto verts = mesh.Vertices();
                const auto idx = mesh.Indices();
                auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                       3 * sizeof(float), verts.size()));
                for (std::size_t i = 0; i < verts.size(); ++i) {
                    vb[3 * i] = verts[i].x;
                    vb[3 * i + 1] = verts[i].y;
                    vb[3 * i + 2] = verts[i].z;
                }
                auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                          3 * sizeof(unsigned), idx.size() / 3));
                std::copy(idx.begin(), idx.end(), ib);
                rtcCommitGeometry(g);
                rtcAttachGeometry(scene, g);
                rtcReleaseGeometry(g);
                const HeapDelta heap;
                const auto t0 = WallSeconds();
                rtcCommitScene(scene);
                stats.buildMs = (WallSeconds() - t0) * 1e3;
                stats.accelBytes = heap.Bytes();
                return stats;
            }
            void SetCast(int k, int width) override {
                packet = k;
                imageWidth = width;
            }
            void Cast(std::span<const Ray> rays, std::span<RawHit> out) override {
                if (packet == 8) {
                    CastPackets<RTCRayHit8, 8>(rays, out);
                } else if (packet == 16) {
                    CastPackets<RTCRayHit16, 16>(rays, out);
                } else {
                    RTCIntersectContext context;
                    rtcInitIntersectContext(&context);
                    for (std::size_t i = 0; i < rays.size(); ++i) {
                        RTCRayHit rh;
                        SetRay(rh, rays[i]);
                        rtcIntersect1(scene, &context, &rh);
                        out[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? RawHit{} : RawHit{std::uintptr_t{rh.hit.primID} + 1, rh.ray.tfar};
                    }
                }
            }
            int Resolve(std::uintptr_t handle) const override { return handle ? static_cast<int>(handle - 1) : -1; }

        private:
            static void SetRay(RTCRayHit& rh, const Ray& r) {
                const Vector3& p = r.GetPosition();
                const Vector3& d = r.GetDirection();
                rh.ray = {p.x, p.y, p.z, 0.0f, d.x, d.y, d.z, 0.0f, RayLength, 0xFFFFFFFFu, 0, 0};
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            }
            template <class RayHitK, int K>
            void CastPacket(RTCIntersectContext& context, std::span<const Ray> rays, const long (&index)[K], std::span<RawHit> out) {
                alignas(64) int valid[K];
                alignas(64) RayHitK rh;
                for (int k = 0; k < K; ++k) {
                    const Ray& r = rays[static_cast<std::size_t>(index[k] >= 0 ? index[k] : index[0])];
                    const Vector3& p = r.GetPosition();
                    const Vector3& d = r.GetDirection();
                    rh.ray.org_x[k] = p.x, rh.ray.org_y[k] = p.y, rh.ray.org_z[k] = p.z, rh.ray.tnear[k] = 0.0f;
                    rh.ray.dir_x[k] = d.x, rh.ray.dir_y[k] = d.y, rh.ray.dir_z[k] = d.z, rh.ray.time[k] = 0.0f;
                    rh.ray.tfar[k] = RayLength, rh.ray.mask[k] = 0xFFFFFFFFu, rh.ray.id[k] = 0, rh.ray.flags[k] = 0;
                    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
                    valid[k] = index[k] >= 0 ? -1 : 0;
                }
                if constexpr (K == 8) {
                    rtcIntersect8(valid, scene, &context, &rh);
                } else {
                    rtcIntersect16(valid, scene, &context, &rh);
                }
                for (int k = 0; k < K; ++k) {
                    if (index[k] >= 0) {
                        out[static_cast<std::size_t>(index[k])] = rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID
                            ? RawHit{} : RawHit{std::uintptr_t{rh.hit.primID[k]} + 1, rh.ray.tfar[k]};
                    }
                }
            }
            template <class RayHitK, int K>
            void CastPackets(std::span<const Ray> rays, std::span<RawHit> out) {
                RTCIntersectContext context;
                rtcInitIntersectContext(&context);
                context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
                ForEachPacket<K>(static_cast<long>(rays.size()), imageWidth, true,
                                 [&](const long (&index)[K]) { CastPacket<RayHitK, K>(context, rays, index, out); });
            }

            const TriangleMesh& mesh;
            EmbreeQuality quality;
            RTCDevice device = nullptr;
            RTCScene scene = nullptr;
            int packet = 1;
            int imageWidth = 0;
        };

    }

    std::unique_ptr<EmbreeMeshEngine> MakeEmbreeMeshEngine(const TriangleMesh& mesh, EmbreeQuality quality) {
        return std::make_unique<EmbreeMesh>(mesh, quality);
    }
}
