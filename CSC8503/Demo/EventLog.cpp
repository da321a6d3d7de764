#include "EventLog.h"

#include "SceneJson.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <unistd.h>

using namespace NCL::CSC8503;
using namespace NCL::Maths;
using NCL::Rendering::Status;

namespace {
    Status SystemError(const std::filesystem::path& path, const char* what) {
        return Status::Error(path.string() + ": " + what + ": " + std::strerror(errno));
    }
}

EventLog::~EventLog() {
    if (fd >= 0) {
        ::close(fd);
    }
}

Status EventLog::Open(const std::filesystem::path& p) {
    path = p;
    fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0666);
    return fd < 0 ? SystemError(p, "cannot create") : Status::Ok();
}

Status EventLog::Append(const RayEvent& e) {
    if (fd < 0) {
        return Status::Error(path.string() + ": not open");
    }
    const std::string line = RayEventToJson(e).dump() + "\n";
    const ssize_t n = ::write(fd, line.data(), line.size());
    if (n != static_cast<ssize_t>(line.size())) {
        if (n >= 0) {
            // A short write (disk full part-way): cut the partial line off again.
            if (::ftruncate(fd, ::lseek(fd, 0, SEEK_END) - n) != 0) {
                // Nothing more can be done; the error below is reported either way.
            }
            errno = ENOSPC;
        }
        return SystemError(path, "cannot write");
    }
    ++lines;
    return Status::Ok();
}

Status EventLog::Close() {
    if (fd < 0) {
        return Status::Ok();
    }
    const bool synced = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file that cannot sync (a pipe)
    const int saved = errno;
    const bool closed = ::close(fd) == 0;
    fd = -1;
    if (!synced) {
        errno = saved;
        return SystemError(path, "cannot sync");
    }
    return closed ? Status::Ok() : SystemError(path, "cannot close");
}
