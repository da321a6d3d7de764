#include "FuzzTargets.h"

#include "SceneFile.h"
#include "SceneJson.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <string_view>
#include <unordered_set>

namespace SceneFuzzTarget {
    using namespace NCL;
    using namespace NCL::CSC8503;
    using namespace NCL::Maths;

    bool Finite(const Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

    // What every loaded scene must hold, whatever the text was.
    const char* Broken(const SceneDescription& scene) {
        std::unordered_set<std::string> names;
        for (const SceneObject& o : scene.objects) {
            if (o.name.empty() || o.name.size() > SceneLimits::MaxNameBytes || !names.insert(o.name).second) {
                return "an object name is empty, too long or repeated";
            }
            if (o.layer < 0 || o.layer > 31) return "a layer is outside 0..31";
            if (!Finite(o.position) || !Finite(o.scale)) return "a position or scale is not finite";
            const Quaternion& q = o.orientation;
            if (std::fabs(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w) - 1.0f) > 1e-4f) {
                return "an orientation is not unit length";
            }
            const SceneVolume& v = o.volume;
            const bool sized = v.type == VolumeType::Sphere || v.type == VolumeType::Capsule;
            if (sized && !(v.radius > 0.0f && v.radius <= SceneLimits::MaxSize)) return "a radius is out of range";
            if (v.type == VolumeType::Capsule && !(v.halfHeight >= v.radius)) return "a capsule is shorter than its radius";
            if ((v.type == VolumeType::AABB || v.type == VolumeType::OBB) &&
                !(v.halfDimensions.x > 0.0f && v.halfDimensions.y > 0.0f && v.halfDimensions.z > 0.0f)) {
                return "half dimensions are not positive";
            }
            if (v.type == VolumeType::Mesh && !v.mesh) return "a mesh volume has no mesh";
        }
        return nullptr;
    }
}  // namespace SceneFuzzTarget

int NCL::Fuzz::SceneTarget(const std::uint8_t* data, std::size_t size) {
    using namespace SceneFuzzTarget;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // OBJ paths resolve under a folder that does not exist: the loader's file errors, not the
    // fuzzer's file system.
    const SceneLoadResult r = ParseScene(text, "fuzz.json", "/nonexistent-ncl-fuzz");
    if (!r.Ok()) {
        if (!r.scene.objects.empty()) return Fail("a failed load returned objects");
        if (r.error.rfind("fuzz.json", 0) != 0) return Fail("an error does not start with the file's name");
        return 0;
    }
    if (const char* why = Broken(r.scene)) return Fail(why);
    // The world it makes dumps to JSON that loads back to as many objects.
    GameWorld world;
    AddSceneToWorld(r.scene, world);
    if (world.GetObjects().size() != r.scene.objects.size()) return Fail("the world lost objects");
    bool meshes = false;
    for (const SceneObject& o : r.scene.objects) meshes = meshes || o.volume.type == VolumeType::Mesh;
    if (!meshes) {   // (a mesh's OBJ would have to load again from the dump's folder)
        const std::string dumped = SceneToJson(world, Vector2(1, 1)).dump(2);
        const SceneLoadResult back = ParseScene(dumped, "fuzz.json", "/nonexistent-ncl-fuzz");
        if (!back.Ok() || back.scene.objects.size() != r.scene.objects.size()) {
            return Fail("the dump of a loaded scene does not load back");
        }
    }
    return 0;
}
