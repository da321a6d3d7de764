#include "DemoScene.h"

#include "DemoMessages.h"
#include "SceneJson.h"
#include "TextEscape.h"

#include <nlohmann/json.hpp>

#include <cstdio>

using namespace NCL;
using namespace NCL::CSC8503;
namespace fs = std::filesystem;

std::optional<ExitCode> NCL::CSC8503::LoadDemoScene(const DemoOptions& options, const fs::path& assets,
                                std::shared_ptr<const SceneDescription>& scene,
                                const std::function<std::optional<ExitCode>()>& stopped) {
    const bool given = !options.scene.empty();
    const fs::path path = given ? fs::path(options.scene) : (assets / "Scenes" / "default.json").lexically_normal();
    std::optional<ExitCode> stop;
    SceneLoadResult loaded = LoadSceneFile(path, [&] {
        stop = stopped ? stopped() : std::nullopt;
        return stop.has_value();
    });
    if (loaded.stopped) {
        return stop;
    }
    if (!loaded.Ok()) {
        SayError("%s\n", loaded.error.c_str());
        return given ? ExitCode::BadUsage : ExitCode::BadEnvironment;
    }
    scene = std::make_shared<const SceneDescription>(std::move(loaded.scene));
    return std::nullopt;
}

namespace {
    fs::path DumpFolder(const std::string& dumpFile) { return fs::absolute(fs::path(dumpFile)).parent_path(); }
}

std::string NCL::CSC8503::DemoSceneDump(const TutorialGame& game, const Maths::Vector2& viewport,
                                        const std::string& dumpFile) {
    SceneJsonOptions options;
    options.relativeTo = DumpFolder(dumpFile);
    options.colour = [&game](const GameObject& o) { return game.BaseColour(o); };
    return SceneToJson(game.GetWorld(), viewport, options).dump(2) + "\n";
}

std::string NCL::CSC8503::SceneDumpProblem(const SceneDescription& scene, const std::string& dumpFile) {
    const fs::path folder = DumpFolder(dumpFile);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        if (o.volume.type != VolumeType::Mesh) continue;
        if (const std::string path = SceneFilePath(o.volume.obj, folder); !IsValidUtf8(path)) {
            return "--dump-scene: '" + dumpFile + "' cannot name the mesh of /objects/" + std::to_string(i) + " ('" +
                   o.name + "'): its path from the dump's folder, '" + path +
                   "', is not UTF-8, and a scene file is JSON text; write the dump where that path is text "
                   "(beside the mesh), or rename the folder";
        }
    }
    return {};
}
