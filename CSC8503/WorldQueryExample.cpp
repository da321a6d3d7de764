// A small world and a few rays through it: what each ray hits, printed one line a ray.
// Usage: world-query-example (no arguments). Exit code 0 on success.
#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "SphereVolume.h"

#include <cstdio>
#include <memory>
#include <string>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace {
    constexpr int LayerCubes = 8;
    constexpr int LayerSpheres = 9;

    GameObject* AddObject(GameWorld& world, const std::string& name, const Vector3& position,
                          std::unique_ptr<CollisionVolume> volume, int layer,
                          const Quaternion& orientation = Quaternion()) {
        auto o = std::make_unique<GameObject>(name);
        o->GetTransform().SetPosition(position).SetOrientation(orientation);
        o->SetBoundingVolume(std::move(volume));
        o->SetLayer(layer);
        return world.AddGameObject(std::move(o));
    }

    void Report(const char* label, const Ray& ray, bool hit, const RayCollision& c) {
        std::printf("%-34s from (%7.2f %7.2f %7.2f) dir (%6.3f %6.3f %6.3f): ", label, ray.GetPosition().x,
                    ray.GetPosition().y, ray.GetPosition().z, ray.GetDirection().x, ray.GetDirection().y,
                    ray.GetDirection().z);
        if (!hit) {
            std::printf("miss\n");
            return;
        }
        const auto* o = static_cast<const GameObject*>(c.node);
        std::printf("hit %-12s at distance %8.4f, point (%7.3f %7.3f %7.3f), normal (%6.3f %6.3f %6.3f)\n",
                    o->GetName().c_str(), c.rayDistance, c.collidedAt.x, c.collidedAt.y, c.collidedAt.z,
                    c.normal.x, c.normal.y, c.normal.z);
    }
}

int main() {
    GameWorld world;
    AddObject(world, "floor", Vector3(0, -2, 0), std::make_unique<AABBVolume>(Vector3(50, 1, 50)), Layer::Default);
    AddObject(world, "sphere", Vector3(0, 1, -10), std::make_unique<SphereVolume>(1.0f), LayerSpheres);
    AddObject(world, "cube", Vector3(0, 1, -20), std::make_unique<AABBVolume>(Vector3(1, 1, 1)), LayerCubes);
    AddObject(world, "rotated-cube", Vector3(6, 1, -10), std::make_unique<OBBVolume>(Vector3(1, 1, 1)), LayerCubes,
              Quaternion::AxisAngleToQuaternion(Vector3(0, 1, 0), 45.0f));
    AddObject(world, "capsule", Vector3(-6, 2, -10), std::make_unique<CapsuleVolume>(2.0f, 0.5f), Layer::Default);

    Camera& camera = world.GetMainCamera();
    camera.SetPosition(Vector3(0, 1, 0)).SetNearPlane(0.1f).SetFarPlane(500.0f);
    const Vector2 screen(1280, 720);

    RayCollision c;
    Ray forward(Vector3(0, 1, 0), Vector3(0, 0, -1));
    Report("forward, closest", forward, world.RaycastClosest(forward, c), c);

    RaycastSettings cubesOnly;
    cubesOnly.layerMask = LayerBit(LayerCubes);
    Report("forward, cubes layer only", forward, world.RaycastClosest(forward, c, cubesOnly), c);

    RaycastSettings shortRange;
    shortRange.maxDistance = 5.0f;
    Report("forward, max distance 5", forward, world.RaycastClosest(forward, c, shortRange), c);

    Ray diagonal(Vector3(0, 1, 0), Vector3(0.6f, 0, -1));
    Report("towards the rotated cube", diagonal, world.RaycastClosest(diagonal, c), c);

    Ray mouse = CollisionDetection::BuildRayFromMouse(camera, Vector2(640, 360), screen);
    Report("mouse at the screen centre", mouse, world.RaycastClosest(mouse, c), c);

    // Where the capsule's centre appears on screen, then the mouse ray back through that pixel.
    const Vector4 clip = camera.BuildProjectionMatrix(screen.x / screen.y) * camera.BuildViewMatrix() *
                         Vector4(Vector3(-6, 2, -10), 1.0f);
    const Vector2 pixel((clip.x / clip.w + 1.0f) * 0.5f * screen.x, (1.0f - clip.y / clip.w) * 0.5f * screen.y);
    Ray mouseAtCapsule = CollisionDetection::BuildRayFromMouse(camera, pixel, screen);
    char label[64];
    std::snprintf(label, sizeof label, "mouse at pixel (%.1f, %.1f)", pixel.x, pixel.y);
    Report(label, mouseAtCapsule, world.RaycastClosest(mouseAtCapsule, c), c);

    Ray down(Vector3(20, 10, 20), Vector3(0, -1, 0));
    Report("straight down", down, world.RaycastClosest(down, c), c);

    Ray up(Vector3(20, 10, 20), Vector3(0, 1, 0));
    Report("straight up", up, world.RaycastClosest(up, c), c);

    std::vector<RayCollision> all;
    world.RaycastAll(forward, all);
    std::printf("every object along the forward ray, nearest first:");
    for (const RayCollision& h : all) {
        std::printf(" %s (%.3f)", static_cast<const GameObject*>(h.node)->GetName().c_str(), h.rayDistance);
    }
    std::printf("\n");
    return 0;
}
