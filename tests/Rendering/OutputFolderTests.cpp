// OutputFolder: every write relative to one directory descriptor, by atomic replacement, never
// through a link; the lock, the stale-temporary sweep and the folder-still-there check.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "DroppedUid.h"
#include "OutputFolder.h"
#include "ScratchDirectory.h"

using NCL::Rendering::CheckNameLimits;
using NCL::Rendering::IsTemporaryName;
using NCL::Rendering::OutputFolder;
using NCL::Rendering::PendingFile;
using NCL::Rendering::Status;
using NCL::Rendering::TemporaryName;
namespace fs = std::filesystem;

namespace OutputFolderTests {

    std::string Contents(const fs::path& path) {
        std::ifstream file(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    }
    void Put(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

    std::unique_ptr<OutputFolder> Opened(const fs::path& path) {
        std::unique_ptr<OutputFolder> folder;
        const Status s = OutputFolder::Open(path, true, folder);
        EXPECT_TRUE(s.IsOk()) << s.Message();
        return folder;
    }

    int Temporaries(const fs::path& dir) {
        int n = 0;
        for (const auto& e : fs::recursive_directory_iterator(dir)) {
            n += IsTemporaryName(e.path().filename().string()) ? 1 : 0;
        }
        return n;
    }

    // Runs each test twice: with openat2 where the kernel has it, and with the O_NOFOLLOW walk.
    class OutputFolderBoth : public testing::TestWithParam<bool> {
    protected:
        void SetUp() override { OutputFolder::UseOpenat2(GetParam()); }
        void TearDown() override { OutputFolder::UseOpenat2(true); }
    };

    TEST(OutputFolderNames, TemporaryName_FixedLength_RoundTrips) {
        // 8 hex digits of PID and counter each: 26 bytes whatever they are.
        EXPECT_EQ(TemporaryName(1, 0), ".ncl-00000001-00000000.tmp");
        EXPECT_EQ(TemporaryName(0x7fffffff, 0xffffffffu).size(), 26u);
        pid_t pid = 0;
        EXPECT_TRUE(IsTemporaryName(TemporaryName(4242, 7), &pid));
        EXPECT_EQ(pid, 4242);
        EXPECT_FALSE(IsTemporaryName(".ncl-0000000g-00000000.tmp"));
        EXPECT_FALSE(IsTemporaryName(".ncl-00000001-00000000.tmpx"));
        EXPECT_FALSE(IsTemporaryName(".a.png.tmp.12.0"));
    }

    TEST(OutputFolderNames, CheckNameLimits_NameMaxAndPathMax) {
        // A 14-byte NAME_MAX (old System V file systems): "abcdefghij.png" (14) fits, 15 does not.
        EXPECT_EQ(CheckNameLimits("abcdefghij.png", 14, 4096, 10), "");
        EXPECT_EQ(CheckNameLimits("d/abcdefghijk.png", 14, 4096, 10),
                  "has a component of 15 bytes; this folder allows NAME_MAX (14)");
        // PATH_MAX 64 with a 50-byte folder: 50 + '/' + 12 + NUL = 64 fits, one byte more does not.
        EXPECT_EQ(CheckNameLimits("abcdefgh.png", 255, 64, 50), "");
        EXPECT_EQ(CheckNameLimits("abcdefghi.png", 255, 64, 50),
                  "makes a path of 64 bytes; this system allows PATH_MAX (64) including the final NUL");
    }

    TEST_P(OutputFolderBoth, WriteFile_CreatesSubfolders_LeavesNoTemporary) {
        ScratchDirectory::Scratch dir;
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        ASSERT_TRUE(folder->WriteFile("a/b/c.png", "xyz", 3).IsOk());
        EXPECT_EQ(Contents(dir.path / "out/a/b/c.png"), "xyz");
        EXPECT_EQ(Temporaries(dir.path), 0);
    }

    TEST_P(OutputFolderBoth, LinkedSubfolder_IsRefused_NothingWrittenOutside) {
        // out/sub -> elsewhere, made after the folder was opened (as another process could).
        ScratchDirectory::Scratch dir;
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        fs::create_directory(dir.path / "elsewhere");
        fs::create_directory_symlink("../elsewhere", dir.path / "out/sub");
        const Status s = folder->WriteFile("sub/new/x.png", "x", 1);
        ASSERT_FALSE(s.IsOk());
        EXPECT_EQ(s.Message(), (dir.path / "out").string() + "/sub: is a symbolic link; outputs are never written through links");
        EXPECT_TRUE(fs::is_empty(dir.path / "elsewhere"));
        EXPECT_NE(folder->CheckName("sub/new/x.png").find("is a symbolic link"), std::string::npos);
    }

    TEST_P(OutputFolderBoth, FileWhereAFolderGoes_IsNamed) {
        ScratchDirectory::Scratch dir;
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        Put(dir.path / "out/events.jsonl", "{}\n");
        const Status s = folder->WriteFile("events.jsonl/x.png", "x", 1);
        ASSERT_FALSE(s.IsOk());
        EXPECT_EQ(s.Message(), (dir.path / "out").string() + "/events.jsonl: is a file, not a folder");
    }

    INSTANTIATE_TEST_SUITE_P(Openat2AndWalk, OutputFolderBoth, testing::Values(true, false),
                             [](const testing::TestParamInfo<bool>& p) { return p.param ? "openat2" : "nofollow_walk"; });

    TEST(OutputFolder, SymlinkHardLinkAndFifo_AreReplaced_TargetsUntouched) {
        ScratchDirectory::Scratch dir;
        Put(dir.path / "victim", "precious\n");
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        fs::create_symlink("../victim", dir.path / "out/link.png");
        fs::create_hard_link(dir.path / "victim", dir.path / "out/hard.png");
        ASSERT_EQ(::mkfifo((dir.path / "out/fifo.png").c_str(), 0644), 0);
        for (const char* name : {"link.png", "hard.png", "fifo.png"}) {
            ASSERT_TRUE(folder->WriteFile(name, "new", 3).IsOk()) << name;
            EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir.path / "out" / name))) << name;
            EXPECT_EQ(Contents(dir.path / "out" / name), "new") << name;
        }
        EXPECT_EQ(Contents(dir.path / "victim"), "precious\n");
        EXPECT_EQ(fs::hard_link_count(dir.path / "victim"), 1u);
    }

    TEST(OutputFolder, CreateStream_ReplacesTheName_ThenAppends) {
        ScratchDirectory::Scratch dir;
        Put(dir.path / "victim", "precious\n");
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        fs::create_symlink("../victim", dir.path / "out/events.jsonl");
        int fd = -1;
        ASSERT_TRUE(folder->CreateStream("events.jsonl", fd).IsOk());
        ASSERT_GE(fd, 0);
        ASSERT_EQ(::write(fd, "a\n", 2), 2);
        ::close(fd);
        EXPECT_EQ(Contents(dir.path / "out/events.jsonl"), "a\n");
        EXPECT_EQ(Contents(dir.path / "victim"), "precious\n");
        EXPECT_EQ(Temporaries(dir.path), 0);
    }

    TEST(OutputFolder, FolderAtTheName_IsRefused) {
        ScratchDirectory::Scratch dir;
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        fs::create_directory(dir.path / "out/a.png");
        EXPECT_EQ(folder->CheckName("a.png"), "cannot be written: " + (dir.path / "out").string() + "/a.png is a folder");
        EXPECT_FALSE(folder->WriteFile("a.png", "x", 1).IsOk());
        EXPECT_EQ(Temporaries(dir.path), 0);
    }

    TEST(OutputFolder, DeviceAtTheName_IsRefused_NotReplaced) {
        // A character device at the name (root: a copy of /dev/null made in the scratch folder;
        // others: /dev/null itself, in a folder they cannot write): a writer that renamed over it
        // would replace the device node; it is refused first and stays a character device.
        ScratchDirectory::Scratch dir;
        fs::path folderPath = "/dev";
        if (::geteuid() == 0) {
            folderPath = dir.path;
            ASSERT_EQ(::mknod((dir.path / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << std::strerror(errno);
        }
        std::unique_ptr<OutputFolder> folder;
        ASSERT_TRUE(OutputFolder::Open(folderPath, false, folder).IsOk());
        const Status s = folder->WriteFile("null", "x", 1);
        EXPECT_EQ(s.Message(), (folderPath / "null").string() + ": exists and is a device or socket; not replaced");
        struct stat st {};
        ASSERT_EQ(::stat((folderPath / "null").c_str(), &st), 0);
        EXPECT_TRUE(S_ISCHR(st.st_mode));
    }

    TEST(OutputFolder, SecondLock_IsRefused_NamingThePID) {
        ScratchDirectory::Scratch dir;
        auto first = Opened(dir.path / "out");
        auto second = Opened(dir.path / "out");
        ASSERT_TRUE(first && second);
        ASSERT_TRUE(first->Lock().IsOk());
        const Status s = second->Lock();
        ASSERT_FALSE(s.IsOk());
        EXPECT_NE(s.Message().find("another run (PID " + std::to_string(::getpid()) + ")"), std::string::npos) << s.Message();
        first.reset();  // released and removed
        EXPECT_FALSE(fs::exists(dir.path / "out" / std::string(OutputFolder::LockFileName)));
        EXPECT_TRUE(second->Lock().IsOk());
    }

    TEST(OutputFolder, LockFileThatIsALink_IsReplaced_TargetUntouched) {
        ScratchDirectory::Scratch dir;
        Put(dir.path / "victim", "precious\n");
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        fs::create_symlink("../victim", dir.path / "out" / std::string(OutputFolder::LockFileName));
        ASSERT_TRUE(folder->Lock().IsOk());
        EXPECT_EQ(Contents(dir.path / "victim"), "precious\n");
    }

    TEST(OutputFolder, StaleTemporaries_OfDeadProcesses_AreRemoved) {
        // PID 0x7ffffffe is above any pid_max Linux allows (4194304), so no process has it.
        ScratchDirectory::Scratch dir;
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        fs::create_directory(dir.path / "out/sub");
        Put(dir.path / "out/sub" / TemporaryName(0x7ffffffe, 1), "x");
        Put(dir.path / "out" / TemporaryName(::getppid(), 1), "live");
        Put(dir.path / "out/.other.tmp", "kept");
        EXPECT_EQ(folder->RemoveStaleTemporaries(), 1);
        EXPECT_FALSE(fs::exists(dir.path / "out/sub" / TemporaryName(0x7ffffffe, 1)));
        EXPECT_TRUE(fs::exists(dir.path / "out" / TemporaryName(::getppid(), 1)));
        EXPECT_TRUE(fs::exists(dir.path / "out/.other.tmp"));
    }

    TEST(OutputFolder, MovedOrRemoved_IsNoticed_NothingRecreated) {
        ScratchDirectory::Scratch dir;
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        ASSERT_TRUE(folder->CheckStillThere().IsOk());
        fs::rename(dir.path / "out", dir.path / "gone");
        Status s = folder->WriteFile("a.png", "x", 1);
        ASSERT_FALSE(s.IsOk());
        EXPECT_NE(s.Message().find("the output folder was moved or replaced during the run"), std::string::npos) << s.Message();
        EXPECT_FALSE(fs::exists(dir.path / "out"));
        EXPECT_FALSE(fs::exists(dir.path / "gone/a.png"));
        fs::remove_all(dir.path / "gone");
        s = folder->CheckStillThere();
        EXPECT_NE(s.Message().find("the output folder was removed during the run"), std::string::npos) << s.Message();
    }

    // Removed after the file was begun and before its rename: the commit's failure says why
    // (Robustness.OutRemovedMidRun once caught a run there, as "rename failed: No such file").
    TEST(OutputFolder, RemovedBeforeTheCommit_IsNoticed) {
        ScratchDirectory::Scratch dir;
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        PendingFile file;
        ASSERT_TRUE(folder->BeginFile("a.png", file).IsOk());
        ASSERT_TRUE(file.Write("x", 1).IsOk());
        fs::remove_all(dir.path / "out");
        const Status s = file.Commit();
        ASSERT_FALSE(s.IsOk());
        EXPECT_NE(s.Message().find("a.png: not written: "), std::string::npos) << s.Message();
        EXPECT_NE(s.Message().find("the output folder was removed during the run"), std::string::npos) << s.Message();
        EXPECT_FALSE(fs::exists(dir.path / "out"));
    }

    TEST(OutputFolder, FileSizeLimit_IsNamed_NoTemporaryLeft) {
        ScratchDirectory::Scratch dir;
        auto folder = Opened(dir.path / "out");
        ASSERT_TRUE(folder);
        rlimit saved{};
        ::getrlimit(RLIMIT_FSIZE, &saved);
        const auto previous = std::signal(SIGXFSZ, SIG_IGN);
        rlimit lowered = saved;
        lowered.rlim_cur = 1000;
        ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &lowered), 0);
        const std::string big(4000, 'x');
        const Status s = folder->WriteFile("big.png", big.data(), big.size());
        ::setrlimit(RLIMIT_FSIZE, &saved);
        std::signal(SIGXFSZ, previous);
        ASSERT_FALSE(s.IsOk());
        EXPECT_NE(s.Message().find("big.png: file size limit exceeded (RLIMIT_FSIZE)"), std::string::npos) << s.Message();
        EXPECT_FALSE(fs::exists(dir.path / "out/big.png"));
        EXPECT_EQ(Temporaries(dir.path), 0);
    }

    TEST(OutputFolder, DanglingLinkAsTheFolder_IsNamed) {
        ScratchDirectory::Scratch dir;
        fs::create_symlink("nowhere", dir.path / "out");
        std::unique_ptr<OutputFolder> folder;
        const Status s = OutputFolder::Open(dir.path / "out", true, folder);
        ASSERT_FALSE(s.IsOk());
        EXPECT_NE(s.Message().find("is a symbolic link to 'nowhere', which does not exist"), std::string::npos) << s.Message();
        EXPECT_FALSE(fs::exists(dir.path / "nowhere"));
    }

    TEST(OutputFolder, UnwritableFolder_Unprivileged_SaysPermissionDenied) {
        // A mode-555 folder; as root the write runs under uid 65534 (DroppedUid.h).
        DroppedUid::Scratch scratch;
        ASSERT_TRUE(scratch.Ok()) << scratch.error;
        const DroppedUid::Outcome r = DroppedUid::RunUnprivileged([&]() -> std::string {
            const fs::path out = scratch.path / "ro";
            std::unique_ptr<OutputFolder> folder;
            if (Status s = OutputFolder::Open(out, true, folder); !s) return "open: " + s.Message();
            ::chmod(out.c_str(), 0555);
            return folder->WriteFile("a.png", "x", 1).Message();
        });
        ASSERT_TRUE(r.ran) << r.error;
        EXPECT_EQ(r.output, (scratch.path / "ro").string() + "/a.png: cannot create temporary file: Permission denied");
    }
}  // namespace OutputFolderTests
