#include "cli/ExperimentInput.h"

#include <cerrno>
#include <cstring>
#include <iostream>

#include "experiment/TextCheck.h"

namespace hopperlab {

namespace {

// The name errors give standard input.
constexpr const char* kStdinName = "<stdin>";

// One byte more than the loader accepts, so that its size check, not a
// silent cut, refuses a longer input.
std::string readStandardInput() {
    std::string text(kMaxFileBytes + 1, '\0');
    std::cin.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(std::cin.gcount()));
    if (std::cin.bad())
        throw InputError(kStdinName, {}, "", "cannot read the experiment: " + std::string(std::strerror(errno)));
    return text;
}

}  // namespace

Experiment loadExperimentArgument(const std::string& fileOrDash) {
    if (fileOrDash == "-") return parseExperiment(readStandardInput(), kStdinName);
    return loadExperiment(fileOrDash);
}

}  // namespace hopperlab
