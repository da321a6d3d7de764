#include "DemoScene.h"

#include "DemoMessages.h"
#include "SceneJson.h"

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

std::string NCL::CSC8503::DemoSceneDump(const TutorialGame& game, const Maths::Vector2& viewport,
                                        const std::string& dumpFile) {
    SceneJsonOptions options;
    options.relativeTo = fs::absolute(fs::path(dumpFile)).parent_path();
    options.colour = [&game](const GameObject& o) { return game.BaseColour(o); };
    return SceneToJson(game.GetWorld(), viewport, options).dump(2) + "\n";
}
