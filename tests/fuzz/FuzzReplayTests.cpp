// Replays the fuzz seed corpora and every crash the fuzzers ever found (tests/fuzz/regressions/)
// through the fuzz targets; a target that crashes fails the test (the process dies, naming the
// file on stderr first), one that returns passes.
#include "FuzzTargets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace FuzzReplayTests {
    using Target = int (*)(const std::uint8_t*, std::size_t);

    // Runs every file under tests/fuzz/<folder>/<name>/ through `target`; returns how many.
    int ReplayFolder(const std::string& folder, const std::string& name, Target target) {
        const fs::path dir = fs::path(NCL_FUZZ_DIR) / folder / name;
        if (!fs::is_directory(dir)) {
            return 0;
        }
        std::vector<fs::path> files;
        for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
            if (e.is_regular_file() && e.path().filename() != "README.md") {
                files.push_back(e.path());
            }
        }
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            std::ifstream in(f, std::ios::binary);
            const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            std::fprintf(stderr, "replaying %s\n", f.string().c_str());
            EXPECT_EQ(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0) << f;
        }
        return static_cast<int>(files.size());
    }
}

using FuzzReplayTests::ReplayFolder;

TEST(FuzzReplay, ScriptCorpusAndRegressions) {
    EXPECT_GT(ReplayFolder("corpus", "script", NCL::Fuzz::ScriptTarget), 0);
    ReplayFolder("regressions", "script", NCL::Fuzz::ScriptTarget);
}

TEST(FuzzReplay, ImageCorpusAndRegressions) {
    EXPECT_GT(ReplayFolder("corpus", "image", NCL::Fuzz::ImageTarget), 0);
    ReplayFolder("regressions", "image", NCL::Fuzz::ImageTarget);
}

TEST(FuzzReplay, JsonCorpusAndRegressions) {
    EXPECT_GT(ReplayFolder("corpus", "json", NCL::Fuzz::JsonTarget), 0);
    ReplayFolder("regressions", "json", NCL::Fuzz::JsonTarget);
}

TEST(FuzzReplay, ObjCorpusAndRegressions) {
    EXPECT_GT(ReplayFolder("corpus", "obj", NCL::Fuzz::ObjTarget), 0);
    ReplayFolder("regressions", "obj", NCL::Fuzz::ObjTarget);
}

TEST(FuzzReplay, EmptyInputIsHarmless) {
    const std::uint8_t none = 0;
    EXPECT_EQ(NCL::Fuzz::ScriptTarget(&none, 0), 0);
    EXPECT_EQ(NCL::Fuzz::ImageTarget(&none, 0), 0);
    EXPECT_EQ(NCL::Fuzz::JsonTarget(&none, 0), 0);
    EXPECT_EQ(NCL::Fuzz::ObjTarget(&none, 0), 0);
}
