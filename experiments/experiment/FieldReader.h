#pragma once
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "experiment/Experiment.h"
#include "experiment/SceneParameters.h"

// The readers' common tools: reading one YAML field, checked, into a value,
// and remembering where it was written.
namespace hopperlab {

// Where a node is written, 1-based as messages count.
SourceMark markOf(const YAML::Node& n);

// Carries the file name and the mark of each field read, so checks made
// after parsing (at sweep points) can still point at the right line.
class FieldReader {
public:
    explicit FieldReader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const YAML::Node& n, const std::string& path, const std::string& message) const;
    [[noreturn]] void fail(SourceMark m, const std::string& path, const std::string& message) const;

    // A map whose keys must all be in `allowed`; duplicate keys are errors
    // (yaml-cpp keeps both, silently using the first).
    void expectMap(const YAML::Node& n, const std::string& path, const std::vector<std::string>& allowed) const;

    // A finite number, written in full ("1e3", not "1e3x" or "nan").
    double number(const YAML::Node& n, const std::string& path) const;
    // A number that satisfies `rule`.
    double checked(const YAML::Node& n, const std::string& path, ValueRule rule) const;
    // A scene parameter's value: a number checked by its rule, the index of
    // one of its choices, or NaN for its unset word.
    double parameter(const YAML::Node& n, const std::string& path, const SceneParameter& p) const;
    // A whole number in [lo, hi].
    long long integer(const YAML::Node& n, const std::string& path, long long lo, long long hi) const;
    std::string text(const YAML::Node& n, const std::string& path) const;

    // Where each field read was written, by its path.
    mutable std::map<std::string, SourceMark> marks;

private:
    std::string file_;
};

// Names are checked after YAML unescaping: "a\u0000b", "a\nb" and "\e[31m"
// are control bytes here, which the raw-text check never sees.
bool hasControlBytes(const std::string& s);

// The name as a message may show it: control bytes as \xNN.
std::string printable(const std::string& s);

}  // namespace hopperlab
