#include "figures/FactorialFigures.h"

#include <cmath>

#include "experiment/SceneParameters.h"

namespace hopperlab {

void drawEffectsOnGain(PlotWriter& plots, const FactorialEffects& e, const std::string& held, const std::string& name) {
    using namespace render;
    PlotSpec spec;
    spec.width = 1200;
    spec.height = 760;
    spec.title = "Effect of each detail, low to high, on the obstacle's gain over D" +
                 (held.empty() ? std::string() : " (" + held + ")");
    spec.xLabel = "effect number (legend; interactions within 2 standard errors of 0 left out)";
    spec.yLabel = "effect on G_D (s⁻¹)";
    int k = 0;  // the effects drawn, numbered 1, 2, ...
    for (const std::vector<Effect>* list : {&e.main, &e.interactions})
        for (const Effect& x : *list) {
            if (list == &e.interactions && std::fabs(x.estimate) < 2.0 * x.stderror) continue;
            ++k;
            Series s;
            s.kind = SeriesKind::Markers;
            s.label = std::to_string(k) + ": " + effectName(x);
            s.x = {double(k)};
            s.y = {x.estimate};
            s.yerr = {x.stderror};
            spec.series.push_back(s);
        }
    spec.referenceLines.push_back({0.0, "no effect", -1});
    // A unit of margin on each side, and a tick at every effect number.
    spec.xMin = 0.0;
    spec.xMax = k + 1.0;
    for (int i = 1; i <= k; ++i) spec.xTicks.push_back({double(i), std::to_string(i)});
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
