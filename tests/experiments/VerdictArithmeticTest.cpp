#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "ScratchFolder.h"
#include "experiment/ExperimentLoader.h"
#include "figures/AngleReport.h"
#include "figures/FactorialReport.h"
#include "results/AngleStudy.h"
#include "results/FactorialRecord.h"
#include "results/VerdictFactorial.h"

// The verdict's arithmetic by hand (issue 40, point 1): small synthetic
// records whose scan and confirmation (fresh-seed) values all differ, and
// every number a study's summary prints computed here by hand, never by the
// code under test. The records of VerdictFactorialTest.cpp and
// AngleStudyTest.cpp have scan and fresh values that coincide (the open
// flowrate, every standard error) or fresh cells with no scan numbers at
// all, so a formula that takes a scan value where the fresh one belongs
// passes them; here it changes a printed number.
namespace hopperlab {
namespace {

// Every point of these records has 4 samples m + c {-3, 1, 1, 1}: their mean
// is m and, with n - 1 = 3 degrees of freedom, their standard error is
//   sqrt((9 + 1 + 1 + 1) c^2 / 3) / sqrt(4) = sqrt(4 c^2) / 2 = c,
// so each point's (mean, standard error) is written down directly below.
constexpr double kDeviations[4] = {-3.0, 1.0, 1.0, 1.0};
// Every scan point's standard error; the fresh ones differ from it and from each other.
constexpr double kScanError = 0.25;

struct Measured {
    double mean, error;
};

void addPoint(StoredResults& r, Measured m) {
    for (double d : kDeviations) r.flowrateSamples.push_back(m.mean + m.error * d);
    r.flowrateMean.push_back(m.mean);
    r.flowrateStderr.push_back(m.error);
}

// A record of `e` whose point k measures measure(scene k).
template <class F>
StoredResults record(const Experiment& e, F measure) {
    StoredResults r;
    r.experiment = e;
    r.points = e.pointCount();
    r.samples = 4;
    for (int k = 0; k < r.points; ++k) addPoint(r, measure(e.sceneAt(k)));
    return r;
}

// ---- the verdict factorial: four cells, refill x disc friction ----

// The scans of the cells refill keep/rest x friction 0.2/0.3 (wall
// thickness, wall friction and damping mass held): each cell has the open
// hopper, D = 1.8 and 1.9 at H = 3, and H = 3.5 and 4 at D = 2.
Experiment factorialScan() {
    return parseExperiment(R"(
name: scan
scene:
  hopper: {angle: 26}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 100}
run: {duration: 20, warmup: 5, samples: 4, seed: 1}
sweep:
  - {parameter: refill, values: [keep, rest]}
  - {parameter: contact.friction, values: [0.2, 0.3]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.8, 1.9]}
      - {parameter: obstacle.height, values: [3.5, 4.0]}
)",
                           "scan.yaml");
}

// One cell's numbers, in 1/s. The scan's means choose the best D and H (the
// largest mean, marked *), each with the standard error kScanError; the
// confirmation measures the open hopper and those two points again with
// fresh seeds, with the errors given.
struct CellNumbers {
    const char* name;  // A: keep, 0.2   B: rest, 0.2   C: keep, 0.3   D: rest, 0.3
    bool rest;
    double friction;
    double open, d18, d19, h35, h40;         // scan means
    Measured openFresh, bestDFresh, bestHFresh;  // confirmation
};

//        scan: open  D=1.8  D=1.9  H=3.5  H=4   fresh: open        best D       best H
const CellNumbers kCells[] = {
    {"A", false, 0.2, 80.0, 84.0 /* * */, 83.0, 81.0, 82.0 /* * */, {79.0, 1.2}, {81.5, 0.5}, {79.5, 0.9}},
    {"B", true, 0.2, 82.0, 83.0, 86.0 /* * */, 85.0 /* * */, 84.0, {81.0, 0.6}, {84.0, 0.8}, {80.5, 0.25}},
    {"C", false, 0.3, 78.0, 80.0, 81.0 /* * */, 79.0, 80.5 /* * */, {77.5, 0.8}, {78.5, 0.6}, {74.5, 1.5}},
    {"D", true, 0.3, 81.0, 85.5 /* * */, 85.0, 83.0 /* * */, 82.0, {80.0, 0.9}, {83.0, 1.2}, {81.0, 4.0}},
};

const CellNumbers& numbersOf(const SceneDef& s) {
    for (const CellNumbers& c : kCells)
        if ((s.refill == RefillMode::Rest) == c.rest && s.contact.friction == c.friction) return c;
    throw std::logic_error("no such cell");
}

// The scan: the mean of the table at each point, every error kScanError.
Measured scanned(const SceneDef& s) {
    const CellNumbers& c = numbersOf(s);
    if (!s.hopper.obstacle) return {c.open, kScanError};
    const ObstacleDef& o = *s.hopper.obstacle;
    if (o.height == 3.0) return {o.diameter == 1.8 ? c.d18 : c.d19, kScanError};
    return {o.height == 3.5 ? c.h35 : c.h40, kScanError};
}

// The confirmation of a cell (the file confirmationYaml writes: the open
// hopper, the best D at H = 3 and the best H at D = 2). A point other than
// the scan's best gets 0 +- 100, which would show in every number.
Measured fresh(const SceneDef& s) {
    const CellNumbers& c = numbersOf(s);
    if (!s.hopper.obstacle) return c.openFresh;
    const ObstacleDef& o = *s.hopper.obstacle;
    const bool bestD = o.height == 3.0 && o.diameter == (c.d18 > c.d19 ? 1.8 : 1.9);
    const bool bestH = o.diameter == 2.0 && o.height == (c.h35 > c.h40 ? 3.5 : 4.0);
    return bestD ? c.bestDFresh : bestH ? c.bestHFresh : Measured{0.0, 100.0};
}

std::vector<GainCell> scannedCells() {
    return gainCells({record(factorialScan(), scanned)}, {"scan.h5"});
}

void confirm(std::vector<GainCell>& cells) {
    std::vector<StoredResults> confirmations;
    std::vector<std::string> names;
    for (const GainCell& c : cells) {
        confirmations.push_back(record(parseExperiment(confirmationYaml(c, "c_" + c.slug), "c.yaml"), fresh));
        names.push_back("c_" + c.slug + ".h5");
    }
    applyConfirmations(cells, confirmations, names);
}

const GainCell& cellOf(const std::vector<GainCell>& cells, bool rest, double friction) {
    for (const GainCell& c : cells)
        if ((c.values[2] == 1.0) == rest && c.values[3] == friction) return c;
    throw std::logic_error("no such cell");
}

// What each cell's summary says, by hand from the table above. The gain is
// the fresh best minus the fresh open flowrate, its error the two fresh
// errors combined:
//   A: G_D = 81.5 - 79.0 = 2.5, sqrt(0.5^2 + 1.2^2) = 1.3;  G_H = 79.5 - 79.0 = 0.5, sqrt(0.9^2 + 1.2^2) = 1.5
//   B: G_D = 84.0 - 81.0 = 3.0, sqrt(0.8^2 + 0.6^2) = 1.0;  G_H = 80.5 - 81.0 = -0.5, sqrt(0.25^2 + 0.6^2) = 0.65
//   C: G_D = 78.5 - 77.5 = 1.0, sqrt(0.6^2 + 0.8^2) = 1.0;  G_H = 74.5 - 77.5 = -3.0, sqrt(1.5^2 + 0.8^2) = 1.7
//   D: G_D = 83.0 - 80.0 = 3.0, sqrt(1.2^2 + 0.9^2) = 1.5;  G_H = 81.0 - 80.0 = 1.0, sqrt(4.0^2 + 0.9^2) = 4.1
// Had the scan's numbers been used, A's G_D would read 84 - 80 = 4 (both
// scan values), 84 - 79 = 5 (the scan's best) or 81.5 - 80 = 1.5 (the
// scan's open hopper), and its error sqrt(0.25^2 + 1.2^2) = 1.23 or
// sqrt(0.5^2 + 0.25^2) = 0.56.
struct ExpectedCell {
    bool rest;
    double friction;
    double bestD, bestH, gainD, gainDError, gainH, gainHError;
};
const ExpectedCell kExpected[] = {
    {false, 0.2, 1.8, 4.0, 2.5, 1.3, 0.5, 1.5},
    {true, 0.2, 1.9, 3.5, 3.0, 1.0, -0.5, 0.65},
    {false, 0.3, 1.9, 4.0, 1.0, 1.0, -3.0, 1.7},
    {true, 0.3, 1.8, 3.5, 3.0, 1.5, 1.0, 4.1},
};

// The best point is the scan's (the largest scan mean), and its flowrate
// and the gains are the confirmation's: the fresh seeds measured at that
// point, not the scan's samples that chose it.
TEST(ConfirmedGains, AreTheFreshBestMinusTheFreshOpenWithTheFreshErrorsCombined) {
    std::vector<GainCell> cells = scannedCells();
    ASSERT_EQ(cells.size(), 4u);
    confirm(cells);
    for (const ExpectedCell& x : kExpected) {
        const GainCell& c = cellOf(cells, x.rest, x.friction);
        SCOPED_TRACE(c.label);
        ASSERT_TRUE(c.confirmed);
        EXPECT_DOUBLE_EQ(c.bestD, x.bestD);
        EXPECT_DOUBLE_EQ(c.bestH, x.bestH);
        EXPECT_DOUBLE_EQ(c.heldH, 3.0);
        EXPECT_DOUBLE_EQ(c.heldD, 2.0);
        EXPECT_NEAR(c.gainD, x.gainD, 1e-9);
        EXPECT_NEAR(c.gainDError, x.gainDError, 1e-9);
        EXPECT_NEAR(c.gainH, x.gainH, 1e-9);
        EXPECT_NEAR(c.gainHError, x.gainHError, 1e-9);
    }
    // The numbers kept beside the gains, for cell A: the scan's (open 80,
    // best D 84, best H 82, each +- 0.25) and the confirmation's (79 +- 1.2,
    // 81.5 +- 0.5, 79.5 +- 0.9).
    const GainCell& a = cellOf(cells, false, 0.2);
    EXPECT_NEAR(a.open.mean, 80.0, 1e-9);
    EXPECT_NEAR(a.open.stderror, 0.25, 1e-12);
    EXPECT_NEAR(a.scanBestD.mean, 84.0, 1e-9);
    EXPECT_NEAR(a.scanBestH.mean, 82.0, 1e-9);
    EXPECT_NEAR(a.openFresh.mean, 79.0, 1e-9);
    EXPECT_NEAR(a.openFresh.stderror, 1.2, 1e-12);
    EXPECT_NEAR(a.bestDFresh.mean, 81.5, 1e-9);
    EXPECT_NEAR(a.bestDFresh.stderror, 0.5, 1e-12);
    EXPECT_NEAR(a.bestHFresh.mean, 79.5, 1e-9);
    EXPECT_NEAR(a.bestHFresh.stderror, 0.9, 1e-12);
    EXPECT_EQ(a.openFresh.count, 4);
}

// The effects by hand. Levels: refill keep -1, rest +1; friction 0.2 -1,
// 0.3 +1; so A = (-,-), B = (+,-), C = (-,+), D = (+,+), and the
// interaction column (the product) is A +, B -, C -, D +. An effect is the
// mean over its + cells minus the mean over its - cells; its error
// sqrt(sum over + cells se^2 / 2^2 + the same over - cells), which in this
// 2^2 design is sqrt(sum of the four se^2) / 2 for every effect.
//
// G_D (A 2.5, B 3.0, C 1.0, D 3.0; errors 1.3, 1.0, 1.0, 1.5):
//   refill      (3.0 + 3.0)/2 - (2.5 + 1.0)/2 = 3.0 - 1.75 = 1.25
//   friction    (1.0 + 3.0)/2 - (2.5 + 3.0)/2 = 2.0 - 2.75 = -0.75
//   interaction (2.5 + 3.0)/2 - (3.0 + 1.0)/2 = 2.75 - 2.0 = 0.75
//   error       sqrt(1.69 + 1 + 1 + 2.25) / 2 = sqrt(5.94) / 2 = 1.218606...
// G_H (A 0.5, B -0.5, C -3.0, D 1.0; errors 1.5, 0.65, 1.7, 4.1):
//   refill      (-0.5 + 1.0)/2 - (0.5 - 3.0)/2 = 0.25 + 1.25 = 1.5
//   friction    (-3.0 + 1.0)/2 - (0.5 - 0.5)/2 = -1.0
//   interaction (0.5 + 1.0)/2 - (-0.5 - 3.0)/2 = 0.75 + 1.75 = 2.5
//   error       sqrt(2.25 + 0.4225 + 2.89 + 16.81) / 2 = sqrt(22.3725) / 2 = 2.364978...
// Open flowrate, fresh once confirmed (A 79, B 81, C 77.5, D 80; errors 1.2, 0.6, 0.8, 0.9):
//   refill      (81 + 80)/2 - (79 + 77.5)/2 = 80.5 - 78.25 = 2.25
//   friction    (77.5 + 80)/2 - (79 + 81)/2 = 78.75 - 80 = -1.25
//   interaction (79 + 80)/2 - (81 + 77.5)/2 = 79.5 - 79.25 = 0.25
//   error       sqrt(1.44 + 0.36 + 0.64 + 0.81) / 2 = sqrt(3.25) / 2 = 0.901387...
// Open flowrate before any confirmation, the scan's (A 80, B 82, C 78, D 81; errors 0.25):
//   refill      (82 + 81)/2 - (80 + 78)/2 = 81.5 - 79 = 2.5
//   friction    (78 + 81)/2 - (80 + 82)/2 = 79.5 - 81 = -1.5
//   interaction (80 + 81)/2 - (82 + 78)/2 = 80.5 - 80 = 0.5
//   error       sqrt(4 x 0.0625) / 2 = 0.25
struct ExpectedEffects {
    double refill, friction, interaction, error;
};
const ExpectedEffects kGainD{1.25, -0.75, 0.75, std::sqrt(5.94) / 2.0};
const ExpectedEffects kGainH{1.5, -1.0, 2.5, std::sqrt(22.3725) / 2.0};
const ExpectedEffects kOpenFresh{2.25, -1.25, 0.25, std::sqrt(3.25) / 2.0};
const ExpectedEffects kOpenScan{2.5, -1.5, 0.5, 0.25};

void expectEffects(const FactorialEffects& e, const ExpectedEffects& x) {
    ASSERT_EQ(e.main.size(), 2u);
    ASSERT_EQ(e.interactions.size(), 1u);
    // Named by their index in verdictFactors(): refill 2, friction 3.
    EXPECT_EQ(e.main[0].factors, std::vector<int>{2});
    EXPECT_EQ(e.main[1].factors, std::vector<int>{3});
    EXPECT_EQ(e.interactions[0].factors, (std::vector<int>{2, 3}));
    EXPECT_NEAR(e.main[0].estimate, x.refill, 1e-9);
    EXPECT_NEAR(e.main[1].estimate, x.friction, 1e-9);
    EXPECT_NEAR(e.interactions[0].estimate, x.interaction, 1e-9);
    for (const Effect* f : {&e.main[0], &e.main[1], &e.interactions[0]}) EXPECT_NEAR(f->stderror, x.error, 1e-9);
}

TEST(ConfirmedGains, EffectsOnEachResponseAreTheContrastsOfItsOwnCellsByHand) {
    std::vector<GainCell> cells = scannedCells();
    EXPECT_EQ(heldFactors(cells), (std::vector<int>{0, 1, 4}));
    {
        SCOPED_TRACE("open flowrate, unconfirmed: the scan's");
        expectEffects(gainEffects(cells, GainResponse::OpenFlowrate), kOpenScan);
    }
    confirm(cells);
    {
        SCOPED_TRACE("open flowrate, confirmed: the fresh seeds'");
        expectEffects(gainEffects(cells, GainResponse::OpenFlowrate), kOpenFresh);
    }
    {
        SCOPED_TRACE("gain over D");
        expectEffects(gainEffects(cells, GainResponse::GainOverD), kGainD);
    }
    {
        SCOPED_TRACE("gain over H");
        expectEffects(gainEffects(cells, GainResponse::GainOverH), kGainH);
    }
}

std::string fileText(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The text of factorial.md from the heading `title` to the next heading.
std::string section(const std::string& md, const std::string& title) {
    const std::size_t at = md.find("### " + title);
    if (at == std::string::npos) return "<no section " + title + ">";
    return md.substr(at, md.find("\n#", at + 1) - at);
}

// factorial.md prints, per cell, the scan's numbers, the fresh open
// flowrate and the fresh gains, and per response the effects with their
// errors and their size in errors (rounded to a tenth), all as worked out
// above: estimate / error for G_D is 1.25 / 1.2186 = 1.03 -> 1, -0.62 ->
// -0.6, 0.62 -> 0.6; for G_H 1.5 / 2.365 = 0.63 -> 0.6, -0.42 -> -0.4,
// 1.06 -> 1.1; for the open flowrate 2.25 / 0.9014 = 2.50 -> 2.5, -1.39 ->
// -1.4, 0.28 -> 0.3. factorial.csv keeps the scan's and the fresh numbers
// in their own columns.
TEST(ConfirmedGains, TheReportPrintsTheFreshNumbersAndTheEffectsWorkedOutByHand) {
    FactorialReportInput input;
    input.cells = scannedCells();
    confirm(input.cells);
    input.scanFiles = 1;
    input.confirmationFiles = 4;
    testing::ScratchFolder dir("confirmed-gains");
    ASSERT_EQ(writeFactorialReport(input, dir.string()), "");
    const std::string md = fileText(dir / "factorial.md");
    // Cell A: scan open 80 +- 0.25, best D 1.8 (84 +- 0.25 there), best H 4
    // (82 +- 0.25); confirmed open 79 +- 1.2; G_D 2.5 +- 1.3; G_H 0.5 +- 1.5.
    EXPECT_NE(md.find("| r_w = 0 m, μ_w = same, refill = keep, μ = 0.2, damping mass = effective | 80.00 +- 0.25 | "
                      "1.8 | 84.00 +- 0.25 | 4 | 82.00 +- 0.25 | 79.00 +- 1.20 | 2.50 +- 1.30 | 0.50 +- 1.50 |"),
              std::string::npos)
        << md;
    // Cell D: scan open 81, best D 1.8 (85.5), best H 3.5 (83); confirmed
    // open 80 +- 0.9; G_D 3 +- 1.5; G_H 1 +- 4.1.
    EXPECT_NE(md.find("| r_w = 0 m, μ_w = same, refill = rest, μ = 0.3, damping mass = effective | 81.00 +- 0.25 | "
                      "1.8 | 85.50 +- 0.25 | 3.5 | 83.00 +- 0.25 | 80.00 +- 0.90 | 3.00 +- 1.50 | 1.00 +- 4.10 |"),
              std::string::npos)
        << md;
    const std::string open = section(md, "Effects on the flowrate without obstacle");
    EXPECT_NE(open.find("| refill | 2.25 +- 0.90 | 2.5 |"), std::string::npos) << open;
    EXPECT_NE(open.find("| friction coefficient μ | -1.25 +- 0.90 | -1.4 |"), std::string::npos) << open;
    EXPECT_NE(open.find("| refill x friction coefficient μ | 0.25 +- 0.90 | 0.3 |"), std::string::npos) << open;
    const std::string gd = section(md, "Effects on the gain over D");
    EXPECT_NE(gd.find("| refill | 1.25 +- 1.22 | 1 |"), std::string::npos) << gd;
    EXPECT_NE(gd.find("| friction coefficient μ | -0.75 +- 1.22 | -0.6 |"), std::string::npos) << gd;
    EXPECT_NE(gd.find("| refill x friction coefficient μ | 0.75 +- 1.22 | 0.6 |"), std::string::npos) << gd;
    const std::string gh = section(md, "Effects on the gain over H");
    EXPECT_NE(gh.find("| refill | 1.50 +- 2.36 | 0.6 |"), std::string::npos) << gh;
    EXPECT_NE(gh.find("| friction coefficient μ | -1.00 +- 2.36 | -0.4 |"), std::string::npos) << gh;
    EXPECT_NE(gh.find("| refill x friction coefficient μ | 2.50 +- 2.36 | 1.1 |"), std::string::npos) << gh;
    EXPECT_NE(md.find("Held over these cells: r_w = 0 m, μ_w = same, damping mass = effective."), std::string::npos)
        << md;

    // factorial.csv, cell A's row: the five factors, the scan (q_open 80 +-
    // 0.25, best D 1.8 at 84 +- 0.25, best H 4 at 82 +- 0.25), confirmed, the
    // fresh numbers and the gains. Compared as numbers, column by column.
    const std::vector<GainCell> back = parseFactorialCsv(fileText(dir / "factorial.csv"), "factorial.csv");
    ASSERT_EQ(back.size(), 4u);
    const GainCell& a = cellOf(back, false, 0.2);
    const double row[] = {a.open.mean,       a.open.stderror,      a.bestD,          a.scanBestD.mean,
                          a.scanBestD.stderror, a.bestH,           a.scanBestH.mean, a.scanBestH.stderror,
                          a.openFresh.mean,  a.openFresh.stderror, a.bestDFresh.mean, a.bestDFresh.stderror,
                          a.bestHFresh.mean, a.bestHFresh.stderror, a.gainD,         a.gainDError,
                          a.gainH,           a.gainHError};
    const double expected[] = {80.0, 0.25, 1.8, 84.0, 0.25, 4.0, 82.0, 0.25, 79.0,
                               1.2,  81.5, 0.5, 79.5, 0.9,  2.5, 1.3,  0.5,  1.5};
    for (std::size_t k = 0; k < std::size(expected); ++k) EXPECT_NEAR(row[k], expected[k], 1e-9) << "column " << k;
    EXPECT_TRUE(a.confirmed);
}

// ---- the angle table: one reading at three angles, from its records ----

// A part as `hopperlab angles` reads it: one reading (refill rest, μ = 0.3,
// particle damping mass, r_w = 0.1585) at one angle, the open hopper, D =
// 1.7, 1.8, 1.9 at H = 3 and H = 2.9, 3.1, 3.3 at D = 2.
Experiment anglePartFile(int theta) {
    return parseExperiment("name: part_theta" + std::to_string(theta) + R"(
scene:
  hopper: {angle: )" + std::to_string(theta) + R"(, wall_thickness: 0.1585}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 100}
  contact: {friction: 0.3, damping_mass: particle}
  refill: rest
run: {duration: 20, warmup: 5, samples: 4, seed: 1}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.7, 1.8, 1.9]}
      - {parameter: obstacle.height, values: [2.9, 3.1, 3.3]}
)",
                           "part.yaml");
}

// One part's numbers: the scan (means, best marked *, each +- kScanError)
// and the confirmation of its best points.
struct PartNumbers {
    int theta;
    double open, d17, d18, d19, h29, h31, h33;
    Measured openFresh, bestDFresh, bestHFresh;
};
//        scan: open  D=1.7 D=1.8 D=1.9  H=2.9 H=3.1 H=3.3   fresh: open  best D  best H
const PartNumbers kParts[] = {
    {26, 70.0, 72.0, 75.0 /* * */, 73.0, 68.0, 72.0 /* * */, 71.0, {69.0, 0.6}, {73.0, 0.8}, {70.5, 0.8}},
    {30, 72.0, 74.0 /* * */, 73.0, 70.0, 71.0, 70.0, 73.0 /* * */, {71.0, 0.9}, {69.0, 1.2}, {67.0, 1.2}},
    {40, 65.0, 66.0, 67.0, 69.0 /* * */, 66.0 /* * */, 64.0, 63.0, {66.0, 0.3}, {67.5, 0.4}, {65.5, 0.4}},
};

const PartNumbers& partOf(const SceneDef& s) {
    for (const PartNumbers& p : kParts)
        if (s.hopper.angleDeg == p.theta) return p;
    throw std::logic_error("no such part");
}

double pick(double v, std::initializer_list<std::pair<double, double>> table) {
    for (const auto& [at, q] : table)
        if (v == at) return q;
    throw std::logic_error("no such point");
}

Measured partScan(const SceneDef& s) {
    const PartNumbers& p = partOf(s);
    if (!s.hopper.obstacle) return {p.open, kScanError};
    const ObstacleDef& o = *s.hopper.obstacle;
    if (o.height == 3.0) return {pick(o.diameter, {{1.7, p.d17}, {1.8, p.d18}, {1.9, p.d19}}), kScanError};
    return {pick(o.height, {{2.9, p.h29}, {3.1, p.h31}, {3.3, p.h33}}), kScanError};
}

// The confirmation holds the open hopper, the best D (at H = 3) and the best H (at D = 2).
Measured partFresh(const SceneDef& s) {
    const PartNumbers& p = partOf(s);
    if (!s.hopper.obstacle) return p.openFresh;
    return s.hopper.obstacle->height == 3.0 ? p.bestDFresh : p.bestHFresh;
}

// A/d in points.csv, made up so that each point's is known: 6 - D on the D
// scan (1.8 -> 4.2), H + 1 on the H scan (3.1 -> 4.1), 7 without obstacle.
double apertureOverD(const SceneDef& s) {
    if (!s.hopper.obstacle) return 7.0;
    return s.hopper.obstacle->height == 3.0 ? 6.0 - s.hopper.obstacle->diameter : s.hopper.obstacle->height + 1.0;
}

// The part's record as the study keeps it: points.csv (the scan's means)
// and the one-cell factorial.csv that `factorial` wrote from the scan and
// its confirmation, read back as `angles` reads them.
AnglePart anglePartOf(int theta) {
    const Experiment e = anglePartFile(theta);
    const StoredResults scan = record(e, partScan);
    std::vector<GainCell> cells = gainCells({scan}, {"scan.h5"});
    const Experiment c = parseExperiment(confirmationYaml(cells.at(0), "confirm"), "confirm.yaml");
    applyConfirmations(cells, {record(c, partFresh)}, {"confirm.h5"});
    std::vector<PointRow> rows;
    for (int k = 0; k < e.pointCount(); ++k) {
        PointRow row;
        row.point = k;
        row.label = e.pointLabel(k);
        row.apertureOverD = apertureOverD(e.sceneAt(k));
        row.flowrate = scan.flowrateMean[std::size_t(k)];
        row.flowrateError = scan.flowrateStderr[std::size_t(k)];
        row.validSamples = 4;
        rows.push_back(row);
    }
    AnglePart p = anglePart(e, rows, parseFactorialCsv(factorialCsv(cells), "factorial.csv"), "points.csv",
                            "factorial.csv");
    p.record = "records/" + p.name;
    return p;
}

// angles.md and angles.csv print, per angle, the fresh open flowrate, the
// scan's best D and H with A/d there, the fresh flowrates there, the fresh
// gains and the verdict on them ("raises" above two combined errors,
// "lowers" below minus two, else "within 2 standard errors"), by hand:
//   26: G_D = 73.0 - 69.0 = 4.0 +- sqrt(0.8^2 + 0.6^2) = 1.0: 4 > 2, raises
//       G_H = 70.5 - 69.0 = 1.5 +- 1.0: 1.5 < 2, within (one error: raises)
//   30: G_D = 69.0 - 71.0 = -2.0 +- sqrt(1.2^2 + 0.9^2) = 1.5: -2 > -3, within (one error: lowers)
//       G_H = 67.0 - 71.0 = -4.0 +- 1.5: -4 < -3, lowers
//   40: G_D = 67.5 - 66.0 = 1.5 +- sqrt(0.4^2 + 0.3^2) = 0.5: 1.5 > 1, raises
//       G_H = 65.5 - 66.0 = -0.5 +- 0.5: within
// From the scan instead, 26's G_H would be 72 - 70 = 2 +- 0.35 (raises)
// and its open flowrate 70.00 +- 0.25.
TEST(AngleTable, PrintsTheFreshGainsAndTheirVerdictsAtTheScansBestPoints) {
    std::vector<AnglePart> parts;
    for (int theta : {40, 26, 30}) parts.push_back(anglePartOf(theta));
    parts = sortedParts(parts);
    ASSERT_EQ(parts.size(), 3u);
    EXPECT_EQ(parts[0].angle, 26.0);
    // The best points are the scan's, A/d there from points.csv: 26: D 1.8
    // (A/d 6 - 1.8 = 4.2), H 3.1 (4.1); 30: D 1.7 (4.3), H 3.3 (4.3); 40: D
    // 1.9 (4.1), H 2.9 (3.9).
    EXPECT_DOUBLE_EQ(parts[1].cell.bestD, 1.7);
    EXPECT_DOUBLE_EQ(parts[1].cell.bestH, 3.3);
    EXPECT_DOUBLE_EQ(parts[2].apertureBestD, 6.0 - 1.9);
    EXPECT_DOUBLE_EQ(parts[2].apertureBestH, 2.9 + 1.0);
    testing::ScratchFolder dir("angle-table");
    writeAngleReport(parts, ReferenceSet{}, dir.string());
    const std::string md = fileText(dir / "angles.md");
    for (const char* row : {
             "| 26 | 69.00 +- 0.60 | 1.8 | 4.20 | 73.00 +- 0.80 | 4.00 +- 1.00 | raises | 3.1 | 4.10 | "
             "70.50 +- 0.80 | 1.50 +- 1.00 | within 2 standard errors |",
             "| 30 | 71.00 +- 0.90 | 1.7 | 4.30 | 69.00 +- 1.20 | -2.00 +- 1.50 | within 2 standard errors | 3.3 | "
             "4.30 | 67.00 +- 1.20 | -4.00 +- 1.50 | lowers |",
             "| 40 | 66.00 +- 0.30 | 1.9 | 4.10 | 67.50 +- 0.40 | 1.50 +- 0.50 | raises | 2.9 | 3.90 | "
             "65.50 +- 0.40 | -0.50 +- 0.50 | within 2 standard errors |"})
        EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
    // angles.csv: the same numbers, as numbers.
    std::istringstream csv(fileText(dir / "angles.csv"));
    std::string header, line;
    std::getline(csv, header);
    std::vector<std::vector<std::string>> rows;
    while (std::getline(csv, line)) {
        std::vector<std::string> fields;
        std::stringstream s(line);
        for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
        rows.push_back(fields);
    }
    ASSERT_EQ(rows.size(), 3u);
    // theta, q_open, its error, best_d, A/d there, q_best_d, its error,
    // gain_d, its error, verdict_d, best_h, A/d there, q_best_h, its error,
    // gain_h, its error, verdict_h.
    const std::vector<std::vector<double>> numbers = {
        {26, 69.0, 0.6, 1.8, 4.2, 73.0, 0.8, 4.0, 1.0, 3.1, 4.1, 70.5, 0.8, 1.5, 1.0},
        {30, 71.0, 0.9, 1.7, 4.3, 69.0, 1.2, -2.0, 1.5, 3.3, 4.3, 67.0, 1.2, -4.0, 1.5},
        {40, 66.0, 0.3, 1.9, 4.1, 67.5, 0.4, 1.5, 0.5, 2.9, 3.9, 65.5, 0.4, -0.5, 0.5}};
    const std::vector<std::pair<std::string, std::string>> verdicts = {
        {"raises", "within 2 standard errors"}, {"within 2 standard errors", "lowers"},
        {"raises", "within 2 standard errors"}};
    const int numberColumns[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14, 15, 16};
    for (std::size_t r = 0; r < rows.size(); ++r) {
        ASSERT_EQ(rows[r].size(), 19u) << "row " << r;
        EXPECT_EQ(rows[r][0], "rw0.1585_wallsame_rest_mu0.3_particle");
        for (std::size_t k = 0; k < std::size(numberColumns); ++k)
            EXPECT_NEAR(std::stod(rows[r][std::size_t(numberColumns[k])]), numbers[r][k], 1e-8)
                << "row " << r << ", column " << numberColumns[k];
        EXPECT_EQ(rows[r][10], verdicts[r].first) << r;
        EXPECT_EQ(rows[r][17], verdicts[r].second) << r;
    }
}

// The verdict's threshold is more than two combined standard errors, on
// either side: exactly two is "within", a hair beyond it is not; between
// one and two errors is "within" (a one-error rule would call it).
TEST(AngleTable, TheVerdictNeedsMoreThanTwoCombinedErrors) {
    EXPECT_EQ(gainVerdict(2.0, 1.0), "within 2 standard errors");
    EXPECT_EQ(gainVerdict(std::nextafter(2.0, 3.0), 1.0), "raises");
    EXPECT_EQ(gainVerdict(-2.0, 1.0), "within 2 standard errors");
    EXPECT_EQ(gainVerdict(std::nextafter(-2.0, -3.0), 1.0), "lowers");
    EXPECT_EQ(gainVerdict(1.5, 1.0), "within 2 standard errors");
    EXPECT_EQ(gainVerdict(-1.5, 1.0), "within 2 standard errors");
    EXPECT_EQ(gainVerdict(0.0, 0.0), "within 2 standard errors");
}

}  // namespace
}  // namespace hopperlab
