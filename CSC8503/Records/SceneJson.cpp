#include "SceneJson.h"

#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "OBBVolume.h"
#include "SphereVolume.h"

#include <nlohmann/json.hpp>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using nlohmann::json;

namespace {
    json Vec(const Vector3& v) { return json::array({v.x, v.y, v.z}); }
    json Vec(const Vector2& v) { return json::array({v.x, v.y}); }
    json Quat(const Quaternion& q) { return json::array({q.x, q.y, q.z, q.w}); }

    // A name as a JSON string that dump() can always write: nlohmann::json throws on invalid
    // UTF-8 at dump time, so each bad byte becomes U+FFFD here, once, where the text is made.
    json Name(const std::string& name) {
        json j = name;
        try {
            (void)j.dump();
            return j;
        } catch (const json::exception&) {
            return json::parse(json(name).dump(-1, ' ', false, json::error_handler_t::replace));
        }
    }

    json VolumeToJson(const CollisionVolume* v) {
        if (!v) {
            return nullptr;
        }
        json j = {{"type", VolumeTypeName(v->type)}};
        switch (v->type) {
            case VolumeType::AABB:
                j["halfDimensions"] = Vec(static_cast<const AABBVolume*>(v)->GetHalfDimensions());
                break;
            case VolumeType::OBB:
                j["halfDimensions"] = Vec(static_cast<const OBBVolume*>(v)->GetHalfDimensions());
                break;
            case VolumeType::Sphere:
                j["radius"] = static_cast<const SphereVolume*>(v)->GetRadius();
                break;
            case VolumeType::Capsule:
                j["halfHeight"] = static_cast<const CapsuleVolume*>(v)->GetHalfHeight();
                j["radius"] = static_cast<const CapsuleVolume*>(v)->GetRadius();
                break;
            default:
                break;
        }
        return j;
    }
}

json NCL::CSC8503::SceneToJson(const GameWorld& world, const Vector2& viewport) {
    const Camera& c = world.GetMainCamera();
    json objects = json::array();
    for (const auto& o : world.GetObjects()) {
        const Transform& t = o->GetTransform();
        objects.push_back({{"name", Name(o->GetName())},
                           {"id", o->GetWorldID()},
                           {"layer", o->GetLayer()},
                           {"active", o->IsActive()},
                           {"volume", VolumeToJson(o->GetBoundingVolume())},
                           {"position", Vec(t.GetPosition())},
                           {"orientation", Quat(t.GetOrientation())},
                           {"scale", Vec(t.GetScale())}});
    }
    return {{"camera",
             {{"position", Vec(c.GetPosition())},
              {"pitch", c.GetPitch()},
              {"yaw", c.GetYaw()},
              {"fov", c.GetFieldOfVision()},
              {"near", c.GetNearPlane()},
              {"far", c.GetFarPlane()},
              {"viewport", Vec(viewport)}}},
            {"objects", std::move(objects)}};
}

json NCL::CSC8503::RayEventToJson(const RayEvent& e) {
    json j = {{"frame", e.frame},
              {"source", RayEventSourceName(e.source)},
              {"origin", Vec(e.ray.GetPosition())},
              {"direction", Vec(e.ray.GetDirection())},
              {"settings",
               {{"maxDistance", e.maxDistance},
                {"layerMask", e.layerMask},
                {"hitFromInside", e.hitFromInside}}}};
    j["mousePixel"] = e.source == RayEvent::Source::Mouse ? Vec(e.mousePixel) : json(nullptr);
    if (e.hit) {
        j["hit"] = {{"object", Name(e.objectName)},
                    {"id", e.objectID},
                    {"layer", e.objectLayer},
                    {"distance", e.collision.rayDistance},
                    {"point", Vec(e.collision.collidedAt)},
                    {"normal", Vec(e.collision.normal)}};
    } else {
        j["hit"] = nullptr;
    }
    return j;
}
