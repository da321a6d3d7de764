// WriteFileAtomically: the complete file or nothing, and a failure that names the path and why.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "AtomicFile.h"
#include "DroppedUid.h"
#include "PendingFile.h"
#include "ScratchDirectory.h"

using NCL::Rendering::IsTemporaryName;
using NCL::Rendering::Status;
using NCL::Rendering::WriteFileAtomically;

namespace AtomicFileTests {
    std::string Contents(const std::filesystem::path& path) {
        std::ifstream file(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    }

    Status Write(const std::filesystem::path& path, const std::string& text) {
        return WriteFileAtomically(path, text.data(), text.size());
    }

    // Lowers RLIMIT_FSIZE for the scope, with SIGXFSZ ignored so that an oversized write fails
    // with EFBIG instead of ending the process: a real write error without a full disk.
    class FileSizeLimit {
    public:
        explicit FileSizeLimit(rlim_t bytes) {
            getrlimit(RLIMIT_FSIZE, &saved);
            previousHandler = std::signal(SIGXFSZ, SIG_IGN);
            rlimit lowered = saved;
            lowered.rlim_cur = bytes;
            active = setrlimit(RLIMIT_FSIZE, &lowered) == 0;
        }
        ~FileSizeLimit() {
            setrlimit(RLIMIT_FSIZE, &saved);
            std::signal(SIGXFSZ, previousHandler);
        }
        bool active = false;

    private:
        rlimit saved{};
        void (*previousHandler)(int) = nullptr;
    };
}

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
    ScratchDirectory::Scratch dir;
    ASSERT_TRUE(AtomicFileTests::Write(dir.path / "a.txt", "hello").IsOk());
    EXPECT_EQ(AtomicFileTests::Contents(dir.path / "a.txt"), "hello");
    EXPECT_EQ(dir.Entries(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, ReplacesAnExistingFileWhole) {
    ScratchDirectory::Scratch dir;
    ASSERT_TRUE(AtomicFileTests::Write(dir.path / "a.txt", "a much longer first version").IsOk());
    ASSERT_TRUE(AtomicFileTests::Write(dir.path / "a.txt", "short").IsOk());
    EXPECT_EQ(AtomicFileTests::Contents(dir.path / "a.txt"), "short");
}

TEST(AtomicFile, NewFileGetsOrdinaryPermissionsNotPrivateOnes) {
    ScratchDirectory::Scratch dir;
    const mode_t previous = umask(022);
    const Status status = AtomicFileTests::Write(dir.path / "a.txt", "x");
    umask(previous);
    ASSERT_TRUE(status.IsOk());
    struct stat info {};
    ASSERT_EQ(stat((dir.path / "a.txt").c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0644u);
}

TEST(AtomicFile, MissingDirectoryFailsNamingThePathAndReason) {
    ScratchDirectory::Scratch dir;
    const auto target = dir.path / "no" / "such" / "dir" / "a.txt";
    const Status status = AtomicFileTests::Write(target, "x");
    ASSERT_FALSE(status.IsOk());
    EXPECT_EQ(status.Message(), target.string() + ": cannot create temporary file: No such file or directory");
    EXPECT_TRUE(dir.Entries().empty());
}

TEST(AtomicFile, DeviceFileIsRefusedAndLeftAlone) {
    struct stat before {};
    ASSERT_EQ(stat("/dev/full", &before), 0) << "this test needs /dev/full";
    const Status status = AtomicFileTests::Write("/dev/full", "x");
    ASSERT_FALSE(status.IsOk());
    EXPECT_EQ(status.Message(), "/dev/full: exists and is not a regular file; not replaced");
    struct stat after {};
    ASSERT_EQ(stat("/dev/full", &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode));
    for (const auto& entry : std::filesystem::directory_iterator("/dev")) {
        pid_t pid = 0;
        const bool ours = IsTemporaryName(entry.path().filename().string(), &pid) && pid == ::getpid();
        EXPECT_FALSE(ours) << entry.path();
    }
}

TEST(AtomicFile, DirectoryInTheWayIsRefused) {
    ScratchDirectory::Scratch dir;
    std::filesystem::create_directory(dir.path / "frame.png");
    const Status status = AtomicFileTests::Write(dir.path / "frame.png", "x");
    ASSERT_FALSE(status.IsOk());
    EXPECT_NE(status.Message().find("not a regular file"), std::string::npos) << status.Message();
}

TEST(AtomicFile, WriteErrorPartWayLeavesTheOldFileAndNoTemporary) {
    ScratchDirectory::Scratch dir;
    const auto target = dir.path / "frame.png";
    ASSERT_TRUE(AtomicFileTests::Write(target, "old").IsOk());
    const std::string big(64 * 1024, 'x');
    Status status;
    {
        AtomicFileTests::FileSizeLimit limit(4096);
        ASSERT_TRUE(limit.active);
        status = AtomicFileTests::Write(target, big);
    }
    ASSERT_FALSE(status.IsOk());
    EXPECT_EQ(status.Message(),
              target.string() + ": file size limit exceeded (RLIMIT_FSIZE): write failed: File too large");
    EXPECT_EQ(AtomicFileTests::Contents(target), "old");
    EXPECT_EQ(dir.Entries(), std::vector<std::string>{"frame.png"});
}

TEST(AtomicFile, DirectoryWithoutWriteRightsFailsNamingThePath) {
    // A folder its owner may list and enter but not write (r-x------); the owner writes into it.
    // As root, whom mode bits do not stop, the owner is uid 65534 and the write runs as that user.
    DroppedUid::Scratch dir;
    ASSERT_TRUE(dir.Ok()) << dir.error;
    std::filesystem::permissions(dir.path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const DroppedUid::Outcome written = DroppedUid::RunUnprivileged([&] {
        const Status status = AtomicFileTests::Write(dir.path / "a.txt", "x");
        return status.IsOk() ? std::string("written") : status.Message();
    });
    std::filesystem::permissions(dir.path, std::filesystem::perms::owner_all);
    ASSERT_TRUE(written.ran) << written.error;
    EXPECT_EQ(written.output, (dir.path / "a.txt").string() + ": cannot create temporary file: Permission denied");
}

TEST(AtomicFile, EmptyPathIsAnError) {
    EXPECT_FALSE(WriteFileAtomically("", "x", 1).IsOk());
}
