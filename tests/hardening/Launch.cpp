#include "Launch.h"

#include <fcntl.h>
#include <poll.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hopperlab::testing {

Outcome runHopperlab(const std::vector<std::string>& args, const Launch& launch) {
    int outPipe[2], errPipe[2];
    if (pipe(outPipe) != 0 || pipe(errPipe) != 0) return {};
    const pid_t pid = fork();
    if (pid == 0) {
        // The user first, so that the working folder is entered as that user.
        if (launch.unprivileged && geteuid() == 0 && (setgroups(0, nullptr) != 0 || setgid(65534) != 0 ||
                                                      setuid(65534) != 0))
            _exit(126);
        if (!launch.workingDir.empty() && chdir(launch.workingDir.c_str()) != 0) _exit(127);
        for (const auto& [name, value] : launch.env) setenv(name.c_str(), value.c_str(), 1);
        if (launch.fileSizeLimit >= 0) {
            // A full disk, as far as write() can tell: it fails with EFBIG.
            signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{rlim_t(launch.fileSizeLimit), rlim_t(launch.fileSizeLimit)};
            setrlimit(RLIMIT_FSIZE, &limit);
        }
        const int devNull = open("/dev/null", O_RDONLY);
        dup2(devNull, STDIN_FILENO);
        dup2(outPipe[1], STDOUT_FILENO);
        dup2(errPipe[1], STDERR_FILENO);
        close(outPipe[0]), close(errPipe[0]), close(outPipe[1]), close(errPipe[1]), close(devNull);
        std::vector<char*> argv{const_cast<char*>(HOPPERLAB_EXE)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(HOPPERLAB_EXE, argv.data());
        _exit(127);
    }
    close(outPipe[1]), close(errPipe[1]);
    Outcome o;
    pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
    std::string* sinks[2] = {&o.out, &o.err};
    int open = 2;
    const auto start = std::chrono::steady_clock::now();
    bool killed = false;
    while (open > 0) {
        int wait = -1;
        if (launch.killAfterSeconds >= 0.0 && !killed) {
            const double left = launch.killAfterSeconds -
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (left <= 0.0) {
                kill(pid, SIGKILL);
                killed = true;
            } else {
                wait = int(left * 1000.0) + 1;
            }
        }
        if (poll(fds, 2, wait) <= 0) continue;
        for (int k = 0; k < 2; ++k) {
            if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            char buf[4096];
            const ssize_t n = read(fds[k].fd, buf, sizeof buf);
            if (n > 0) {
                sinks[k]->append(buf, std::size_t(n));
            } else {
                close(fds[k].fd);
                fds[k].fd = -1;
                --open;
            }
        }
    }
    int status = 0;
    waitpid(pid, &status, 0);
    o.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return o;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool unprivilegedCanRun(const std::string& folder) {
    Launch asUser;
    asUser.unprivileged = true;
    asUser.workingDir = folder;
    return runHopperlab({"--version"}, asUser).exitCode == 0;
}

}  // namespace hopperlab::testing
