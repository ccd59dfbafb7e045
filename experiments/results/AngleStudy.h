#pragma once
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "results/PointsRecord.h"
#include "results/VerdictFactorial.h"

namespace hopperlab {

// A reading of the scene (the verdict factorial's five details) at study
// fidelity against the hopper angle (experiments/study/README.md, "The best
// reading at study fidelity"). Each part is one reading at one angle: the
// open hopper, a D scan and an H scan, whose best points were measured
// again with fresh seeds (a one-cell `hopperlab factorial`). What a part
// brings is its record, not its results file: the part's experiment file,
// its points.csv (every point's A/d and flowrate) and its factorial.csv
// (the fresh-seed gains).

// One point of a scan, from the record.
struct ScanPoint {
    double value = 0.0;          // m: D on the D scan, H on the H scan
    double apertureOverD = 0.0;  // nominal A/d
    double flowrate = 0.0, error = 0.0;  // 1/s, +- its standard error
};

struct AnglePart {
    std::string name;     // the experiment's name
    std::string record;   // where its record was read (the command sets it), named in angles.md
    std::string reading;  // the five details, cellLabel
    std::string slug;     // the same as a file name, cellSlug
    double angle = 0.0;   // deg
    GainCell cell;        // the confirmed cell: open, best D, best H, gains
    std::vector<ScanPoint> diameterScan, heightScan;  // in the order of D or H
    double heldH = 0.0, heldD = 0.0;  // m: H during the D scan, D during the H scan
    // A/d at the best D and at the best H of the scan (the points the
    // confirmation measured again).
    double apertureBestD = 0.0, apertureBestH = 0.0;
};

// One part from its experiment file and its record. Throws
// std::invalid_argument naming the file when the record is not that
// experiment's (another number of points or another label at a point), the
// experiment varies the hopper angle or one of the five details, lacks the
// open hopper or a scan, or the factorial table does not hold exactly one
// confirmed cell of the experiment's details.
AnglePart anglePart(const Experiment& part, const std::vector<PointRow>& points,
                    const std::vector<GainCell>& cells, const std::string& pointsPath,
                    const std::string& cellsPath);

// Does an obstacle raise the flowrate at one angle: the gain over a scan is
// "raises" when more than two combined standard errors above 0, "lowers"
// when more than two below, else "within 2 standard errors".
std::string gainVerdict(double gain, double error);

// The parts sorted by reading then angle. Throws std::invalid_argument when
// two parts hold the same reading at the same angle.
std::vector<AnglePart> sortedParts(std::vector<AnglePart> parts);

}  // namespace hopperlab
