// POSIX: open(O_NONBLOCK) + fstat on the descriptor, so the type check and the read see the same file. Elsewhere
// (Windows) std::filesystem + streams: there a named pipe is not a path in the file tree, so the check-then-read
// race that O_NONBLOCK closes on POSIX does not arise.
#include "breach/platform/files.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <new>
#include <system_error>

#if defined(__unix__) || defined(__APPLE__)
#define BREACH_POSIX_FILES 1
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#else
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <cerrno>
#include <cstring>
#include <io.h> // _isatty
#endif
#include "breach/platform/detail/win32.h"

namespace breach::platform {

namespace fs = std::filesystem;

FileInfo fileInfo(const std::string& path) {
    FileInfo info;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || st.type() == fs::file_type::not_found) {
        info.error = ec ? ec.message() : std::make_error_code(std::errc::no_such_file_or_directory).message();
        return info;
    }
    if (st.type() != fs::file_type::regular) {
        info.kind = FileKind::Other;
        return info;
    }
    info.kind = FileKind::Regular;
    info.size = uint64_t(fs::file_size(path, ec));
    if (ec) info.size = 0;
    return info;
}

#if BREACH_POSIX_FILES
ReadResult readRegularFile(const std::string& path, uint64_t maxBytes, std::vector<uint8_t>& out) {
    ReadResult r;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        r.error = std::strerror(errno);
        return r;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        r.status = ReadStatus::NotRegular;
        return r;
    }
    r.size = uint64_t(st.st_size);
    if (r.size > maxBytes) {
        ::close(fd);
        r.status = ReadStatus::TooLarge;
        return r;
    }
    try {
        out.resize(size_t(r.size));
    } catch (const std::bad_alloc&) {
        ::close(fd);
        r.status = ReadStatus::OutOfMemory;
        return r;
    }
    size_t done = 0;
    while (done < out.size()) {
        const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += size_t(n);
    }
    ::close(fd);
    r.status = done == out.size() ? ReadStatus::Ok : ReadStatus::ShortRead;
    return r;
}

bool writeFileAtomically(const std::string& path, const uint8_t* data, size_t size, std::string& why) {
    static std::atomic<uint64_t> counter{0};
    const std::string tmp = path + ".tmp-" + std::to_string(uint64_t(::getpid())) + "-" + std::to_string(++counter);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        why = std::string("cannot write: ") + std::strerror(errno);
        return false;
    }
    size_t done = 0;
    int error = 0;
    while (done < size) {
        const ssize_t n = ::write(fd, data + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = n < 0 ? errno : EIO;
            break;
        }
        done += size_t(n);
    }
    if (!error && ::fsync(fd) != 0) error = errno;
    if (::close(fd) != 0 && !error) error = errno;
    if (error) {
        ::unlink(tmp.c_str());
        why = std::string("cannot write: ") + std::strerror(error);
        return false;
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        error = errno;
        ::unlink(tmp.c_str());
        why = std::string("cannot move the written file into place: ") + std::strerror(error);
        return false;
    }
    return true;
}

bool stderrIsTerminal() { return ::isatty(2) == 1; }

std::string hostName() {
    char b[256] = {};
    if (gethostname(b, sizeof b - 1) != 0 || !*b) return "unknown";
    return b;
}
#else
ReadResult readRegularFile(const std::string& path, uint64_t maxBytes, std::vector<uint8_t>& out) {
    ReadResult r;
    const FileInfo info = fileInfo(path);
    if (info.kind == FileKind::Missing) {
        r.error = info.error;
        return r;
    }
    if (info.kind != FileKind::Regular) {
        r.status = ReadStatus::NotRegular;
        return r;
    }
    r.size = info.size;
    if (r.size > maxBytes) {
        r.status = ReadStatus::TooLarge;
        return r;
    }
    std::ifstream in(fs::path(path), std::ios::binary);
    if (!in) {
        r.error = "cannot open";
        return r;
    }
    try {
        out.resize(size_t(r.size));
    } catch (const std::bad_alloc&) {
        r.status = ReadStatus::OutOfMemory;
        return r;
    }
    in.read(reinterpret_cast<char*>(out.data()), std::streamsize(out.size()));
    r.status = size_t(in.gcount()) == out.size() ? ReadStatus::Ok : ReadStatus::ShortRead;
    return r;
}

bool writeFileAtomically(const std::string& path, const uint8_t* data, size_t size, std::string& why) {
    static std::atomic<uint64_t> counter{0};
    const std::string tmp = path + ".tmp-" +
                            std::to_string(uint64_t(std::chrono::steady_clock::now().time_since_epoch().count())) + "-" +
                            std::to_string(++counter);
    {
        errno = 0; // the C runtime's open under the stream sets it (ENOENT for a missing folder)
        std::ofstream o(fs::path(tmp), std::ios::binary | std::ios::trunc);
        if (!o || !o.write(reinterpret_cast<const char*>(data), std::streamsize(size)) || !o.flush()) {
            const int error = errno;
            std::error_code ignored;
            fs::remove(tmp, ignored);
            why = std::string("cannot write: ") + (error ? std::strerror(error) : "the file could not be written");
            return false;
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        why = "cannot move the written file into place: " + ec.message();
        return false;
    }
    return true;
}

bool stderrIsTerminal() { return _isatty(2) != 0; }

std::string hostName() {
    const char* name = std::getenv("COMPUTERNAME");
    return name && *name ? name : "unknown";
}
#endif

bool readWholeFile(const std::string& path, uint64_t maxBytes, std::vector<uint8_t>& out, std::string& why) {
    auto tooLarge = [&](uint64_t size) {
        return std::to_string(size) + " bytes, over the limit of " + std::to_string(maxBytes);
    };
    // The size and type first (no open), then the read, which checks them again on the opened file.
    const FileInfo info = fileInfo(path);
    if (info.kind == FileKind::Missing) why = "cannot open: " + info.error;
    else if (info.kind != FileKind::Regular) why = "not a regular file";
    else if (info.size > maxBytes) why = tooLarge(info.size);
    if (!why.empty()) return false;
    const ReadResult read = readRegularFile(path, maxBytes, out);
    switch (read.status) {
    case ReadStatus::Ok: return true;
    case ReadStatus::CannotOpen: why = "cannot open: " + read.error; break;
    case ReadStatus::NotRegular: why = "not a regular file"; break;
    case ReadStatus::TooLarge: why = tooLarge(read.size); break;
    case ReadStatus::OutOfMemory: why = "out of memory"; break;
    case ReadStatus::ShortRead: why = "short read"; break;
    }
    out.clear();
    return false;
}

MappedFile::~MappedFile() { release(); }

MappedFile::MappedFile(MappedFile&& other) noexcept { *this = std::move(other); }

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this == &other) return *this;
    release();
    map_ = other.map_;
    size_ = other.size_;
    owned_ = std::move(other.owned_);
    data_ = map_ ? static_cast<const uint8_t*>(map_) : owned_.data();
    other.map_ = nullptr;
    other.data_ = nullptr;
    other.size_ = 0;
    return *this;
}

void MappedFile::release() {
#if BREACH_POSIX_FILES
    if (map_) ::munmap(map_, size_);
#elif defined(_WIN32)
    if (map_) UnmapViewOfFile(map_);
#endif
    map_ = nullptr;
    data_ = nullptr;
    size_ = 0;
    owned_.clear();
    owned_.shrink_to_fit();
}

bool MappedFile::open(const std::string& path, uint64_t maxBytes, std::string& why) {
    release();
#if BREACH_POSIX_FILES
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        why = std::string("cannot open: ") + std::strerror(errno);
        return false;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        why = "not a regular file";
        return false;
    }
    const uint64_t size = uint64_t(st.st_size);
    if (size > maxBytes || size > uint64_t(SIZE_MAX)) {
        ::close(fd);
        why = std::to_string(size) + " bytes, over the limit of " + std::to_string(maxBytes);
        return false;
    }
    if (size == 0) {
        ::close(fd);
        return true; // mmap refuses length 0; an empty file is empty bytes
    }
    int flags = MAP_PRIVATE;
#ifdef MAP_POPULATE
    flags |= MAP_POPULATE; // the loader reads every byte (checksums): fault the pages in with one call
#endif
    void* p = ::mmap(nullptr, size_t(size), PROT_READ, flags, fd, 0);
    const int error = errno;
    ::close(fd); // the mapping keeps the file
    if (p == MAP_FAILED) {
        why = std::string("cannot map: ") + std::strerror(error);
        return false;
    }
    map_ = p;
    data_ = static_cast<const uint8_t*>(p);
    size_ = size_t(size);
    return true;
#elif defined(_WIN32)
    // A read-only view of a file mapping. Windows keeps a mapped file from being replaced while the view lives (the
    // package writer's rename then fails, saying so), which POSIX allows.
    const FileInfo info = fileInfo(path);
    if (info.kind == FileKind::Missing) {
        why = "cannot open: " + info.error;
        return false;
    }
    if (info.kind != FileKind::Regular) {
        why = "not a regular file";
        return false;
    }
    HANDLE file = CreateFileW(fs::path(path).c_str(), GENERIC_READ, FILE_SHARE_READ | FILE_SHARE_DELETE, nullptr,
                              OPEN_EXISTING, FILE_ATTRIBUTE_NORMAL, nullptr);
    if (file == INVALID_HANDLE_VALUE) {
        why = "cannot open: " + win32ErrorText(GetLastError());
        return false;
    }
    LARGE_INTEGER li{};
    if (GetFileType(file) != FILE_TYPE_DISK || !GetFileSizeEx(file, &li)) { // checked on the opened handle
        CloseHandle(file);
        why = "not a regular file";
        return false;
    }
    const uint64_t size = uint64_t(li.QuadPart);
    if (size > maxBytes || size > uint64_t(SIZE_MAX)) {
        CloseHandle(file);
        why = std::to_string(size) + " bytes, over the limit of " + std::to_string(maxBytes);
        return false;
    }
    if (size == 0) {
        CloseHandle(file);
        return true; // a mapping of length 0 is refused; an empty file is empty bytes
    }
    HANDLE mapping = CreateFileMappingW(file, nullptr, PAGE_READONLY, 0, 0, nullptr);
    const DWORD mapError = GetLastError();
    CloseHandle(file); // the mapping keeps the file
    if (!mapping) {
        why = "cannot map: " + win32ErrorText(mapError);
        return false;
    }
    void* p = MapViewOfFile(mapping, FILE_MAP_READ, 0, 0, size_t(size));
    const DWORD viewError = GetLastError();
    CloseHandle(mapping); // the view keeps the mapping
    if (!p) {
        why = "cannot map: " + win32ErrorText(viewError);
        return false;
    }
    map_ = p;
    data_ = static_cast<const uint8_t*>(p);
    size_ = size_t(size);
    return true;
#else
    if (!readWholeFile(path, maxBytes, owned_, why)) return false;
    data_ = owned_.data();
    size_ = owned_.size();
    return true;
#endif
}

std::string canonicalPath(const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::canonical(path, ec);
    return ec ? std::string() : p.string();
}

bool isBelow(const std::string& file, const std::string& dir) {
    if (file.empty() || dir.empty()) return false;
    const fs::path f(file);
    fs::path d(dir);
    if (!d.has_filename() && d.has_relative_path()) d = d.parent_path(); // "/a/b/" is "/a/b"
    const auto [dIt, fIt] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
    return dIt == d.end() && fIt != f.end();
}

} // namespace breach::platform
