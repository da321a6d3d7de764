#pragma once
// events.jsonl: one JSON object per ray cast (schema in the README), streamed to disk as the
// demo runs so that long scripts stay in bounded memory. Each line goes out in one write(2) on
// a file opened with O_APPEND, so a run killed part-way leaves only whole lines behind.
#include "RayEvent.h"
#include "Status.h"

#include <cstddef>
#include <filesystem>

namespace NCL::CSC8503 {
    class EventLog {
    public:
        EventLog() = default;
        EventLog(const EventLog&) = delete;
        EventLog& operator=(const EventLog&) = delete;
        ~EventLog();

        // Creates (or truncates) the file. "<path>: <strerror>" on failure.
        Rendering::Status Open(const std::filesystem::path& path);
        // Appends one line. "<path>: <strerror>" on failure (a full disk, say).
        Rendering::Status Append(const RayEvent& e);
        // fsyncs and closes; reports a failure that only shows at that point.
        Rendering::Status Close();

        std::size_t LinesWritten() const { return lines; }

    private:
        std::filesystem::path path;
        int fd = -1;
        std::size_t lines = 0;
    };
}
