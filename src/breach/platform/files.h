// Files as the importers need them, behind one interface so that nothing outside platform/ is tied to POSIX.
// GL-free: the offline tools and the importers link this module without any GL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace breach::platform {

enum class FileKind { Missing, Regular, Other }; // Other: a folder, FIFO, device, socket ...

struct FileInfo {
    FileKind kind = FileKind::Missing;
    uint64_t size = 0;  // bytes, for regular files
    std::string error;  // Missing: why (the system's message, e.g. "No such file or directory")
};

// What `path` is, following symbolic links.
FileInfo fileInfo(const std::string& path);

enum class ReadStatus { Ok, CannotOpen, NotRegular, TooLarge, OutOfMemory, ShortRead };

struct ReadResult {
    ReadStatus status = ReadStatus::CannotOpen;
    uint64_t size = 0;  // the file's size when known (TooLarge reports it)
    std::string error;  // CannotOpen: the system's message
};

// Reads a whole regular file of at most maxBytes into out. The type is checked on the opened file, and opening
// never blocks: a path that was swapped for a FIFO or a device after an earlier check is refused, not waited on.
ReadResult readRegularFile(const std::string& path, uint64_t maxBytes, std::vector<uint8_t>& out);

// fileInfo, then readRegularFile, with the reason as the importers' messages say it: "cannot open: <system message>",
// "not a regular file", "<n> bytes, over the limit of <max>", "out of memory", "short read". false + why.
bool readWholeFile(const std::string& path, uint64_t maxBytes, std::vector<uint8_t>& out, std::string& why);

// Writes size bytes to path atomically: into a new temporary file beside it (same folder, so the same file system),
// flushed to disk, then renamed over path. A reader sees the old file or the whole new one, never a part; on failure
// the temporary file is removed and path is untouched. false + why: "cannot write: <system message>" or
// "cannot move the written file into place: <system message>".
bool writeFileAtomically(const std::string& path, const uint8_t* data, size_t size, std::string& why);

// The absolute path with every symbolic link, "." and ".." resolved; empty when the path does not exist.
std::string canonicalPath(const std::string& path);

// True when canonical path `file` lies strictly below canonical folder `dir`.
bool isBelow(const std::string& file, const std::string& dir);

// This machine's name (for reports); "unknown" when the system does not say.
std::string hostName();

} // namespace breach::platform
