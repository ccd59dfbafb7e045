#include "figures/FactorialFigures.h"

#include <cmath>
#include <utility>
#include <vector>

#include "experiment/SceneParameters.h"

namespace hopperlab {

// A forest plot: one row per effect, named on the y axis, the estimate a
// marker and its standard error a bar along x, so every name reads where
// its number is and the bars compare against zero (dash-dotted) at a
// glance. Main effects come first (circles), then the interactions that
// stand out of their errors (diamonds).
void drawEffectsOnGain(PlotWriter& plots, const FactorialEffects& e, const std::string& held, const std::string& name) {
    using namespace render;
    PlotSpec spec;
    spec.width = 1200;
    spec.height = 760;
    spec.title = "Effect of each detail, low to high, on the gain over D" +
                 (held.empty() ? std::string() : " (" + held + ")");
    spec.xLabel = "effect on G_D (s⁻¹), ± 1 standard error";
    std::vector<std::pair<const Effect*, bool>> drawn;  // the effect, and whether it is an interaction
    for (const Effect& x : e.main) drawn.push_back({&x, false});
    int hidden = 0;
    for (const Effect& x : e.interactions) {
        if (std::fabs(x.estimate) < 2.0 * x.stderror) ++hidden;
        else drawn.push_back({&x, true});
    }
    const int rows = int(drawn.size());
    for (int k = 0; k < rows; ++k) {
        const auto [x, interaction] = drawn[k];
        const double row = rows - k;  // the first effect on top
        const int colour = interaction ? 1 : 0;
        Series bar;
        bar.kind = SeriesKind::Line;
        bar.colorIndex = colour;
        bar.x = {x->estimate - x->stderror, x->estimate + x->stderror};
        bar.y = {row, row};
        spec.series.push_back(bar);
        Series dot;
        dot.kind = SeriesKind::Markers;
        dot.colorIndex = colour;
        dot.markerIndex = interaction ? 3 : 0;
        dot.x = {x->estimate};
        dot.y = {row};
        spec.series.push_back(dot);
        spec.yTicks.insert(spec.yTicks.begin(), AxisTick{row, effectName(*x)});
    }
    // No legend: the names say which rows are interactions ("a x b"), and
    // the axes keep the width.
    if (hidden > 0)
        spec.xLabel += " (" + std::to_string(hidden) + (hidden == 1 ? " interaction" : " interactions") +
                       " within 2 standard errors of 0 not shown)";
    spec.verticalMarkers.push_back({0.0, "", -1});
    spec.yMin = 0.4;
    spec.yMax = rows + 0.6;
    plots.save(spec, name);
}

void drawLargestInteraction(PlotWriter& plots, const std::vector<GainCell>& cells, const Effect& x, const std::string& name) {
    using namespace render;
    const int a = x.factors[0], b = x.factors[1];
    const SceneParameter* pa = findSceneParameter(verdictFactors()[a]);
    const SceneParameter* pb = findSceneParameter(verdictFactors()[b]);
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    spec.title = std::string("Interaction of ") + pa->label + " and " + pb->label + " on the gain over D";
    spec.xLabel = std::string(pa->label) + ", low and high level";
    spec.yLabel = "mean G_D over the other cells (s⁻¹)";
    // The value of factor k at level (-1 or +1), as the scene file writes it.
    const auto levelWord = [&](int k, int level) {
        for (const GainCell& c : cells)
            if (c.levels[k] == level) return factorValue(k, c.values[k]);
        return std::string();
    };
    // A two-level factor's axis is ticked at its two levels only.
    spec.xTicks = {{-1.0, "low: " + levelWord(a, -1)}, {1.0, "high: " + levelWord(a, 1)}};
    for (int lb : {-1, 1}) {
        Series s;
        s.kind = SeriesKind::MarkersWithLine;
        for (int la : {-1, 1}) {
            double sum = 0.0, var = 0.0;
            int n = 0;
            for (const GainCell& c : cells)
                if (c.levels[a] == la && c.levels[b] == lb) sum += c.gainD, var += c.gainDError * c.gainDError, ++n;
            s.x.push_back(la);
            s.y.push_back(sum / n);
            s.yerr.push_back(std::sqrt(var) / n);
            s.label = std::string(pb->symbol) + " = " + levelWord(b, lb);
        }
        spec.series.push_back(s);
    }
    spec.referenceLines.push_back({0.0, "no gain", -1});
    spec.xMin = -1.5;
    spec.xMax = 1.5;
    plots.save(spec, name);
}

}  // namespace hopperlab
