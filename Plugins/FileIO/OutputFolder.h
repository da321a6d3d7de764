#pragma once
// A run's output folder (--out) as one directory descriptor; everything is written relative to it.
// No link inside it is followed (openat2 RESOLVE_BENEATH | RESOLVE_NO_SYMLINKS, else O_NOFOLLOW a
// component at a time); each file appears by renaming a PendingFile over its name, never opening
// what sat there; a folder moved or removed fails the next write; Lock() holds a flock. Messages
// read "<folder>/<name>: <what>: <reason>" (details: docs/robustness.md).
#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "PendingFile.h"
#include "Status.h"

namespace NCL::Rendering {
    class OutputFolder {
    public:
        // The lock file, created in the folder by Lock() and removed when the object goes.
        static constexpr std::string_view LockFileName = ".csc8503-demo.lock";

        ~OutputFolder();
        OutputFolder(const OutputFolder&) = delete;
        OutputFolder& operator=(const OutputFolder&) = delete;

        // Opens `path` as the folder; with `create`, makes it first (and missing parents, as
        // mkdir -p) when it does not exist. Fails with "<path>: cannot create output folder:
        // <reason>", "<path>: is a symbolic link to 'T', which does not exist" or "<path>: not a
        // folder" (exit-4 material for the demo).
        static Status Open(const std::filesystem::path& path, bool create, std::unique_ptr<OutputFolder>& out);

        // Takes the exclusive lock and writes this PID into the lock file. A lock file that is a
        // link, a FIFO or a hard link is replaced first, never written through. Fails at once when
        // another process holds it: "<path>: another run (PID N) is writing into this folder".
        Status Lock();

        // Removes files named like TemporaryName whose PID is not a live process (left by a run
        // that was killed), in the folder and its sub-folders (links are not followed). Returns
        // how many were removed.
        int RemoveStaleTemporaries();

        // Checks before anything is written that `name` (relative, '/'-separated, no empty, '.' or
        // '..' component: the script parser's rule) can be written here: its limits
        // (CheckNameLimits with this folder's NAME_MAX and PATH_MAX) and what exists now (no
        // sub-folder component may be a link or a file; the name itself may not be a folder).
        // "" when fine, else the reason (to follow "<name> ").
        std::string CheckName(std::string_view name) const;

        // Writes `size` bytes to `name` by atomic replacement, creating missing sub-folders.
        Status WriteFile(std::string_view name, const void* data, std::size_t size);
        // Creates an empty file at `name` by atomic replacement and opens it for appending
        // (O_APPEND): `fd` is the caller's to close. The name is in place before the first byte.
        Status CreateStream(std::string_view name, int& fd);

        // Starts `name` as a PendingFile (same name rules and checks as WriteFile); `append` opens
        // it O_APPEND.
        Status BeginFile(std::string_view name, PendingFile& out, bool append = false);

        // Fails when the folder was removed, moved or replaced since Open.
        Status CheckStillThere() const;

        // "<folder>/<name>", as messages and the demo's "wrote" lines print it.
        std::string Display(std::string_view name) const;
        const std::filesystem::path& Path() const { return path; }
        int Descriptor() const { return dirFd; }
        long NameMax() const { return nameMax; }
        long PathMax() const { return pathMax; }

        // Tests: false forces the O_NOFOLLOW walk even where openat2 exists.
        static void UseOpenat2(bool use);

    private:
        OutputFolder() = default;
        // Opens the sub-folder holding `name`'s last component (creating missing ones when
        // `create`); `leaf` gets that component. Returns the descriptor or -1 with `error` set.
        int OpenParent(std::string_view name, bool create, std::string& leaf, Status& error) const;
        Status Replace(std::string_view name, const void* data, std::size_t size, int* streamFd);

        std::filesystem::path path;      // as given
        std::filesystem::path absolute;  // to check the folder is still there
        int dirFd = -1;
        dev_t device = 0;
        ino_t inode = 0;
        long nameMax = 255;
        long pathMax = 4096;
        int lockFd = -1;
    };

    // "" when `name` fits a folder whose path is `folderPathBytes` long (absolute) with these
    // limits, else why: "has a component of N bytes; this folder allows NAME_MAX (M)" or "makes a
    // path of N bytes; this system allows PATH_MAX (M) including the final NUL".
    std::string CheckNameLimits(std::string_view name, long nameMax, long pathMax, std::size_t folderPathBytes);
}
