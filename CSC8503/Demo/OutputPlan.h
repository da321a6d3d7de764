#pragma once
// The plan of a run's outputs, checked as a whole before the first frame, so that a run never
// stops part-way over a name it could have refused at the start.
//   CheckScriptPlan: the script alone (exit 2, nothing written): a name used as both a file and a
//     folder ("a.png" and "a.png/b.png"), a folder component equal to the event log's or the lock
//     file's name, a click outside the window's pixels (0 <= x < width, 0 <= y < height).
//     Duplicates were decided by the parser: a name may be written once per run; a second
//     screenshot or pickmap of the same name is refused ("... is already used on line N").
//   ResolveSceneDump: --dump-scene (exit 2): not a folder (".", "x/", an existing folder), not a
//     device or FIFO, its folder existing (or being --out itself, which the run creates), and not
//     one of the run's own outputs (events.jsonl, the lock file, a screenshot or pickmap).
//   CheckFolderPlan: against the opened output folder (exit 4): every name within NAME_MAX and
//     PATH_MAX of that folder, no existing link or file where a sub-folder goes, no folder where
//     a file goes (events.jsonl included).
#include "OutputFolder.h"
#include "ScriptParser.h"

#include <filesystem>
#include <string>
#include <vector>

namespace NCL::CSC8503 {
    inline constexpr const char* EventLogName = "events.jsonl";

    // A file the run writes besides the script's screenshots and pickmaps and the event log: the
    // report, the JUnit file, the video. `option` names it in messages ("--junit").
    struct RunOutput {
        std::string name;    // inside --out
        std::string option;  // "--report", "--junit", "--video"
    };

    // Every problem, one "file:line:column: ..." line each ("" when the plan is sound). The run's
    // own outputs take part: none may share a name with another output or use one as a folder.
    std::string CheckScriptPlan(const Script& script, const std::vector<RunOutput>& runOutputs = {});

    struct SceneDumpTarget {
        std::filesystem::path folder;  // the folder the dump is written into
        std::string name;              // the file name inside it
        bool inOutFolder = false;      // that folder is --out
    };
    // "" and `target` filled when --dump-scene `dump` can be written, else the reason.
    std::string ResolveSceneDump(const std::string& dump, const std::string& outDir, const Script& script,
                                 SceneDumpTarget& target, const std::vector<RunOutput>& runOutputs = {});

    std::string CheckFolderPlan(const Script& script, const Rendering::OutputFolder& folder,
                                const std::vector<RunOutput>& runOutputs = {});
}
