// Replays the fuzz seed corpora and every crash the fuzzers ever found (tests/fuzz/regressions/)
// through the fuzz targets, one test per file: FuzzReplay/File.KeepsEveryInvariant/<folder>_<target>_<file>.
// A broken invariant makes the target return non-zero (Fail() does not abort here), which fails
// that file's test with the file's path; a crash kills only that file's test, which CTest names.
// FuzzReplay.EveryFolderHasItsFiles checks how many files are replayed from each folder, so a
// missing, empty or unlisted folder fails instead of replaying nothing.
#include "FuzzTargets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace FuzzReplayTests {
    using Target = int (*)(const std::uint8_t*, std::size_t);

    struct Folder {
        const char* folder;   // corpus or regressions
        const char* target;   // script, image, json, obj, scene
        int files;            // how many inputs it holds: a file added or removed updates this
    };
    // Every folder the fuzzers and the replay use. regressions/ holds image crashes and scenes nested
    // 100,000 deep (once a stack overflow); adding regressions/<target>/ means a row here.
    constexpr Folder kFolders[] = {
        {"corpus", "script", 5},      {"corpus", "image", 8}, {"corpus", "json", 5},
        {"corpus", "obj", 7},         {"corpus", "scene", 8},  {"regressions", "image", 2},
        {"regressions", "scene", 3},
    };

    Target TargetNamed(const std::string& name) {
        if (name == "script") return NCL::Fuzz::ScriptTarget;
        if (name == "image") return NCL::Fuzz::ImageTarget;
        if (name == "json") return NCL::Fuzz::JsonTarget;
        if (name == "obj") return NCL::Fuzz::ObjTarget;
        if (name == "scene") return NCL::Fuzz::SceneTarget;
        return nullptr;
    }

    // The inputs of tests/fuzz/<folder>/<target>/, sorted; none when the folder is missing.
    std::vector<fs::path> FilesIn(const std::string& folder, const std::string& target) {
        const fs::path dir = fs::path(NCL_FUZZ_DIR) / folder / target;
        std::vector<fs::path> files;
        std::error_code ec;
        for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
            if (e.is_regular_file() && e.path().filename() != "README.md") {
                files.push_back(e.path());
            }
        }
        std::sort(files.begin(), files.end());
        return files;
    }

    struct Input {
        std::string target;
        fs::path path;
        std::string testName;   // <folder>_<target>_<file name>, letters, digits and '_' only
    };
    void PrintTo(const Input& input, std::ostream* os) { *os << input.path.string(); }

    std::vector<Input> AllInputs() {
        std::vector<Input> inputs;
        for (const Folder& f : kFolders) {
            for (const fs::path& p : FilesIn(f.folder, f.target)) {
                std::string name = std::string(f.folder) + "_" + f.target + "_" + p.filename().string();
                for (char& c : name) {
                    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                }
                inputs.push_back({f.target, p, name});
            }
        }
        return inputs;
    }

    class File : public testing::TestWithParam<Input> {};
}

using FuzzReplayTests::File;
using FuzzReplayTests::Input;

TEST_P(File, KeepsEveryInvariant) {
    const Input& input = GetParam();
    const FuzzReplayTests::Target target = FuzzReplayTests::TargetNamed(input.target);
    ASSERT_NE(target, nullptr) << input.target;
    std::ifstream in(input.path, std::ios::binary);
    ASSERT_TRUE(in) << input.path << ": cannot read";
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "replaying %s\n", input.path.string().c_str());
    NCL::Fuzz::SetAbortOnFailure(false);
    EXPECT_EQ(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0)
        << input.path.string() << ": fuzz-" << input.target << " broke an invariant (its reason is on stderr)";
}

INSTANTIATE_TEST_SUITE_P(FuzzReplay, File, testing::ValuesIn(FuzzReplayTests::AllInputs()),
                         [](const testing::TestParamInfo<Input>& info) { return info.param.testName; });

TEST(FuzzReplay, EveryFolderHasItsFiles) {
    // Each listed folder exists and holds exactly its count; no folder goes unlisted.
    int expected = 0;
    std::set<std::string> listed;
    for (const FuzzReplayTests::Folder& f : FuzzReplayTests::kFolders) {
        const fs::path dir = fs::path(NCL_FUZZ_DIR) / f.folder / f.target;
        EXPECT_TRUE(fs::is_directory(dir)) << dir << " is missing";
        EXPECT_EQ(FuzzReplayTests::FilesIn(f.folder, f.target).size(), static_cast<std::size_t>(f.files))
            << dir << ": replayed this many files, expected " << f.files << " (kFolders)";
        EXPECT_GT(f.files, 0) << dir << ": an empty folder replays nothing";
        expected += f.files;
        listed.insert(std::string(f.folder) + "/" + f.target);
    }
    for (const char* folder : {"corpus", "regressions"}) {
        for (const fs::directory_entry& e : fs::directory_iterator(fs::path(NCL_FUZZ_DIR) / folder)) {
            if (e.is_directory()) {
                const std::string name = std::string(folder) + "/" + e.path().filename().string();
                EXPECT_TRUE(listed.count(name)) << name << " is not replayed: add it to kFolders";
            }
        }
    }
    EXPECT_EQ(FuzzReplayTests::AllInputs().size(), static_cast<std::size_t>(expected));
}

TEST(FuzzReplay, FailReturnsNonZeroOrAborts) {
    NCL::Fuzz::SetAbortOnFailure(false);
    EXPECT_EQ(NCL::Fuzz::Fail("probe"), 1);
    EXPECT_DEATH(
        {
            NCL::Fuzz::SetAbortOnFailure(true);
            NCL::Fuzz::Fail("probe");
        },
        "fuzz invariant broken: probe");
}

TEST(FuzzReplay, EmptyInputIsHarmless) {
    const std::uint8_t none = 0;
    NCL::Fuzz::SetAbortOnFailure(false);
    EXPECT_EQ(NCL::Fuzz::ScriptTarget(&none, 0), 0);
    EXPECT_EQ(NCL::Fuzz::ImageTarget(&none, 0), 0);
    EXPECT_EQ(NCL::Fuzz::JsonTarget(&none, 0), 0);
    EXPECT_EQ(NCL::Fuzz::ObjTarget(&none, 0), 0);
}
