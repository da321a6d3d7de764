#include "AllocationCounter.h"
#include "Engines.h"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

#include <chrono>
#include <vector>

namespace RaycastBench {
    namespace {
        using Clock = std::chrono::steady_clock;
        double MsSince(Clock::time_point t0) {
            return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }

        // Bullet allocates through btAlignedAlloc; routing it through the counting malloc makes
        // its memory visible to the same counters as operator new.
        void* BulletAlloc(size_t bytes) { return CountingMalloc(bytes); }
        void BulletFree(void* p) { CountingFree(p); }

        // btCollisionWorld with a btDbvtBroadphase, one btSphereShape or btBoxShape per object
        // (the OBB's rotation in its btTransform), rays through rayTest with a
        // ClosestRayResultCallback from the origin to origin + direction * RayLength; shapes keep
        // Bullet's default 0.04 collision margin. The ray against each shape is Bullet's default
        // sub-simplex cast, which reports hits on shapes that the ray passes up to about 5e-4 t
        // away, or on request its GJK cast (kF_UseGjkConvexCastRaytest: slower, closer, but it
        // sees box edges rounded by the margin).
        class BulletEngine : public Engine {
        public:
            BulletEngine(bool optimise, bool gjk) : optimiseTree(optimise), useGjk(gjk) {}

            ~BulletEngine() override {
                // The world's destructor frees every object's broadphase proxy (removing objects one
                // by one would search the object array linearly each time).
                world.reset();
                objects.clear();
                shapes.clear();
                broadphase.reset();
                dispatcher.reset();
                configuration.reset();
            }

            BuildStats Build(std::span<const SceneObject> scene) override {
                BuildStats stats;
                // The configuration's pools (a few MB, for contact manifolds) are not the scene's.
                configuration = std::make_unique<btDefaultCollisionConfiguration>();
                dispatcher = std::make_unique<btCollisionDispatcher>(configuration.get());
                {
                    const HeapDelta heap;
                    const auto t0 = Clock::now();
                    shapes.reserve(scene.size());
                    objects.reserve(scene.size());
                    for (std::size_t i = 0; i < scene.size(); ++i) {
                        const SceneObject& s = scene[i];
                        if (s.type == VolumeType::Sphere) {
                            shapes.push_back(std::make_unique<btSphereShape>(s.half.x));
                        } else {
                            shapes.push_back(std::make_unique<btBoxShape>(btVector3(s.half.x, s.half.y, s.half.z)));
                        }
                        auto o = std::make_unique<btCollisionObject>();
                        o->setCollisionShape(shapes.back().get());
                        const Quaternion& q = s.orientation;
                        o->setWorldTransform(btTransform(btQuaternion(q.x, q.y, q.z, q.w),
                                                         btVector3(s.centre.x, s.centre.y, s.centre.z)));
                        o->setUserIndex(static_cast<int>(i));
                        objects.push_back(std::move(o));
                    }
                    stats.sceneMs = MsSince(t0);
                    stats.sceneBytes = heap.Bytes();
                }
                const HeapDelta heap;
                ResetHeapPeak();
                const std::int64_t peakBase = ReadHeap().peakBytes;
                const auto t0 = Clock::now();
                broadphase = std::make_unique<btDbvtBroadphase>();
                // Rays need no overlapping pairs: deferred, pairs are found only by a collision
                // step, which never runs here (by default every insertion finds its pairs).
                broadphase->m_deferedcollide = true;
                world = std::make_unique<btCollisionWorld>(dispatcher.get(), broadphase.get(), configuration.get());
                for (auto& o : objects) {
                    world->addCollisionObject(o.get());
                }
                if (optimiseTree) {
                    broadphase->optimize();
                }
                stats.buildMs = MsSince(t0);
                stats.accelBytes = heap.Bytes();
                stats.buildPeakBytes = ReadHeap().peakBytes - peakBase;
                stats.accelSource = optimiseTree
                    ? "counted heap: btDbvtBroadphase (deferred pairs) + addCollisionObject x N + optimize()"
                    : "counted heap: btDbvtBroadphase (deferred pairs) + addCollisionObject x N";
                return stats;
            }

            void Cast(std::span<const Ray> rays, std::span<RawHit> out) override {
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    const Vector3& p = rays[i].GetPosition();
                    const Vector3 q = rays[i].PointAt(RayLength);
                    const btVector3 from(p.x, p.y, p.z), to(q.x, q.y, q.z);
                    btCollisionWorld::ClosestRayResultCallback cb(from, to);
                    cb.m_flags = useGjk ? btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest
                                        : btTriangleRaycastCallback::kF_UseSubSimplexConvexCastRaytest;
                    world->rayTest(from, to, cb);
                    out[i] = cb.hasHit() ? RawHit{reinterpret_cast<std::uintptr_t>(cb.m_collisionObject),
                                                  cb.m_closestHitFraction * RayLength}
                                         : RawHit{};
                }
            }

            int Resolve(std::uintptr_t handle) const override {
                return handle ? reinterpret_cast<const btCollisionObject*>(handle)->getUserIndex() : -1;
            }

        private:
            bool optimiseTree;
            bool useGjk;
            std::unique_ptr<btDefaultCollisionConfiguration> configuration;
            std::unique_ptr<btCollisionDispatcher> dispatcher;
            std::unique_ptr<btDbvtBroadphase> broadphase;
            std::unique_ptr<btCollisionWorld> world;
            std::vector<std::unique_ptr<btCollisionShape>> shapes;
            std::vector<std::unique_ptr<btCollisionObject>> objects;
        };
    }

    void InstallBulletAllocator() { btAlignedAllocSetCustom(BulletAlloc, BulletFree); }

    std::unique_ptr<Engine> MakeBulletEngine(bool optimiseTree, bool gjkRaytest) {
        return std::make_unique<BulletEngine>(optimiseTree, gjkRaytest);
    }

    std::string BulletVersion() {
        const int v = btGetVersion();
        return std::to_string(v / 100) + "." + std::to_string(v % 100);
    }
}
