#pragma once
// The one way this project writes a file so that it appears whole or not at all: a PendingFile.
// OutputFolder (every file of a run), WriteFileAtomically (AtomicFile.h) and the video encoder all
// write through it.
#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "Status.h"

namespace NCL::Rendering {
    // A file written under a temporary name (O_EXCL, 0666 less the umask) in its folder: Commit
    // fsyncs and renames it over the name; one never committed is removed when the object goes.
    class PendingFile {
    public:
        // Asked after a step fails whether the folder went away; a failed status replaces the
        // step's reason ("<shown>: not written: <its message>").
        using FolderCheck = std::function<Status()>;

        PendingFile() = default;
        ~PendingFile();
        PendingFile(const PendingFile&) = delete;
        PendingFile& operator=(const PendingFile&) = delete;

        // Creates the temporary in folder `folderFd` (always taken over: closed on failure, Commit
        // or Discard), to become `leaf` there; `shown` names it in messages; `append`: O_APPEND.
        Status Begin(int folderFd, std::string_view leaf, std::string shown, bool append = false,
                     FolderCheck folderCheck = {});

        bool IsOpen() const { return fd >= 0; }
        // The temporary file's descriptor, for writers that need one (seek, fstat); the object
        // keeps it and closes it on Commit or Discard.
        int Descriptor() const { return fd; }
        // The name as messages print it.
        const std::string& Shown() const { return shown; }
        // Writes all of `size` bytes; on failure removes the temporary ("<shown>: write failed: ...").
        Status Write(const void* data, std::size_t size);
        // fsyncs, closes and renames the temporary over the name (a folder at the name is refused).
        Status Commit();
        // Renames now and hands the open descriptor to the caller (a log appended to as it runs).
        Status CommitKeepingOpen(int& streamFd);
        // Removes the temporary, if any. Safe to call twice.
        void Discard();

    private:
        Status Publish(int* streamFd);
        Status Failed(const std::string& what);

        FolderCheck folderCheck;
        int parentFd = -1;      // the folder holding the name
        int fd = -1;
        std::string temporary;  // TemporaryName in that folder
        std::string leaf;       // the name's last component
        std::string shown;
    };

    // ".ncl-PPPPPPPP-NNNNNNNN.tmp": 8 hex digits of the PID and 8 of a per-process counter, 26
    // bytes whatever the file is called, so every name the script parser accepts can be written.
    std::string TemporaryName(pid_t pid, unsigned counter);
    // True when `name` has exactly that form; `pid` gets its PID.
    bool IsTemporaryName(std::string_view name, pid_t* pid = nullptr);
}
