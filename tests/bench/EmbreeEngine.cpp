#include "AllocationCounter.h"
#include "EmbreeSupport.h"
#include "Engines.h"

#include <embree3/rtcore.h>

#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace RaycastBench {
    namespace {
        using Clock = std::chrono::steady_clock;
        double MsSince(Clock::time_point t0) {
            return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }

        // One device with threads=1 (single-threaded build, as the other engines), one scene with
        // two geometries: geometry 0, every sphere as an RTC_GEOMETRY_TYPE_SPHERE_POINT; geometry 1,
        // every box (AABB and OBB) as 8 vertices and 12 triangles. rtcIntersect1 per ray.
        class EmbreeEngine : public Engine {
        public:
            explicit EmbreeEngine(EmbreeQuality q) : quality(q) {}
            ~EmbreeEngine() override {
                if (scene) {
                    rtcReleaseScene(scene);
                }
                if (device) {
                    rtcReleaseDevice(device);
                }
            }

            BuildStats Build(std::span<const SceneObject> objects) override {
                BuildStats stats;
                {
                    const HeapDelta heap;
                    const auto t0 = Clock::now();
                    device = NewBenchDevice();
                    for (std::size_t i = 0; i < objects.size(); ++i) {
                        (objects[i].type == VolumeType::Sphere ? sphereObject : boxObject).push_back(static_cast<int>(i));
                    }
                    scene = rtcNewScene(device);
                    rtcSetSceneBuildQuality(scene, quality == EmbreeQuality::High ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
                    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_NONE);
                    AddSpheres(objects);
                    AddBoxes(objects);
                    stats.sceneMs = MsSince(t0);
                    stats.sceneBytes = heap.Bytes();
                }
                const HeapDelta heap;
                ResetHeapPeak();
                const std::int64_t peakBase = ReadHeap().peakBytes;
                const auto t0 = Clock::now();
                rtcCommitScene(scene);
                stats.buildMs = MsSince(t0);
                stats.accelBytes = heap.Bytes();
                stats.buildPeakBytes = ReadHeap().peakBytes - peakBase;
                stats.accelSource = "memory monitor + counted heap across rtcCommitScene";
                return stats;
            }

            void Cast(std::span<const Ray> rays, std::span<RawHit> out) override {
                RTCIntersectContext context;
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    rtcInitIntersectContext(&context);
                    const Vector3& p = rays[i].GetPosition();
                    const Vector3& d = rays[i].GetDirection();
                    RTCRayHit rh;
                    rh.ray.org_x = p.x;
                    rh.ray.org_y = p.y;
                    rh.ray.org_z = p.z;
                    rh.ray.tnear = 0.0f;
                    rh.ray.dir_x = d.x;
                    rh.ray.dir_y = d.y;
                    rh.ray.dir_z = d.z;
                    rh.ray.time = 0.0f;
                    rh.ray.tfar = RayLength;
                    rh.ray.mask = 0xFFFFFFFFu;
                    rh.ray.id = 0;
                    rh.ray.flags = 0;
                    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                    rtcIntersect1(scene, &context, &rh);
                    out[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID
                                 ? RawHit{}
                                 : RawHit{(static_cast<std::uintptr_t>(rh.hit.geomID) << 32 | rh.hit.primID) + 1, rh.ray.tfar};
                }
            }

            int Resolve(std::uintptr_t handle) const override {
                if (!handle) {
                    return -1;
                }
                const std::uintptr_t h = handle - 1;
                const auto geom = static_cast<unsigned>(h >> 32);
                const auto prim = static_cast<std::size_t>(h & 0xFFFFFFFFu);
                return geom == sphereGeom ? sphereObject[prim] : boxObject[prim / 12];
            }

        private:
            void AddSpheres(std::span<const SceneObject> objects) {
                RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
                auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                                       4 * sizeof(float), sphereObject.size()));
                for (std::size_t k = 0; k < sphereObject.size(); ++k) {
                    const SceneObject& s = objects[static_cast<std::size_t>(sphereObject[k])];
                    v[4 * k + 0] = s.centre.x;
                    v[4 * k + 1] = s.centre.y;
                    v[4 * k + 2] = s.centre.z;
                    v[4 * k + 3] = s.half.x;
                }
                rtcCommitGeometry(g);
                sphereGeom = rtcAttachGeometry(scene, g);
                rtcReleaseGeometry(g);
            }

            void AddBoxes(std::span<const SceneObject> objects) {
                RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
                auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                       3 * sizeof(float), 8 * boxObject.size()));
                auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                            3 * sizeof(unsigned), 12 * boxObject.size()));
                // Corner c has bit 0, 1, 2 set for +x, +y, +z; two triangles per face, faces in
                // the order -x, +x, -z, +z, -y, +y (triangles are two-sided, winding is free).
                static constexpr unsigned faces[12][3] = {
                    {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3},
                    {0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5},
                    {0, 4, 5}, {0, 5, 1}, {2, 3, 7}, {2, 7, 6}};
                for (std::size_t k = 0; k < boxObject.size(); ++k) {
                    const SceneObject& s = objects[static_cast<std::size_t>(boxObject[k])];
                    for (unsigned c = 0; c < 8; ++c) {
                        const Vector3 local((c & 1) ? s.half.x : -s.half.x, (c & 2) ? s.half.y : -s.half.y,
                                            (c & 4) ? s.half.z : -s.half.z);
                        const Vector3 w = s.centre + s.orientation * local;
                        v[3 * (8 * k + c) + 0] = w.x;
                        v[3 * (8 * k + c) + 1] = w.y;
                        v[3 * (8 * k + c) + 2] = w.z;
                    }
                    for (unsigned f = 0; f < 12; ++f) {
                        for (unsigned e = 0; e < 3; ++e) {
                            idx[3 * (12 * k + f) + e] = static_cast<unsigned>(8 * k) + faces[f][e];
                        }
                    }
                }
                rtcCommitGeometry(g);
                rtcAttachGeometry(scene, g);
                rtcReleaseGeometry(g);
            }

            EmbreeQuality quality;
            RTCDevice device = nullptr;
            RTCScene scene = nullptr;
            unsigned sphereGeom = 0;
            std::vector<int> sphereObject;  // sphere primitive -> scene index
            std::vector<int> boxObject;     // box (12 triangles) -> scene index
        };
    }

    std::unique_ptr<Engine> MakeEmbreeEngine(EmbreeQuality quality) { return std::make_unique<EmbreeEngine>(quality); }

    std::string EmbreeVersion() {
        return std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
               std::to_string(RTC_VERSION_PATCH);
    }
}
