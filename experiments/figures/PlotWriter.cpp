#include "figures/PlotWriter.h"

#include <cmath>
#include <filesystem>
#include <iterator>
#include <set>
#include <stdexcept>
#include <utility>

#include "experiment/SceneParameters.h"
#include "figures/Figures.h"
#include "results/NumberText.h"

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

void tickSweptValues(render::PlotSpec& spec) {
    constexpr std::size_t kFew = 4;
    if (!spec.xTicks.empty() || spec.xLog) return;
    std::set<double> xs;
    for (const render::Series& s : spec.series)
        for (double x : s.x)
            if (std::isfinite(x)) xs.insert(x);
    if (xs.empty() || xs.size() > kFew) return;
    const double span = *xs.rbegin() - *xs.begin();
    for (auto a = xs.begin(), b = std::next(a); b != xs.end(); ++a, ++b)
        if (*b - *a < 0.1 * span) return;
    for (double x : xs) spec.xTicks.push_back({x, plainNumber(x)});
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
