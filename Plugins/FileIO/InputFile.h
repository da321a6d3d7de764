#pragma once
// The one way this project reads a file the user names (script, scene, mesh, image): opened
// O_NONBLOCK | O_CLOEXEC so a FIFO or device never blocks, fstat'ed, regular files only, a size
// cap per kind checked before the first byte is read, every failure a Status naming the path.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "Status.h"

namespace NCL::Rendering {
    // What a file is read as: its name in messages and the most bytes it may hold.
    struct InputKind {
        std::string_view what;    // "script", "scene", "mesh", "image"
        std::uint64_t maxBytes;
    };
    inline constexpr InputKind ScriptInput{"script", std::uint64_t(64) << 20};   // 64 MiB
    inline constexpr InputKind SceneInput{"scene", std::uint64_t(1) << 30};      // 1 GiB
    inline constexpr InputKind MeshInput{"mesh", std::uint64_t(256) << 20};      // 256 MiB of OBJ text
    inline constexpr InputKind ImageInput{"image", std::uint64_t(256) << 20};    // 256 MiB of PNG

    // What a file of mode `mode` (st_mode) is, for messages: "a folder", "a FIFO (named pipe)",
    // "a character device", "a block device", "a socket", "a symbolic link" or "a regular file".
    std::string_view FileTypeName(unsigned mode);

    // Reads the whole of `path` into `out` (replaced only on success). Failures:
    //   "<path>: cannot read <what>: <strerror>"                    (open or read failed)
    //   "<path>: cannot read <what>: Is a directory"                (a folder)
    //   "<path>: cannot read <what>: it is a FIFO (named pipe), not a regular file"   (and so on)
    //   "<path>: the file is N bytes; a <what> may be at most M bytes"
    //   "<path>: cannot read <what>: out of memory for N bytes"
    Status ReadInputFile(const std::filesystem::path& path, const InputKind& kind, std::string& out);
}
