#include "FuzzTargets.h"

#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "SceneJson.h"
#include "SphereVolume.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <memory>
#include <string>

namespace JsonFuzzTarget {
    using namespace NCL;
    using namespace NCL::CSC8503;
    using namespace NCL::Maths;

    // Reads the fuzz input as a stream of values; past the end, everything reads as zero.
    struct Bytes {
        const std::uint8_t* data;
        std::size_t size;
        std::size_t at = 0;

        std::uint8_t U8() { return at < size ? data[at++] : 0; }
        float F32() {   // any bit pattern: NaN, infinities, denormals
            std::uint32_t bits = 0;
            for (int i = 0; i < 4; ++i) {
                bits = (bits << 8) | U8();
            }
            float f;
            std::memcpy(&f, &bits, sizeof f);
            return f;
        }
        Vector3 V3() {
            const float x = F32(), y = F32(), z = F32();
            return Vector3(x, y, z);
        }
        std::string Text() {   // any bytes, invalid UTF-8 included
            const std::size_t n = U8() % 24;
            std::string s;
            for (std::size_t i = 0; i < n; ++i) {
                s += static_cast<char>(U8());
            }
            return s;
        }
    };

    // Writes `j` as the demo does and checks that the text parses back to an object (0), or Fail()s.
    int CheckRoundTrip(const nlohmann::json& j, int indent) {
        const std::string text = j.dump(indent);   // as EventLog (-1) and --dump-scene (2) write it
        const nlohmann::json back = nlohmann::json::parse(text, nullptr, false);
        const bool oneLine = text.find('\n') == std::string::npos;
        if (back.is_discarded() || !back.is_object() || (indent < 0 && !oneLine)) {
            return NCL::Fuzz::Fail("written JSON does not parse back to one object");
        }
        return 0;
    }
}  // namespace JsonFuzzTarget

int NCL::Fuzz::JsonTarget(const std::uint8_t* data, std::size_t size) {
    using namespace JsonFuzzTarget;
    Bytes in{data, size};
    GameWorld world;
    world.GetMainCamera().SetPosition(in.V3()).SetPitch(in.F32()).SetYaw(in.F32());
    const int objects = in.U8() % 8;
    for (int i = 0; i < objects; ++i) {
        auto o = std::make_unique<GameObject>(in.Text());
        o->SetLayer(static_cast<int>(in.U8()) - 128);
        o->SetActive(in.U8() & 1);
        switch (in.U8() % 5) {
            case 0: o->SetBoundingVolume(std::make_unique<AABBVolume>(in.V3())); break;
            case 1: o->SetBoundingVolume(std::make_unique<OBBVolume>(in.V3())); break;
            case 2: o->SetBoundingVolume(std::make_unique<SphereVolume>(in.F32())); break;
            case 3: {
                const float h = in.F32();
                o->SetBoundingVolume(std::make_unique<CapsuleVolume>(h, in.F32()));
                break;
            }
            default: break;   // no volume
        }
        o->GetTransform().SetPosition(in.V3()).SetScale(in.V3());
        world.AddGameObject(std::move(o));
    }
    if (const int failed = CheckRoundTrip(SceneToJson(world, Vector2(in.F32(), in.F32())), 2)) {
        return failed;
    }

    while (in.at < in.size) {
        RayEvent e;
        e.frame = static_cast<int>(in.U8()) << 16 | in.U8();
        e.source = (in.U8() & 1) ? RayEvent::Source::Sight : RayEvent::Source::Mouse;
        e.mousePixel = Vector2(in.F32(), in.F32());
        const Vector3 origin = in.V3();
        e.ray = Ray(origin, in.V3());
        e.maxDistance = in.F32();
        e.layerMask = static_cast<LayerMask>(in.U8()) << 24 | in.U8();
        e.hitFromInside = in.U8() & 1;
        e.hit = in.U8() & 1;
        e.objectName = in.Text();
        e.objectID = static_cast<int>(in.U8()) - 1;
        e.objectLayer = in.U8() % 32;
        e.collision.rayDistance = in.F32();
        e.collision.collidedAt = in.V3();
        e.collision.normal = in.V3();
        if (const int failed = CheckRoundTrip(RayEventToJson(e), -1)) {
            return failed;
        }
    }
    return 0;
}
