#include "PendingFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace NCL::Rendering {
    namespace {
        std::atomic<unsigned> temporaryCounter{0};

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

    std::string TemporaryName(pid_t pid, unsigned counter) {
        char text[32];
        std::snprintf(text, sizeof text, ".ncl-%08x-%08x.tmp", static_cast<unsigned>(pid), counter);
        return text;
    }

    bool IsTemporaryName(std::string_view name, pid_t* pid) {
        if (name.size() != 26 || !name.starts_with(".ncl-") || name[13] != '-' || !name.ends_with(".tmp")) {
            return false;
        }
        unsigned value = 0;
        for (std::size_t i = 5; i < 22; ++i) {
            if (i == 13) continue;
            const char c = name[i];
            const bool hex = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
            if (!hex) return false;
            if (i < 13) value = value * 16 + static_cast<unsigned>(c <= '9' ? c - '0' : c - 'a' + 10);
        }
        if (pid) *pid = static_cast<pid_t>(value);
        return true;
    }

    PendingFile::~PendingFile() { Discard(); }

    void PendingFile::Discard() {
        if (fd >= 0) ::close(fd);
        if (parentFd >= 0) {
            if (!temporary.empty()) ::unlinkat(parentFd, temporary.c_str(), 0);
            ::close(parentFd);
        }
        fd = parentFd = -1;
        temporary.clear();
    }

    Status PendingFile::Failed(const std::string& what) {
        Status failed = Status::Error(shown + ": " + what);
        if (folderCheck) {
            if (Status there = folderCheck(); !there) {
                failed = Status::Error(shown + ": not written: " + there.Message());
            }
        }
        Discard();
        return failed;
    }

    Status PendingFile::Begin(int folderFd, std::string_view name, std::string shownName, bool append,
                              FolderCheck check) {
        Discard();
        parentFd = folderFd;
        leaf = std::string(name);
        shown = std::move(shownName);
        folderCheck = std::move(check);
        for (int attempt = 0; attempt < 100; ++attempt) {
            std::string candidate = TemporaryName(::getpid(), temporaryCounter.fetch_add(1));
            fd = ::openat(parentFd, candidate.c_str(),
                          O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC | (append ? O_APPEND : 0), 0666);
            if (fd >= 0) {
                temporary = std::move(candidate);
                return Status::Ok();
            }
            if (errno != EEXIST) {
                return Failed("cannot create temporary file: " + Reason(errno));
            }
        }
        return Failed("cannot create temporary file: " + Reason(EEXIST));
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
        if (!streamFd) {
            if (::fsync(fd) != 0) {
                return Failed("fsync failed: " + Reason(errno));
            }
            const int closed = ::close(fd);
            fd = -1;
            if (closed != 0) {
                return Failed("close failed: " + Reason(errno));
            }
        }
        struct stat existing {};
        if (::fstatat(parentFd, leaf.c_str(), &existing, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(existing.st_mode)) {
            return Failed("is a folder; not replaced");
        }
        // A folder removed or moved during the run makes this fail with ENOENT; Failed then says so.
        if (::renameat(parentFd, temporary.c_str(), parentFd, leaf.c_str()) != 0) {
            return Failed("rename failed: " + Reason(errno));
        }
        temporary.clear();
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
