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

void refuseNonRegularOutput(const std::string& path) {
    struct stat st;
    if (lstat(path.c_str(), &st) != 0) return;  // not there: fine
    if (S_ISLNK(st.st_mode))
        throw std::runtime_error(path + ": is a symbolic link where an output belongs; hopperlab does not write "
                                 "through links (remove it, or choose another --out)");
    if (S_ISDIR(st.st_mode))
        throw std::runtime_error(path + ": is a folder where an output file belongs (remove it, or choose another --out)");
    if (!S_ISREG(st.st_mode))
        throw std::runtime_error(path + ": is not a regular file (remove it, or choose another --out)");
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
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int error = n < 0 ? errno : EIO;
            ::close(fd);
            fail("cannot write", error);
        }
        done += std::size_t(n);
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
