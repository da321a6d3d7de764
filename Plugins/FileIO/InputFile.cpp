#include "InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>

namespace NCL::Rendering {
    namespace {
        struct Fd {
            int fd;
            ~Fd() {
                if (fd >= 0) ::close(fd);
            }
        };
    }

    std::string_view FileTypeName(unsigned mode) {
        switch (mode & S_IFMT) {
            case S_IFDIR: return "a folder";
            case S_IFIFO: return "a FIFO (named pipe)";
            case S_IFCHR: return "a character device";
            case S_IFBLK: return "a block device";
            case S_IFSOCK: return "a socket";
            case S_IFLNK: return "a symbolic link";
            case S_IFREG: return "a regular file";
            default: return "not a regular file";
        }
    }

    Status ReadInputFile(const std::filesystem::path& path, const InputKind& kind, std::string& out) {
        const std::string shown = path.string();
        const std::string cannot = shown + ": cannot read " + std::string(kind.what) + ": ";
        if (shown.empty()) {
            return Status::Error("'': the " + std::string(kind.what) + " file name is empty");
        }
        // O_NONBLOCK: opening a FIFO with no writer, or a device, returns at once; O_NOCTTY: a
        // terminal named as input never becomes the controlling one.
        Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
        if (file.fd < 0) {
            return Status::Error(cannot + std::strerror(errno));
        }
        struct stat st {};
        if (::fstat(file.fd, &st) != 0) {
            return Status::Error(cannot + std::strerror(errno));
        }
        if (S_ISDIR(st.st_mode)) {
            return Status::Error(cannot + std::strerror(EISDIR));
        }
        if (!S_ISREG(st.st_mode)) {
            return Status::Error(cannot + "it is " + std::string(FileTypeName(st.st_mode)) + ", not a regular file");
        }
        const std::string tooLarge = "; a " + std::string(kind.what) + " may be at most " +
                                     std::to_string(kind.maxBytes) + " bytes";
        if (static_cast<std::uint64_t>(st.st_size) > kind.maxBytes) {
            return Status::Error(shown + ": the file is " + std::to_string(st.st_size) + " bytes" + tooLarge);
        }
        std::string text;
        try {
            // st_size bytes, then on to the end: a file may grow, and /proc files report 0.
            text.resize(static_cast<std::size_t>(st.st_size) + 1);
            std::size_t have = 0;
            for (;;) {
                if (have == text.size()) {
                    if (have > kind.maxBytes) {
                        return Status::Error(shown + ": the file grew past " + std::to_string(kind.maxBytes) +
                                             " bytes while it was read" + tooLarge);
                    }
                    text.resize(std::min<std::uint64_t>(kind.maxBytes + 1, have * 2 + 4096));
                }
                const ssize_t got = ::read(file.fd, text.data() + have, text.size() - have);
                if (got < 0) {
                    if (errno == EINTR) continue;
                    return Status::Error(cannot + std::strerror(errno));
                }
                if (got == 0) break;
                have += static_cast<std::size_t>(got);
            }
            if (have > kind.maxBytes) {
                return Status::Error(shown + ": the file grew past " + std::to_string(kind.maxBytes) +
                                     " bytes while it was read" + tooLarge);
            }
            text.resize(have);
        } catch (const std::bad_alloc&) {
            return Status::Error(cannot + "out of memory for " + std::to_string(st.st_size) + " bytes");
        }
        out = std::move(text);
        return Status::Ok();
    }
}
