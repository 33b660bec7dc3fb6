#include "atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <unistd.h>
#include <vector>

namespace oh {

namespace {

[[noreturn]] void fail(const std::string& path, const char* step, int err)
{
    // Stream errors need not set errno; say so rather than print "Success".
    throw OutputError(fmt::format("output file '{}': {} failed: {}", path, step,
                                  err ? std::strerror(err) : "stream error"));
}

/// Forces the data to disk before the rename, so after a crash the name never points at an empty
/// file (the rename can reach the disk before delayed data blocks do).
void syncToDisk(const std::string& tmp, const std::string& path)
{
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(path, "reopen for fsync", errno);
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0) fail(path, "fsync", err);
}

} // namespace

std::string inDir(const std::string& dir, const std::string& name) { return (std::filesystem::path(dir) / name).string(); }

std::string temporaryPath(const std::string& path)
{
    return fmt::format("{}.tmp.{}", path, ::getpid());
}

int removeTemporaries(const std::string& dir)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    std::vector<fs::path> stale;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const size_t at = name.rfind(".tmp.");
        if (at == std::string::npos || at + 5 == name.size() || !it->is_regular_file()) continue;
        if (name.find_first_not_of("0123456789", at + 5) == std::string::npos) stale.push_back(it->path());
    }
    if (ec && ec != std::errc::no_such_file_or_directory)
        throw OutputError(fmt::format("run folder '{}': cannot list it: {}", dir, ec.message()));
    for (const fs::path& p : stale)
        if (!fs::remove(p, ec) && ec) throw OutputError(fmt::format("output file '{}': remove failed: {}", p.string(), ec.message()));
    return int(stale.size());
}

void writeFileAtomically(const std::string& path, const std::string& content)
{
    writeFileAtomically(path, [&](std::ostream& out) { out << content; });
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write)
{
    const std::string tmp = temporaryPath(path);
    try {
        errno = 0;
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) fail(path, "open", errno);
        errno = 0;
        write(out);
        out.close();
        if (out.fail()) fail(path, "write", errno);
        syncToDisk(tmp, path);
        if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(path, "rename", errno);
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
}

} // namespace oh
