// Seven rays along one line through each volume, as Jolt's UnitTests/Physics/RayShapeTests.cpp:
//   l1 -O---->- l2 |A  i1 ... i2  B| r1 -O---->- r2      (A, B: where the line crosses the surface)
// Our rays are half-lines with a limit, so "the ray ends at L" is rayDistance = L seeded before
// the call (a hit only at t <= L), and a zero-length ray is rayDistance = 0. Each line is run
// forward and reversed, with hitFromInside off and on, directly through the shape's own test and
// through a GameWorld that holds the shape far from the origin.
#include "ShapeTestUtils.h"

namespace SevenRayPatternTestsHelpers {
    using namespace ShapeTestUtils;

    // Where a line through the shape meets its surface, in the shape's local frame, with the
    // outward normals there.
    struct Line {
        Vector3 a, b;
        Vector3 normalA, normalB;
    };

    // Casts a world ray with the given limit and inside policy; fills `c` on a hit.
    using Caster = std::function<bool(const Ray& r, float maxDistance, bool hitFromInside, RayCollision& c)>;

    // Distances, points and normals allowed off by these amounts.
    struct Tolerance {
        float distance;  // distances and points
        float normal;    // normal components
    };
    // Shapes of size 2..4 near the origin: coordinates below 16, so 2e-5 is about 20 float ULPs
    // there, room for the rotation into and out of a box's frame.
    constexpr Tolerance kNearOrigin{2e-5f, 2e-5f};
    // Shapes at 1e4 from the origin: a float there has a ULP of 2^-10 ~ 9.8e-4, so the ray's origin
    // alone is rounded by up to 4.9e-4 per component, and the hit point (origin + t d) once more.
    // 4e-3 is four ULPs at 1e4 for distances and points. Normals come from a local hit point off by
    // that much over a radius of 2: 2e-3.
    constexpr Tolerance kFarFromOrigin{4e-3f, 2e-3f};

    enum class Expect { Miss, EntryHit, InsideHit };

    struct SevenRayCase {
        const char* picture;
        double start;   // ray origin as a fraction of A -> B (A = 0, B = 1)
        double length;  // seeded rayDistance as a fraction of |B - A|
        Expect expect;  // for a solid shape; InsideHit becomes Miss when hitFromInside is off
    };

    // Jolt's l1 = A - 2 delta, l2 = A - 0.1 delta, i1 = A + 0.1 delta, i2 = B - 0.1 delta,
    // r1 = B + 0.1 delta, r2 = B + 2 delta.
    constexpr SevenRayCase kSevenRays[] = {
        {"(1) -O---->-|--------|--------  ends short of the shape", -2.0, 1.9, Expect::Miss},
        {"(2) -----O>-|--------|--------  zero length outside", -0.1, 0.0, Expect::Miss},
        {"(3) ------O-|->------|--------  ends inside", -0.1, 0.2, Expect::EntryHit},
        {"(4) ------O-|--------|->------  passes through", -0.1, 1.2, Expect::EntryHit},
        {"(5) --------|-----O>-|--------  zero length inside", 0.9, 0.0, Expect::InsideHit},
        {"(6) --------|------O-|->------  leaves from inside", 0.9, 0.2, Expect::InsideHit},
        {"(7) --------|--------|-O---->-  starts past the shape", 1.1, 4.0, Expect::Miss},
    };

    // Runs the seven rays of `line`, forward and reversed, hitFromInside off and on. `frame` places
    // the local line in the world; `checkUntouched` also demands the sentinel survive each miss.
    void RunSevenRays(const Line& line, const DFrame& frame, const Caster& cast, const Tolerance& tol,
                      bool checkUntouched, bool checkNodeUntouched) {
        for (const bool reversed : {false, true}) {
            const D3 a(reversed ? line.b : line.a);
            const D3 b(reversed ? line.a : line.b);
            const D3 normalAtEntry(reversed ? line.normalB : line.normalA);
            const D3 delta = b - a;
            const double span = Length(delta);
            const Vector3 dir = frame.Rotate(delta * (1.0 / span)).ToFloat();
            const Vector3 entryPoint = frame.ToWorld(a).ToFloat();
            const Vector3 entryNormal = frame.Rotate(normalAtEntry).ToFloat();

            for (const bool hitFromInside : {false, true}) {
                for (const SevenRayCase& rc : kSevenRays) {
                    SCOPED_TRACE(::testing::Message()
                                 << rc.picture << (reversed ? ", reversed" : ", forward") << ", hitFromInside "
                                 << hitFromInside << ", line " << Str(line.a) << " -> " << Str(line.b));
                    const Vector3 origin = frame.ToWorld(a + delta * rc.start).ToFloat();
                    const float maxDistance = float(rc.length * span);
                    const Ray ray(origin, dir);
                    ASSERT_TRUE(ray.IsValid());

                    RayCollision c = Sentinel(maxDistance);
                    const bool hit = cast(ray, maxDistance, hitFromInside, c);

                    Expect expect = rc.expect;
                    if (expect == Expect::InsideHit && !hitFromInside) expect = Expect::Miss;
                    switch (expect) {
                        case Expect::Miss:
                            EXPECT_FALSE(hit) << "distance " << c.rayDistance << " point " << Str(c.collidedAt);
                            if (checkUntouched) {
                                EXPECT_TRUE(Untouched(c, maxDistance));
                            }
                            break;
                        case Expect::EntryHit:
                            ExpectHit(hit, c, float(0.1 * span), entryPoint, entryNormal, tol.distance, tol.normal);
                            break;
                        case Expect::InsideHit:
                            // Distance 0 at the origin itself, normal against the direction.
                            ExpectHit(hit, c, 0.0f, origin, -dir, tol.distance, tol.normal);
                            break;
                    }
                    if (hit && checkNodeUntouched) {
                        EXPECT_EQ(c.node, &sentinelTarget) << "shape tests never write node";
                    }
                }
            }
        }
    }

    const Vector3 kFarOffset(1e4f, -1e4f, 1e4f);
    const Vector3 kNearOffset(2.0f, 3.0f, 4.0f);
    // Jolt's test rotation: a quarter of pi about X.
    Quaternion JoltRotation() { return Quaternion::AxisAngleToQuaternion(Vector3(1, 0, 0), 45.0f); }

    const Line kSphereLines[] = {
        {{-2, 0, 0}, {2, 0, 0}, {-1, 0, 0}, {1, 0, 0}},
        {{0, -2, 0}, {0, 2, 0}, {0, -1, 0}, {0, 1, 0}},
        {{0, 0, -2}, {0, 0, 2}, {0, 0, -1}, {0, 0, 1}},
    };
    const Line kBoxLines[] = {
        {{-2, 0, 0}, {2, 0, 0}, {-1, 0, 0}, {1, 0, 0}},
        {{0, -3, 0}, {0, 3, 0}, {0, -1, 0}, {0, 1, 0}},
        {{0, 0, -4}, {0, 0, 4}, {0, 0, -1}, {0, 0, 1}},
        // Off-centre, through two faces at once with a line not along an axis of the box.
        {{-2, -1.5f, 0}, {2, 1.5f, 0}, {-1, 0, 0}, {1, 0, 0}},
    };
    // Capsule of half height 4 and radius 2: inner segment (0, -2, 0)..(0, 2, 0).
    const float kRoot3 = std::sqrt(3.0f);
    const Line kCapsuleLines[] = {
        {{-2, 0, 0}, {2, 0, 0}, {-1, 0, 0}, {1, 0, 0}},        // across the cylinder
        {{0, -4, 0}, {0, 4, 0}, {0, -1, 0}, {0, 1, 0}},        // tip to tip along the axis
        {{0, 0, -2}, {0, 0, 2}, {0, 0, -1}, {0, 0, 1}},        // across the cylinder
        {{-2, 1.5f, 0}, {2, 1.5f, 0}, {-1, 0, 0}, {1, 0, 0}},  // across the cylinder off centre
        // Parallel to the axis, through both caps.
        {{1, -2 - kRoot3, 0}, {1, 2 + kRoot3, 0}, {0.5f, -0.5f * kRoot3, 0}, {0.5f, 0.5f * kRoot3, 0}},
    };

    // The shape's own test at `t`.
    void RunLines(const ShapeDesc& desc, const Transform& t, const Line* lines, size_t n, const Tolerance& tol) {
        SCOPED_TRACE(::testing::Message() << KindName(desc.kind) << " at " << Str(t.GetPosition()) << " directly");
        const std::unique_ptr<CollisionVolume> vol = MakeVolume(desc);
        const Caster cast = [&](const Ray& r, float, bool inside, RayCollision& c) {
            return CastShape(desc, *vol, t, r, c, inside);
        };
        const RefShape ref(desc, t);
        for (size_t i = 0; i < n; ++i) RunSevenRays(lines[i], ref.frame, cast, tol, true, true);
    }

    // The same through GameWorld::RaycastClosest, with a second object out of the way to show the
    // loop does not stop at the first.
    void RunLinesThroughWorld(const ShapeDesc& desc, const Vector3& position, const Quaternion& orientation,
                              const Line* lines, size_t n, const Tolerance& tol) {
        SCOPED_TRACE(::testing::Message() << KindName(desc.kind) << " at " << Str(position) << " through a GameWorld");
        GameWorld world;
        GameObject* decoy = world.AddGameObject(std::make_unique<GameObject>("decoy"));
        decoy->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        decoy->GetTransform().SetPosition(position + Vector3(0, 1000, 0));
        GameObject* object = world.AddGameObject(std::make_unique<GameObject>("shape"));
        object->SetBoundingVolume(MakeVolume(desc));
        object->GetTransform().SetPosition(position).SetOrientation(orientation);

        const Caster cast = [&](const Ray& r, float maxDistance, bool inside, RayCollision& c) {
            RaycastSettings settings;
            settings.maxDistance = maxDistance;
            settings.hitFromInside = inside;
            const bool hit = world.RaycastClosest(r, c, settings);
            if (hit) {
                EXPECT_EQ(c.node, static_cast<void*>(object));
            }
            return hit;
        };
        const RefShape ref(desc, object->GetTransform());
        for (size_t i = 0; i < n; ++i) RunSevenRays(lines[i], ref.frame, cast, tol, false, false);
    }

    // ---- Sphere, radius 2 ----------------------------------------------------------------------

    TEST(SevenRayPattern, Sphere_DirectAtOrigin) {
        RunLines(SphereDesc(2), MakeTransform({0, 0, 0}), kSphereLines, std::size(kSphereLines), kNearOrigin);
    }
    TEST(SevenRayPattern, Sphere_DirectOffCentreAndRotated_OrientationIrrelevant) {
        RunLines(SphereDesc(2), MakeTransform(kNearOffset, JoltRotation()), kSphereLines, std::size(kSphereLines),
                 kNearOrigin);
    }
    TEST(SevenRayPattern, Sphere_ThroughWorldAtOffset1e4) {
        RunLinesThroughWorld(SphereDesc(2), kFarOffset, JoltRotation(), kSphereLines, std::size(kSphereLines),
                             kFarFromOrigin);
    }

    // ---- AABB, half sizes (2, 3, 4); the orientation of its transform never rotates it --------

    TEST(SevenRayPattern, AABB_DirectAtOrigin) {
        RunLines(AABBDesc({2, 3, 4}), MakeTransform({0, 0, 0}), kBoxLines, std::size(kBoxLines), kNearOrigin);
    }
    TEST(SevenRayPattern, AABB_DirectOffCentre) {
        RunLines(AABBDesc({2, 3, 4}), MakeTransform(kNearOffset), kBoxLines, std::size(kBoxLines), kNearOrigin);
    }
    TEST(SevenRayPattern, AABB_ThroughWorldAtOffset1e4) {
        RunLinesThroughWorld(AABBDesc({2, 3, 4}), kFarOffset, Quaternion(), kBoxLines, std::size(kBoxLines),
                             kFarFromOrigin);
    }

    // ---- OBB, half sizes (2, 3, 4) ----------------------------------------------------------------

    TEST(SevenRayPattern, OBB_DirectAtOrigin) {
        RunLines(OBBDesc({2, 3, 4}), MakeTransform({0, 0, 0}), kBoxLines, std::size(kBoxLines), kNearOrigin);
    }
    TEST(SevenRayPattern, OBB_DirectRotated45AboutX) {
        RunLines(OBBDesc({2, 3, 4}), MakeTransform(kNearOffset, JoltRotation()), kBoxLines, std::size(kBoxLines),
                 kNearOrigin);
    }
    TEST(SevenRayPattern, OBB_DirectRandomOrientations) {
        std::mt19937 rng(7001);
        for (int i = 0; i < 8; ++i) {
            SCOPED_TRACE(i);
            RunLines(OBBDesc({2, 3, 4}), MakeTransform(kNearOffset, RandomOrientation(rng)), kBoxLines,
                     std::size(kBoxLines), kNearOrigin);
        }
    }
    TEST(SevenRayPattern, OBB_ThroughWorldAtOffset1e4) {
        RunLinesThroughWorld(OBBDesc({2, 3, 4}), kFarOffset, JoltRotation(), kBoxLines, std::size(kBoxLines),
                             kFarFromOrigin);
    }

    // ---- Capsule, half height 4, radius 2 -----------------------------------------------------

    TEST(SevenRayPattern, Capsule_DirectAtOrigin) {
        RunLines(CapsuleDesc(4, 2), MakeTransform({0, 0, 0}), kCapsuleLines, std::size(kCapsuleLines), kNearOrigin);
    }
    TEST(SevenRayPattern, Capsule_DirectRotated45AboutX) {
        RunLines(CapsuleDesc(4, 2), MakeTransform(kNearOffset, JoltRotation()), kCapsuleLines, std::size(kCapsuleLines),
                 kNearOrigin);
    }
    TEST(SevenRayPattern, Capsule_DirectRandomOrientations) {
        std::mt19937 rng(7002);
        for (int i = 0; i < 8; ++i) {
            SCOPED_TRACE(i);
            RunLines(CapsuleDesc(4, 2), MakeTransform(kNearOffset, RandomOrientation(rng)), kCapsuleLines,
                     std::size(kCapsuleLines), kNearOrigin);
        }
    }
    TEST(SevenRayPattern, Capsule_ThroughWorldAtOffset1e4) {
        RunLinesThroughWorld(CapsuleDesc(4, 2), kFarOffset, JoltRotation(), kCapsuleLines, std::size(kCapsuleLines),
                             kFarFromOrigin);
    }
}  // namespace SevenRayPatternTestsHelpers
