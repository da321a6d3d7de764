#include "TutorialGame.h"

#include "AABBVolume.h"
#include "CameraControl.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "MeshVolume.h"
#include "MeshFile.h"
#include "OBBVolume.h"
#include "Sampler.h"
#include "SphereVolume.h"

#include <cmath>
#include <cstdio>
#include <random>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace {
    constexpr Vector4 CubeColour{0.85f, 0.55f, 0.25f, 1.0f};
    constexpr Vector4 SphereColour{0.35f, 0.55f, 0.95f, 1.0f};
    constexpr Vector4 OBBColour{0.95f, 0.85f, 0.30f, 1.0f};
    constexpr Vector4 CapsuleColour{0.55f, 0.85f, 0.85f, 1.0f};
    constexpr Vector4 MeshColour{0.80f, 0.45f, 0.80f, 1.0f};
    constexpr Vector4 FloorColour{1.0f, 1.0f, 1.0f, 1.0f};
    constexpr Vector4 MouseRayColour{1.0f, 1.0f, 0.0f, 1.0f};   // yellow
    constexpr Vector4 SightRayColour{1.0f, 0.0f, 1.0f, 1.0f};   // magenta
    constexpr Vector4 HelpColour{1.0f, 1.0f, 1.0f, 1.0f};
    constexpr Vector4 InfoColour{0.2f, 1.0f, 0.2f, 1.0f};
}

const std::vector<TutorialGame::MaskChoice>& TutorialGame::MaskChoices() {
    static const std::vector<MaskChoice> choices = {
        {"all", DefaultRaycastLayers},
        {"no spheres", DefaultRaycastLayers & ~LayerBit(GameLayer::Spheres)},
        {"cubes only", LayerBit(GameLayer::Cubes)},
        {"spheres only", LayerBit(GameLayer::Spheres)},
        {"no floor", DefaultRaycastLayers & ~LayerBit(GameLayer::Floor)},
    };
    return choices;
}

TutorialGame::TutorialGame(unsigned worldSeed, const std::filesystem::path& assetDir) : seed(worldSeed) {
    std::string error;
    torusPath = std::filesystem::absolute(assetDir / "Meshes" / "torus.obj").lexically_normal().string();
    if (!LoadMeshFile((assetDir / "Meshes" / "torus.obj").string(), torusMesh, error)) {
        missingAssets = error;
    }
    InitCamera();
    InitWorld();
}

TutorialGame::TutorialGame(std::shared_ptr<const SceneDescription> worldScene) : seed(0), scene(std::move(worldScene)) {
    InitCamera();
    InitWorld();
}

Vector4 TutorialGame::BaseColour(const GameObject& o) const {
    const auto it = baseColours.find(&o);
    return it != baseColours.end() ? it->second : o.GetColour();
}

const TutorialGame::MaskChoice& TutorialGame::GetMouseMask() const { return MaskChoices()[maskIndex]; }

void TutorialGame::InitCamera() {
    lockedObject = nullptr;
    if (scene) {
        PlaceSceneCamera(scene->camera, world.GetMainCamera());
        return;
    }
    world.GetMainCamera()
        .SetNearPlane(0.1f)
        .SetFarPlane(500.0f)
        .SetPitch(-15.0f)
        .SetYaw(315.0f)
        .SetPosition(Vector3(-60, 40, 60));
    lockedObject = nullptr;
}

void TutorialGame::InitWorld() {
    world.Clear();
    baseColours.clear();
    selectionObject = nullptr;
    seenObject = nullptr;
    lockedObject = nullptr;
    if (scene) {
        AddSceneToWorld(*scene, world);
        for (const auto& o : world.GetObjects()) {
            baseColours[o.get()] = o->GetColour();
        }
        return;
    }
    InitMixedGridWorld(10, 10, 3.5f, 3.5f);
}

void TutorialGame::InitMixedGridWorld(int numRows, int numCols, float rowSpacing, float colSpacing) {
    // The tutorial's grid picks cube or sphere with rand(); a seeded generator makes every run
    // the same. Every seventh cell holds a rotated cube (OBB) or a capsule so that every volume
    // type can be clicked.
    // The project sampler (Sampler.h), not std:: distributions, so that the world is the same on
    // every standard library. OBBs are tilted at most 10 degrees, near level, so that sight rays
    // cross the grid.
    std::mt19937 rng(seed);
    auto coin = [&rng]() { return UniformInt(rng, 0, 1); };
    auto yaw = [&rng]() { return Uniform(rng, 0.0f, 360.0f); };
    auto tilt = [&rng]() { return Uniform(rng, -10.0f, 10.0f); };
    const float sphereRadius = 1.0f;
    const Vector3 cubeDims(1, 1, 1);
    for (int x = 0; x < numCols; ++x) {
        for (int z = 0; z < numRows; ++z) {
            const Vector3 position(x * colSpacing, 10.0f, z * rowSpacing);
            char name[32];
            const bool special = (x * numRows + z) % 7 == 3;
            const bool heads = coin() != 0;
            if (special && heads) {
                std::snprintf(name, sizeof name, "obb-%d-%d", x, z);
                const float pitch = tilt();
                const float roll = tilt();
                const Quaternion q = Quaternion::EulerAnglesToQuaternion(pitch, yaw(), roll);
                AddOBBToWorld(name, position, cubeDims, q);
            } else if (special) {
                std::snprintf(name, sizeof name, "capsule-%d-%d", x, z);
                AddCapsuleToWorld(name, position, 1.5f, 0.75f);
            } else if (heads) {
                std::snprintf(name, sizeof name, "cube-%d-%d", x, z);
                AddCubeToWorld(name, position, cubeDims);
            } else {
                std::snprintf(name, sizeof name, "sphere-%d-%d", x, z);
                AddSphereToWorld(name, position, sphereRadius);
            }
        }
    }
    AddFloorToWorld(Vector3(0, -2, 0));
    if (torusMesh) {
        // A triangle mesh beyond the grid, turned to face the tutorial's camera: a ray through
        // its hole misses it, as no box or sphere volume could show.
        const Vector3 position(-14, 8, 24);
        const Vector3 towardsCamera = (Vector3(-60, 40, 60) - position).Normalised();
        const Vector3 axis = Vector3::Cross(Vector3(0, 1, 0), towardsCamera);
        const float degrees = RadiansToDegrees(std::acos(towardsCamera.y));
        AddMeshToWorld("torus", position, Quaternion::AxisAngleToQuaternion(axis, degrees * 0.8f));
    }
}

GameObject* TutorialGame::AddObject(std::unique_ptr<GameObject> o, const Vector4& colour) {
    o->SetColour(colour);
    GameObject* added = world.AddGameObject(std::move(o));
    baseColours[added] = colour;
    return added;
}

GameObject* TutorialGame::AddFloorToWorld(const Vector3& position) {
    auto floor = std::make_unique<GameObject>("floor");
    const Vector3 floorSize(100, 2, 100);
    floor->SetBoundingVolume(std::make_unique<AABBVolume>(floorSize));
    floor->GetTransform().SetScale(floorSize * 2.0f).SetPosition(position);
    floor->SetLayer(GameLayer::Floor);
    return AddObject(std::move(floor), FloorColour);
}

GameObject* TutorialGame::AddSphereToWorld(const std::string& name, const Vector3& position, float radius) {
    auto sphere = std::make_unique<GameObject>(name);
    sphere->SetBoundingVolume(std::make_unique<SphereVolume>(radius));
    sphere->GetTransform().SetScale(Vector3(radius, radius, radius)).SetPosition(position);
    sphere->SetLayer(GameLayer::Spheres);
    return AddObject(std::move(sphere), SphereColour);
}

GameObject* TutorialGame::AddCubeToWorld(const std::string& name, const Vector3& position, const Vector3& dimensions) {
    auto cube = std::make_unique<GameObject>(name);
    cube->SetBoundingVolume(std::make_unique<AABBVolume>(dimensions));
    cube->GetTransform().SetPosition(position).SetScale(dimensions * 2.0f);
    cube->SetLayer(GameLayer::Cubes);
    return AddObject(std::move(cube), CubeColour);
}

GameObject* TutorialGame::AddOBBToWorld(const std::string& name, const Vector3& position, const Vector3& dimensions,
                                        const Quaternion& orientation) {
    auto cube = std::make_unique<GameObject>(name);
    cube->SetBoundingVolume(std::make_unique<OBBVolume>(dimensions));
    cube->GetTransform().SetPosition(position).SetScale(dimensions * 2.0f).SetOrientation(orientation);
    cube->SetLayer(GameLayer::Cubes);
    return AddObject(std::move(cube), OBBColour);
}

GameObject* TutorialGame::AddCapsuleToWorld(const std::string& name, const Vector3& position, float halfHeight,
                                            float radius) {
    auto capsule = std::make_unique<GameObject>(name);
    capsule->SetBoundingVolume(std::make_unique<CapsuleVolume>(halfHeight, radius));
    capsule->GetTransform().SetScale(Vector3(radius * 2.0f, halfHeight * 2.0f, radius * 2.0f)).SetPosition(position);
    capsule->SetLayer(GameLayer::Capsules);
    return AddObject(std::move(capsule), CapsuleColour);
}

GameObject* TutorialGame::AddMeshToWorld(const std::string& name, const Vector3& position,
                                         const Quaternion& orientation) {
    auto mesh = std::make_unique<GameObject>(name);
    mesh->SetBoundingVolume(std::make_unique<MeshVolume>(torusMesh, false, torusPath));
    mesh->GetTransform().SetPosition(position).SetOrientation(orientation);
    mesh->SetLayer(GameLayer::Meshes);
    return AddObject(std::move(mesh), MeshColour);
}

void TutorialGame::UpdateGame(float dt, const InputState& input, const Vector2& screenSize) {
    ++frame;
    if (!inSelectionMode) {
        UpdateCamera(world.GetMainCamera(), input, dt);
    }
    UpdateKeys(input.keyboard);
    SelectObject(input, screenSize);
    UpdateLock(input.keyboard);
    if (selectionObject && input.keyboard.KeyPressed(KeyboardKeys::K)) {
        CastSightRay();
    }
    UpdateLockedCamera();
    PrintHelp();
}

void TutorialGame::UpdateKeys(const Keyboard& keyboard) {
    if (keyboard.KeyPressed(KeyboardKeys::F1)) {
        InitWorld();
    }
    if (keyboard.KeyPressed(KeyboardKeys::F2)) {
        InitCamera();
    }
    if (keyboard.KeyPressed(KeyboardKeys::M)) {
        maskIndex = (maskIndex + 1) % MaskChoices().size();
    }
    if (keyboard.KeyPressed(KeyboardKeys::Q)) {
        inSelectionMode = !inSelectionMode;
    }
}

bool TutorialGame::SelectObject(const InputState& input, const Vector2& screenSize) {
    // ButtonPressed, not the tutorial's ButtonDown: one ray per click, not one per held frame.
    if (!inSelectionMode || !input.mouse.ButtonPressed(MouseButtons::LEFT)) {
        return false;
    }
    // The mouse names a pixel; the ray goes through that pixel's centre.
    const Vector2 pixel = input.mouse.GetAbsolutePosition();
    const Ray ray = CollisionDetection::BuildRayFromMouse(world.GetMainCamera(), pixel + Vector2(0.5f, 0.5f), screenSize);
    RaycastSettings settings;
    settings.layerMask = GetMouseMask().mask;
    RayCollision closestCollision;
    GameObject* hit = CastAndRecord(RayEvent::Source::Mouse, pixel, ray, settings, MouseRayColour, closestCollision);
    SetSelected(hit);
    if (hit) {
        selectionDistance = closestCollision.rayDistance;
    }
    return hit != nullptr;
}

void TutorialGame::UpdateLock(const Keyboard& keyboard) {
    if (keyboard.KeyPressed(KeyboardKeys::L) && selectionObject) {
        lockedObject = (lockedObject == selectionObject) ? nullptr : selectionObject;
    }
}

void TutorialGame::CastSightRay() {
    // Further Work 2: what the selected object can see along its forward (-Z) axis.
    const Ray ray = CollisionDetection::BuildRayFromModelMatrix(selectionObject->GetTransform().GetMatrix());
    RaycastSettings settings;
    settings.ignore.push_back(selectionObject);
    RayCollision collision;
    SetSeen(CastAndRecord(RayEvent::Source::Sight, Vector2(), ray, settings, SightRayColour, collision));
}

void TutorialGame::UpdateLockedCamera() {
    if (!lockedObject) {
        return;
    }
    // The tutorial's lock: a view matrix looking at the object, inverted to a model matrix, its
    // rotation read back as pitch and yaw.
    const Vector3 objPos = lockedObject->GetTransform().GetPosition();
    const Vector3 camPos = objPos + lockedOffset;
    const Matrix4 modelMat = Matrix4::BuildViewMatrix(camPos, objPos, Vector3(0, 1, 0)).Inverse();
    const Vector3 angles = Quaternion(modelMat).ToEuler();
    world.GetMainCamera().SetPosition(camPos).SetPitch(angles.x).SetYaw(angles.y < 0 ? angles.y + 360.0f : angles.y);
}

void TutorialGame::PrintHelp() const {
    Debug::Print(inSelectionMode ? "Press Q to change to camera mode!" : "Press Q to change to select mode!",
                 Vector2(5, 85), HelpColour);
    Debug::Print(std::string("Mouse ray layers (M): ") + GetMouseMask().name, Vector2(5, 90), HelpColour);
    Debug::Print("WASD/SHIFT/SPACE move, K sight ray, L lock, F1 reset world, F2 reset camera", Vector2(5, 95),
                 HelpColour);
    if (selectionObject) {
        char text[96];
        std::snprintf(text, sizeof text, "Selected: %s (%.2f)", selectionObject->GetName().c_str(), selectionDistance);
        Debug::Print(text, Vector2(5, 5), InfoColour);
        Debug::Print(lockedObject ? "Press L to unlock object!" : "Press L to lock selected object!", Vector2(5, 80),
                     HelpColour);
    }
    if (seenObject) {
        Debug::Print("Sees: " + seenObject->GetName(), Vector2(5, 10), SeenColour);
    }
}

GameObject* TutorialGame::CastAndRecord(RayEvent::Source source, const Vector2& pixel, const Ray& ray,
                                        const RaycastSettings& settings, const Vector4& colour, RayCollision& collision) {
    const bool hit = world.RaycastClosest(ray, collision, settings);
    RayEvent e;
    e.frame = frame;
    e.source = source;
    e.mousePixel = pixel;
    e.ray = ray;
    e.maxDistance = settings.maxDistance;
    e.layerMask = settings.layerMask;
    e.hitFromInside = settings.hitFromInside;
    e.hit = hit;
    GameObject* object = hit ? static_cast<GameObject*>(collision.node) : nullptr;
    if (object) {
        e.objectName = object->GetName();
        e.objectID = object->GetWorldID();
        e.objectLayer = object->GetLayer();
        e.collision = collision;
        e.collision.node = nullptr;
    }
    pendingEvents.push_back(e);
    lastEvent = e;
    hasLastEvent = true;

    const Vector3 rayEnd = hit ? collision.collidedAt : ray.PointAt(world.GetMainCamera().GetFarPlane());
    Debug::DrawLine(ray.GetPosition(), rayEnd, colour, RayLineSeconds);
    return object;
}

std::vector<RayEvent> TutorialGame::TakeRayEvents() {
    std::vector<RayEvent> out;
    out.swap(pendingEvents);
    return out;
}

void TutorialGame::SetSelected(GameObject* o) {
    GameObject* previous = selectionObject;
    selectionObject = o;
    if (lockedObject && lockedObject != o) {
        lockedObject = nullptr;
    }
    if (o != previous) {
        SetSeen(nullptr);  // what the old selection could see says nothing about the new one
    }
    RefreshColour(previous);
    RefreshColour(o);
}

void TutorialGame::SetSeen(GameObject* o) {
    GameObject* previous = seenObject;
    seenObject = o;
    RefreshColour(previous);
    RefreshColour(o);
}

void TutorialGame::RefreshColour(GameObject* o) {
    // Selection wins over sight; otherwise the object's own colour comes back.
    if (!o) {
        return;
    }
    if (o == selectionObject) {
        o->SetColour(SelectedColour);
    } else if (o == seenObject) {
        o->SetColour(SeenColour);
    } else if (auto it = baseColours.find(o); it != baseColours.end()) {
        o->SetColour(it->second);
    }
}
