#include "OutputFolder.h"

#include <dirent.h>
#include <fcntl.h>
#include <linux/openat2.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

namespace NCL::Rendering {
    namespace {
        std::atomic<bool> openat2Wanted{true};

        std::string Reason(int error) { return std::strerror(error); }

        // Closes a descriptor on scope exit.
        struct Fd {
            int fd = -1;
            explicit Fd(int f = -1) : fd(f) {}
            ~Fd() {
                if (fd >= 0) ::close(fd);
            }
            Fd(const Fd&) = delete;
            Fd& operator=(const Fd&) = delete;
            int Release() {
                const int f = fd;
                fd = -1;
                return f;
            }
        };

        // One directory step below `at`, never through a link. -1 with errno on failure.
        int OpenStep(int at, const std::string& component) {
            return ::openat(at, component.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        }

        // openat2 beneath `at` with no link anywhere; -1 with errno (ENOSYS where the kernel lacks it).
        int OpenBeneath(int at, const std::string& relative) {
            open_how how{};
            how.flags = O_RDONLY | O_DIRECTORY | O_CLOEXEC;
            how.resolve = RESOLVE_BENEATH | RESOLVE_NO_SYMLINKS;
            return static_cast<int>(::syscall(SYS_openat2, at, relative.c_str(), &how, sizeof how));
        }

        // Splits "a/b/c.png" into {"a", "b", "c.png"}.
        std::vector<std::string> Components(std::string_view name) {
            std::vector<std::string> parts;
            std::size_t start = 0;
            while (start <= name.size()) {
                const std::size_t slash = name.find('/', start);
                const std::size_t end = slash == std::string_view::npos ? name.size() : slash;
                parts.emplace_back(name.substr(start, end - start));
                if (slash == std::string_view::npos) break;
                start = slash + 1;
            }
            return parts;
        }

        bool ValidName(std::string_view name) {
            if (name.empty() || name.front() == '/') return false;
            for (const std::string& part : Components(name)) {
                if (part.empty() || part == "." || part == "..") return false;
            }
            return true;
        }

        std::string Joined(const std::vector<std::string>& parts, std::size_t count) {
            std::string out;
            for (std::size_t i = 0; i < count; ++i) {
                out += (i ? "/" : "") + parts[i];
            }
            return out;
        }

        void RemoveStale(int dirFd, int depth, int& removed) {
            if (depth > 64) return;
            const int listFd = ::dup(dirFd);
            if (listFd < 0) return;
            DIR* dir = ::fdopendir(listFd);
            if (!dir) {
                ::close(listFd);
                return;
            }
            std::vector<std::string> subfolders;
            while (const dirent* entry = ::readdir(dir)) {
                const std::string name = entry->d_name;
                if (name == "." || name == "..") continue;
                pid_t pid = 0;
                if (IsTemporaryName(name, &pid)) {
                    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH &&
                        ::unlinkat(dirFd, name.c_str(), 0) == 0) {
                        ++removed;
                    }
                    continue;
                }
                struct stat st {};
                if (entry->d_type == DT_DIR ||
                    (entry->d_type == DT_UNKNOWN && ::fstatat(dirFd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 &&
                     S_ISDIR(st.st_mode))) {
                    subfolders.push_back(name);
                }
            }
            ::closedir(dir);
            for (const std::string& sub : subfolders) {
                Fd fd(OpenStep(dirFd, sub));
                if (fd.fd >= 0) RemoveStale(fd.fd, depth + 1, removed);
            }
        }
    }

    std::string CheckNameLimits(std::string_view name, long nameMax, long pathMax, std::size_t folderPathBytes) {
        for (const std::string& part : Components(name)) {
            if (nameMax > 0 && static_cast<long>(part.size()) > nameMax) {
                return "has a component of " + std::to_string(part.size()) + " bytes; this folder allows NAME_MAX (" +
                       std::to_string(nameMax) + ")";
            }
        }
        const std::size_t total = folderPathBytes + 1 + name.size() + 1;  // folder '/' name NUL
        if (pathMax > 0 && static_cast<long>(total) > pathMax) {
            return "makes a path of " + std::to_string(total - 1) + " bytes; this system allows PATH_MAX (" +
                   std::to_string(pathMax) + ") including the final NUL";
        }
        return {};
    }

    void OutputFolder::UseOpenat2(bool use) { openat2Wanted = use; }

    OutputFolder::~OutputFolder() {
        if (lockFd >= 0) {
            // Removed while still held: a run waiting on the old inode re-checks identity.
            struct stat held {}, named {};
            if (::fstat(lockFd, &held) == 0 &&
                ::fstatat(dirFd, std::string(LockFileName).c_str(), &named, AT_SYMLINK_NOFOLLOW) == 0 &&
                held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
                ::unlinkat(dirFd, std::string(LockFileName).c_str(), 0);
            }
            ::close(lockFd);
        }
        if (dirFd >= 0) ::close(dirFd);
    }

    Status OutputFolder::Open(const std::filesystem::path& path, bool create, std::unique_ptr<OutputFolder>& out) {
        const std::string shown = path.string();
        if (path.empty()) {
            return Status::Error("'': the output folder name is empty");
        }
        struct stat linkStat {};
        if (::lstat(path.c_str(), &linkStat) == 0 && S_ISLNK(linkStat.st_mode)) {
            struct stat target {};
            if (::stat(path.c_str(), &target) != 0 && errno == ENOENT) {
                std::error_code ec;
                const std::filesystem::path to = std::filesystem::read_symlink(path, ec);
                return Status::Error(shown + ": is a symbolic link to '" + to.string() +
                                     "', which does not exist; not followed to create a folder");
            }
        }
        if (create) {
            std::error_code ec;
            std::filesystem::create_directories(path, ec);
            if (ec) {
                return Status::Error(shown + ": cannot create output folder: " + ec.message());
            }
        }
        std::unique_ptr<OutputFolder> folder(new OutputFolder());
        folder->path = path;
        folder->dirFd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (folder->dirFd < 0) {
            const int error = errno;
            return Status::Error(shown + (error == ENOTDIR ? std::string(": cannot create output folder: not a folder")
                                                           : ": cannot open output folder: " + Reason(error)));
        }
        struct stat st {};
        if (::fstat(folder->dirFd, &st) != 0) {
            return Status::Error(shown + ": cannot open output folder: " + Reason(errno));
        }
        folder->device = st.st_dev;
        folder->inode = st.st_ino;
        std::error_code ec;
        folder->absolute = std::filesystem::absolute(path, ec);
        if (ec) folder->absolute = path;
        errno = 0;
        if (const long n = ::fpathconf(folder->dirFd, _PC_NAME_MAX); n > 0) folder->nameMax = n;
        if (const long n = ::fpathconf(folder->dirFd, _PC_PATH_MAX); n > 0) folder->pathMax = n;
        out = std::move(folder);
        return Status::Ok();
    }

    std::string OutputFolder::Display(std::string_view name) const {
        std::string shown = path.string();
        if (!shown.empty() && shown.back() != '/') shown += '/';
        return shown + std::string(name);
    }

    Status OutputFolder::Lock() {
        const std::string lockName(LockFileName);
        for (int attempt = 0; attempt < 8; ++attempt) {
            Fd fd(::openat(dirFd, lockName.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644));
            struct stat st {};
            const bool usable = fd.fd >= 0 && ::fstat(fd.fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_nlink == 1;
            if (!usable) {
                const int error = fd.fd < 0 ? errno : 0;
                if (fd.fd < 0 && error != ELOOP && error != ENXIO && error != EISDIR) {
                    return Status::Error(Display(lockName) + ": cannot create lock file: " + Reason(error));
                }
                // A link, FIFO, socket or hard link at the lock's name: replace the entry, never use it.
                if (::unlinkat(dirFd, lockName.c_str(), 0) != 0) {
                    return Status::Error(Display(lockName) + ": is not a plain lock file and cannot be removed: " +
                                         Reason(errno));
                }
                continue;
            }
            if (::flock(fd.fd, LOCK_EX | LOCK_NB) != 0) {
                const int error = errno;
                if (error != EWOULDBLOCK) {
                    return Status::Error(Display(lockName) + ": cannot lock: " + Reason(error));
                }
                char text[32] = {};
                const ssize_t n = ::pread(fd.fd, text, sizeof text - 1, 0);
                const long pid = n > 0 ? std::strtol(text, nullptr, 10) : 0;
                return Status::Error(path.string() + ": another run (PID " + (pid > 0 ? std::to_string(pid) : "unknown") +
                                     ") is writing into this folder; wait for it or choose another --out");
            }
            struct stat named {};
            if (::fstatat(dirFd, lockName.c_str(), &named, AT_SYMLINK_NOFOLLOW) != 0 || named.st_ino != st.st_ino ||
                named.st_dev != st.st_dev) {
                continue;  // the holder removed it between our open and our lock: take the new one
            }
            const std::string text = std::to_string(::getpid()) + "\n";
            if (::ftruncate(fd.fd, 0) != 0 || ::pwrite(fd.fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
                return Status::Error(Display(lockName) + ": cannot write lock file: " + Reason(errno));
            }
            lockFd = fd.Release();
            return Status::Ok();
        }
        return Status::Error(Display(lockName) + ": cannot take the lock: the file keeps changing");
    }

    int OutputFolder::RemoveStaleTemporaries() {
        int removed = 0;
        RemoveStale(dirFd, 0, removed);
        return removed;
    }

    Status OutputFolder::CheckStillThere() const {
        struct stat st {};
        if (::fstat(dirFd, &st) != 0 || st.st_nlink == 0) {
            return Status::Error(path.string() + ": the output folder was removed during the run; nothing more is written");
        }
        struct stat now {};
        if (::stat(absolute.c_str(), &now) != 0 || now.st_dev != device || now.st_ino != inode) {
            return Status::Error(path.string() +
                                 ": the output folder was moved or replaced during the run; nothing more is written");
        }
        return Status::Ok();
    }

    int OutputFolder::OpenParent(std::string_view name, bool create, std::string& leaf, Status& error) const {
        const std::vector<std::string> parts = Components(name);
        leaf = parts.back();
        const std::size_t dirs = parts.size() - 1;
        if (dirs == 0) {
            const int fd = ::fcntl(dirFd, F_DUPFD_CLOEXEC, 0);
            if (fd < 0) error = Status::Error(Display(name) + ": " + Reason(errno));
            return fd;
        }
        if (openat2Wanted) {
            const int fd = OpenBeneath(dirFd, Joined(parts, dirs));
            if (fd >= 0) return fd;
            if (errno == ENOSYS) openat2Wanted = false;
            // Otherwise (missing, a link, a file) the walk below creates or names the component.
        }
        Fd current(::fcntl(dirFd, F_DUPFD_CLOEXEC, 0));
        for (std::size_t i = 0; i < dirs && current.fd >= 0; ++i) {
            int next = OpenStep(current.fd, parts[i]);
            if (next < 0 && errno == ENOENT && create) {
                if (::mkdirat(current.fd, parts[i].c_str(), 0777) != 0 && errno != EEXIST) {
                    error = Status::Error(Display(Joined(parts, i + 1)) + ": cannot create folder: " + Reason(errno));
                    return -1;
                }
                next = OpenStep(current.fd, parts[i]);
            }
            if (next < 0) {
                const int why = errno;
                struct stat st {};
                const std::string shown = Display(Joined(parts, i + 1));
                if (::fstatat(current.fd, parts[i].c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode)) {
                    error = Status::Error(shown + ": is a symbolic link; outputs are never written through links");
                } else if (why == ENOTDIR) {
                    error = Status::Error(shown + ": is a file, not a folder");
                } else {
                    error = Status::Error(shown + ": cannot open folder: " + Reason(why));
                }
                return -1;
            }
            ::close(current.fd);
            current.fd = next;
        }
        return current.Release();
    }

    std::string OutputFolder::CheckName(std::string_view name) const {
        if (!ValidName(name)) {
            return "is not a relative name inside the folder";
        }
        if (std::string limit = CheckNameLimits(name, nameMax, pathMax, absolute.string().size()); !limit.empty()) {
            return limit;
        }
        const std::vector<std::string> parts = Components(name);
        Fd current(::fcntl(dirFd, F_DUPFD_CLOEXEC, 0));
        for (std::size_t i = 0; i < parts.size() && current.fd >= 0; ++i) {
            struct stat st {};
            if (::fstatat(current.fd, parts[i].c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
                return {};  // missing from here on: created when written
            }
            const bool last = i + 1 == parts.size();
            const std::string shown = Display(Joined(parts, i + 1));
            if (last) {
                return S_ISDIR(st.st_mode) ? "cannot be written: " + shown + " is a folder" : std::string();
            }
            if (S_ISLNK(st.st_mode)) {
                return "cannot be written: " + shown + " is a symbolic link; outputs are never written through links";
            }
            if (!S_ISDIR(st.st_mode)) {
                return "cannot be written: " + shown + " is a file, not a folder";
            }
            const int next = OpenStep(current.fd, parts[i]);
            if (next < 0) {
                return "cannot be written: " + shown + ": " + Reason(errno);
            }
            ::close(current.fd);
            current.fd = next;
        }
        return {};
    }

    Status OutputFolder::WriteFile(std::string_view name, const void* data, std::size_t size) {
        return Replace(name, data, size, nullptr);
    }

    Status OutputFolder::CreateStream(std::string_view name, int& fd) {
        fd = -1;
        return Replace(name, nullptr, 0, &fd);
    }

    Status OutputFolder::BeginFile(std::string_view name, PendingFile& out, bool append) {
        out.Discard();
        const std::string shown = Display(name);
        if (!ValidName(name)) {
            return Status::Error(shown + ": not a relative name inside the output folder");
        }
        // A folder removed or moved after this check makes the steps below fail with ENOENT;
        // `failed` then reports that, as the check would have.
        auto failed = [&](Status why) {
            if (Status there = CheckStillThere(); !there) {
                return Status::Error(shown + ": not written: " + there.Message());
            }
            return why;
        };
        if (Status there = CheckStillThere(); !there) {
            return Status::Error(shown + ": not written: " + there.Message());
        }
        std::string leaf;
        Status error;
        Fd parent(OpenParent(name, true, leaf, error));
        if (parent.fd < 0) {
            return failed(error);
        }
        struct stat before {};
        if (::fstatat(parent.fd, leaf.c_str(), &before, AT_SYMLINK_NOFOLLOW) == 0 &&
            (S_ISCHR(before.st_mode) || S_ISBLK(before.st_mode) || S_ISSOCK(before.st_mode))) {
            return Status::Error(shown + ": exists and is a device or socket; not replaced");
        }
        return out.Begin(parent.Release(), leaf, shown, append, [this] { return CheckStillThere(); });
    }

    Status OutputFolder::Replace(std::string_view name, const void* data, std::size_t size, int* streamFd) {
        PendingFile pending;
        if (Status s = BeginFile(name, pending, streamFd != nullptr); !s) {
            return s;
        }
        if (size > 0) {
            if (Status s = pending.Write(data, size); !s) {
                return s;
            }
        }
        return streamFd ? pending.CommitKeepingOpen(*streamFd) : pending.Commit();
    }
}
