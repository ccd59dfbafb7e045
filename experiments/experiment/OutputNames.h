#pragma once
#include <string>
#include <utility>
#include <vector>

#include "experiment/Experiment.h"

namespace hopperlab {

// No two outputs of one run share a name in the output folder: the results
// file, its journal and partial file, report.md, the snapshots/ and
// trajectories/ folders, every plot, panel and snapshot file. Two snapshot or panel times that
// round to the same file name (1 ms) are a clash too. Throws InputError at
// the later of the two fields.
void validateOutputNames(const Experiment& e);

// The PNG files one plot entry writes: its `file`, or a name from its type
// and axis ("flowrate_vs_obstacle_diameter.png"); a band or optimum plot
// writes three, named with suffixes ("band_velocity.png", ...).
std::vector<std::string> plotFiles(const PlotOutputs& plot);
std::string defaultPlotName(const PlotOutputs& plot);
// "band.png" + "_velocity" -> "band_velocity.png"
std::string plotFileWithSuffix(const std::string& file, const std::string& suffix);

// The time part of a snapshot or panel file name, "t0002.000": times closer
// than 1 ms share it.
std::string figureTimeTag(double t);
// snapshots/point<PPP>_sample<SSS>_t<TTTT.TTT>.png and panel_sample<SSS>_t<TTTT.TTT>.png
std::string snapshotFileName(int point, int sample, double t);
std::string panelFileName(int sample, double t);

// Every snapshot and panel file the experiment's outputs name, with what
// each shows ("point 1 (D = 2 m), sample 0, t = 20 s"), whether or not a
// run drew it (a sample that failed early has fewer frames).
std::vector<std::pair<std::string, std::string>> snapshotFigureNames(const Experiment& e);

// "D = 2 m, θ = 30°" for a sweep point; "" for an experiment without sweep.
std::string pointCaption(const Experiment& e, int point);

}  // namespace hopperlab
