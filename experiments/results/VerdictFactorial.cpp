#include "results/VerdictFactorial.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "experiment/ExperimentLoader.h"
#include "experiment/ResolvedYaml.h"
#include "experiment/SceneParameters.h"
#include "results/NumberText.h"

namespace hopperlab {

const std::vector<std::string>& verdictFactors() {
    static const std::vector<std::string> factors = {"hopper.wall_thickness", "contact.wall_friction", "refill",
                                                     "contact.friction", "contact.damping_mass"};
    return factors;
}

std::vector<double> factorValues(const SceneDef& scene) {
    std::vector<double> v;
    for (const std::string& f : verdictFactors()) v.push_back(findSceneParameter(f)->get(scene));
    return v;
}

std::string factorValue(int factor, double value) {
    const SceneParameter* p = findSceneParameter(verdictFactors()[std::size_t(factor)]);
    if (!p->word(value).empty()) return p->word(value);
    std::ostringstream s;
    s << value << (*p->unit ? " " : "") << p->unit;
    return s.str();
}

std::string factorSetting(int factor, double value) {
    return std::string(findSceneParameter(verdictFactors()[std::size_t(factor)])->symbol) + " = " +
           factorValue(factor, value);
}

std::string effectName(const Effect& e) {
    std::string s;
    for (int f : e.factors) s += (s.empty() ? "" : " x ") + std::string(findSceneParameter(verdictFactors()[f])->label);
    return s;
}

bool sameFactorValue(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

bool sameFactorValues(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), sameFactorValue);
}

namespace {

// NaN (wall friction "same") is one value, below every number.
bool lessValue(double a, double b) { return std::isnan(b) ? false : std::isnan(a) || a < b; }

}  // namespace

std::string cellLabel(const std::vector<double>& values) {
    std::string label;
    for (std::size_t f = 0; f < values.size(); ++f) label += (label.empty() ? "" : ", ") + factorSetting(int(f), values[f]);
    return label;
}

// A name that stays the same whichever scans are given, with every digit
// of a value: two cells are told apart by it (a recorded table's cell
// twice, a confirmation file's name).
std::string cellSlug(const std::vector<double>& values) {
    const char* prefix[] = {"rw", "wall", "", "mu", ""};
    std::string slug;
    for (std::size_t f = 0; f < values.size(); ++f) {
        const std::string word = findSceneParameter(verdictFactors()[f])->word(values[f]);
        if (!slug.empty()) slug += '_';
        slug += prefix[f] + (word.empty() ? exactNumber(values[f]) : word);
    }
    return slug;
}

namespace {

bool sameCell(const GainCell& a, const std::vector<double>& values) { return sameFactorValues(a.values, values); }

// Levels: each factor takes two values over the cells, the lower is -1; a
// factor with one value (or more than two) gets 0 everywhere, and
// gainEffects says why.
void assignLevels(std::vector<GainCell>& cells) {
    for (GainCell& c : cells) c.levels.clear();
    for (std::size_t f = 0; f < verdictFactors().size(); ++f) {
        std::vector<double> distinct;
        for (const GainCell& c : cells)
            if (std::none_of(distinct.begin(), distinct.end(), [&](double v) { return sameFactorValue(v, c.values[f]); }))
                distinct.push_back(c.values[f]);
        if (distinct.size() != 2) {
            for (GainCell& c : cells) c.levels.push_back(0);
            continue;
        }
        const double low = lessValue(distinct[0], distinct[1]) ? distinct[0] : distinct[1];
        for (GainCell& c : cells) c.levels.push_back(sameFactorValue(c.values[f], low) ? -1 : 1);
    }
}

std::vector<double> samplesOf(const StoredResults& r, int point) {
    return {r.flowrateSamples.begin() + std::size_t(point) * r.samples,
            r.flowrateSamples.begin() + std::size_t(point + 1) * r.samples};
}


struct Scan {
    int open = -1;
    std::vector<int> diameter, height;
};

// Per distinct factor values, in the order first met: the points of each role.
std::vector<std::pair<std::vector<double>, Scan>> scansOf(const StoredResults& r) {
    std::vector<std::pair<std::vector<double>, Scan>> out;
    for (int k = 0; k < r.points; ++k) {
        const std::vector<double> v = factorValues(r.experiment.sceneAt(k));
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& c) { return sameFactorValues(c.first, v); });
        if (it == out.end()) it = out.insert(out.end(), {v, Scan{}});
        switch (scanRole(r.experiment, k)) {
            case ScanRole::Open: it->second.open = k; break;
            case ScanRole::DiameterScan: it->second.diameter.push_back(k); break;
            case ScanRole::HeightScan: it->second.height.push_back(k); break;
            case ScanRole::Other: break;
        }
    }
    return out;
}

int bestOf(const StoredResults& r, const std::vector<int>& points) {
    int best = -1;
    for (int k : points)
        if (std::isfinite(r.flowrateMean[k]) && (best < 0 || r.flowrateMean[k] > r.flowrateMean[best])) best = k;
    return best;
}

MeanError measured(const StoredResults& r, int point) { return meanAndError(samplesOf(r, point)); }

// The scans' results files the cells come from, "a.h5, b.h5".
std::string scanNames(const std::vector<GainCell>& cells) {
    std::vector<std::string> names;
    for (const GainCell& c : cells)
        if (!c.recorded && std::find(names.begin(), names.end(), c.source) == names.end()) names.push_back(c.source);
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
    return text.empty() ? "no scan given" : text;
}

// A point's whole scene as text, to compare two files' scenes in every
// detail, not only the five factors.
std::string sceneText(const Experiment& e, int point) {
    Experiment one;
    one.scene = e.sceneAt(point);
    return resolvedYaml(one);
}

// A confirmation re-measures its cell's scan points: the same scene without
// obstacle (not only the same five factors: the angle, the discs, ...),
// and the scan's best D and H. Throws naming both files otherwise.
void refuseForeignConfirmation(const GainCell& c, const StoredResults& r, const Scan& scan, const std::string& path) {
    if (scan.open < 0 || scan.diameter.size() != 1 || scan.height.size() != 1)
        throw std::invalid_argument(path + ": a confirmation holds one point without obstacle, one D and one H");
    if (sceneText(r.experiment, scan.open) != sceneText(c.scan, c.openPoint))
        throw std::invalid_argument(path + ": cell " + c.label + ": its scene without obstacle is not that of " +
                                    c.source + " (the same five factors, another detail): not a confirmation of it");
    const ObstacleDef d = *r.experiment.sceneAt(scan.diameter[0]).hopper.obstacle;
    const ObstacleDef h = *r.experiment.sceneAt(scan.height[0]).hopper.obstacle;
    if (d.diameter != c.bestD || d.height != c.heldH || h.height != c.bestH || h.diameter != c.heldD)
        throw std::invalid_argument(path + ": cell " + c.label + " confirms D = " + exactNumber(d.diameter) +
                                    " (at H = " + exactNumber(d.height) + "), H = " + exactNumber(h.height) +
                                    " (at D = " + exactNumber(h.diameter) + "), not the scan's best in " + c.source +
                                    ": D = " + exactNumber(c.bestD) + " (at H = " + exactNumber(c.heldH) +
                                    "), H = " + exactNumber(c.bestH) + " (at D = " + exactNumber(c.heldD) + ")");
}

}  // namespace

ScanRole scanRole(const Experiment& e, int point) {
    if (!e.sceneAt(point).hopper.obstacle) return ScanRole::Open;
    for (const SweepSetting& s : e.pointSettings(point)) {
        if (s.parameter == "obstacle.diameter") return ScanRole::DiameterScan;
        if (s.parameter == "obstacle.height") return ScanRole::HeightScan;
    }
    return ScanRole::Other;
}

std::vector<GainCell> gainCells(const std::vector<StoredResults>& scans, const std::vector<std::string>& paths) {
    std::vector<GainCell> cells;
    for (std::size_t s = 0; s < scans.size(); ++s) {
        const StoredResults& r = scans[s];
        for (const auto& [values, scan] : scansOf(r)) {
            GainCell c;
            c.values = values;
            c.label = cellLabel(values);
            c.slug = cellSlug(values);
            c.source = paths[s];
            if (scan.open < 0 || scan.diameter.empty() || scan.height.empty())
                throw std::invalid_argument(paths[s] + ": cell " + c.label +
                                            " needs a point without obstacle, a D scan and an H scan");
            for (const GainCell& other : cells)
                if (sameCell(other, values))
                    throw std::invalid_argument(paths[s] + ": cell " + c.label + " is also in " + other.source);
            const int bd = bestOf(r, scan.diameter), bh = bestOf(r, scan.height);
            if (bd < 0 || bh < 0) throw std::invalid_argument(paths[s] + ": cell " + c.label + " has a scan without a valid sample");
            c.open = measured(r, scan.open);
            c.scanBestD = measured(r, bd);
            c.scanBestH = measured(r, bh);
            c.bestD = r.experiment.sceneAt(bd).hopper.obstacle->diameter;
            c.heldH = r.experiment.sceneAt(bd).hopper.obstacle->height;
            c.bestH = r.experiment.sceneAt(bh).hopper.obstacle->height;
            c.heldD = r.experiment.sceneAt(bh).hopper.obstacle->diameter;
            c.scan = r.experiment;
            c.openPoint = scan.open;
            cells.push_back(std::move(c));
        }
    }
    assignLevels(cells);
    return cells;
}

int addRecordedCells(std::vector<GainCell>& cells, const std::vector<GainCell>& recorded) {
    const std::size_t scanned = cells.size();
    int added = 0;
    for (const GainCell& r : recorded) {
        const auto same = [&](const GainCell& c) { return sameCell(c, r.values); };
        if (std::any_of(cells.begin(), cells.begin() + std::ptrdiff_t(scanned), same)) continue;
        const auto twice = std::find_if(cells.begin() + std::ptrdiff_t(scanned), cells.end(), same);
        if (twice != cells.end())
            throw std::invalid_argument("cell " + r.label +
                                        " is in two recorded tables; give one table that holds it");
        cells.push_back(r);
        ++added;
    }
    assignLevels(cells);
    return added;
}

void applyConfirmations(std::vector<GainCell>& cells, const std::vector<StoredResults>& confirmations,
                        const std::vector<std::string>& paths) {
    for (std::size_t s = 0; s < confirmations.size(); ++s) {
        const StoredResults& r = confirmations[s];
        for (const auto& [values, scan] : scansOf(r)) {
            auto it = std::find_if(cells.begin(), cells.end(), [&](const GainCell& c) { return sameCell(c, values); });
            if (it == cells.end())
                throw std::invalid_argument(paths[s] + ": cell " + cellLabel(values) + " is in none of the scans (" +
                                            scanNames(cells) + ")");
            GainCell& c = *it;
            if (c.recorded)
                throw std::invalid_argument(paths[s] + ": cell " + c.label +
                                            " is recorded, not scanned here: give its scan's results file to "
                                            "confirm it");
            refuseForeignConfirmation(c, r, scan, paths[s]);
            c.confirmed = true;
            c.openFresh = measured(r, scan.open);
            c.bestDFresh = measured(r, scan.diameter[0]);
            c.bestHFresh = measured(r, scan.height[0]);
            c.gainD = c.bestDFresh.mean - c.openFresh.mean;
            c.gainDError = std::hypot(c.bestDFresh.stderror, c.openFresh.stderror);
            c.gainH = c.bestHFresh.mean - c.openFresh.mean;
            c.gainHError = std::hypot(c.bestHFresh.stderror, c.openFresh.stderror);
        }
    }
}

std::string confirmationYaml(const GainCell& cell, const std::string& name) {
    Experiment e = cell.scan;
    e.name = name;
    e.scene = cell.scan.sceneAt(cell.openPoint);
    e.scene.hopper.obstacle = ObstacleDef{cell.heldD, cell.heldH};
    e.run.seed = cell.scan.run.seed + 1000;
    e.sweep.clear();
    e.outputs = Experiment{}.outputs;
    std::ostringstream text;
    text << "# Confirmation of one verdict-factorial cell with fresh seeds (run.seed + 1000):\n"
         << "# " << cell.label << "\n# scan: " << cell.source << "\n"
         << resolvedYaml(e) << "\nsweep:\n  - union:\n"
         << "      - {parameter: obstacle.diameter, values: [none, " << exactNumber(cell.bestD) << "]}\n"
         << "      - {parameter: obstacle.height, values: [" << exactNumber(cell.bestH) << "]}\n";
    // What we write must load, hold exactly the three points, and the best
    // D and H to the last bit: applyConfirmations compares them exactly.
    const Experiment written = parseExperiment(text.str(), name + ".yaml");
    if (written.pointCount() != 3)
        throw std::logic_error("a confirmation file does not hold three points");
    if (written.sceneAt(1).hopper.obstacle->diameter != cell.bestD ||
        written.sceneAt(2).hopper.obstacle->height != cell.bestH)
        throw std::logic_error("a confirmation file does not hold the scan's best D and H exactly");
    return text.str();
}

std::vector<GainCell> halfFraction(const std::vector<GainCell>& cells, int sign, std::vector<GainCell>* outside) {
    if (sign != 1 && sign != -1) throw std::invalid_argument("a half fraction is I = +ABCDE or I = -ABCDE");
    std::vector<GainCell> kept;
    for (const GainCell& c : cells) {
        int product = 1;
        for (std::size_t f = 0; f < c.levels.size(); ++f) {
            if (c.levels[f] == 0)
                throw std::invalid_argument("the half fraction needs every factor at two values over the cells; " +
                                            verdictFactors()[f] + " has one");
            product *= c.levels[f];
        }
        if (product == sign)
            kept.push_back(c);
        else if (outside)
            outside->push_back(c);
    }
    return kept;
}

std::string halfFractionName(int sign) {
    std::string name = std::string("I = ") + (sign < 0 ? "-" : "+") + "ABCDE (";
    for (std::size_t f = 0; f < verdictFactors().size(); ++f)
        name += (f ? ", " : "") + std::string(1, char('A' + f)) + " " +
                findSceneParameter(verdictFactors()[f])->label;
    return name + ")";
}

std::vector<int> heldFactors(const std::vector<GainCell>& cells) {
    std::vector<int> held;
    for (std::size_t f = 0; f < verdictFactors().size(); ++f)
        if (cells.empty() || cells.front().levels[f] == 0) held.push_back(int(f));
    return held;
}

FactorialEffects gainEffects(const std::vector<GainCell>& cells, GainResponse response) {
    // The factors that take two values; the others are held, and the effects
    // are those at their one value (heldFactors).
    std::vector<int> varying;
    for (std::size_t f = 0; f < verdictFactors().size(); ++f)
        if (!cells.empty() && cells.front().levels[f] != 0) varying.push_back(int(f));
    if (varying.size() < 2) {
        std::string held;
        for (int f : heldFactors(cells)) held += (held.empty() ? "" : ", ") + verdictFactors()[std::size_t(f)];
        throw std::invalid_argument("fewer than two factors take two values over the cells given (held: " + held + ")");
    }
    std::vector<DesignCell> design;
    for (const GainCell& c : cells) {
        DesignCell d;
        for (int f : varying) d.levels.push_back(c.levels[std::size_t(f)]);
        switch (response) {
            case GainResponse::OpenFlowrate:
                // The fresh no-obstacle samples when there are, else the scan's: either is unbiased.
                d.response = c.confirmed ? c.openFresh.mean : c.open.mean;
                d.stderror = c.confirmed ? c.openFresh.stderror : c.open.stderror;
                break;
            case GainResponse::GainOverD:
                d.response = c.gainD, d.stderror = c.gainDError;
                break;
            case GainResponse::GainOverH:
                d.response = c.gainH, d.stderror = c.gainHError;
                break;
        }
        if (!std::isfinite(d.response))
            throw std::invalid_argument("cell " + c.label + " is not confirmed yet");
        design.push_back(d);
    }
    FactorialEffects effects = twoLevelEffects(int(varying.size()), design);
    // Back to the indices of verdictFactors().
    for (std::vector<Effect>* list : {&effects.main, &effects.interactions})
        for (Effect& e : *list)
            for (int& f : e.factors) f = varying[std::size_t(f)];
    return effects;
}

}  // namespace hopperlab
