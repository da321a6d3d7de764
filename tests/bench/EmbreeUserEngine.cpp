#include "AllocationCounter.h"
#include "EmbreeSupport.h"
#include "Engines.h"

#include "RayPrimitives.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace RaycastBench {
    namespace {
        using Clock = std::chrono::steady_clock;
        double MsSince(Clock::time_point t0) {
            return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }

        // Embree's documented way to hand a callback its own data: a context whose first member is
        // Embree's. `rays` are the benchmark's own Ray objects, found by each Embree ray's id, so
        // the shape tests read exactly the origin and unit direction our world query reads.
        struct BenchContext {
            RTCIntersectContext embree;
            const Ray* rays = nullptr;
            std::uint64_t tests = 0;  // shape tests run, by the counting callback only
        };

        // One object as our world's plain shape holds it (PlainShape.h): the OBB's orientation
        // normalised as Transform::SetOrientation does, so every input is bit-equal to ours.
        struct UserObject {
            VolumeType type = VolumeType::Sphere;
            Vector3 centre;
            Vector3 half;
            Quaternion orientation;
        };

        // The same tier-1 call our world query ends in for each kind (PlainShape.h).
        bool TestObject(const UserObject& o, const Ray& r, NCL::CSC8503::RayCollision& c) {
            namespace CD = NCL::CSC8503::CollisionDetection;
            switch (o.type) {
                case VolumeType::Sphere: return CD::RaySphereIntersection(r, o.centre, o.half.x, c);
                case VolumeType::AABB: return CD::RayBoxIntersection(r, o.centre, o.half, c);
                default: return CD::RayOBBIntersection(r, o.centre, o.orientation, o.half, c);
            }
        }

        // World AABB of one object, widened by 1e-3 + 1e-5 |x| so that Embree's (non-robust) box
        // test cannot cull a hit that our exact shape test would report; widening costs a few
        // extra callbacks, never an answer.
        void Bounds(const RTCBoundsFunctionArguments* args) {
            const auto* objects = static_cast<const UserObject*>(args->geometryUserPtr);
            const UserObject& o = objects[args->primID];
            Vector3 lo = o.centre, hi = o.centre;
            if (o.type == VolumeType::OBB) {
                for (unsigned c = 0; c < 8; ++c) {
                    const Vector3 local((c & 1) ? o.half.x : -o.half.x, (c & 2) ? o.half.y : -o.half.y,
                                        (c & 4) ? o.half.z : -o.half.z);
                    const Vector3 w = o.centre + o.orientation * local;
                    lo = Vector3(std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z));
                    hi = Vector3(std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z));
                }
            } else {
                const Vector3 h = o.type == VolumeType::Sphere ? Vector3(o.half.x, o.half.x, o.half.x) : o.half;
                lo = o.centre - h;
                hi = o.centre + h;
            }
            auto pad = [](float a, float b) { return 1e-3f + 1e-5f * std::max(std::fabs(a), std::fabs(b)); };
            const float px = pad(lo.x, hi.x), py = pad(lo.y, hi.y), pz = pad(lo.z, hi.z);
            RTCBounds* b = args->bounds_o;
            b->lower_x = lo.x - px;
            b->lower_y = lo.y - py;
            b->lower_z = lo.z - pz;
            b->upper_x = hi.x + px;
            b->upper_y = hi.y + py;
            b->upper_z = hi.z + pz;
        }

        // For each valid ray of the N: our shape test seeded with the ray's tfar (closest hit
        // in/out, RayPrimitives.h); a hit is kept when nearer, or at an equal distance when its
        // object index is lower than the current hit's, which is our world query's tie rule
        // (RayCollectors.h: equal distances keep the lower world ID; primID is the scene index).
        // Counted: also adds the tests run to the context's count (--counts; never timed).
        template <bool Counted>
        void Intersect(const RTCIntersectFunctionNArguments* args) {
            const auto* objects = static_cast<const UserObject*>(args->geometryUserPtr);
            auto* context = reinterpret_cast<BenchContext*>(args->context);
            const UserObject& o = objects[args->primID];
            const unsigned n = args->N;
            RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, n);
            RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, n);
            for (unsigned i = 0; i < n; ++i) {
                if (args->valid[i] == 0) {
                    continue;
                }
                if constexpr (Counted) {
                    ++context->tests;
                }
                float& tfar = RTCRayN_tfar(rays, n, i);
                NCL::CSC8503::RayCollision c;
                c.rayDistance = tfar;
                if (!TestObject(o, context->rays[RTCRayN_id(rays, n, i)], c)) {
                    continue;
                }
                unsigned& geomID = RTCHitN_geomID(hits, n, i);
                unsigned& primID = RTCHitN_primID(hits, n, i);
                if (c.rayDistance == tfar && geomID != RTC_INVALID_GEOMETRY_ID && primID < args->primID) {
                    continue;
                }
                tfar = c.rayDistance;
                geomID = args->geomID;
                primID = args->primID;
                RTCHitN_instID(hits, n, i, 0) = context->embree.instID[0];
                RTCHitN_u(hits, n, i) = 0.0f;
                RTCHitN_v(hits, n, i) = 0.0f;
                RTCHitN_Ng_x(hits, n, i) = c.normal.x;
                RTCHitN_Ng_y(hits, n, i) = c.normal.y;
                RTCHitN_Ng_z(hits, n, i) = c.normal.z;
            }
        }

        template <class RayHitK>
        void SetLane(RayHitK& rh, int k, const Ray& r, unsigned id) {
            const Vector3& p = r.GetPosition();
            const Vector3& d = r.GetDirection();
            rh.ray.org_x[k] = p.x;
            rh.ray.org_y[k] = p.y;
            rh.ray.org_z[k] = p.z;
            rh.ray.tnear[k] = 0.0f;
            rh.ray.dir_x[k] = d.x;
            rh.ray.dir_y[k] = d.y;
            rh.ray.dir_z[k] = d.z;
            rh.ray.time[k] = 0.0f;
            rh.ray.tfar[k] = RayLength;
            rh.ray.mask[k] = 0xFFFFFFFFu;
            rh.ray.id[k] = id;
            rh.ray.flags[k] = 0;
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }

        // One device with threads=1 (single-threaded build, as the other engines), one scene with
        // one RTC_GEOMETRY_TYPE_USER geometry of one primitive per object (primID = scene index).
        class EmbreeUser : public EmbreeUserEngine {
        public:
            explicit EmbreeUser(EmbreeQuality q) : quality(q) {}
            ~EmbreeUser() override {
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
                    shapes.reserve(objects.size());
                    for (const SceneObject& s : objects) {
                        shapes.push_back({s.type, s.centre, s.half,
                                          s.type == VolumeType::OBB ? s.orientation.Normalised() : Quaternion()});
                    }
                    scene = rtcNewScene(device);
                    rtcSetSceneBuildQuality(scene, quality == EmbreeQuality::High ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
                    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_NONE);
                    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
                    rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(shapes.size()));
                    rtcSetGeometryUserData(g, shapes.data());
                    rtcSetGeometryBoundsFunction(g, Bounds, nullptr);
                    rtcSetGeometryIntersectFunction(g, Intersect<false>);
                    rtcCommitGeometry(g);
                    rtcAttachGeometry(scene, g);
                    rtcReleaseGeometry(g);
                    stats.sceneMs = MsSince(t0);
                    stats.sceneBytes = heap.Bytes();
                }
                const HeapDelta heap;
                ResetHeapPeak();
                const std::int64_t peakBase = ReadHeap().peakBytes;
                const auto t0 = Clock::now();
                rtcCommitScene(scene);  // calls Bounds for every object, then builds the BVH
                stats.buildMs = MsSince(t0);
                stats.accelBytes = heap.Bytes();
                stats.buildPeakBytes = ReadHeap().peakBytes - peakBase;
                stats.accelSource = "memory monitor + counted heap across rtcCommitScene";
                return stats;
            }

            void Cast(std::span<const Ray> rays, std::span<RawHit> out) override {
                switch (cast) {
                    case EmbreeCast::Single: CastSingle(rays, out); break;
                    case EmbreeCast::Packet8: CastPackets<RTCRayHit8, 8>(rays, out); break;
                    case EmbreeCast::Packet16: CastPackets<RTCRayHit16, 16>(rays, out); break;
                }
            }

            int Resolve(std::uintptr_t handle) const override { return handle ? static_cast<int>(handle - 1) : -1; }

            void SetCast(EmbreeCast c) override { cast = c; }
            void SetImage(int width, bool tiles) override {
                imageWidth = width;
                useTiles = tiles;
            }

            RayCounts Count(std::span<const Ray> rays) override {
                if (!counting) {
                    RTCGeometry g = rtcGetGeometry(scene, 0);
                    rtcSetGeometryIntersectFunction(g, Intersect<true>);
                    rtcCommitGeometry(g);
                    rtcCommitScene(scene);
                    counting = true;
                }
                std::vector<RawHit> out(rays.size());
                lastTests = 0;
                Cast(rays, out);
                RayCounts c;
                c.rays = rays.size();
                c.shapeTests = static_cast<double>(lastTests);
                return c;
            }

            bool NativePackets(int width) const override {
                const RTCDeviceProperty p = width == 16 ? RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED
                                          : width == 8  ? RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED
                                                        : RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED;
                return device && rtcGetDeviceProperty(device, p) != 0;
            }

        private:
            void CastSingle(std::span<const Ray> rays, std::span<RawHit> out) {
                BenchContext context;
                rtcInitIntersectContext(&context.embree);
                context.rays = rays.data();
                for (std::size_t i = 0; i < rays.size(); ++i) {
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
                    rh.ray.id = static_cast<unsigned>(i);
                    rh.ray.flags = 0;
                    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                    rtcIntersect1(scene, &context.embree, &rh);
                    out[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? RawHit{}
                                                                      : RawHit{std::uintptr_t{rh.hit.primID} + 1, rh.ray.tfar};
                }
                lastTests = context.tests;
            }

            // One packet of up to K rays: lane k casts rays[index[k]], or nothing if index[k] < 0.
            template <class RayHitK, int K>
            void CastPacket(BenchContext& context, std::span<const Ray> rays, const long (&index)[K], std::span<RawHit> out) {
                alignas(64) int valid[K];
                alignas(64) RayHitK rh;
                for (int k = 0; k < K; ++k) {
                    const std::size_t i = static_cast<std::size_t>(index[k] >= 0 ? index[k] : index[0]);
                    SetLane(rh, k, rays[i], static_cast<unsigned>(i));
                    valid[k] = index[k] >= 0 ? -1 : 0;
                }
                if constexpr (K == 8) {
                    rtcIntersect8(valid, scene, &context.embree, &rh);
                } else {
                    rtcIntersect16(valid, scene, &context.embree, &rh);
                }
                for (int k = 0; k < K; ++k) {
                    if (index[k] >= 0) {
                        out[static_cast<std::size_t>(index[k])] =
                            rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID
                                ? RawHit{}
                                : RawHit{std::uintptr_t{rh.hit.primID[k]} + 1, rh.ray.tfar[k]};
                    }
                }
            }

            // Packets in ForEachPacket's order: tiles (SetImage, the span whole rows of that width)
            // or rows.
            template <class RayHitK, int K>
            void CastPackets(std::span<const Ray> rays, std::span<RawHit> out) {
                BenchContext context;
                rtcInitIntersectContext(&context.embree);
                context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
                context.rays = rays.data();
                ForEachPacket<K>(static_cast<long>(rays.size()), imageWidth, useTiles,
                                 [&](const long (&index)[K]) { CastPacket<RayHitK, K>(context, rays, index, out); });
                lastTests = context.tests;
            }

            EmbreeQuality quality;
            EmbreeCast cast = EmbreeCast::Single;
            int imageWidth = 0;
            bool useTiles = false;
            bool counting = false;        // the counting callback is registered (Count)
            std::uint64_t lastTests = 0;  // the last cast's shape tests, when counting
            RTCDevice device = nullptr;
            RTCScene scene = nullptr;
            std::vector<UserObject> shapes;  // primitive i = scene object i
        };
    }

    std::unique_ptr<EmbreeUserEngine> MakeEmbreeUserEngine(EmbreeQuality quality) {
        return std::make_unique<EmbreeUser>(quality);
    }

    bool CpuHasAvx512() {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
        return __builtin_cpu_supports("avx512f");
#else
        return false;
#endif
    }
}
