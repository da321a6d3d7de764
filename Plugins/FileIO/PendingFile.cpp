#include "PendingFile.h"

#include "OutputFolder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>

namespace NCL::Rendering {
    namespace {
        std::string Reason(int error) { return std::strerror(error); }

        int WriteAll(int fd, const unsigned char* data, std::size_t size) {
            while (size > 0) {
                const ssize_t written = ::write(fd, data, size);
                if (written < 0) {
                    if (errno == EINTR) continue;
                    return errno;
                }
                if (written == 0) return ENOSPC;
                data += written;
                size -= static_cast<std::size_t>(written);
            }
            return 0;
        }

        std::string WriteFailure(int error) {
            // EFBIG from write(2) with SIGXFSZ ignored is RLIMIT_FSIZE, not a full disk.
            return error == EFBIG ? "file size limit exceeded (RLIMIT_FSIZE): write failed: " + Reason(error)
                                  : "write failed: " + Reason(error);
        }
    }

    PendingFile::~PendingFile() { Discard(); }

    void PendingFile::Discard() {
        if (fd >= 0) ::close(fd);
        if (parentFd >= 0) {
            ::unlinkat(parentFd, temporary.c_str(), 0);
            ::close(parentFd);
        }
        fd = parentFd = -1;
    }

    Status PendingFile::Write(const void* data, std::size_t size) {
        if (fd < 0) {
            return Status::Error(shown + ": not open");
        }
        if (const int e = WriteAll(fd, static_cast<const unsigned char*>(data), size); e != 0) {
            const Status failed = Status::Error(shown + ": " + WriteFailure(e));
            Discard();
            return failed;
        }
        return Status::Ok();
    }

    Status PendingFile::Commit() { return Publish(nullptr); }

    Status PendingFile::CommitKeepingOpen(int& streamFd) {
        streamFd = -1;
        return Publish(&streamFd);
    }

    Status PendingFile::Publish(int* streamFd) {
        if (fd < 0 || parentFd < 0) {
            return Status::Error(shown + ": not open");
        }
        // A folder removed or moved during the run makes a step fail (the rename with ENOENT);
        // that is then what the error says.
        auto fail = [&](const std::string& what) {
            Status failed = Status::Error(shown + ": " + what);
            if (folder) {
                if (Status there = folder->CheckStillThere(); !there) {
                    failed = Status::Error(shown + ": not written: " + there.Message());
                }
            }
            Discard();
            return failed;
        };
        if (!streamFd) {
            if (::fsync(fd) != 0) {
                return fail("fsync failed: " + Reason(errno));
            }
            const int closed = ::close(fd);
            fd = -1;
            if (closed != 0) {
                return fail("close failed: " + Reason(errno));
            }
        }
        struct stat existing {};
        if (::fstatat(parentFd, leaf.c_str(), &existing, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(existing.st_mode)) {
            return fail("is a folder; not replaced");
        }
        if (::renameat(parentFd, temporary.c_str(), parentFd, leaf.c_str()) != 0) {
            return fail("rename failed: " + Reason(errno));
        }
        ::fsync(parentFd);  // durability of the rename; the file is complete either way
        ::close(parentFd);
        parentFd = -1;
        if (streamFd) {
            *streamFd = fd;
            fd = -1;
        }
        return Status::Ok();
    }
}
