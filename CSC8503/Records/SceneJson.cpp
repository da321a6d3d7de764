#include "SceneJson.h"

#include "CollisionVolume.h"

#include <nlohmann/json.hpp>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using nlohmann::json;

namespace {
    json Vec(const Vector3& v) { return json::array({v.x, v.y, v.z}); }
    json Vec(const Vector2& v) { return json::array({v.x, v.y}); }
    json Quat(const Quaternion& q) { return json::array({q.x, q.y, q.z, q.w}); }
    json Vec(const Vector4& v) { return json::array({v.x, v.y, v.z, v.w}); }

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

    // A volume's size values (CollisionVolume::Describe) as members of a JSON object.
    class JsonVolumeWriter final : public VolumeWriter {
    public:
        JsonVolumeWriter(json& out, const std::filesystem::path& relativeTo) : out(out), relativeTo(relativeTo) {}
        void Number(const char* key, float value) override { out[key] = value; }
        void Vector(const char* key, const Vector3& value) override { out[key] = Vec(value); }
        void Flag(const char* key, bool value) override { out[key] = value; }
        void File(const char* key, const std::string& path) override { out[key] = Name(SceneFilePath(path, relativeTo)); }

    private:
        json& out;
        std::filesystem::path relativeTo;
    };

    json VolumeToJson(const CollisionVolume* v, const std::filesystem::path& relativeTo) {
        if (!v) {
            return nullptr;
        }
        json j = {{"type", VolumeTypeName(v->type)}};
        JsonVolumeWriter writer(j, relativeTo);
        v->Describe(writer);
        return j;
    }
}

std::string NCL::CSC8503::SceneFilePath(const std::string& path, const std::filesystem::path& relativeTo) {
    // Relative to the dump's folder (a scene file resolves it from its own folder).
    const std::filesystem::path p(path);
    if (relativeTo.empty() || !p.is_absolute()) {
        return p.generic_string();
    }
    const std::filesystem::path relative = p.lexically_relative(std::filesystem::absolute(relativeTo).lexically_normal());
    return (relative.empty() ? p : relative).generic_string();
}

json NCL::CSC8503::SceneToJson(const GameWorld& world, const Vector2& viewport, const SceneJsonOptions& options) {
    const Camera& c = world.GetMainCamera();
    const std::filesystem::path relativeTo =
        options.relativeTo.empty() ? options.relativeTo : std::filesystem::absolute(options.relativeTo).lexically_normal();
    json objects = json::array();
    for (const auto& o : world.GetObjects()) {
        const Transform& t = o->GetTransform();
        objects.push_back({{"name", Name(o->GetName())},
                           {"id", o->GetWorldID()},
                           {"layer", o->GetLayer()},
                           {"active", o->IsActive()},
                           {"volume", VolumeToJson(o->GetBoundingVolume(), relativeTo)},
                           {"position", Vec(t.GetPosition())},
                           {"orientation", Quat(t.GetOrientation())},
                           {"scale", Vec(t.GetScale())},
                           {"colour", Vec(options.colour ? options.colour(*o) : o->GetColour())}});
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
