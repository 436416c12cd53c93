#include "base/files.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rs {

namespace {
std::string systemError(const std::string& what, const std::string& path) {
    return what + " '" + path + "': " + std::strerror(errno);
}

// Keeps the extension last, so writers that choose a format by extension still work.
std::string temporaryName(const std::string& target) {
    static std::atomic<unsigned> counter{0};
    size_t slash = target.find_last_of('/');
    size_t dot = target.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        dot = target.size();
    return target.substr(0, dot) + ".tmp-" + std::to_string(getpid()) + "-" +
           std::to_string(counter++) + target.substr(dot);
}
} // namespace

Expected<std::string> readFile(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return makeError(systemError("cannot open", path));
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return makeError("cannot read '" + path + "': not a regular file");
    }
    std::string data;
    data.resize(static_cast<size_t>(st.st_size));
    size_t done = 0;
    while (done < data.size()) {
        ssize_t n = ::read(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += static_cast<size_t>(n);
    }
    ::close(fd);
    data.resize(done);
    return data;
}

Expected<void> writeFileAtomically(const std::string& path, std::string_view data) {
    AtomicOutput out(path);
    int fd = ::open(out.tempPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return makeError(systemError("cannot create", path));
    size_t done = 0;
    while (done < data.size()) {
        ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            std::string msg = systemError("cannot write", path);
            ::close(fd);
            return makeError(msg);
        }
        done += static_cast<size_t>(n);
    }
    if (::close(fd) != 0) return makeError(systemError("cannot write", path));
    return out.commit();
}

AtomicOutput::AtomicOutput(std::string target)
    : target_(std::move(target)), temp_(temporaryName(target_)) {}

AtomicOutput::~AtomicOutput() {
    if (!committed_) std::remove(temp_.c_str());
}

Expected<void> AtomicOutput::commit() {
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
        std::string msg = systemError("cannot rename to", target_);
        std::remove(temp_.c_str());
        committed_ = true;
        return makeError(msg);
    }
    committed_ = true;
    return {};
}

} // namespace rs
