#include "figures/AngleReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "execution/DurableFile.h"
#include "experiment/SceneParameters.h"
#include "figures/Figures.h"
#include "figures/ReferenceFlowrates.h"
#include "results/NumberText.h"

namespace hopperlab {

namespace fs = std::filesystem;
using render::PlotSpec;
using render::Series;
using render::SeriesKind;

namespace {

// The readings, in the parts' order, each named by the details in which it
// differs from the others ("μ = 0.3"); one reading alone is named by none.
struct Reading {
    std::string slug, name;
    std::vector<const AnglePart*> parts;
};

std::vector<Reading> readingsOf(const std::vector<AnglePart>& parts) {
    std::vector<Reading> readings;
    for (const AnglePart& p : parts) {
        if (readings.empty() || readings.back().slug != p.slug) readings.push_back({p.slug, "", {}});
        readings.back().parts.push_back(&p);
    }
    for (Reading& r : readings) {
        const std::vector<double>& values = r.parts.front()->cell.values;
        for (std::size_t f = 0; f < values.size(); ++f) {
            bool differs = false;
            for (const Reading& other : readings) {
                const double v = other.parts.front()->cell.values[f];
                differs = differs || !((std::isnan(v) && std::isnan(values[f])) || v == values[f]);
            }
            if (differs) r.name += (r.name.empty() ? "" : ", ") + factorSetting(int(f), values[f]);
        }
    }
    return readings;
}

std::string suffix(const Reading& r) { return r.name.empty() ? "" : ", " + r.name; }

void save(const PlotSpec& spec, const fs::path& path) {
    const render::Api& api = renderer();
    render::Image image;
    std::string error;
    if (!api.plot(spec, &image, &error) || !api.writePng(path.string(), image, &error))
        throw std::runtime_error(path.string() + ": " + error);
}

Series curve(SeriesKind kind, int index, const std::string& label) {
    Series s;
    s.kind = kind;
    s.colorIndex = render::curveColor(index);
    s.markerIndex = index % render::kMarkerCount;
    s.label = label;
    return s;
}

void add(Series& s, double x, const MeanError& m) {
    s.x.push_back(x);
    s.y.push_back(m.mean);
    s.yerr.push_back(std::isfinite(m.stderror) ? m.stderror : 0.0);
}

// A/d falls as D grows and rises with H: each scan drawn in the order of A/d.
Series inOrderOfX(Series s) {
    std::vector<std::size_t> order(s.x.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
    Series sorted = s;
    for (std::size_t k = 0; k < order.size(); ++k) {
        sorted.x[k] = s.x[order[k]];
        sorted.y[k] = s.y[order[k]];
        sorted.yerr[k] = s.yerr[order[k]];
    }
    return sorted;
}

// Two degrees beyond the angles drawn, so a marker at an end stays clear of the axes.
void angleAxis(PlotSpec& spec, const std::vector<Reading>& readings) {
    double lo = INFINITY, hi = -INFINITY;
    for (const Reading& r : readings)
        for (const AnglePart* p : r.parts) lo = std::min(lo, p->angle), hi = std::max(hi, p->angle);
    spec.xMin = lo - 2.0;
    spec.xMax = hi + 2.0;
}

PlotSpec figure(const std::string& title, const std::string& xLabel, const std::string& yLabel) {
    PlotSpec spec;
    spec.width = 1200;
    spec.height = 800;
    spec.title = title;
    spec.xLabel = xLabel;
    spec.yLabel = yLabel;
    return spec;
}

void drawOptimum(const std::vector<Reading>& readings, const ReferenceSet& refs, const fs::path& path) {
    PlotSpec spec = figure("Best flowrate against the hopper angle (fresh seeds)", "hopper angle θ (°)",
                           "flowrate Q (s⁻¹)");
    int index = 0;
    for (const Reading& r : readings) {
        const AnglePart& first = *r.parts.front();
        Series d = curve(SeriesKind::MarkersWithLine, index++,
                         "best Q over D (H = " + plainNumber(first.heldH) + " m)" + suffix(r));
        Series h = curve(SeriesKind::MarkersWithLine, index++,
                         "best Q over H (D = " + plainNumber(first.heldD) + " m)" + suffix(r));
        Series open = curve(SeriesKind::MarkersWithLine, index++, "no obstacle" + suffix(r));
        open.lineStyle = render::LineStyle::Dashed;
        open.fill = render::MarkerFill::Open;
        for (const AnglePart* p : r.parts) {
            add(d, p->angle, p->cell.bestDFresh);
            add(h, p->angle, p->cell.bestHFresh);
            add(open, p->angle, p->cell.openFresh);
        }
        spec.series.push_back(d);
        spec.series.push_back(h);
        spec.series.push_back(open);
    }
    addReferenceFlowrates(spec, refs.optimum);
    angleAxis(spec, readings);
    save(spec, path);
}

void drawGain(const std::vector<Reading>& readings, const ReferenceSet& refs, const fs::path& path) {
    PlotSpec spec = figure("Gain of the best obstacle over the open hopper against the hopper angle",
                           "hopper angle θ (°)", "gain G = Q(best) - Q(no obstacle) (s⁻¹)");
    int index = 0;
    for (const Reading& r : readings) {
        Series d = curve(SeriesKind::MarkersWithLine, index++, "G_D, over D" + suffix(r));
        Series h = curve(SeriesKind::MarkersWithLine, index++, "G_H, over H" + suffix(r));
        for (const AnglePart* p : r.parts) {
            add(d, p->angle, {p->cell.gainD, p->cell.gainDError, 0});
            add(h, p->angle, {p->cell.gainH, p->cell.gainHError, 0});
        }
        spec.series.push_back(d);
        spec.series.push_back(h);
    }
    spec.referenceLines.push_back({0.0, "no gain", -1});
    addReferenceFlowrates(spec, refs.gain);
    angleAxis(spec, readings);
    save(spec, path);
}

void drawAperture(const Reading& r, const ReferenceSet& refs, const fs::path& path) {
    PlotSpec spec = figure(
        "Flowrate against the normalised aperture" + (r.name.empty() ? std::string() : " (" + r.name + ")"),
        "nominal aperture A/d (filled: D scan at H = " + plainNumber(r.parts.front()->heldH) + " m; open: H scan at D = " +
            plainNumber(r.parts.front()->heldD) + " m; dashed: no obstacle)",
        "flowrate Q (s⁻¹)");
    int index = 0;
    for (const AnglePart* p : r.parts) {
        Series d = curve(SeriesKind::MarkersWithLine, index, "θ = " + plainNumber(p->angle) + "°");
        Series h = curve(SeriesKind::MarkersWithLine, index, "");
        h.fill = render::MarkerFill::Open;
        ++index;
        // The open hopper of each angle, dashed in its colour (out of the legend).
        spec.referenceLines.push_back({p->cell.openFresh.mean, "", d.colorIndex});
        for (const ScanPoint& s : p->diameterScan) add(d, s.apertureOverD, {s.flowrate, s.error, 0});
        for (const ScanPoint& s : p->heightScan) add(h, s.apertureOverD, {s.flowrate, s.error, 0});
        spec.series.push_back(inOrderOfX(d));
        spec.series.push_back(inOrderOfX(h));
    }
    addReferenceFlowrates(spec, refs.aperture);
    save(spec, path);
}

// The published values at `angle` (the `optimum` references whose x is the
// angle), as lines across a scan's figure.
std::vector<ReferenceFlowrate> publishedAt(const ReferenceSet& refs, double angle) {
    std::vector<ReferenceFlowrate> lines;
    for (ReferenceFlowrate r : refs.optimum)
        if (r.x && *r.x == angle) r.x.reset(), lines.push_back(r);
    return lines;
}

// One scan of every reading at one angle: Q against D (overDiameter) or
// against H, a colour per reading, its open hopper dashed in that colour,
// the published values at the angle as black lines. Without a reading at
// the angle nothing is drawn; returns whether it was.
bool drawScansAt(const std::vector<Reading>& readings, double angle, bool overDiameter, const ReferenceSet& refs,
                 const fs::path& path) {
    const std::string axis = overDiameter ? "obstacle diameter D" : "obstacle height H";
    const AnglePart& any = *readings.front().parts.front();  // the scans hold H (or D) at one value
    PlotSpec spec = figure("Flowrate against " + axis + " at θ = " + plainNumber(angle) + "° (dashed: no obstacle)",
                           axis + " (m), at " +
                               (overDiameter ? "H = " + plainNumber(any.heldH) : "D = " + plainNumber(any.heldD)) + " m",
                           "flowrate Q (s⁻¹)");
    int index = 0;
    for (const Reading& r : readings) {
        const auto at = std::find_if(r.parts.begin(), r.parts.end(), [&](const AnglePart* p) { return p->angle == angle; });
        if (at == r.parts.end()) {
            ++index;  // a reading keeps its colour from figure to figure
            continue;
        }
        const AnglePart& p = **at;
        Series s = curve(SeriesKind::MarkersWithLine, index++, r.name.empty() ? "flowrate Q" : r.name);
        // A reading whose scan holds H (or D) elsewhere than the axis says names it.
        const double held = overDiameter ? p.heldH : p.heldD;
        if (held != (overDiameter ? any.heldH : any.heldD))
            s.label += std::string(overDiameter ? ", H = " : ", D = ") + plainNumber(held) + " m";
        for (const ScanPoint& point : overDiameter ? p.diameterScan : p.heightScan)
            add(s, point.value, {point.flowrate, point.error, 0});
        spec.referenceLines.push_back({p.cell.openFresh.mean, "", s.colorIndex});
        spec.series.push_back(s);
    }
    if (spec.series.empty()) return false;
    addReferenceFlowrates(spec, publishedAt(refs, angle));
    save(spec, path);
    return true;
}

std::string csvOf(const std::vector<AnglePart>& parts) {
    std::ostringstream csv;
    csv.precision(10);
    csv << "reading,theta,q_open,q_open_stderr,best_d,a_over_d_best_d,q_best_d,q_best_d_stderr,gain_d,gain_d_stderr,"
           "verdict_d,best_h,a_over_d_best_h,q_best_h,q_best_h_stderr,gain_h,gain_h_stderr,verdict_h,part\n";
    for (const AnglePart& p : parts) {
        const GainCell& c = p.cell;
        csv << p.slug << "," << p.angle << "," << c.openFresh.mean << "," << c.openFresh.stderror << "," << c.bestD
            << "," << p.apertureBestD << "," << c.bestDFresh.mean << "," << c.bestDFresh.stderror << "," << c.gainD
            << "," << c.gainDError << "," << gainVerdict(c.gainD, c.gainDError) << "," << c.bestH << ","
            << p.apertureBestH << "," << c.bestHFresh.mean << "," << c.bestHFresh.stderror << "," << c.gainH << ","
            << c.gainHError << "," << gainVerdict(c.gainH, c.gainHError) << "," << p.name << "\n";
    }
    return csv.str();
}

}  // namespace

void writeAngleReport(const std::vector<AnglePart>& parts, const ReferenceSet& references,
                      const std::string& outDir) {
    const fs::path out(outDir);
    const std::vector<Reading> readings = readingsOf(parts);
    std::ostringstream md;
    md << "# The best obstacle against the hopper angle\n\n"
       << parts.size() << " part(s): one reading of the scene at one angle each, its open hopper, best D and best "
          "H measured again with fresh seeds (the numbers below; the scans chose the points). A gain \"raises\" the "
          "flowrate when it is more than two combined standard errors above 0.\n";
    for (const Reading& r : readings) {
        const AnglePart& first = *r.parts.front();
        md << "\n## " << first.reading << "\n\nD scan at " << "H = " << plainNumber(first.heldH)
           << " m, H scan at D = " << plainNumber(first.heldD) << " m.\n\n"
           << "| θ (°) | Q open (1/s) | best D (m) | A/d there | Q there (1/s) | G_D | over D | best H (m) | "
              "A/d there "
              "| Q there (1/s) | G_H | over H |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const AnglePart* p : r.parts) {
            const GainCell& c = p->cell;
            md << "| " << plainNumber(p->angle) << " | " << withError(c.openFresh.mean, c.openFresh.stderror) << " | "
               << plainNumber(c.bestD) << " | " << numberText(p->apertureBestD, "%.2f") << " | "
               << withError(c.bestDFresh.mean, c.bestDFresh.stderror) << " | " << withError(c.gainD, c.gainDError) << " | "
               << gainVerdict(c.gainD, c.gainDError) << " | " << plainNumber(c.bestH) << " | "
               << numberText(p->apertureBestH, "%.2f") << " | " << withError(c.bestHFresh.mean, c.bestHFresh.stderror) << " | "
               << withError(c.gainH, c.gainHError) << " | " << gainVerdict(c.gainH, c.gainHError) << " |\n";
        }
    }
    md << "\nRecords:";
    for (std::size_t k = 0; k < parts.size(); ++k) md << (k ? ", " : " ") << parts[k].record;
    md << ".\n\n![best flowrate against the angle](optimum_vs_angle.png)\n\n"
          "![gain against the angle](gain_vs_angle.png)\n";
    drawOptimum(readings, references, out / "optimum_vs_angle.png");
    drawGain(readings, references, out / "gain_vs_angle.png");
    for (const Reading& r : readings) {
        const std::string name = "flowrate_vs_aperture_" + r.slug + ".png";
        drawAperture(r, references, out / name);
        md << "\n![flowrate against A/d, " << r.parts.front()->reading << "](" << name << ")\n";
    }
    std::vector<double> angles;
    for (const AnglePart& p : parts) angles.push_back(p.angle);
    std::sort(angles.begin(), angles.end());
    angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
    for (double angle : angles)
        for (const bool overDiameter : {true, false}) {
            const std::string name = std::string(overDiameter ? "flowrate_vs_obstacle_diameter" : "flowrate_vs_obstacle_height") +
                                     "_theta" + plainNumber(angle) + ".png";
            if (drawScansAt(readings, angle, overDiameter, references, out / name))
                md << "\n![flowrate against " << (overDiameter ? "D" : "H") << " at θ = " << plainNumber(angle) << "°]("
                   << name << ")\n";
        }
    writeFileReplacing((out / "angles.md").string(), md.str());
    writeFileReplacing((out / "angles.csv").string(), csvOf(parts));
}

}  // namespace hopperlab
