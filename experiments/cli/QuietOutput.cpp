#include "cli/QuietOutput.h"

#include <unistd.h>

namespace hopperlab {

QuietOutput::QuietOutput(bool quiet) {
    if (!quiet) return;
    hold(out_, stdout, STDOUT_FILENO);
    hold(err_, stderr, STDERR_FILENO);
}

QuietOutput::~QuietOutput() { finish(0); }

// Without a temporary file (a full /tmp) the stream stays as it was: a
// quiet command that prints is better than one that loses its error.
void QuietOutput::hold(Held& held, std::FILE* stream, int fd) {
    std::FILE* file = std::tmpfile();
    if (file == nullptr) return;
    std::fflush(stream);
    held.saved = dup(fd);
    if (held.saved < 0 || dup2(fileno(file), fd) < 0) {
        if (held.saved >= 0) close(held.saved);
        std::fclose(file);
        held.saved = -1;
        return;
    }
    held.fd = fd;
    held.file = file;
}

void QuietOutput::release(Held& held, std::FILE* stream, bool replay) {
    if (held.file == nullptr) return;
    std::fflush(stream);
    dup2(held.saved, held.fd);
    close(held.saved);
    if (replay) {
        std::rewind(held.file);
        char buffer[4096];
        for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, held.file)) > 0;)
            std::fwrite(buffer, 1, n, stream);
        std::fflush(stream);
    }
    std::fclose(held.file);
    held = Held{};
}

int QuietOutput::finish(int exitCode) {
    release(out_, stdout, exitCode != 0);
    release(err_, stderr, exitCode != 0);
    return exitCode;
}

}  // namespace hopperlab
