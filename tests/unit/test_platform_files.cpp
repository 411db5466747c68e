// platform/files: what the importers rely on (type checks that never block, size limits, confinement below a folder).
#include "breach/platform/files.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "fifo.h"

using namespace breach::platform;
namespace fs = std::filesystem;

namespace {

struct FilesTempDir {
    fs::path path;
    FilesTempDir() {
        path = fs::temp_directory_path() / ("breach-files-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~FilesTempDir() { fs::remove_all(path); }
    std::string file(const std::string& name, const std::string& bytes) const {
        std::ofstream(path / name, std::ios::binary) << bytes;
        return (path / name).string();
    }
};

} // namespace

TEST(PlatformFiles, InfoTellsRegularFilesFromEverythingElse) {
    FilesTempDir d;
    const std::string f = d.file("a.bin", "12345");
    EXPECT_EQ(fileInfo(f).kind, FileKind::Regular);
    EXPECT_EQ(fileInfo(f).size, 5u);
    EXPECT_EQ(fileInfo(d.path.string()).kind, FileKind::Other);
    const FileInfo missing = fileInfo((d.path / "nope").string());
    EXPECT_EQ(missing.kind, FileKind::Missing);
    EXPECT_EQ(missing.error, "No such file or directory");
    if (!breach::test::kHaveFifos) GTEST_SKIP() << "no FIFOs on this system (regular files and folders were checked)";
    const std::string fifo = (d.path / "fifo").string();
    ASSERT_TRUE(breach::test::makeFifo(fifo));
    EXPECT_EQ(fileInfo(fifo).kind, FileKind::Other);
}

TEST(PlatformFiles, ReadsWholeFilesAndRefusesWhatItMustNotWaitOn) {
    FilesTempDir d;
    std::vector<uint8_t> out;
    const std::string f = d.file("a.bin", std::string("ab\0cd", 5));
    ReadResult r = readRegularFile(f, 5, out);
    EXPECT_EQ(r.status, ReadStatus::Ok);
    EXPECT_EQ(out, (std::vector<uint8_t>{'a', 'b', 0, 'c', 'd'}));
    r = readRegularFile(f, 4, out);
    EXPECT_EQ(r.status, ReadStatus::TooLarge);
    EXPECT_EQ(r.size, 5u);
    // A FIFO with no writer: a blocking open would hang this test forever.
    const std::string fifo = (d.path / "fifo").string();
    if (breach::test::makeFifo(fifo)) EXPECT_EQ(readRegularFile(fifo, 100, out).status, ReadStatus::NotRegular);
    else EXPECT_FALSE(breach::test::kHaveFifos) << "mkfifo failed";
    EXPECT_EQ(readRegularFile(d.path.string(), 100, out).status, ReadStatus::NotRegular);
    r = readRegularFile((d.path / "nope").string(), 100, out);
    EXPECT_EQ(r.status, ReadStatus::CannotOpen);
    EXPECT_EQ(r.error, "No such file or directory");
    EXPECT_EQ(readRegularFile(d.file("empty", ""), 0, out).status, ReadStatus::Ok);
    EXPECT_TRUE(out.empty());
}

TEST(PlatformFiles, BelowMeansStrictlyInsideAfterResolvingLinks) {
    FilesTempDir d;
    fs::create_directories(d.path / "assets" / "sub");
    fs::create_directories(d.path / "assets-other");
    const std::string inside = d.file("assets/sub/t.png", "x");
    const std::string sibling = d.file("assets-other/t.png", "x");
    const std::string base = canonicalPath((d.path / "assets").string());
    ASSERT_FALSE(base.empty());
    EXPECT_TRUE(isBelow(canonicalPath(inside), base));
    EXPECT_TRUE(isBelow(canonicalPath(inside), base + "/"));
    EXPECT_FALSE(isBelow(canonicalPath(sibling), base)); // a shared name prefix is not a parent folder
    EXPECT_FALSE(isBelow(base, base));
    EXPECT_FALSE(isBelow("", base));
    EXPECT_FALSE(isBelow(canonicalPath(inside), ""));
    // A link inside the folder that points out of it resolves outside.
    std::error_code linkError;
    fs::create_symlink(sibling, d.path / "assets" / "link.png", linkError);
#if defined(_WIN32)
    // Windows lets only privileged (or developer-mode) processes make symbolic links; Wine has none.
    if (linkError) std::printf("symbolic link not made (%s): the link case is not checked here\n", linkError.message().c_str());
#else
    ASSERT_FALSE(linkError) << linkError.message();
#endif
    if (!linkError) {
        EXPECT_FALSE(isBelow(canonicalPath((d.path / "assets" / "link.png").string()), base));
    }
    EXPECT_EQ(canonicalPath((d.path / "assets" / "sub" / ".." / "sub" / "t.png").string()), canonicalPath(inside));
    EXPECT_TRUE(canonicalPath((d.path / "nope").string()).empty());
    EXPECT_TRUE(isBelow("/x", "/"));
}

TEST(PlatformFiles, HostNameIsNeverEmpty) { EXPECT_FALSE(hostName().empty()); }

TEST(PlatformFiles, WritesAtomicallyOverAnOldFileAndLeavesNothingOnFailure) {
    FilesTempDir d;
    const std::string f = (d.path / "out.bin").string();
    std::string why;
    const std::vector<uint8_t> a = {1, 2, 3}, b = {4, 5};
    ASSERT_TRUE(writeFileAtomically(f, a.data(), a.size(), why)) << why;
    ASSERT_TRUE(writeFileAtomically(f, b.data(), b.size(), why)) << why; // replaces it
    std::vector<uint8_t> out;
    ASSERT_TRUE(readWholeFile(f, 100, out, why)) << why;
    EXPECT_EQ(out, b);
    ASSERT_TRUE(writeFileAtomically(f, nullptr, 0, why)) << why; // an empty file is a file
    EXPECT_EQ(fileInfo(f).size, 0u);
    size_t entries = 0;
    for (const auto& e : fs::directory_iterator(d.path)) entries += e.exists();
    EXPECT_EQ(entries, 1u) << "no temporary file is left behind";
    // A folder that does not exist: nothing written, the reason said.
    const std::string missing = (d.path / "no" / "out.bin").string();
    EXPECT_FALSE(writeFileAtomically(missing, a.data(), a.size(), why));
    EXPECT_EQ(why, "cannot write: No such file or directory");
    // A folder in the way of the rename: the temporary file is removed again.
    fs::create_directories(d.path / "dir.bin" / "inside");
    EXPECT_FALSE(writeFileAtomically((d.path / "dir.bin").string(), a.data(), a.size(), why));
    EXPECT_EQ(why.rfind("cannot move the written file into place: ", 0), 0u) << why;
    entries = 0;
    for (const auto& e : fs::directory_iterator(d.path)) entries += e.exists();
    EXPECT_EQ(entries, 2u) << "out.bin and dir.bin only";
}

TEST(PlatformFiles, MapsRegularFilesAndRefusesTheRest) {
    FilesTempDir d;
    std::string bytes(70000, '\0');
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i * 7 + 3);
    const std::string f = d.file("m.bin", bytes);
    std::string why;
    {
        MappedFile m;
        ASSERT_TRUE(m.open(f, bytes.size(), why)) << why;
        EXPECT_TRUE(m.mapped()); // POSIX mmap, or the Windows file mapping: both systems here map
        ASSERT_EQ(m.size(), bytes.size());
        EXPECT_EQ(std::memcmp(m.data(), bytes.data(), bytes.size()), 0);
        MappedFile moved(std::move(m));
        EXPECT_EQ(moved.size(), bytes.size());
        EXPECT_EQ(m.size(), 0u);
        EXPECT_EQ(std::memcmp(moved.data(), bytes.data(), bytes.size()), 0);
    }
    MappedFile m;
    EXPECT_FALSE(m.open(f, bytes.size() - 1, why));
    EXPECT_EQ(why, "70000 bytes, over the limit of 69999");
    EXPECT_FALSE(m.open(d.path.string(), 100, why));
    EXPECT_EQ(why, "not a regular file");
    EXPECT_FALSE(m.open((d.path / "nope").string(), 100, why));
    EXPECT_EQ(why, "cannot open: No such file or directory");
    ASSERT_TRUE(m.open(d.file("empty", ""), 0, why)) << why;
    EXPECT_EQ(m.size(), 0u);
    EXPECT_EQ(m.data(), nullptr);
}
