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

Status EventLog::Open(NCL::Rendering::OutputFolder& folder, std::string_view name) {
    path = folder.Display(name);
    return folder.CreateStream(name, fd);
}

Status EventLog::Append(const RayEvent& e) {
    if (fd < 0) {
        return Status::Error(path.string() + ": not open");
    }
    const std::string line = RayEventToJson(e).dump() + "\n";
    std::size_t done = 0;
    while (done < line.size()) {
        const ssize_t n = ::write(fd, line.data() + done, line.size() - done);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            // A write that stopped part-way (disk full, the size limit): the retry above gave the
            // real errno; cut the partial line off again.
            const int error = n == 0 ? ENOSPC : errno;
            if (done > 0 && ::ftruncate(fd, bytes) != 0) {
                // Nothing more can be done; the error below is reported either way.
            }
            if (error == EFBIG) {
                return Status::Error(path.string() + ": cannot write: file size limit exceeded (RLIMIT_FSIZE): " +
                                     std::strerror(error));
            }
            errno = error;
            return SystemError(path, "cannot write");
        }
        done += static_cast<std::size_t>(n);
    }
    bytes += static_cast<off_t>(line.size());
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
