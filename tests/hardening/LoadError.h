#pragma once
#include <string>

#include "experiment/ExperimentLoader.h"

namespace hopperlab::testing {

// The loader's error text for `yaml` read as the file `file`, or "" when it
// loads: what a user sees for a bad experiment file.
inline std::string loadErrorOf(const std::string& yaml, const std::string& file = "bad.yaml") {
    try {
        parseExperiment(yaml, file);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace hopperlab::testing
