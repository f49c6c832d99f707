#include "emit/output_file.h"

#include "base/errors.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace bristlebot {

namespace fs = std::filesystem;

namespace {

// The system's reason for a failed call, never "Success" (errno can be 0
// when a library reports a failure without a system error).
std::string reason(int err) { return err != 0 ? std::strerror(err) : "write failed"; }

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw UsageError("cannot write " + (path == "-" ? std::string("to standard output") : path) + ": " + why);
}

// What a path names, looked at without following a final symbolic link
// first (a link is written through, in place, never replaced).
enum class Kind { Absent, Regular, Stream, Link, Directory, Refused };

// The names of the process's own standard streams: written in place and
// never "existing" (the shell has just opened them).
bool is_standard_stream_name(const std::string& path) {
    return path == "/dev/stdout" || path == "/dev/stderr" || path.rfind("/dev/fd/", 0) == 0 ||
           path.rfind("/proc/self/fd/", 0) == 0;
}

Kind kind_of(const std::string& path, struct stat& target) {
    struct stat link {};
    if (lstat(path.c_str(), &link) != 0) {
        if (errno == ENOENT) return Kind::Absent;
        fail(path, reason(errno));
    }
    if (S_ISREG(link.st_mode)) {
        target = link;
        return Kind::Regular;
    }
    if (S_ISDIR(link.st_mode)) return Kind::Directory;
    if (S_ISCHR(link.st_mode) || S_ISFIFO(link.st_mode)) {
        target = link;
        return Kind::Stream;
    }
    if (S_ISLNK(link.st_mode)) {
        if (stat(path.c_str(), &target) != 0) {
            if (errno == ENOENT) return Kind::Link;  // dangling: the target is created
            fail(path, reason(errno));
        }
        if (S_ISDIR(target.st_mode)) return Kind::Directory;
        if (S_ISCHR(target.st_mode) || S_ISFIFO(target.st_mode)) return Kind::Stream;
        if (S_ISREG(target.st_mode)) return Kind::Link;
    }
    return Kind::Refused;
}

fs::path directory_of(const std::string& path) {
    const fs::path p(path);
    return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// A new temporary file beside path, opened for writing: its descriptor and name.
int open_temporary(const std::string& path, std::string& name) {
    const fs::path p(path);
    std::string pattern = (directory_of(path) / ("." + p.filename().string() + ".XXXXXX")).string();
    const int fd = mkstemp(pattern.data());
    if (fd < 0) fail(path, reason(errno));
    name = pattern;
    return fd;
}

void write_all(int fd, const std::string& text, const std::string& path) {
    const char* data = text.data();
    std::size_t left = text.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(path, reason(errno));
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
}

void close_checked(int fd, const std::string& path) {
    if (::close(fd) != 0) fail(path, reason(errno));
}

// Temporary file + rename; mode as a newly created file (0666 & ~umask).
void replace_regular_file(const std::string& path, const std::string& text) {
    std::string tmp;
    const int fd = open_temporary(path, tmp);
    try {
        write_all(fd, text, path);
        const mode_t mask = umask(0);
        umask(mask);
        if (fchmod(fd, 0666 & ~mask) != 0) fail(path, reason(errno));
        close_checked(fd, path);
    } catch (...) {
        ::close(fd);
        ::unlink(tmp.c_str());
        throw;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        fail(path, reason(err));
    }
}

void write_in_place(const std::string& path, const std::string& text) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOCTTY | O_CLOEXEC, 0666);
    if (fd < 0) fail(path, reason(errno));
    try {
        write_all(fd, text, path);
    } catch (...) {
        ::close(fd);
        throw;
    }
    close_checked(fd, path);
}

// The file a path will write: symbolic links followed, also a dangling one
// (a link to a file not yet written names that file), parents made
// canonical. Two outputs that meet here would overwrite each other.
fs::path written_file(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::absolute(path, ec);
    for (int hops = 0; hops < 40; ++hops) {
        const fs::path parent = fs::weakly_canonical(p.parent_path(), ec);
        p = parent / p.filename();
        if (!fs::is_symlink(fs::symlink_status(p, ec))) break;
        const fs::path target = fs::read_symlink(p, ec);
        if (ec) break;
        p = target.is_absolute() ? target : parent / target;
    }
    return fs::weakly_canonical(p, ec);
}

}  // namespace

void check_output_path(const std::string& path, bool force) {
    if (path == "-") return;
    if (path.empty()) throw UsageError("an output path is empty");
    struct stat st {};
    const Kind kind = kind_of(path, st);
    switch (kind) {
        case Kind::Directory:
            fail(path, "it is a directory");
        case Kind::Refused:
            fail(path, "not a regular file, character device or FIFO");
        case Kind::Stream:
            if (access(path.c_str(), W_OK) != 0) fail(path, reason(errno));
            return;
        case Kind::Link:
        case Kind::Regular: {
            if (!force && !is_standard_stream_name(path)) {
                struct stat target {};
                if (kind == Kind::Link && ::stat(path.c_str(), &target) != 0)
                    throw UsageError("output file " + path +
                                     " is a symbolic link to a file that does not exist (use --force to write "
                                     "through it)");
                throw UsageError("output file " + path + " exists (use --force to overwrite)");
            }
            if (kind == Kind::Link) {
                if (access(path.c_str(), W_OK) != 0 && errno != ENOENT) fail(path, reason(errno));
                return;
            }
            break;
        }
        case Kind::Absent:
            break;
    }
    // A new or replaced regular file: its directory must exist and accept
    // a new file (the rename's temporary). Creating one is the only test
    // that is right for root, read-only mounts and /proc alike.
    const fs::path dir = directory_of(path);
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw UsageError("cannot write " + path + ": directory " + dir.string() + " does not exist");
    std::string probe;
    const int fd = open_temporary(path, probe);
    ::close(fd);
    ::unlink(probe.c_str());
}

void check_output_paths(const std::vector<NamedOutput>& outputs, bool force) {
    std::vector<std::pair<const NamedOutput*, fs::path>> seen;
    for (const NamedOutput& o : outputs) {
        if (o.second.empty()) continue;
        check_output_path(o.second, force);
        struct stat st {};
        if (o.second != "-" && stat(o.second.c_str(), &st) == 0 && S_ISCHR(st.st_mode)) continue;
        const fs::path id = o.second == "-" ? fs::path("-") : written_file(o.second);
        for (const auto& [other, other_id] : seen)
            if (other_id == id)
                throw UsageError(o.first + " and " + other->first + " name the same file (" +
                                 (o.second == "-" ? std::string("standard output") : o.second) + ")");
        seen.emplace_back(&o, id);
    }
}

OutputDirectory::OutputDirectory(const std::string& option, const std::string& path) : path_(path) {
    if (path.empty()) throw UsageError(option + " needs a directory (got an empty string)");
    const fs::path dir(path);
    std::error_code ec;
    if (path == "-")
        throw UsageError(option + " writes several files into a directory; '-' (standard output) is not one");
    if (fs::is_directory(dir, ec)) return;
    if (fs::exists(fs::symlink_status(dir, ec))) throw UsageError(option + " " + path + " is not a directory");
    // `--cpp x.h` would make a directory named x.h: the files' names come from --basename.
    const std::string ext = dir.extension().string();
    if (ext == ".h" || ext == ".hpp" || ext == ".cpp" || ext == ".cc" || ext == ".m")
        throw UsageError(option + " takes a directory, not a file name (got '" + path +
                         "'; the files are named <model>_order<K>, or by --basename)");
    // The outermost missing ancestor is what a failure must remove.
    fs::path outer = dir;
    for (fs::path p = dir.parent_path(); !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path())
        outer = p;
    if (!fs::create_directories(dir, ec) || ec)
        throw UsageError("cannot create directory " + path + ": " + (ec ? ec.message() : std::string("failed")));
    created_ = outer.string();
}

OutputDirectory::OutputDirectory(OutputDirectory&& other) noexcept
    : path_(std::move(other.path_)), created_(std::move(other.created_)) {
    other.created_.clear();
}

OutputDirectory& OutputDirectory::operator=(OutputDirectory&& other) noexcept {
    if (this != &other) {
        std::swap(path_, other.path_);
        std::swap(created_, other.created_);
    }
    return *this;
}

OutputDirectory::~OutputDirectory() {
    if (created_.empty()) return;
    std::error_code ec;
    fs::remove_all(created_, ec);
}

void write_output_file(const std::string& path, const std::string& text, bool force) {
    if (path == "-") {
        write_stdout(text);
        return;
    }
    check_output_path(path, force);
    struct stat st {};
    const Kind kind = kind_of(path, st);
    if (kind == Kind::Absent || kind == Kind::Regular)
        replace_regular_file(path, text);
    else
        write_in_place(path, text);
}

void write_stdout(const std::string& text) {
    std::cout.flush();
    if (std::fflush(stdout) != 0 || !std::cout) fail("-", reason(errno));
    write_all(STDOUT_FILENO, text, "-");
}

void finish_stdout() {
    errno = 0;
    std::cout.flush();
    const bool ok = std::fflush(stdout) == 0 && !std::ferror(stdout) && std::cout;
    if (!ok) {
        std::cout.clear();
        fail("-", reason(errno));
    }
}

}  // namespace bristlebot
