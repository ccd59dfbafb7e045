#pragma once
#include <cstdio>

namespace hopperlab {

// --quiet: nothing on the terminal when the command succeeds. While it is
// alive, standard output and standard error (the file descriptors, so a
// child process's lines too) go to temporary files; finish() puts the
// terminal back and, when the command failed, prints what was held back
// there, so an error still reads as without --quiet.
class QuietOutput {
public:
    explicit QuietOutput(bool quiet);
    ~QuietOutput();
    QuietOutput(const QuietOutput&) = delete;
    QuietOutput& operator=(const QuietOutput&) = delete;

    // Returns `exitCode`, for `return quiet.finish(command(args));`.
    int finish(int exitCode);

private:
    struct Held {
        int fd = -1;           // the stream's own descriptor (1 or 2)
        int saved = -1;        // where it pointed before
        std::FILE* file = nullptr;  // what was written meanwhile
    };
    Held out_, err_;
    void hold(Held& held, std::FILE* stream, int fd);
    void release(Held& held, std::FILE* stream, bool replay);
};

}  // namespace hopperlab
