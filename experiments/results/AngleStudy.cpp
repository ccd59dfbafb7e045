#include "results/AngleStudy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hopperlab {

namespace {

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// The A/d of the scan point at `value` (the best point), or NaN if the scan has none there.
double apertureAt(const std::vector<ScanPoint>& scan, double value) {
    for (const ScanPoint& p : scan)
        if (std::fabs(p.value - value) < 1e-9) return p.apertureOverD;
    return NAN;
}

}  // namespace

AnglePart anglePart(const Experiment& e, const std::vector<PointRow>& points, const std::vector<GainCell>& cells,
                    const std::string& pointsPath, const std::string& cellsPath) {
    const std::string file = e.name;
    if (int(points.size()) != e.pointCount())
        throw std::invalid_argument(pointsPath + ": " + std::to_string(points.size()) + " point(s), but " + file +
                                    " has " + std::to_string(e.pointCount()) + ": not its record");
    AnglePart part;
    part.name = e.name;
    const SceneDef first = e.sceneAt(0);
    part.angle = first.hopper.angleDeg;
    const std::vector<double> values = factorValues(first);
    bool open = false;
    for (int k = 0; k < e.pointCount(); ++k) {
        const PointRow& row = points[std::size_t(k)];
        if (row.label != e.pointLabel(k))
            throw std::invalid_argument(pointsPath + ": point " + std::to_string(k) + " is '" + row.label +
                                        "', but " + file + "'s is '" + e.pointLabel(k) + "': not its record");
        const SceneDef scene = e.sceneAt(k);
        if (scene.hopper.angleDeg != part.angle)
            throw std::invalid_argument(file + ": varies the hopper angle; a part holds one angle");
        const std::vector<double> here = factorValues(scene);
        for (std::size_t f = 0; f < here.size(); ++f)
            if (!sameFactorValue(here[f], values[f]))
                throw std::invalid_argument(file + ": varies " + verdictFactors()[f] + "; a part holds one reading");
        const ScanPoint p{0.0, row.apertureOverD, row.flowrate, row.flowrateError};
        switch (scanRole(e, k)) {
            case ScanRole::Open: open = true; break;
            case ScanRole::DiameterScan:
                part.diameterScan.push_back(p);
                part.diameterScan.back().value = scene.hopper.obstacle->diameter;
                part.heldH = scene.hopper.obstacle->height;
                break;
            case ScanRole::HeightScan:
                part.heightScan.push_back(p);
                part.heightScan.back().value = scene.hopper.obstacle->height;
                part.heldD = scene.hopper.obstacle->diameter;
                break;
            case ScanRole::Other: break;
        }
    }
    if (!open || part.diameterScan.empty() || part.heightScan.empty())
        throw std::invalid_argument(file + ": a part needs a point without obstacle, a D scan and an H scan");
    const auto byValue = [](const ScanPoint& a, const ScanPoint& b) { return a.value < b.value; };
    std::sort(part.diameterScan.begin(), part.diameterScan.end(), byValue);
    std::sort(part.heightScan.begin(), part.heightScan.end(), byValue);

    part.reading = cellLabel(values);
    part.slug = cellSlug(values);
    if (cells.size() != 1)
        throw std::invalid_argument(cellsPath + ": holds " + std::to_string(cells.size()) +
                                    " cell(s); a part's table holds its one cell");
    part.cell = cells.front();
    if (!sameFactorValues(part.cell.values, values))
        throw std::invalid_argument(cellsPath + ": its cell is " + part.cell.label + ", but " + file + " is " +
                                    part.reading + ": not its record");
    if (!part.cell.confirmed)
        throw std::invalid_argument(cellsPath + ": its cell is not confirmed yet (run the part's confirmation)");
    part.apertureBestD = apertureAt(part.diameterScan, part.cell.bestD);
    part.apertureBestH = apertureAt(part.heightScan, part.cell.bestH);
    if (std::isnan(part.apertureBestD) || std::isnan(part.apertureBestH))
        throw std::invalid_argument(cellsPath + ": its best D (" + number(part.cell.bestD) + " m) or best H (" +
                                    number(part.cell.bestH) + " m) is not a point of " + file + "'s scans");
    return part;
}

std::string gainVerdict(double gain, double error) {
    if (gain > 2.0 * error) return "raises";
    if (gain < -2.0 * error) return "lowers";
    return "within 2 standard errors";
}

std::vector<AnglePart> sortedParts(std::vector<AnglePart> parts) {
    std::sort(parts.begin(), parts.end(), [](const AnglePart& a, const AnglePart& b) {
        return a.slug != b.slug ? a.slug < b.slug : a.angle < b.angle;
    });
    for (std::size_t k = 1; k < parts.size(); ++k)
        if (parts[k].slug == parts[k - 1].slug && parts[k].angle == parts[k - 1].angle)
            throw std::invalid_argument(parts[k].name + " and " + parts[k - 1].name + ": both hold " +
                                        parts[k].reading + " at theta = " + number(parts[k].angle) + " deg");
    return parts;
}

}  // namespace hopperlab
