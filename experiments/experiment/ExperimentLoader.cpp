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
#include "experiment/OutputsReader.h"
#include "experiment/TextCheck.h"

namespace hopperlab {

namespace {

// The one YAML document of a file's text, its raw text checked first
// (TextCheck.h). `expected` says what the file holds, for the error of an
// empty one.
YAML::Node oneDocument(const std::string& text, const FieldReader& r, const std::string& sourceName,
                       const std::string& what, const std::string& expected) {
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
        r.fail(documents[1], "", "a second YAML document or top-level value; " + what + " holds one map");
    if (documents.empty() || documents[0].IsNull()) r.fail(SourceMark{1, 1}, "", "the file is empty; " + expected);
    return documents[0];
}

// A file's text, refused before reading when it is not a regular file
// (not /dev/zero or a pipe, which would be read forever) and cut one byte
// past the size limit, which checkText then refuses.
std::string readYamlFile(const std::string& path, const std::string& what) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0)
        throw InputError(path, {}, "", "cannot open the " + what + ": " + std::string(strerror(errno)));
    if (S_ISDIR(st.st_mode)) throw InputError(path, {}, "", "is a directory, not an " + what);
    if (!S_ISREG(st.st_mode)) throw InputError(path, {}, "", "is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, {}, "", "cannot open the " + what);
    std::string text(kMaxFileBytes + 1, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    if (in.bad()) throw InputError(path, {}, "", "cannot read the " + what + ": " + std::string(strerror(errno)));
    return text;
}

}  // namespace

Experiment parseExperiment(const std::string& text, const std::string& sourceName) {
    const FieldReader r(sourceName);
    const YAML::Node document = oneDocument(text, r, sourceName, "an experiment file",
                                            "expected a map with keys name, scene, run, sweep, outputs");
    Experiment e = readExperiment(document, sourceName);
    e.sourceText = text;
    validatePoints(e);
    validateOutputs(e);
    return e;
}

Experiment loadExperiment(const std::string& path) {
    return parseExperiment(readYamlFile(path, "experiment file"), path);
}

ReferenceSet parseReferenceSet(const std::string& text, const std::string& sourceName) {
    const FieldReader r(sourceName);
    const YAML::Node document =
        oneDocument(text, r, sourceName, "a reference file", "expected a map with keys optimum, gain, aperture");
    r.expectMap(document, "", {"optimum", "gain", "aperture"});
    ReferenceSet set;
    if (document["optimum"]) set.optimum = readReferenceFlowrates(r, document["optimum"], "optimum");
    if (document["gain"]) set.gain = readReferenceFlowrates(r, document["gain"], "gain");
    if (document["aperture"]) set.aperture = readReferenceFlowrates(r, document["aperture"], "aperture");
    return set;
}

ReferenceSet loadReferenceSet(const std::string& path) {
    return parseReferenceSet(readYamlFile(path, "reference file"), path);
}

}  // namespace hopperlab
