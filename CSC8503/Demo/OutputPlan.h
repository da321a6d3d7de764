#pragma once
// The plan of a run's outputs, checked as a whole before the first frame, so that a run never
// stops part-way over a name it could have refused at the start.
#include "OutputFolder.h"
#include "ScriptParser.h"

#include <filesystem>
#include <map>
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

    // The files a failing `expect image` line writes into --out: <stem>.actual.png,
    // <stem>.expected.png and (same size only) <stem>.diff.png.
    std::vector<std::string> FailurePictures(const std::string& stem);
    // Each `expect image` line's stem, by line: the golden's file name without .png (its first 242
    // bytes, so every picture's name fits NAME_MAX); a line whose
    // stem an earlier line has gets <stem>-2, -3, ... (the first whose pictures nothing else writes).
    std::map<int, std::string> FailurePictureStems(const Script& script, const std::vector<RunOutput>& runOutputs = {});

    // The script alone (exit 2): a name used as both a file and a folder, a folder component equal
    // to the event log's or the lock file's name, a click outside the window's pixels; the run's
    // own outputs and the failure pictures of `expect image` take part. Every problem, one "file:line:column: ..." line each; "" when sound.
    std::string CheckScriptPlan(const Script& script, const std::vector<RunOutput>& runOutputs = {});

    struct SceneDumpTarget {
        std::filesystem::path folder;  // the folder the dump is written into
        std::string name;              // the file name inside it
        bool inOutFolder = false;      // that folder is --out
    };
    // "" and `target` filled when --dump-scene `dump` can be written, else the reason (exit 2):
    // not a folder, device or FIFO; its folder existing (or --out); none of the run's own outputs.
    std::string ResolveSceneDump(const std::string& dump, const std::string& outDir, const Script& script,
                                 SceneDumpTarget& target, const std::vector<RunOutput>& runOutputs = {});

    // Against the opened folder (exit 4): every name within its NAME_MAX and PATH_MAX, no link or
    // file where a sub-folder goes, no folder where a file goes. Problems one a line; "" when sound.
    std::string CheckFolderPlan(const Script& script, const Rendering::OutputFolder& folder,
                                const std::vector<RunOutput>& runOutputs = {});
}
