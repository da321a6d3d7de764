#include "AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "PendingFile.h"

namespace NCL::Rendering {
    namespace {
        // The folder to hold the file, for the *at calls and the fsync after the rename; a folder
        // that may be written but not read is opened O_PATH (no fsync then). -1 with errno.
        int OpenFolder(const std::filesystem::path& folder) {
            const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            return fd >= 0 || errno != EACCES ? fd : ::open(folder.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
        }
    }

    Status WriteFileAtomically(const std::filesystem::path& path, const void* data, std::size_t size) {
        if (path.empty() || !path.has_filename()) {
            return Status::Error("'" + path.string() + "': not a file name");
        }
        struct stat existing {};
        if (::lstat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode) && !S_ISLNK(existing.st_mode)) {
            return Status::Error(path.string() + ": exists and is not a regular file; not replaced");
        }
        const int folderFd = OpenFolder(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."));
        if (folderFd < 0) {
            return Status::Error(path.string() + ": cannot create temporary file: " + std::strerror(errno));
        }
        PendingFile file;
        if (Status begun = file.Begin(folderFd, path.filename().string(), path.string()); !begun) {
            return begun;
        }
        if (Status written = file.Write(data, size); !written) {
            return written;
        }
        return file.Commit();
    }
}
