// Scene descriptions (SceneFile.h) turned into world objects.
#include "SceneFile.h"

#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "MeshVolume.h"
#include "OBBVolume.h"
#include "SphereVolume.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace {
    std::unique_ptr<CollisionVolume> MakeVolume(const SceneVolume& v) {
        switch (v.type) {
            case VolumeType::AABB: return std::make_unique<AABBVolume>(v.halfDimensions);
            case VolumeType::OBB: return std::make_unique<OBBVolume>(v.halfDimensions);
            case VolumeType::Sphere: return std::make_unique<SphereVolume>(v.radius);
            case VolumeType::Capsule: return std::make_unique<CapsuleVolume>(v.halfHeight, v.radius);
            case VolumeType::Mesh: return std::make_unique<MeshVolume>(v.mesh, v.cullBackFaces, v.obj);
            default: return nullptr;
        }
    }
}

void NCL::CSC8503::PlaceSceneCamera(const SceneCamera& c, Camera& out) {
    out.SetPosition(c.position)
        .SetPitch(c.pitch)
        .SetYaw(c.yaw)
        .SetFieldOfVision(c.fov)
        .SetNearPlane(c.nearPlane)
        .SetFarPlane(c.farPlane);
}

void NCL::CSC8503::AddSceneToWorld(const SceneDescription& scene, GameWorld& world) {
    for (const SceneObject& s : scene.objects) {
        auto o = std::make_unique<GameObject>(s.name);
        if (auto volume = MakeVolume(s.volume)) {
            o->SetBoundingVolume(std::move(volume));
        }
        o->GetTransform().SetPosition(s.position).SetOrientation(s.orientation).SetScale(s.scale);
        o->SetColour(s.colour);
        o->SetLayer(s.layer);
        o->SetActive(s.active);
        world.AddGameObject(std::move(o));
    }
}
