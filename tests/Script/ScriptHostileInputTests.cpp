// Hostile scripts and files: each gets a clear message naming the place, quickly, and nothing
// escapes as an exception or an assert.
#include "ScriptParser.h"

#include "DroppedUid.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace ScriptHostileInputTests {
    std::string Errors(std::string_view text) {
        return ParseScript(text, "bad.txt").ErrorText();
    }

    // A scratch file under the system temp folder, removed with the object.
    struct TempFile {
        std::filesystem::path path;
        explicit TempFile(std::string_view contents) {
            path = std::filesystem::temp_directory_path() /
                   ("script_hostile_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".txt");
            std::ofstream(path, std::ios::binary) << contents;
        }
        ~TempFile() {
            std::error_code ec;
            std::filesystem::remove(path, ec);
        }
        static inline int counter = 0;
    };
}

using ScriptHostileInputTests::Errors;
using ScriptHostileInputTests::TempFile;

TEST(ScriptHostileInput, EmptyFileIsAnError) {
    EXPECT_EQ(Errors(""), "bad.txt: the script has no commands\n");
    EXPECT_EQ(Errors("# only comments\n\n   \n"), "bad.txt: the script has no commands\n");
}

TEST(ScriptHostileInput, NulByteNamesLineAndColumnAndStops) {
    const std::string text = std::string("wait 1\nwa") + '\0' + "it 1\nclik\n";
    EXPECT_EQ(Errors(text), "bad.txt:2:3: NUL byte; this looks like a binary file, not a script\n");
}

TEST(ScriptHostileInput, BinaryGarbageGivesOneError) {
    std::string bytes;
    for (int i = 0; i < 4096; ++i) {
        bytes += static_cast<char>((i * 37 + 11) & 0xFF);
    }
    const ScriptParseResult r = ParseScript(bytes, "bad.txt");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_NE(r.errors[0].message.find("NUL byte"), std::string::npos);
}

TEST(ScriptHostileInput, ControlCharacterIsNamed) {
    EXPECT_EQ(Errors("wait 1\ntap \x07Q\n"), "bad.txt:2:5: control character 0x07; a script is plain text\n");
    EXPECT_EQ(Errors("wait 1\rwait 2\n"), "bad.txt:1:7: control character 0x0D; a script is plain text\n");
}

TEST(ScriptHostileInput, ByteOrderMarkIsSkipped) {
    const ScriptParseResult r = ParseScript("\xEF\xBB\xBFwait 2\n", "bom.txt");
    ASSERT_TRUE(r.Ok()) << r.ErrorText();
    EXPECT_EQ(std::get<Commands::Wait>(r.script.commands[0]).frames, 2);
}

TEST(ScriptHostileInput, TenMegabyteLineIsRejectedQuickly) {
    const std::string text = "wait 1\n" + std::string(10u << 20, 'a') + "\nwait 1\n";
    const auto start = std::chrono::steady_clock::now();
    const std::string errors = Errors(text);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(errors, "bad.txt:2:1: line is 10485760 bytes long; a script line may be at most 4096 bytes\n");
    EXPECT_LT(seconds, 1.0);   // one memchr over 10 MB; a generous bound for slow CI machines
}

TEST(ScriptHostileInput, LongestAllowedLineIsAccepted) {
    const std::string line = "wait 1" + std::string(4096 - 6, ' ');
    EXPECT_EQ(Errors(line + "\n"), "");
    EXPECT_NE(Errors(line + " \n"), "");
}

TEST(ScriptHostileInput, ManyErrorsStopAtTheCap) {
    std::string text;
    for (int i = 0; i < 1000; ++i) {
        text += "clik\n";
    }
    const ScriptParseResult r = ParseScript(text, "bad.txt");
    ASSERT_EQ(r.errors.size(), ScriptLimits::MaxErrors + 1);
    EXPECT_EQ(r.errors.back().ToString(), "bad.txt: too many errors; stopped after 50");
}

TEST(ScriptHostileInput, HugeTokenIsQuotedShort) {
    const std::string token(4000, 'z');
    EXPECT_EQ(Errors(token), "bad.txt:1:1: unknown command '" + std::string(40, 'z') + "...'\n");
}

TEST(ScriptHostileInput, MissingFileNamesPathAndReason) {
    const std::string path = "/nonexistent_dir_for_script_tests/missing.txt";
    const ScriptParseResult r = LoadScript(path);
    EXPECT_EQ(r.ErrorText(), path + ": cannot read script: No such file or directory\n");
}

TEST(ScriptHostileInput, DirectoryIsNotAScript) {
    const std::string path = std::filesystem::temp_directory_path().string();
    const ScriptParseResult r = LoadScript(path);
    EXPECT_EQ(r.ErrorText(), path + ": cannot read script: Is a directory\n");
}

TEST(ScriptHostileInput, UnreadableFileNamesPathAndReason) {
    // A script with mode ---------, loaded by a user other than root (root reads files whatever
    // their mode, so as root the load runs under uid 65534).
    DroppedUid::Scratch dir;
    ASSERT_TRUE(dir.Ok()) << dir.error;
    const std::filesystem::path path = dir.path / "unreadable.txt";
    std::ofstream(path, std::ios::binary) << "wait 1\n";
    std::filesystem::permissions(path, std::filesystem::perms::none);
    const DroppedUid::Outcome loaded = DroppedUid::RunUnprivileged([&] {
        const ScriptParseResult r = LoadScript(path.string());
        return r.Ok() ? std::string("loaded") : r.ErrorText();
    });
    ASSERT_TRUE(loaded.ran) << loaded.error;
    EXPECT_EQ(loaded.output, path.string() + ": cannot read script: Permission denied\n");
}

TEST(ScriptHostileInput, FileParsesLikeText) {
    TempFile file("window 320 200\nclick LEFT 10 10\n");
    const ScriptParseResult r = LoadScript(file.path.string());
    ASSERT_TRUE(r.Ok()) << r.ErrorText();
    EXPECT_EQ(r.script.fileName, file.path.string());
    EXPECT_EQ(r.script.windowWidth, 320);
    ASSERT_EQ(r.script.commands.size(), 2u);
}

TEST(ScriptHostileInput, FileErrorsNameTheFile) {
    TempFile file("wait 1\nclik\n");
    EXPECT_EQ(LoadScript(file.path.string()).ErrorText(),
              file.path.string() + ":2:1: unknown command 'clik' (did you mean 'click'?)\n");
}

TEST(ScriptHostileInput, DeviceIsNotAScript) {
    if (!std::filesystem::exists("/dev/zero")) {
        GTEST_SKIP() << "no /dev/zero";
    }
    const ScriptParseResult r = LoadScript("/dev/zero");
    EXPECT_EQ(r.ErrorText(), "/dev/zero: cannot read script: it is a character device, not a regular file\n");
}

TEST(ScriptHostileInput, OversizedTextIsRejectedWhole) {
    const std::string text(ScriptLimits::MaxScriptBytes + 1, '\n');
    EXPECT_EQ(Errors(text), "bad.txt: the script is 67108865 bytes; at most 67108864 bytes are allowed\n");
}
