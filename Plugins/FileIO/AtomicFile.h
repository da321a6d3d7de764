#pragma once
#include <cstddef>
#include <filesystem>

#include "Status.h"

namespace NCL::Rendering {
    // Writes `size` bytes to `path` whole or not at all, through a PendingFile in its directory.
    // On failure the temporary is removed and the status reads "<path>: <what failed>: <reason>".
    // A `path` neither a regular file nor a link is refused; a link is replaced, not followed.
    Status WriteFileAtomically(const std::filesystem::path& path, const void* data, std::size_t size);
}
