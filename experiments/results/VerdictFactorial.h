#pragma once
#include <string>
#include <vector>

#include "results/Factorial.h"
#include "results/Statistics.h"
#include "results/StoredResults.h"

namespace hopperlab {

// The verdict study (experiments/study/README.md, "Against the published study"): does an
// obstacle raise the flowrate, and which unstated details of the scene
// decide it? Each cell of a two-level factorial over scene details holds a
// no-obstacle point, a D scan and an H scan; its gain over D is
// G_D = Q(best D) - Q(no obstacle), and G_H the same over H.
//
// The best point of a scan, chosen from its samples, is biased upward (the
// best of several noisy means), so the gains are taken from a confirmation
// run: the cell's no-obstacle point, best D and best H again, with fresh
// seeds (confirmationYaml). Until a cell is confirmed its gains are NaN and
// only the scan's numbers are shown.

// The scene details varied, in the study's order: wall thickness, wall
// friction, refill, disc friction, damping mass.
const std::vector<std::string>& verdictFactors();

struct GainCell {
    std::vector<double> values;  // per factor: the scene value (NaN for wall friction "same")
    // Per factor: -1 (the lower value, or "same") or +1; 0 when the factor
    // does not take two values over the cells.
    std::vector<int> levels;
    std::string label;           // "r_w = 0.1585 m, μ_w = same, refill = rest, μ = 0.3, damping mass = particle"
    std::string slug;            // the same as a file name: "rw0.1585_wallsame_rest_mu0.3_particle"
    std::string source;          // the scan's results file
    // From the scan (the samples that chose the best points).
    MeanError open, scanBestD, scanBestH;
    double bestD = 0.0, bestH = 0.0;  // m: the largest mean of each scan
    double heldH = 0.0, heldD = 0.0;  // m: the other dimension during each scan
    // From the confirmation (fresh seeds); NaN until confirmed.
    bool confirmed = false;
    MeanError openFresh, bestDFresh, bestHFresh;
    double gainD = NAN, gainDError = NAN, gainH = NAN, gainHError = NAN;
    // The resolved experiment of the scan and the point without obstacle,
    // from which the confirmation is written.
    Experiment scan;
    int openPoint = -1;
    // Read from an earlier summary's factorial.csv (FactorialRecord.h), not
    // from a scan: its numbers are the table's, and it has no `scan`.
    bool recorded = false;
};

// A scene's values of the five factors, in verdictFactors() order (NaN for
// wall friction "same").
std::vector<double> factorValues(const SceneDef& scene);

// Whether two factor values are the same setting: NaN (wall friction
// "same") is one value and equals itself.
bool sameFactorValue(double a, double b);
bool sameFactorValues(const std::vector<double>& a, const std::vector<double>& b);

// The role of a point in a scan or a confirmation: no obstacle, on the D
// scan (a point of the obstacle.diameter axis or union member), on the H
// scan, or neither.
enum class ScanRole { Open, DiameterScan, HeightScan, Other };
ScanRole scanRole(const Experiment& e, int point);

// "r_w = 0.1585 m, μ_w = same, ...": a cell's label from its factor values.
std::string cellLabel(const std::vector<double>& values);
// "rw0.1585_wallsame_rest_mu0.3_particle": the same as a file name.
std::string cellSlug(const std::vector<double>& values);

// One cell per distinct combination of factor values among the scans'
// points. Throws std::invalid_argument when a scan lacks the no-obstacle
// point or either scan of a cell, or two scans hold the same cell.
std::vector<GainCell> gainCells(const std::vector<StoredResults>& scans,
                                const std::vector<std::string>& paths);

// Adds the recorded cells (readFactorialCsv) that no cell of `cells` holds
// (a scan at hand replaces its cell's recorded row) and sets every cell's
// levels anew. Returns how many recorded cells were added. Throws
// std::invalid_argument when two recorded tables hold the same cell.
int addRecordedCells(std::vector<GainCell>& cells, const std::vector<GainCell>& recorded);

// Takes each confirmation run's numbers into the cell of the same factor
// values (a confirmation that matches no cell, whose scene without obstacle
// differs from the scan's in any detail, or whose best points are not the
// cell's, to the last bit, is an error naming both files: it was written
// for other scans; so is a confirmation of a recorded cell, which has no
// scan to check it against).
void applyConfirmations(std::vector<GainCell>& cells, const std::vector<StoredResults>& confirmations,
                        const std::vector<std::string>& paths);

// The experiment file that re-measures one cell: its scene, the scan's run
// settings with run.seed + 1000 (fresh seeds), and one union of the
// no-obstacle point, the best D (at the scan's H) and the best H (at the
// scan's D), every number written exactly (exactNumber, NumberText.h).
std::string confirmationYaml(const GainCell& cell, const std::string& name);

// The main effects and two-factor interactions, on one response of every
// cell, of the factors that take two values over the cells (at least two);
// the others are held at their one value (heldFactors) and the effects are
// those there, not averages over them. Each Effect names factors by their
// index in verdictFactors(). Throws std::invalid_argument unless every
// response is measured (gains: confirmed) and the cells form a full 2^k
// design or a resolution-V fraction in the varying factors (twoLevelEffects).
enum class GainResponse { OpenFlowrate, GainOverD, GainOverH };
FactorialEffects gainEffects(const std::vector<GainCell>& cells, GainResponse response);
// The half fraction I = sign x ABCDE of a 2^5 design over the five
// factors (A..E in verdictFactors() order, low -1, high +1): the cells whose
// five levels multiply to `sign` (+1 or -1), a resolution-V design in
// which every main effect and two-factor interaction is estimated without
// aliasing to another (only to four- and three-factor interactions).
// The cells outside it go to `outside` when given. Throws
// std::invalid_argument when `sign` is not +-1 or a factor does not take
// two values over the cells.
std::vector<GainCell> halfFraction(const std::vector<GainCell>& cells, int sign,
                                   std::vector<GainCell>* outside = nullptr);
// "I = -ABCDE (A wall thickness, B wall friction, ...)", as reports name it.
std::string halfFractionName(int sign);
// "0.1585 m", "same": one factor's value, as cell labels write it.
std::string factorValue(int factor, double value);
// "r_w = 0.1585 m", "μ_w = same": one factor at one value, as cell labels write it.
std::string factorSetting(int factor, double value);
// "wall thickness r_w x refill": an effect named by its factors' labels.
std::string effectName(const Effect& e);
// The factors (indices in verdictFactors()) with one value over the cells.
std::vector<int> heldFactors(const std::vector<GainCell>& cells);

}  // namespace hopperlab
