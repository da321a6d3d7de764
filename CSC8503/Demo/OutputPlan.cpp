#include "OutputPlan.h"

#include "DemoMessages.h"

#include <sys/stat.h>

#include <map>
#include <set>
#include <string_view>

using namespace NCL::CSC8503;
namespace fs = std::filesystem;

namespace {
    // A command that writes a file into --out (screenshot, pickmap): its name and what it is.
    struct OutputOf {
        const std::string* file = nullptr;  // null: the command writes nothing
        const char* what = "";
    };
    OutputOf Output(const ScriptCommand& c) {
        if (const auto* shot = std::get_if<Commands::Screenshot>(&c)) return {&shot->file, "screenshot"};
        if (const auto* pick = std::get_if<Commands::Pickmap>(&c)) return {&pick->file, "pickmap"};
        return {};
    }
    std::string Formatted(float v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') s.pop_back();
        return s;
    }
    fs::path Canonical(const fs::path& p) {
        std::error_code ec;
        fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
        return ec ? p.lexically_normal() : c.lexically_normal();
    }
}

std::vector<std::string> NCL::CSC8503::FailurePictures(const std::string& stem) {
    return {stem + ".actual.png", stem + ".expected.png", stem + ".diff.png"};
}

std::map<int, std::string> NCL::CSC8503::FailurePictureStems(const Script& script,
                                                             const std::vector<RunOutput>& runOutputs) {
    std::set<std::string> written;   // every other file of the run
    for (const RunOutput& r : runOutputs) written.insert(r.name);
    for (const ScriptCommand& c : script.commands) {
        if (const OutputOf o = Output(c); o.file) written.insert(*o.file);
    }
    std::map<int, std::string> stems;
    std::set<std::string> taken;
    for (const ScriptCommand& c : script.commands) {
        const auto* expect = std::get_if<Commands::ExpectImage>(&c);
        if (!expect) continue;
        // At most 242 bytes, so that "<stem>.expected.png" fits NAME_MAX (255); cut between characters.
        std::string base = fs::path(expect->golden).stem().string();
        if (base.size() > 242) {
            std::size_t cut = 242;
            while (cut > 0 && (static_cast<unsigned char>(base[cut]) & 0xC0) == 0x80) --cut;
            base.resize(cut);
        }
        std::string stem = base;
        for (int n = 2; taken.count(stem) != 0; ++n) {
            stem = base + "-" + std::to_string(n);
            for (const std::string& name : FailurePictures(stem)) {
                if (written.count(name) != 0) taken.insert(stem);   // try the next number
            }
        }
        taken.insert(stem);
        stems.emplace(PlaceOf(c).line, stem);
    }
    return stems;
}

std::string NCL::CSC8503::CheckScriptPlan(const Script& script, const std::vector<RunOutput>& runOutputs) {
    std::string problems;
    for (const ScriptCommand& c : script.commands) {
        const auto* click = std::get_if<Commands::Click>(&c);
        if (click && click->pixel &&
            (click->pixel->x >= static_cast<float>(script.windowWidth) ||
             click->pixel->y >= static_cast<float>(script.windowHeight))) {
            problems += Place(script, PlaceOf(c)) + ": click position (" + Formatted(click->pixel->x) + ", " +
                        Formatted(click->pixel->y) +
                        ") is not a pixel of the " + std::to_string(script.windowWidth) + "x" +
                        std::to_string(script.windowHeight) + " window (x 0 to " +
                        std::to_string(script.windowWidth - 1) + ", y 0 to " + std::to_string(script.windowHeight - 1) +
                        ")\n";
        }
    }
    // Every planned file: the run's own first (named by their option), then the script's (by line).
    struct Planned {
        std::string name;
        std::string head;  // "demo.txt:3:1: screenshot name 'a.png' "
        std::string who;   // "line 3", "--junit"
    };
    std::vector<Planned> planned;
    for (const RunOutput& r : runOutputs) {
        planned.push_back({r.name, r.option + ": name '" + r.name + "' ", r.option});
    }
    const std::map<int, std::string> stems = FailurePictureStems(script, runOutputs);
    for (const ScriptCommand& c : script.commands) {
        const std::string line = std::to_string(PlaceOf(c).line);
        if (const OutputOf o = Output(c); o.file) {
            planned.push_back({*o.file, Place(script, PlaceOf(c)) + ": " + o.what + " name '" + *o.file + "' ", "line " + line});
        } else if (std::holds_alternative<Commands::ExpectImage>(c)) {
            for (const std::string& name : FailurePictures(stems.at(PlaceOf(c).line))) {
                planned.push_back({name, Place(script, PlaceOf(c)) + ": expect image's failure picture '" + name + "' ",
                                   "line " + line + " (a failure picture of expect image)"});
            }
        }
    }
    std::map<std::string, const Planned*> files;    // name -> what writes it
    std::map<std::string, const Planned*> folders;  // folder prefix -> the first that uses it
    const std::string lock(Rendering::OutputFolder::LockFileName);
    for (const Planned& p : planned) {
        if (p.name == EventLogName || p.name == lock) {
            problems += p.head + "is the " + (p.name == EventLogName ? "event log's name" : "lock file's name") + "\n";
        }
        for (std::size_t slash = p.name.find('/'); slash != std::string::npos; slash = p.name.find('/', slash + 1)) {
            const std::string folder = p.name.substr(0, slash);
            const std::string component = folder.substr(folder.rfind('/') == std::string::npos ? 0 : folder.rfind('/') + 1);
            if (folder == EventLogName || component == lock) {
                problems += p.head + "uses '" + folder + "' as a folder, but that is the " +
                            (folder == EventLogName ? "event log's name" : "lock file's name") + "\n";
            } else if (const auto f = files.find(folder); f != files.end()) {
                problems += p.head + "uses '" + folder + "' as a folder, but " + f->second->who + " writes the file '" +
                            folder + "'\n";
            }
            folders.emplace(folder, &p);
        }
        if (const auto d = folders.find(p.name); d != folders.end() && d->second != &p) {
            problems += p.head + "is a file, but " + d->second->who + " writes '" + d->second->name +
                        "' inside it as a folder\n";
        }
        if (const auto f = files.find(p.name); f != files.end()) {
            problems += p.head + "is also written by " + f->second->who + "\n";
        }
        files.emplace(p.name, &p);
    }
    return problems;
}

std::string NCL::CSC8503::ResolveSceneDump(const std::string& dump, const std::string& outDir, const Script& script,
                                           SceneDumpTarget& target, const std::vector<RunOutput>& runOutputs) {
    const std::string head = "--dump-scene: '" + dump + "' ";
    const fs::path path(dump);
    const std::string leaf = path.filename().string();
    if (leaf.empty() || leaf == "." || leaf == "..") {
        return head + "names a folder; give a file name (e.g. scene.json)";
    }
    struct stat st {};
    if (::lstat(dump.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) {
            return head + "is a folder; give a file name (e.g. scene.json)";
        }
        if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) {
            return head + "exists and is not a regular file; not replaced";
        }
    }
    const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
    const fs::path canonicalParent = Canonical(parent);
    const fs::path canonicalOut = Canonical(outDir);
    target.folder = parent;
    target.name = leaf;
    target.inOutFolder = canonicalParent == canonicalOut;
    if (!target.inOutFolder) {
        std::error_code ec;
        if (!fs::is_directory(parent, ec)) {
            return head + "cannot be written: its folder '" + parent.string() + "' does not exist";
        }
    }
    const fs::path canonicalDump = canonicalParent / leaf;
    auto ownOutput = [&](const std::string& name) { return Canonical(canonicalOut / name) == canonicalDump; };
    if (ownOutput(EventLogName)) {
        return head + "is the run's own event log (" + (fs::path(outDir) / EventLogName).string() + ")";
    }
    if (ownOutput(std::string(Rendering::OutputFolder::LockFileName))) {
        return head + "is the run's lock file";
    }
    for (const ScriptCommand& c : script.commands) {
        if (const OutputOf o = Output(c); o.file && ownOutput(*o.file)) {
            return head + "is the run's own " + o.what + " '" + *o.file + "' (" + Place(script, PlaceOf(c)) + ")";
        }
    }
    for (const RunOutput& r : runOutputs) {
        if (ownOutput(r.name)) {
            return head + "is the run's own " + r.option + " file '" + r.name + "'";
        }
    }
    return {};
}

std::string NCL::CSC8503::CheckFolderPlan(const Script& script, const Rendering::OutputFolder& folder,
                                          const std::vector<RunOutput>& runOutputs) {
    std::string problems;
    for (const RunOutput& r : runOutputs) {
        if (const std::string why = folder.CheckName(r.name); !why.empty()) {
            problems += r.option + ": name '" + r.name + "' " + why + "\n";
        }
    }
    if (const std::string why = folder.CheckName(EventLogName); !why.empty()) {
        problems += folder.Display(EventLogName) + ": the event log " + why + "\n";
    }
    const std::map<int, std::string> stems = FailurePictureStems(script, runOutputs);
    for (const ScriptCommand& c : script.commands) {
        const OutputOf o = Output(c);
        if (o.file) {
            if (const std::string why = folder.CheckName(*o.file); !why.empty()) {
                problems += Place(script, PlaceOf(c)) + ": " + o.what + " name '" + *o.file + "' " + why + "\n";
            }
        } else if (std::holds_alternative<Commands::ExpectImage>(c)) {
            for (const std::string& name : FailurePictures(stems.at(PlaceOf(c).line))) {
                if (const std::string why = folder.CheckName(name); !why.empty()) {
                    problems += Place(script, PlaceOf(c)) + ": expect image's failure picture '" + name + "' " + why + "\n";
                }
            }
        }
    }
    return problems;
}
