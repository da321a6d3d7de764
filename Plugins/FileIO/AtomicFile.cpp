#include "AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

namespace NCL::Rendering {
    namespace {
        std::atomic<unsigned> temporaryCounter{0};

        Status Failure(const std::filesystem::path& path, const std::string& what, int error) {
            return Status::Error(path.string() + ": " + what + ": " + std::strerror(error));
        }

        // Writes all of `size` bytes, retrying short writes and EINTR. Returns 0 or an errno.
        int WriteAll(int fd, const unsigned char* data, std::size_t size) {
            while (size > 0) {
                const ssize_t written = ::write(fd, data, size);
                if (written < 0) {
                    if (errno == EINTR) {
                        continue;
                    }
                    return errno;
                }
                if (written == 0) {
                    return ENOSPC;
                }
                data += written;
                size -= static_cast<std::size_t>(written);
            }
            return 0;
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
        const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");

        std::filesystem::path temporary;
        int fd = -1;
        for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
            temporary = directory / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                                     std::to_string(temporaryCounter.fetch_add(1)));
            fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd < 0 && errno != EEXIST) {
                return Failure(path, "cannot create temporary file", errno);
            }
        }
        if (fd < 0) {
            return Failure(path, "cannot create temporary file", EEXIST);
        }

        auto abandon = [&](const std::string& what, int error) {
            if (fd >= 0) {
                ::close(fd);
            }
            ::unlink(temporary.c_str());
            return Failure(path, what, error);
        };
        if (const int error = WriteAll(fd, static_cast<const unsigned char*>(data), size); error != 0) {
            return abandon("write failed", error);
        }
        if (::fsync(fd) != 0) {
            return abandon("fsync failed", errno);
        }
        const int closed = ::close(fd);
        fd = -1;
        if (closed != 0) {
            return abandon("close failed", errno);
        }
        if (::rename(temporary.c_str(), path.c_str()) != 0) {
            return abandon("rename failed", errno);
        }
        // Durability of the rename itself; a failure here leaves a complete file, so it is ignored.
        if (const int dirFd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dirFd >= 0) {
            ::fsync(dirFd);
            ::close(dirFd);
        }
        return Status::Ok();
    }
}
