#pragma once
#include <string>
#include <vector>

#include "experiment/ExperimentLoader.h"
#include "results/AngleStudy.h"

namespace hopperlab {

// What `hopperlab angles` writes into its folder from the parts (sorted by
// reading, then angle), each file written whole or not at all (one at a
// time: a failure leaves the files before it replaced, the rest as they were):
// - angles.md: per reading and angle, the open hopper, the best D and the
//   best H with A/d there and the fresh-seed flowrates, the gains G_D and
//   G_H +- their combined standard errors and whether the obstacle raises
//   the flowrate; then the figures;
// - angles.csv: the same numbers, one row per part;
// - optimum_vs_angle.png: the open hopper's flowrate and the best
//   obstacle's over D and over H against the angle (fresh seeds), with the
//   reference set's `optimum` values;
// - gain_vs_angle.png: G_D and G_H against the angle, with `gain`;
// - flowrate_vs_aperture_<reading slug>.png, one per reading: every scan's
//   flowrate against A/d, a colour per angle (filled markers: the D scan;
//   open: the H scan), with `aperture`;
// - flowrate_vs_obstacle_diameter_theta<angle>.png and
//   flowrate_vs_obstacle_height_theta<angle>.png, one pair per angle: the
//   scan of every reading at that angle (a colour per reading, its open
//   hopper dashed in that colour), with the `optimum` values whose x is the
//   angle as lines.
// angles.md names each part's record (AnglePart::record). Throws
// std::runtime_error when a file cannot be drawn or written.
void writeAngleReport(const std::vector<AnglePart>& parts, const ReferenceSet& references,
                      const std::string& outDir);

// The names of every file writeAngleReport may write for `parts`, relative
// to its folder (a scans figure is drawn only where a scan exists), for the
// command to check before it writes any.
std::vector<std::string> angleReportFiles(const std::vector<AnglePart>& parts);

}  // namespace hopperlab
