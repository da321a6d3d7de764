#include "SceneFile.h"

#include "EditDistance.h"
#include "InputFile.h"
#include "MeshFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
    // A broken rule: the JSON pointer of the value and what is wrong with it.
    struct SceneError {
        std::string pointer;
        std::string rule;
    };
    struct LoadStopped {
        std::size_t objects;   // converted before the stop check said stop
    };
    [[noreturn]] void Broken(const std::string& pointer, const std::string& rule) { throw SceneError{pointer, rule}; }

    std::string PointerToken(const std::string& key) {   // RFC 6901: '~' -> ~0, '/' -> ~1
        std::string out;
        for (char c : key) {
            out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
        }
        return out;
    }

    // A value as the message quotes it: at most 40 bytes of its JSON, "..." when cut, written by
    // an explicit walk that stops there (a value 100,000 arrays deep is never serialised whole).
    std::string Shown(const json& v) {
        constexpr std::size_t limit = 40;
        std::string s;
        struct Open {
            const json* container;
            json::const_iterator next;
        };
        std::vector<Open> open;
        const json* value = &v;
        while (s.size() <= limit) {
            if (value) {
                if (value->is_array() || value->is_object()) {
                    s += value->is_array() ? '[' : '{';
                    open.push_back({value, value->cbegin()});
                } else if (value->is_number_float() && !std::isfinite(value->get<double>())) {
                    const double d = value->get<double>();
                    s += std::isnan(d) ? "nan" : d > 0 ? "inf" : "-inf";
                } else if (value->is_string() && value->get_ref<const std::string&>().size() > limit) {
                    s += json(value->get_ref<const std::string&>().substr(0, limit)).dump(-1, ' ', false,
                                                                                         json::error_handler_t::replace);
                } else {
                    s += value->dump(-1, ' ', false, json::error_handler_t::replace);
                }
                value = nullptr;
                continue;
            }
            if (open.empty()) break;
            Open& top = open.back();
            if (top.next == top.container->cend()) {
                s += top.container->is_array() ? ']' : '}';
                open.pop_back();
                continue;
            }
            if (top.next != top.container->cbegin()) s += ',';
            if (top.container->is_object()) {
                s += json(top.next.key()).dump(-1, ' ', false, json::error_handler_t::replace) + ':';
            }
            value = &*top.next;
            ++top.next;
        }
        return s.size() > limit ? s.substr(0, limit - 3) + "..." : s;
    }

    // A name or key as a message quotes it: at most 40 bytes, cut on a UTF-8 boundary, "..." when cut.
    std::string Excerpt(std::string_view name) {
        constexpr std::size_t limit = 40;
        if (name.size() <= limit) return std::string(name);
        std::size_t cut = limit - 3;
        while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
        return std::string(name.substr(0, cut)) + "...";
    }

    std::string Format(double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        return buf;
    }

    // Every key of `o` must be one of `known`; else "unknown field" with the nearest known one.
    void OnlyKnown(const json& o, const std::string& at, std::span<const std::string_view> known) {
        for (const auto& [key, value] : o.items()) {
            bool found = false;
            for (std::string_view k : known) {
                found = found || k == key;
            }
            if (!found) {
                const auto near = ClosestName(key, known);
                Broken(at + "/" + PointerToken(key),
                       "unknown field '" + Excerpt(key) + "'" + (near ? " (did you mean '" + std::string(*near) + "'?)" : ""));
            }
        }
    }

    const json& Object(const json& v, const std::string& at) {
        if (!v.is_object()) Broken(at, "must be an object, got " + Shown(v));
        return v;
    }

    float Number(const json& v, const std::string& at) {
        if (!v.is_number()) Broken(at, "must be a number, got " + Shown(v));
        const double d = v.get<double>();
        if (!std::isfinite(d)) Broken(at, "must be a finite number, got " + Shown(v));
        if (std::fabs(d) > FLT_MAX) Broken(at, "is beyond float range, got " + Shown(v));
        return static_cast<float>(d);
    }

    float Size(const json& v, const std::string& at) {   // a volume size: (0, MaxSize]
        const float f = Number(v, at);
        if (!(f > 0.0f)) Broken(at, "must be > 0, got " + Shown(v));
        if (f > SceneLimits::MaxSize) Broken(at, "must be <= " + Format(SceneLimits::MaxSize) + ", got " + Shown(v));
        return f;
    }

    float InRange(const json& v, const std::string& at, float lo, float hi) {
        const float f = Number(v, at);
        if (f < lo || f > hi) Broken(at, "must be from " + Format(lo) + " to " + Format(hi) + ", got " + Shown(v));
        return f;
    }

    template <std::size_t N>
    std::array<float, N> Numbers(const json& v, const std::string& at) {
        if (!v.is_array() || v.size() != N) {
            Broken(at, "must be an array of " + std::to_string(N) + " numbers, got " + Shown(v));
        }
        std::array<float, N> out{};
        for (std::size_t i = 0; i < N; ++i) {
            out[i] = Number(v[i], at + "/" + std::to_string(i));
        }
        return out;
    }

    Vector3 Vec3(const json& v, const std::string& at) {
        const auto a = Numbers<3>(v, at);
        return Vector3(a[0], a[1], a[2]);
    }

    bool Bool(const json& v, const std::string& at) {
        if (!v.is_boolean()) Broken(at, "must be true or false, got " + Shown(v));
        return v.get<bool>();
    }

    constexpr std::string_view kTopFields[] = {"camera", "objects"};
    constexpr std::string_view kCameraFields[] = {"position", "pitch", "yaw", "fov", "near", "far", "viewport"};
    constexpr std::string_view kObjectFields[] = {"name",   "id",    "layer", "active", "volume",
                                                  "position", "orientation", "euler", "scale", "colour"};
    constexpr std::string_view kVolumeTypes[] = {"AABB", "OBB", "Sphere", "Capsule", "Mesh"};

    SceneCamera ReadCamera(const json& c) {
        const std::string at = "/camera";
        OnlyKnown(Object(c, at), at, kCameraFields);
        SceneCamera out;
        if (c.contains("position")) out.position = Vec3(c["position"], at + "/position");
        if (c.contains("pitch")) out.pitch = InRange(c["pitch"], at + "/pitch", -90.0f, 90.0f);
        if (c.contains("yaw")) out.yaw = Number(c["yaw"], at + "/yaw");
        if (c.contains("fov")) {
            out.fov = Number(c["fov"], at + "/fov");
            if (!(out.fov > 0.0f && out.fov < 180.0f)) Broken(at + "/fov", "must be > 0 and < 180, got " + Shown(c["fov"]));
        }
        if (c.contains("near")) out.nearPlane = Size(c["near"], at + "/near");
        if (c.contains("far")) out.farPlane = Number(c["far"], at + "/far");
        if (!(out.farPlane > out.nearPlane)) {
            Broken(at + "/far", "must be > near (" + Format(out.nearPlane) + "), got " + Format(out.farPlane));
        }
        if (c.contains("viewport")) {   // written by the dump; the window is the script's or --size
            for (float side : Numbers<2>(c["viewport"], at + "/viewport")) {
                if (side < 0.0f) Broken(at + "/viewport", "must not be negative, got " + Shown(c["viewport"]));
            }
        }
        return out;
    }

    // Meshes by absolute path, each file read once however many objects use it.
    using MeshCache = std::unordered_map<std::string, std::shared_ptr<const TriangleMesh>>;

    SceneVolume ReadVolume(const json& v, const std::string& at, const fs::path& baseDir, MeshCache& meshes) {
        SceneVolume out;
        if (v.is_null()) return out;
        Object(v, at);
        if (!v.contains("type")) Broken(at, "needs a \"type\": AABB, OBB, Sphere, Capsule or Mesh");
        const json& type = v["type"];
        const std::string t = type.is_string() ? type.get<std::string>() : std::string();
        auto allow = [&](std::initializer_list<std::string_view> fields) {
            std::vector<std::string_view> known{"type"};
            known.insert(known.end(), fields);
            OnlyKnown(v, at, known);
            for (std::string_view f : fields) {
                if (f != "cullBackFaces" && !v.contains(f)) {
                    Broken(at, "a " + t + " volume needs \"" + std::string(f) + "\"");
                }
            }
        };
        if (t == "AABB" || t == "OBB") {
            allow({"halfDimensions"});
            out.type = t == "AABB" ? VolumeType::AABB : VolumeType::OBB;
            const auto d = Numbers<3>(v["halfDimensions"], at + "/halfDimensions");
            for (int i = 0; i < 3; ++i) {
                Size(v["halfDimensions"][i], at + "/halfDimensions/" + std::to_string(i));
            }
            out.halfDimensions = Vector3(d[0], d[1], d[2]);
        } else if (t == "Sphere") {
            allow({"radius"});
            out.type = VolumeType::Sphere;
            out.radius = Size(v["radius"], at + "/radius");
        } else if (t == "Capsule") {
            allow({"halfHeight", "radius"});
            out.type = VolumeType::Capsule;
            out.radius = Size(v["radius"], at + "/radius");
            out.halfHeight = Size(v["halfHeight"], at + "/halfHeight");
            if (out.halfHeight < out.radius) {
                Broken(at + "/halfHeight", "must be >= radius (" + Format(out.radius) + ", centre to tip), got " +
                                               Shown(v["halfHeight"]));
            }
        } else if (t == "Mesh") {
            allow({"obj", "cullBackFaces"});
            out.type = VolumeType::Mesh;
            if (!v["obj"].is_string() || v["obj"].get<std::string>().empty()) {
                Broken(at + "/obj", "must be an OBJ file's path, got " + Shown(v["obj"]));
            }
            if (v.contains("cullBackFaces")) out.cullBackFaces = Bool(v["cullBackFaces"], at + "/cullBackFaces");
            out.obj = fs::absolute(baseDir / v["obj"].get<std::string>()).lexically_normal().string();
            auto [it, inserted] = meshes.try_emplace(out.obj);
            if (inserted) {
                std::string error;
                if (!LoadMeshFile(out.obj, it->second, error)) {
                    meshes.erase(it);
                    Broken(at + "/obj", error);
                }
            }
            out.mesh = it->second;
        } else {
            const auto near = type.is_string() ? ClosestName(t, kVolumeTypes) : std::nullopt;
            Broken(at + "/type", "must be AABB, OBB, Sphere, Capsule or Mesh, got " + Shown(type) +
                                     (near ? " (did you mean '" + std::string(*near) + "'?)" : ""));
        }
        return out;
    }

    Quaternion ReadOrientation(const json& v, const std::string& at) {
        const auto q = Numbers<4>(v, at);
        const double length = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] +
                                        double(q[3]) * q[3]);
        if (length == 0.0) Broken(at, "the quaternion [x, y, z, w] is zero; the identity is [0, 0, 0, 1]");
        if (std::fabs(length - 1.0) > SceneLimits::UnitTolerance) {
            Broken(at, "must be a unit quaternion [x, y, z, w] (|q| within " + Format(SceneLimits::UnitTolerance) +
                           " of 1), got |q| = " + Format(length));
        }
        return Quaternion(q[0], q[1], q[2], q[3]).Normalised();
    }

    struct Loader {
        std::string fileName;
        fs::path baseDir;
        SceneDescription scene;
        MeshCache meshes;
        std::unordered_map<std::string, std::size_t> names;
        const SceneStopCheck& stop;

        void ReadObject(const json& o, std::size_t index) {
            const std::string at = "/objects/" + std::to_string(index);
            OnlyKnown(Object(o, at), at, kObjectFields);
            SceneObject out;
            if (!o.contains("name")) Broken(at, "needs a \"name\"");
            const json& name = o["name"];
            if (!name.is_string() || name.get_ref<const std::string&>().empty() ||
                name.get_ref<const std::string&>().size() > SceneLimits::MaxNameBytes) {
                Broken(at + "/name", "must be a string of 1 to " + std::to_string(SceneLimits::MaxNameBytes) +
                                         " bytes, got " + Shown(name));
            }
            out.name = name.get<std::string>();
            if (auto [it, inserted] = names.try_emplace(out.name, index); !inserted) {
                Broken(at + "/name", "duplicate name '" + Excerpt(out.name) + "' (first at /objects/" +
                                         std::to_string(it->second) + ")");
            }
            if (o.contains("id") && !(o["id"].is_number_integer() && o["id"].get<std::int64_t>() >= 0)) {
                Broken(at + "/id", "must be an integer >= 0 (ids are given in file order; this one is ignored), got " +
                                       Shown(o["id"]));
            }
            if (o.contains("layer")) {
                const json& l = o["layer"];
                if (!l.is_number_integer() || l.get<std::int64_t>() < 0 || l.get<std::int64_t>() > 31) {
                    Broken(at + "/layer", "must be an integer from 0 to 31, got " + Shown(l));
                }
                out.layer = l.get<int>();
            }
            if (o.contains("active")) out.active = Bool(o["active"], at + "/active");
            if (o.contains("volume")) out.volume = ReadVolume(o["volume"], at + "/volume", baseDir, meshes);
            if (o.contains("position")) out.position = Vec3(o["position"], at + "/position");
            if (o.contains("orientation") && o.contains("euler")) {
                Broken(at + "/euler", "give \"orientation\" (a quaternion) or \"euler\", not both");
            }
            if (o.contains("orientation")) out.orientation = ReadOrientation(o["orientation"], at + "/orientation");
            if (o.contains("euler")) {   // [pitch, yaw, roll] in degrees, as Quaternion::EulerAnglesToQuaternion
                const Vector3 e = Vec3(o["euler"], at + "/euler");
                out.orientation = Quaternion::EulerAnglesToQuaternion(e.x, e.y, e.z).Normalised();
            }
            if (o.contains("scale")) out.scale = Vec3(o["scale"], at + "/scale");
            if (o.contains("colour")) {
                const auto c = Numbers<4>(o["colour"], at + "/colour");
                for (int i = 0; i < 4; ++i) {
                    InRange(o["colour"][i], at + "/colour/" + std::to_string(i), 0.0f, 1.0f);
                }
                out.colour = Vector4(c[0], c[1], c[2], c[3]);
            }
            scene.objects.push_back(std::move(out));
        }

        // Parses `text`, converting each element of "objects" as it completes and dropping its JSON.
        void Parse(std::string_view text) {
            std::string topKey;
            bool inObjects = false;
            bool sawObjects = false;
            std::size_t index = 0;
            std::vector<std::vector<std::string>> keys;   // keys seen, per open object depth
            json::parser_callback_t callback = [&](int depth, json::parse_event_t event, json& parsed) -> bool {
                using E = json::parse_event_t;
                const auto d = static_cast<std::size_t>(depth);
                if (event == E::object_start) {
                    if (keys.size() < d + 2) keys.resize(d + 2);
                    keys[d + 1].clear();
                } else if (event == E::key) {
                    const std::string& k = parsed.get_ref<const std::string&>();
                    if (keys.size() <= d) keys.resize(d + 1);
                    for (const std::string& seen : keys[d]) {
                        if (seen == k) {
                            const std::string prefix = depth == 1   ? ""
                                                       : depth == 2 ? "/" + PointerToken(topKey)
                                                       : inObjects  ? "/objects/" + std::to_string(index)
                                                                    : "";
                            Broken(prefix + "/" + PointerToken(k), "duplicate field '" + Excerpt(k) + "'");
                        }
                    }
                    keys[d].push_back(k);
                    if (depth == 1) topKey = k;
                } else if (depth == 1 && topKey == "objects" && event == E::array_start) {
                    inObjects = sawObjects = true;
                } else if (depth == 1 && event == E::array_end) {
                    inObjects = false;
                }
                if (depth == 2 && inObjects &&
                    (event == E::object_end || event == E::array_end || event == E::value)) {
                    if (index >= SceneLimits::MaxObjects) {
                        Broken("/objects/" + std::to_string(index),
                               "more than " + std::to_string(SceneLimits::MaxObjects) +
                                   " objects; a scene may hold at most " + std::to_string(SceneLimits::MaxObjects));
                    }
                    ReadObject(parsed, index++);
                    if (stop && index % SceneLimits::StopCheckObjects == 0 && stop()) throw LoadStopped{index};
                    return false;   // converted: not kept in the tree
                }
                return true;
            };
            const json top = json::parse(text.begin(), text.end(), callback);
            if (!top.is_object()) Broken("", "the scene must be a JSON object {\"camera\": ..., \"objects\": [...]}");
            OnlyKnown(top, "", kTopFields);
            if (!top.contains("objects") || !top["objects"].is_array() || !sawObjects) {
                Broken(top.contains("objects") ? "/objects" : "", top.contains("objects")
                                                                      ? "must be an array, got " + Shown(top["objects"])
                                                                      : "needs \"objects\": [...]");
            }
            if (top.contains("camera")) scene.camera = ReadCamera(top["camera"]);
        }
    };

    // Accepts everything; remembers where parsing failed and the token there.
    struct FailurePlace : json::json_sax_t {
        std::size_t position = 0;
        std::string token;
        bool failed = false;
        bool null() override { return true; }
        bool boolean(bool) override { return true; }
        bool number_integer(number_integer_t) override { return true; }
        bool number_unsigned(number_unsigned_t) override { return true; }
        bool number_float(number_float_t, const string_t&) override { return true; }
        bool string(string_t&) override { return true; }
        bool binary(binary_t&) override { return true; }
        bool start_object(std::size_t) override { return true; }
        bool key(string_t&) override { return true; }
        bool end_object() override { return true; }
        bool start_array(std::size_t) override { return true; }
        bool end_array() override { return true; }
        bool parse_error(std::size_t at, const std::string& last, const json::exception&) override {
            position = at;
            token = last;
            failed = true;
            return false;
        }
    };

    // The 0-based offset and text of the number that overflowed, from the parser's own position.
    std::optional<std::pair<std::size_t, std::string>> FirstOverflow(std::string_view text) {
        FailurePlace place;
        json::sax_parse(text.begin(), text.end(), &place);
        if (!place.failed || place.token.size() > place.position) return std::nullopt;
        return std::make_pair(place.position - place.token.size(), place.token);
    }

    // Line and column (1-based, bytes) of the byte at 0-based `offset`.
    std::string LineColumn(std::string_view text, std::size_t offset) {
        offset = std::min(offset, text.size());
        std::size_t line = 1, lineStart = 0;
        for (std::size_t i = 0; i < offset; ++i) {
            if (text[i] == '\n') {
                ++line;
                lineStart = i + 1;
            }
        }
        return std::to_string(line) + ":" + std::to_string(offset - lineStart + 1);
    }
}

SceneLoadResult NCL::CSC8503::ParseScene(std::string_view text, const std::string& fileName, const fs::path& baseDir,
                                         const SceneStopCheck& stop) {
    Loader loader{fileName, baseDir, {}, {}, {}, stop};
    SceneLoadResult result;
    try {
        loader.Parse(text);
        result.scene = std::move(loader.scene);
    } catch (const LoadStopped& e) {
        result.stopped = true;
        result.error = fileName + ": /objects/" + std::to_string(e.objects) + ": loading stopped, as asked";
    } catch (const SceneError& e) {
        result.error = fileName + ": " + (e.pointer.empty() ? "/" : e.pointer) + ": " + e.rule;
    } catch (const json::parse_error& e) {
        // e.byte: 1-based count of the bytes read when the error was found (the offending byte).
        std::string what = e.what();
        const std::size_t colon = what.find(": ", what.find("parse error"));
        what = colon == std::string::npos ? what : what.substr(colon + 2);
        result.error = fileName + ":" + LineColumn(text, e.byte == 0 ? 0 : e.byte - 1) + ": " + what;
    } catch (const json::out_of_range& e) {
        // 406, "number overflow parsing '1e999'": the DOM parser drops the place, a SAX pass over
        // the same text reports it (the end of the token; a scene number must be a finite float).
        const std::optional<std::pair<std::size_t, std::string>> at = FirstOverflow(text);
        result.error = at ? fileName + ":" + LineColumn(text, at->first) + ": number '" + Excerpt(at->second) +
                                "' is not a finite number (beyond float range)"
                          : fileName + ": " + e.what();
    } catch (const std::bad_alloc&) {
        result.error = fileName + ": out of memory while reading the scene";
    } catch (const json::exception& e) {
        result.error = fileName + ": " + e.what();
    }
    return result;
}

SceneLoadResult NCL::CSC8503::LoadSceneFile(const fs::path& path, const SceneStopCheck& stop) {
    static_assert(SceneLimits::MaxFileBytes == Rendering::SceneInput.maxBytes);
    SceneLoadResult result;
    std::string text;
    if (const Rendering::Status read = Rendering::ReadInputFile(path, Rendering::SceneInput, text); !read) {
        result.error = read.Message();
        return result;
    }
    return ParseScene(text, path.string(), path.parent_path(), stop);
}
