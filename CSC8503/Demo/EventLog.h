#pragma once
// events.jsonl: one JSON object per ray cast (schema in docs/run-outputs.md), streamed to disk
// as the demo runs so that long scripts stay in bounded memory. The file is made new for each run
// through the output folder (OutputFolder::CreateStream: a fresh file under a temporary name,
// renamed over events.jsonl at once, so a link, hard link or FIFO that sat at the name is
// replaced, never written through), then each line goes out in one write(2) on that descriptor
// (O_APPEND); a write that fails part-way is cut back to the last whole line, so a run killed or
// stopped part-way leaves only whole lines behind.
#include "RayEvent.h"
#include "OutputFolder.h"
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

        // Creates `name` in `folder` as a new, empty file. "<folder>/<name>: <reason>" on failure.
        Rendering::Status Open(Rendering::OutputFolder& folder, std::string_view name);
        // Appends one line. "<path>: cannot write: <strerror>" on failure (a full disk; with a
        // file size limit: "file size limit exceeded (RLIMIT_FSIZE)").
        Rendering::Status Append(const RayEvent& e);
        // fsyncs and closes; reports a failure that only shows at that point.
        Rendering::Status Close();

        std::size_t LinesWritten() const { return lines; }

    private:
        std::filesystem::path path;
        int fd = -1;
        std::size_t lines = 0;
        off_t bytes = 0;  // the length of the whole lines written
    };
}
