#include "experiment/ExperimentLoader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sys/stat.h>
#include <vector>

#include "experiment/ExperimentReader.h"
#include "experiment/FieldReader.h"
#include "experiment/TextCheck.h"

namespace hopperlab {

Experiment parseExperiment(const std::string& text, const std::string& sourceName) {
    const FieldReader r(sourceName);
    checkText(text, sourceName);
    std::vector<YAML::Node> documents;
    try {
        documents = YAML::LoadAll(text);
    } catch (const YAML::DeepRecursion& ex) {
        throw InputError(sourceName, {ex.mark.line + 1, ex.mark.column + 1}, "",
                         "nesting deeper than the YAML parser allows");
    } catch (const YAML::Exception& ex) {
        throw InputError(sourceName, {ex.mark.line + 1, ex.mark.column + 1}, "",
                         "YAML syntax error: " + ex.msg);
    }
    if (documents.size() > 1)
        r.fail(documents[1], "", "a second YAML document or top-level value; an experiment file holds one map");
    if (documents.empty() || documents[0].IsNull())
        r.fail(SourceMark{1, 1}, "", "the file is empty; expected a map with keys name, scene, run, sweep, outputs");
    Experiment e = readExperiment(documents[0], sourceName);
    e.sourceText = text;
    validatePoints(e);
    validateOutputs(e);
    return e;
}

Experiment loadExperiment(const std::string& path) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0)
        throw InputError(path, {}, "", "cannot open the experiment file: " + std::string(strerror(errno)));
    if (S_ISDIR(st.st_mode)) throw InputError(path, {}, "", "is a directory, not an experiment file");
    // Not /dev/zero or a pipe, which would be read forever.
    if (!S_ISREG(st.st_mode)) throw InputError(path, {}, "", "is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, {}, "", "cannot open the experiment file");
    // One byte past the limit is enough for parseExperiment to refuse it.
    std::string text(kMaxFileBytes + 1, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    if (in.bad()) throw InputError(path, {}, "", "cannot read the experiment file: " + std::string(strerror(errno)));
    return parseExperiment(text, path);
}

}  // namespace hopperlab
