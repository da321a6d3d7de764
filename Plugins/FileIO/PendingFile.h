#pragma once
#include <cstddef>
#include <string>

#include "Status.h"

namespace NCL::Rendering {
    class OutputFolder;

    // A file being written into an OutputFolder under a temporary name (OutputFolder::BeginFile):
    // nothing appears at its name until Commit, and a file never committed (an error, an early
    // return, a run stopped part-way) is removed when the object goes. For outputs written over
    // a whole run, such as a video, that must appear whole or not at all.
    class PendingFile {
    public:
        PendingFile() = default;
        ~PendingFile();
        PendingFile(const PendingFile&) = delete;
        PendingFile& operator=(const PendingFile&) = delete;

        bool IsOpen() const { return fd >= 0; }
        // The temporary file's descriptor, for writers that need one (seek, fstat); the object
        // keeps it and closes it on Commit or Discard.
        int Descriptor() const { return fd; }
        // "<folder>/<name>", as messages print it.
        const std::string& Shown() const { return shown; }
        // Writes all of `size` bytes; on failure removes the temporary ("<shown>: write failed: ...").
        Status Write(const void* data, std::size_t size);
        // fsyncs, closes and renames the temporary over the name (a folder at the name is refused).
        // When a step fails because the output folder went away, the error says so, as
        // OutputFolder::CheckStillThere words it.
        Status Commit();
        // Renames now and hands the open descriptor to the caller (a log appended to as it runs).
        Status CommitKeepingOpen(int& streamFd);
        // Removes the temporary, if any. Safe to call twice.
        void Discard();

    private:
        friend class OutputFolder;
        Status Publish(int* streamFd);

        const OutputFolder* folder = nullptr;  // the folder that began it (it outlives the file, and is never copied or moved)
        int parentFd = -1;      // the folder holding the name
        int fd = -1;
        std::string temporary;  // TemporaryName in that folder
        std::string leaf;       // the name's last component
        std::string shown;
    };
}
