#include "execution/DurableFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hopperlab {

namespace {

// "PATH: is a symbolic link ..." and the like for what lstat finds at a
// name where an output file belongs; "" when nothing or a regular file is there.
std::string inTheWay(const std::string& path) {
    struct stat st;
    if (lstat(path.c_str(), &st) != 0) return "";
    if (S_ISLNK(st.st_mode))
        return path + ": is a symbolic link where an output belongs; hopperlab does not write through links "
                      "(remove it, or choose another --out)";
    if (S_ISDIR(st.st_mode)) return path + ": is a folder where an output file belongs (remove it, or choose another --out)";
    if (!S_ISREG(st.st_mode)) return path + ": is not a regular file (remove it, or choose another --out)";
    return "";
}

}  // namespace

void refuseNonRegularOutput(const std::string& path) {
    if (const std::string problem = inTheWay(path); !problem.empty()) throw std::runtime_error(problem);
}

int createNewFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0) return fd;
    const int error = errno;
    if (const std::string problem = inTheWay(path); error == EEXIST && !problem.empty())
        throw std::runtime_error(problem);
    throw std::runtime_error(path + ": cannot create: " + std::strerror(error));
}

int openOwnFile(const std::string& path, int flags) {
    if (const std::string problem = inTheWay(path); !problem.empty())
        throw std::runtime_error(problem);
    const int fd = ::open(path.c_str(), flags | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
        const int error = errno;
        if (const std::string problem = inTheWay(path); !problem.empty())
            throw std::runtime_error(problem);
        throw std::runtime_error(path + ": cannot open: " + std::strerror(error));
    }
    // What the name held between the check and the open: a fifo or device
    // opened through O_NONBLOCK is still no regular file.
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw std::runtime_error(path + ": is not a regular file (remove it, or choose another --out)");
    }
    return fd;
}

void createFolder(const std::string& path) {
    if (path.empty() || path == "." || path == "/") return;
    struct stat st;
    if (lstat(path.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) return;
        if (S_ISLNK(st.st_mode))
            throw std::runtime_error(path + ": is a symbolic link where a folder belongs; hopperlab does not write "
                                            "through links (give the folder it points to, or remove it)");
        throw std::runtime_error(path + ": is a file, not a folder");
    }
    std::string parent = path;
    while (parent.size() > 1 && parent.back() == '/') parent.pop_back();
    const std::string::size_type slash = parent.rfind('/');
    if (slash != std::string::npos) {
        parent.resize(slash == 0 ? 1 : slash);
        // A parent that exists (a link to a folder included) is the user's.
        struct stat up;
        if (::stat(parent.c_str(), &up) != 0) createFolder(parent);
    }
    if (::mkdir(path.c_str(), 0755) != 0) {
        const int error = errno;
        // Another command made it meanwhile: fine if it is a real folder.
        if (error == EEXIST && lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return;
        if (error == EEXIST) createFolder(path);  // says what is in the way
        throw std::runtime_error(path + ": " + std::strerror(error));
    }
}

std::string withoutPath(const std::string& message, const std::string& path) {
    const std::string prefix = path + ": ";
    return message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size()) : message;
}

bool writeWhole(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n == 0) errno = EIO;
        if (n <= 0) return false;
        done += std::size_t(n);
    }
    return true;
}

void writeFileReplacing(const std::string& path, const std::string& content) {
    refuseNonRegularOutput(path);
    const std::string::size_type slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::string temporary = dir + "." + name + ".new-" + std::to_string(getpid());
    auto fail = [&](const std::string& what, int error) {
        ::unlink(temporary.c_str());
        throw std::runtime_error(path + ": " + what + ": " + std::strerror(error));
    };
    int fd = -1;
    try {
        fd = createNewFile(temporary);
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": cannot write: " + e.what());
    }
    if (!writeWhole(fd, content)) {
        const int error = errno ? errno : EIO;
        ::close(fd);
        fail("cannot write", error);
    }
    if (::fsync(fd) != 0) {
        const int error = errno;
        ::close(fd);
        fail("cannot write", error);
    }
    if (::close(fd) != 0) fail("cannot write", errno);
    refuseNonRegularOutput(path);
    if (::rename(temporary.c_str(), path.c_str()) != 0) fail("cannot replace", errno);
}

std::string readTableFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(path + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw std::invalid_argument(path + ": cannot be read");
    return text.str();
}

}  // namespace hopperlab
