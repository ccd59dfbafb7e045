#include "figures/PlotWriter.h"

#include <filesystem>
#include <stdexcept>
#include <utility>

#include "experiment/SceneParameters.h"
#include "figures/Figures.h"

namespace hopperlab {

PlotWriter::PlotWriter(std::string outDir, std::string missingNote)
    : outDir_(std::move(outDir)), missingNote_(std::move(missingNote)) {}

void PlotWriter::save(render::PlotSpec spec, const std::string& name) {
    if (!missingNote_.empty()) spec.title += " (" + missingNote_ + ")";
    render::Image image;
    std::string error;
    const render::Api& api = renderer();
    if (!api.plot(spec, &image, &error)) throw std::runtime_error(name + ": " + error);
    if (!api.writePng((std::filesystem::path(outDir_) / name).string(), image, &error))
        throw std::runtime_error(error);
    written_.push_back(name);
}

render::PlotSpec plotSpecOf(const PlotOutputs& p) {
    render::PlotSpec spec;
    spec.width = p.size.width;
    spec.height = p.size.height;
    return spec;
}

std::string parameterUnit(const std::string& parameter) {
    const SceneParameter* p = findSceneParameter(parameter);
    if (!p) return "";
    return std::string(p->unit) == "deg" ? "°" : p->unit;
}

std::string lowerFirst(std::string s) {
    if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = char(s[0] - 'A' + 'a');
    return s;
}

}  // namespace hopperlab
