// libFuzzer target: any bytes are an experiment file. The loader must answer
// every input with an Experiment or an InputError, quickly; anything else
// escaping (another exception, a crash, a sanitizer report, a hang caught by
// -timeout) is a bug. Run through .ci/fuzz; tests/README.md says how to run longer.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "experiment/ExperimentLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const hopperlab::Experiment e = hopperlab::parseExperiment(text, "fuzz.yaml");
        // What run and check do next with a valid experiment.
        hopperlab::parseExperiment(hopperlab::resolvedYaml(e), "resolved.yaml");
    } catch (const hopperlab::InputError&) {
    } catch (const std::exception& ex) {
        std::fprintf(stderr, "escaped the loader: %s\n", ex.what());
        std::abort();
    }
    return 0;
}
