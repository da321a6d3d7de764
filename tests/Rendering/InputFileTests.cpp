// ReadInputFile: regular files only, never blocking, a size cap before the first byte, errors
// naming the path and what it is.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>

#include "InputFile.h"
#include "ScratchDirectory.h"

using NCL::Rendering::InputKind;
using NCL::Rendering::ReadInputFile;
using NCL::Rendering::Status;

namespace InputFileTests {
    constexpr InputKind Small{"scene", 16};   // a cap of 16 bytes

    std::string Read(const std::filesystem::path& path, const InputKind& kind, Status& status) {
        std::string text = "untouched";
        status = ReadInputFile(path, kind, text);
        return text;
    }

    TEST(InputFile, RegularFile_IsReadWhole) {
        ScratchDirectory::Scratch dir;
        std::ofstream(dir.path / "a.json") << "0123456789abcdef";   // exactly the cap
        Status s;
        EXPECT_EQ(Read(dir.path / "a.json", Small, s), "0123456789abcdef");
        EXPECT_TRUE(s.IsOk()) << s.Message();
    }

    TEST(InputFile, OverTheCap_IsRefusedFromItsSize) {
        ScratchDirectory::Scratch dir;
        std::ofstream(dir.path / "a.json") << "0123456789abcdefg";  // 17 bytes
        Status s;
        EXPECT_EQ(Read(dir.path / "a.json", Small, s), "untouched");
        EXPECT_EQ(s.Message(), (dir.path / "a.json").string() + ": the file is 17 bytes; a scene may be at most 16 bytes");
    }

    TEST(InputFile, SparseFileOverTheCap_IsNotRead) {
        // A 3 GiB hole: refused from fstat's size before a byte is read (the mesh cap is 256 MiB).
        ScratchDirectory::Scratch dir;
        const auto path = dir.path / "sparse.obj";
        ASSERT_EQ(::truncate((std::ofstream(path), path.c_str()), 3LL << 30), 0);
        Status s;
        Read(path, NCL::Rendering::MeshInput, s);
        EXPECT_EQ(s.Message(), path.string() + ": the file is 3221225472 bytes; a mesh may be at most 268435456 bytes");
    }

    TEST(InputFile, Folder_IsADirectory) {
        ScratchDirectory::Scratch dir;
        Status s;
        Read(dir.path, NCL::Rendering::MeshInput, s);
        EXPECT_EQ(s.Message(), dir.path.string() + ": cannot read mesh: Is a directory");
    }

    TEST(InputFile, FifoWithoutWriter_IsRefusedAtOnce) {
        // Opening a FIFO for reading blocks until a writer comes, unless O_NONBLOCK.
        ScratchDirectory::Scratch dir;
        const auto path = dir.path / "g.png";
        ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
        const auto start = std::chrono::steady_clock::now();
        Status s;
        Read(path, NCL::Rendering::ImageInput, s);
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
        EXPECT_EQ(s.Message(), path.string() + ": cannot read image: it is a FIFO (named pipe), not a regular file");
    }

    TEST(InputFile, Devices_AreRefused) {
        Status s;
        Read("/dev/zero", NCL::Rendering::SceneInput, s);
        EXPECT_EQ(s.Message(), "/dev/zero: cannot read scene: it is a character device, not a regular file");
    }

    TEST(InputFile, ProcMem_IsAReadError) {
        // /proc/self/mem is a regular file of size 0 whose offset 0 cannot be read: EIO.
        Status s;
        Read("/proc/self/mem", NCL::Rendering::SceneInput, s);
        EXPECT_EQ(s.Message(), "/proc/self/mem: cannot read scene: Input/output error");
    }

    TEST(InputFile, Missing_NamesThePath) {
        Status s;
        Read("/nonexistent/x.txt", NCL::Rendering::ScriptInput, s);
        EXPECT_EQ(s.Message(), "/nonexistent/x.txt: cannot read script: No such file or directory");
    }
}
