#pragma once
#include <cstddef>
#include <filesystem>

#include "Status.h"

namespace NCL::Rendering {
    // Writes `size` bytes to `path` so that a reader sees either the old file or the complete new
    // one, never a part, through a PendingFile in `path`'s directory (PendingFile.h: a temporary
    // named TemporaryName, fsync'd and renamed over `path`, then the directory fsync'd). On any
    // failure (no such directory, no rights, no space, a quota, a write error reported only by
    // fsync or close) the temporary file is removed and the status reads "<path>: <what failed>:
    // <strerror(errno)>". An existing `path` that is neither a regular file nor a symbolic link
    // (a directory, /dev/full) is refused and left alone; a symbolic link is replaced by the
    // file, not followed.
    Status WriteFileAtomically(const std::filesystem::path& path, const void* data, std::size_t size);
}
