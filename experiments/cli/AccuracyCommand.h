#pragma once
#include <optional>
#include <string>

namespace hopperlab {

struct AccuracyCommandArgs {
    std::string experimentFile;
    std::string outDir;  // default: out/<experiment name>
    int jobs = 0;        // 0: all cores
    std::optional<int> samples;
    std::optional<double> duration;
    bool quiet = false;
};
int accuracyCommand(const AccuracyCommandArgs& args);

}  // namespace hopperlab
