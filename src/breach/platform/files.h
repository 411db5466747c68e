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

// A regular file mapped read-only (POSIX mmap, populated up front; on Windows a file mapping's view), or read whole
// where the platform has neither. Opening checks the type on the opened descriptor and never blocks, as readRegularFile. The bytes stay valid
// while the object lives. A file truncated by another process while mapped raises SIGBUS on access: the package
// writer replaces files by rename (writeFileAtomically), so a file being read in place is never shortened.
class MappedFile {
public:
    MappedFile() = default;
    ~MappedFile();
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    // false + why, worded as readWholeFile's ("cannot open: ...", "not a regular file", "<n> bytes, over the limit
    // of <max>", "cannot map: <system message>", ...).
    bool open(const std::string& path, uint64_t maxBytes, std::string& why);
    const uint8_t* data() const { return size_ ? data_ : nullptr; }
    size_t size() const { return size_; }
    bool mapped() const { return map_ != nullptr; } // false: read into memory (or empty)

private:
    void release();
    const uint8_t* data_ = nullptr;
    size_t size_ = 0;
    void* map_ = nullptr;         // the mapping, when mapped
    std::vector<uint8_t> owned_;  // the bytes, when read
};

// Writes size bytes to path atomically: into a new temporary file beside it (same folder, so the same file system),
// flushed to disk, then renamed over path. A reader sees the old file or the whole new one, never a part; on failure
// the temporary file is removed and path is untouched. false + why: "cannot write: <system message>" or
// "cannot move the written file into place: <system message>".
bool writeFileAtomically(const std::string& path, const uint8_t* data, size_t size, std::string& why);

// The absolute path with every symbolic link, "." and ".." resolved; empty when the path does not exist.
std::string canonicalPath(const std::string& path);

// True when canonical path `file` lies strictly below canonical folder `dir`.
bool isBelow(const std::string& file, const std::string& dir);

// Whether the process's standard error is a terminal (progress bars redraw in place only there).
bool stderrIsTerminal();

// This machine's name (for reports); "unknown" when the system does not say.
std::string hostName();

} // namespace breach::platform
