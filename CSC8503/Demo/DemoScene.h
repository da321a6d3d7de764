#pragma once
// Which world a demo run plays in (--scene FILE, else the asset folder's Scenes/default.json),
// and the world as --dump-scene writes it, in the format a scene file reads back.
#include "DemoOptions.h"
#include "SceneFile.h"
#include "TutorialGame.h"
#include "Vector2.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace NCL::CSC8503 {
    // The scene of the run: `--scene` when given, else <assets>/Scenes/default.json (the seeded
    // world of seed 1234 as a file). Returns std::nullopt with `scene` set, else prints why and
    // returns BadUsage for a bad --scene file (a bad input), BadEnvironment for a bad default file.
    // `stopped` is asked while objects load (SceneStopCheck); a code from it ends the load with it.
    std::optional<ExitCode> LoadDemoScene(const DemoOptions& options, const std::filesystem::path& assets,
                                          std::shared_ptr<const SceneDescription>& scene,
                                          const std::function<std::optional<ExitCode>()>& stopped);

    // SceneToJson with each object's own colour (not its highlight) and OBJ paths relative to
    // the folder of `dumpFile`, so the dump reloads with --scene; two-space indented, newline.
    std::string DemoSceneDump(const TutorialGame& game, const Maths::Vector2& viewport, const std::string& dumpFile);
    // Why DemoSceneDump of `scene` to `dumpFile` would not reload: an OBJ path that, as written
    // from the dump's folder, is not UTF-8 (a folder named in another encoding); empty when none.
    std::string SceneDumpProblem(const SceneDescription& scene, const std::string& dumpFile);
}
