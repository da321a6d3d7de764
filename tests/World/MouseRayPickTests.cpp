// Picking as the demo does it: project an object's centre to a pixel (GLM as the oracle), build the
// mouse ray there and ask the world what it hits, for hundreds of camera poses and every volume.
#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "SphereVolume.h"
#include "Support/RandomScene.h"
#include "WorldTestNames.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace MouseRayPickTests {
    using namespace WorldTestNames;

    glm::dvec3 ToGlm(const Vector3& v) { return {v.x, v.y, v.z}; }
    Vector3 FromGlm(const glm::dvec3& v) { return {float(v.x), float(v.y), float(v.z)}; }


    glm::dmat4 GlmView(const Camera& c) {
        glm::dmat4 v = glm::rotate(glm::dmat4(1.0), glm::radians(-double(c.GetPitch())), glm::dvec3(1, 0, 0));
        v = glm::rotate(v, glm::radians(-double(c.GetYaw())), glm::dvec3(0, 1, 0));
        return glm::translate(v, -ToGlm(c.GetPosition()));
    }

    using RandomScene::RandomOrientation;

    // A volume of the given type with sizes 0.2-3, and the radius of a sphere that bounds it.
    std::unique_ptr<CollisionVolume> RandomVolume(VolumeType type, std::mt19937& rng, float& boundingRadius) {
        switch (type) {
            case VolumeType::Sphere: {
                const float r = Uniform(rng, 0.2f, 3.0f);
                boundingRadius = r;
                return std::make_unique<SphereVolume>(r);
            }
            case VolumeType::AABB:
            case VolumeType::OBB: {
                const Vector3 h(Uniform(rng, 0.2f, 3.0f), Uniform(rng, 0.2f, 3.0f), Uniform(rng, 0.2f, 3.0f));
                boundingRadius = h.Length();
                if (type == VolumeType::AABB) {
                    return std::make_unique<AABBVolume>(h);
                }
                return std::make_unique<OBBVolume>(h);
            }
            default: {
                const float r = Uniform(rng, 0.2f, 1.5f);
                const float halfHeight = r + Uniform(rng, 0.0f, 2.0f);
                boundingRadius = halfHeight;
                return std::make_unique<CapsuleVolume>(halfHeight, r);
            }
        }
    }

    struct Scene {
        Camera camera;
        Vector2 screen;
        glm::dvec3 viewPointDir;  // view-space direction (z = -1) to the object's centre
        double depth = 0.0;       // view-space depth of the object's centre
    };

    // A camera pose (pitch in [-80, 80], yaw in [0, 360), fov 30-90), a window of some aspect
    // ratio, and a view-space spot within 80% of the frustum for an object of bounding radius
    // `extent`, deep enough that the near plane (where the ray starts) is clear of it.
    Scene RandomView(std::mt19937& rng, float extent) {
        Scene s;
        s.camera = Camera(Uniform(rng, -80.0f, 80.0f), Uniform(rng, 0.0f, 360.0f),
                          Vector3(Uniform(rng, -50.0f, 50.0f), Uniform(rng, -50.0f, 50.0f), Uniform(rng, -50.0f, 50.0f)));
        const float nearPlane = Uniform(rng, 0.1f, 1.0f);
        s.camera.SetFieldOfVision(Uniform(rng, 30.0f, 90.0f)).SetNearPlane(nearPlane).SetFarPlane(Uniform(rng, 100.0f, 500.0f));
        static constexpr float sizes[][2] = {{640, 480}, {800, 600}, {1280, 720}, {1920, 1080}, {1080, 1920}, {512, 512}, {2560, 1080}, {333, 777}};
        const auto& size = sizes[NCL::Maths::UniformInt(rng, 0, 7)];
        s.screen = Vector2(size[0], size[1]);
        const double aspect = double(s.screen.x) / double(s.screen.y);
        const double tanHalf = std::tan(glm::radians(double(s.camera.GetFieldOfVision())) * 0.5);
        s.viewPointDir = glm::dvec3(tanHalf * aspect * double(Uniform(rng, -0.8f, 0.8f)),
                                    tanHalf * double(Uniform(rng, -0.8f, 0.8f)), -1.0);
        // The centre is at least extent + 1 beyond the near plane along the view axis and far
        // enough inside the far plane that the whole object is visible.
        s.depth = double(nearPlane) + extent + 1.0 + double(Uniform(rng, 0.0f, 80.0f));
        return s;
    }

    glm::dvec3 WorldPoint(const Scene& s, const glm::dvec3& viewPoint) {
        return glm::dvec3(glm::inverse(GlmView(s.camera)) * glm::dvec4(viewPoint, 1.0));
    }

    // The pixel (top-left origin) where GLM projects a world point.
    Vector2 ProjectToPixel(const Scene& s, const glm::dvec3& world) {
        const double aspect = double(s.screen.x) / double(s.screen.y);
        const glm::dmat4 proj = glm::perspective(glm::radians(double(s.camera.GetFieldOfVision())), aspect,
                                                 double(s.camera.GetNearPlane()), double(s.camera.GetFarPlane()));
        const glm::dvec3 w = glm::projectNO(world, GlmView(s.camera), proj, glm::dvec4(0, 0, s.screen.x, s.screen.y));
        return {float(w.x), float(double(s.screen.y) - w.y)};
    }

    // Runs `poses` random scenes with one object of `type` at the projected spot and checks that
    // the mouse ray at its projected centre hits it, through both the tutorial's Raycast and
    // RaycastClosest, at a distance no greater than the distance to its centre.
    void CheckPicks(VolumeType type, unsigned seed, int poses) {
        std::mt19937 rng(seed);
        for (int i = 0; i < poses; ++i) {
            float extent = 0.0f;
            auto volume = RandomVolume(type, rng, extent);
            const Scene s = RandomView(rng, extent);
            const glm::dvec3 centre = WorldPoint(s, s.viewPointDir * s.depth);

            GameWorld world;
            world.GetMainCamera() = s.camera;
            auto obj = std::make_unique<GameObject>("target");
            obj->GetTransform().SetPosition(FromGlm(centre)).SetOrientation(RandomOrientation(rng));
            obj->SetBoundingVolume(std::move(volume));
            GameObject* target = world.AddGameObject(std::move(obj));

            const Vector2 mouse = ProjectToPixel(s, centre);
            const Ray ray = CD::BuildRayFromMouse(world.GetMainCamera(), mouse, s.screen);
            ASSERT_TRUE(ray.IsValid());

            RayCollision hit;
            ASSERT_TRUE(world.Raycast(ray, hit, true)) << "pose " << i << ": mouse (" << mouse.x << ", " << mouse.y
                                                       << ") in " << s.screen.x << "x" << s.screen.y
                                                       << ", pitch " << s.camera.GetPitch() << " yaw "
                                                       << s.camera.GetYaw() << " fov " << s.camera.GetFieldOfVision();
            EXPECT_EQ(hit.node, target);
            const double toCentre = glm::length(centre - ToGlm(ray.GetPosition()));
            // The entry is no further than the centre (1e-5 relative: float positions).
            EXPECT_LE(double(hit.rayDistance), toCentre * (1.0 + 1e-5));
            EXPECT_GE(hit.rayDistance, 0.0f);

            RayCollision closest;
            ASSERT_TRUE(world.RaycastClosest(ray, closest));
            EXPECT_EQ(closest.node, target);
        }
    }

    TEST(MouseRayPick, SphereUnderMouseIsHitFromManyPoses) {
        // A sphere somewhere in view; the mouse over its projected centre.
        CheckPicks(VolumeType::Sphere, 2001, 300);
    }

    TEST(MouseRayPick, AABBUnderMouseIsHitFromManyPoses) {
        // An axis-aligned box somewhere in view; the mouse over its projected centre.
        CheckPicks(VolumeType::AABB, 2002, 300);
    }

    TEST(MouseRayPick, OBBUnderMouseIsHitFromManyPoses) {
        // A randomly rotated box somewhere in view; the mouse over its projected centre.
        CheckPicks(VolumeType::OBB, 2003, 300);
    }

    TEST(MouseRayPick, CapsuleUnderMouseIsHitFromManyPoses) {
        // A randomly tilted capsule somewhere in view; the mouse over its projected centre.
        CheckPicks(VolumeType::Capsule, 2004, 300);
    }

    TEST(MouseRayPick, ObjectBesideTheMouseIsMissed) {
        // Eye, object at distance L, and a mouse ray turned by theta = asin(2 r / L) from the line
        // of sight (towards the view axis, so it stays in front): it passes 2 r from the centre, r
        // being the object's bounding radius, so it cannot touch the volume.
        std::mt19937 rng(2005);
        const VolumeType types[] = {VolumeType::Sphere, VolumeType::AABB, VolumeType::OBB, VolumeType::Capsule};
        for (int i = 0; i < 400; ++i) {
            float extent = 0.0f;
            auto volume = RandomVolume(types[i % 4], rng, extent);
            Scene s = RandomView(rng, extent);
            s.depth += 3.0 * extent;  // L >= 4 r, so theta <= 30 degrees
            const glm::dvec3 viewCentre = s.viewPointDir * s.depth;
            const glm::dvec3 centre = WorldPoint(s, viewCentre);
            const double L = glm::length(viewCentre);
            const glm::dvec3 sight = viewCentre / L;
            glm::dvec3 towardsAxis = glm::dvec3(0, 0, -1) - sight * glm::dot(glm::dvec3(0, 0, -1), sight);
            towardsAxis = glm::length(towardsAxis) > 1e-6 ? glm::normalize(towardsAxis) : glm::dvec3(1, 0, 0);
            const double sinTheta = 2.0 * extent / L;
            const glm::dvec3 turned = sight * std::sqrt(1.0 - sinTheta * sinTheta) + towardsAxis * sinTheta;
            const glm::dvec3 beside = WorldPoint(s, turned * L);

            GameWorld world;
            auto obj = std::make_unique<GameObject>("target");
            obj->GetTransform().SetPosition(FromGlm(centre)).SetOrientation(RandomOrientation(rng));
            obj->SetBoundingVolume(std::move(volume));
            world.AddGameObject(std::move(obj));

            const Ray ray = CD::BuildRayFromMouse(s.camera, ProjectToPixel(s, beside), s.screen);
            RayCollision hit;
            EXPECT_FALSE(world.Raycast(ray, hit, true)) << "pose " << i;
        }
    }
}
