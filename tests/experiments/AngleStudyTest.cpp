#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "experiment/ExperimentLoader.h"
#include "figures/AngleReport.h"
#include "results/AngleStudy.h"
#include "results/PointsRecord.h"

// The best reading against the angle from records: a part's experiment, its
// points.csv and its one confirmed cell give the table's numbers and A/d at
// the best points; a record of another experiment is refused.
namespace hopperlab {
namespace {

namespace fs = std::filesystem;

Experiment part(int theta, const std::string& friction = "0.3") {
    return parseExperiment("name: part_mu" + friction + "_theta" + std::to_string(theta) + R"(
scene:
  hopper: {angle: )" + std::to_string(theta) + R"(, wall_thickness: 0.1585}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 100}
  contact: {friction: )" + friction + R"(, damping_mass: particle}
  refill: rest
run: {duration: 20, warmup: 5, samples: 4, seed: 1}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.7, 1.8, 1.9]}
      - {parameter: obstacle.height, values: [2.9, 3.1, 3.3]}
)",
                           "part.yaml");
}

// Q = 70 open; the D scan peaks at 1.8 (+5), the H scan at 3.1 (+2); A/d
// made up as 4 + point / 10, so the best points' A/d are known.
std::vector<PointRow> points(const Experiment& e) {
    std::vector<PointRow> rows;
    for (int k = 0; k < e.pointCount(); ++k) {
        PointRow r;
        r.point = k;
        r.label = e.pointLabel(k);
        r.apertureOverD = 4.0 + k / 10.0;
        r.validSamples = 4;
        const auto& o = e.sceneAt(k).hopper.obstacle;
        r.flowrate = !o ? 70.0 : o->height == 3.0 ? 70.0 + (o->diameter == 1.8 ? 5.0 : -3.0)
                                                  : 70.0 + (o->height == 3.1 ? 2.0 : -4.0);
        r.flowrateError = 0.5;
        rows.push_back(r);
    }
    return rows;
}

// The part's one cell, confirmed: fresh flowrates open 69, best D 73 (G_D =
// +4 +- 0.5), best H 69.4 (G_H = +0.4 +- 0.5).
GainCell confirmedCell(const Experiment& e) {
    GainCell c;
    c.values = factorValues(e.sceneAt(0));
    c.label = cellLabel(c.values);
    c.slug = cellSlug(c.values);
    c.bestD = 1.8;
    c.bestH = 3.1;
    c.confirmed = true;
    c.openFresh = {69.0, 0.3, 4};
    c.bestDFresh = {73.0, 0.4, 4};
    c.bestHFresh = {69.4, 0.4, 4};
    c.gainD = 4.0, c.gainDError = 0.5;
    c.gainH = 0.4, c.gainHError = 0.5;
    return c;
}

TEST(AngleStudy, APartTakesItsScansFromTheRecordAndItsGainsFromTheConfirmedCell) {
    const Experiment e = part(30);
    const AnglePart p = anglePart(e, points(e), {confirmedCell(e)}, "points.csv", "factorial.csv");
    EXPECT_DOUBLE_EQ(p.angle, 30.0);
    EXPECT_EQ(p.slug, "rw0.1585_wallsame_rest_mu0.3_particle");
    ASSERT_EQ(p.diameterScan.size(), 3u);
    ASSERT_EQ(p.heightScan.size(), 3u);
    EXPECT_DOUBLE_EQ(p.diameterScan[1].value, 1.8);
    EXPECT_DOUBLE_EQ(p.diameterScan[1].flowrate, 75.0);
    EXPECT_DOUBLE_EQ(p.heightScan[1].value, 3.1);
    EXPECT_DOUBLE_EQ(p.heldH, 3.0);
    EXPECT_DOUBLE_EQ(p.heldD, 2.0);
    // Points: 0 open, 1-3 D = 1.7, 1.8, 1.9, 4-6 H = 2.9, 3.1, 3.3.
    EXPECT_DOUBLE_EQ(p.apertureBestD, 4.2);
    EXPECT_DOUBLE_EQ(p.apertureBestH, 4.5);
    EXPECT_EQ(gainVerdict(p.cell.gainD, p.cell.gainDError), "raises");
    EXPECT_EQ(gainVerdict(p.cell.gainH, p.cell.gainHError), "within 2 standard errors");
    EXPECT_EQ(gainVerdict(-1.2, 0.5), "lowers");
}

std::string refusal(const Experiment& e, const std::vector<PointRow>& rows, const std::vector<GainCell>& cells) {
    try {
        anglePart(e, rows, cells, "points.csv", "factorial.csv");
    } catch (const std::invalid_argument& x) {
        return x.what();
    }
    return "";
}

TEST(AngleStudy, ARecordOfAnotherExperimentIsRefused) {
    const Experiment e = part(30);
    std::vector<PointRow> rows = points(e);
    rows.pop_back();
    EXPECT_EQ(refusal(e, rows, {confirmedCell(e)}),
              "points.csv: 6 point(s), but part_mu0.3_theta30 has 7: not its record");
    rows = points(e);
    rows[2].label = "obstacle.diameter = 2.8";
    EXPECT_EQ(refusal(e, rows, {confirmedCell(e)}),
              "points.csv: point 2 is 'obstacle.diameter = 2.8', but part_mu0.3_theta30's is 'obstacle.diameter = "
              "1.8': not its record");
    const GainCell other = confirmedCell(part(30, "0.2"));
    EXPECT_NE(refusal(e, points(e), {other}).find("factorial.csv: its cell is r_w = 0.1585 m, μ_w = same, refill = "
                                                  "rest, μ = 0.2"),
              std::string::npos);
    GainCell unconfirmed = confirmedCell(e);
    unconfirmed.confirmed = false;
    EXPECT_EQ(refusal(e, points(e), {unconfirmed}),
              "factorial.csv: its cell is not confirmed yet (run the part's confirmation)");
    GainCell elsewhere = confirmedCell(e);
    elsewhere.bestD = 2.5;
    EXPECT_EQ(refusal(e, points(e), {elsewhere}),
              "factorial.csv: its best D (2.5 m) or best H (3.1 m) is not a point of part_mu0.3_theta30's scans");
    EXPECT_EQ(refusal(e, points(e), {}), "factorial.csv: holds 0 cell(s); a part's table holds its one cell");
}

TEST(AngleStudy, APartHoldsOneAngleAndOneReading) {
    const Experiment e = parseExperiment(R"(
name: two_angles
scene: {obstacle: {diameter: 2, height: 3}, particles: {count: 100}}
sweep:
  - {parameter: hopper.angle, values: [26, 30]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.8]}
      - {parameter: obstacle.height, values: [3.1]}
)",
                                         "two.yaml");
    EXPECT_EQ(refusal(e, points(e), {confirmedCell(e)}), "two_angles: varies the hopper angle; a part holds one angle");
    const Experiment f = parseExperiment(R"(
name: two_frictions
scene: {obstacle: {diameter: 2, height: 3}, particles: {count: 100}}
sweep:
  - {parameter: contact.friction, values: [0.2, 0.3]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.8]}
      - {parameter: obstacle.height, values: [3.1]}
)",
                                         "two.yaml");
    EXPECT_EQ(refusal(f, points(f), {confirmedCell(f)}),
              "two_frictions: varies contact.friction; a part holds one reading");
}

TEST(AngleStudy, PartsSortByReadingThenAngleAndOneReadingAtOneAngleComesOnce) {
    const Experiment a = part(40), b = part(26), c = part(26, "0.2");
    std::vector<AnglePart> parts;
    for (const Experiment* e : {&a, &b, &c}) parts.push_back(anglePart(*e, points(*e), {confirmedCell(*e)}, "p", "f"));
    const std::vector<AnglePart> sorted = sortedParts(parts);
    ASSERT_EQ(sorted.size(), 3u);
    EXPECT_EQ(sorted[0].name, "part_mu0.2_theta26");
    EXPECT_EQ(sorted[1].name, "part_mu0.3_theta26");
    EXPECT_EQ(sorted[2].name, "part_mu0.3_theta40");
    parts.push_back(parts[1]);
    EXPECT_THROW(sortedParts(parts), std::invalid_argument);
}

TEST(AngleStudy, PointsCsvReadsExportsColumnsByName) {
    const std::vector<PointRow> rows = parsePointsCsv(
        "point,label,obstacle.diameter,aperture,aperture_over_d,valid_samples,flowrate_mean,flowrate_stderr,J\n"
        "0,\"hopper.angle = 26, obstacle.diameter = none\",,2,6.3,16,70.5,0.25,60\n"
        "1,obstacle.diameter = 1.8,1.8,1.3,4.1,16,,,50\r\n",
        "points.csv");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].label, "hopper.angle = 26, obstacle.diameter = none");
    EXPECT_DOUBLE_EQ(rows[0].apertureOverD, 6.3);
    EXPECT_DOUBLE_EQ(rows[0].flowrate, 70.5);
    EXPECT_DOUBLE_EQ(rows[0].flowrateError, 0.25);
    EXPECT_EQ(rows[0].validSamples, 16);
    EXPECT_TRUE(std::isnan(rows[1].flowrate));  // no valid sample: an empty field
    auto refusal = [](const std::string& text) {
        try {
            parsePointsCsv(text, "points.csv");
        } catch (const std::invalid_argument& x) {
            return std::string(x.what());
        }
        return std::string();
    };
    EXPECT_EQ(refusal("point,label,aperture_over_d,valid_samples,flowrate_mean\n"),
              "points.csv: line 1: no column 'flowrate_stderr'; expected the table of `hopperlab export --per-point`");
    const std::string header = "point,label,aperture_over_d,valid_samples,flowrate_mean,flowrate_stderr\n";
    EXPECT_EQ(refusal(header + "0,a,4.1,16,7x,0.2\n"), "points.csv: line 2: flowrate_mean: '7x' is not a number");
    EXPECT_EQ(refusal(header + "1,a,4.1,16,70,0.2\n"), "points.csv: line 2: point: expected 0, got '1'");
    EXPECT_EQ(refusal(header + "0,a,4.1,16,70\n"), "points.csv: line 2: 5 column(s), expected 6");
    EXPECT_EQ(refusal(header + "0,\"a,4.1,16,70,0.2\n"), "points.csv: line 2: a quoted field is not closed");
    EXPECT_EQ(refusal(header + "0,a,4.1,1.5,70,0.2\n"), "points.csv: line 2: valid_samples: '1.5' is not a count");
}

TEST(AngleStudy, TheReportTablesEveryPartAndDrawsTheFigures) {
    const Experiment a = part(26), b = part(40), c = part(26, "0.2");
    std::vector<AnglePart> parts;
    for (const Experiment* e : {&a, &b, &c}) parts.push_back(anglePart(*e, points(*e), {confirmedCell(*e)}, "p", "f"));
    parts = sortedParts(parts);
    for (AnglePart& p : parts) p.record = "r/" + p.name;
    const fs::path out = fs::temp_directory_path() / ("hopperlab_angles_" + std::to_string(::getpid()));
    fs::remove_all(out);
    fs::create_directories(out);
    ReferenceSet refs = parseReferenceSet("optimum: [{label: published, flowrate: 74.2, error: 0.1, x: 26}]\n"
                                          "gain: [{label: published G_D, flowrate: 3.6, x: 26}]\n",
                                          "refs.yaml");
    writeAngleReport(parts, refs, out.string());
    std::ifstream md(out / "angles.md");
    std::stringstream text;
    text << md.rdbuf();
    EXPECT_NE(text.str().find("| 40 | 69.00 +- 0.30 | 1.8 | 4.20 | 73.00 +- 0.40 | 4.00 +- 0.50 | raises | 3.1 | "
                              "4.50 | 69.40 +- 0.40 | 0.40 +- 0.50 | within 2 standard errors |"),
              std::string::npos)
        << text.str();
    EXPECT_NE(text.str().find("## r_w = 0.1585 m, μ_w = same, refill = rest, μ = 0.2, damping mass = particle"),
              std::string::npos);
    EXPECT_NE(text.str().find("Records: r/part_mu0.2_theta26, r/part_mu0.3_theta26, r/part_mu0.3_theta40."),
              std::string::npos)
        << text.str();
    std::ifstream csv(out / "angles.csv");
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_EQ(row, "rw0.1585_wallsame_rest_mu0.2_particle,26,69,0.3,1.8,4.2,73,0.4,4,0.5,raises,3.1,4.5,69.4,0.4,0.4,0.5,"
                   "within 2 standard errors,part_mu0.2_theta26");
    for (const char* name : {"optimum_vs_angle.png", "gain_vs_angle.png",
                             "flowrate_vs_aperture_rw0.1585_wallsame_rest_mu0.3_particle.png",
                             "flowrate_vs_aperture_rw0.1585_wallsame_rest_mu0.2_particle.png"})
        EXPECT_GT(fs::file_size(out / name), 1000u) << name;
    // Every angle's scans, every reading on one figure, linked from angles.md.
    for (const char* name : {"flowrate_vs_obstacle_diameter_theta26.png", "flowrate_vs_obstacle_height_theta26.png",
                             "flowrate_vs_obstacle_diameter_theta40.png", "flowrate_vs_obstacle_height_theta40.png"}) {
        EXPECT_GT(fs::file_size(out / name), 1000u) << name;
        EXPECT_NE(text.str().find(std::string("](") + name + ")"), std::string::npos) << name;
    }
    // The published values at 26 deg are drawn on the 26 deg scans only.
    const fs::path bare = out / "without_references";
    fs::create_directories(bare);
    writeAngleReport(parts, ReferenceSet{}, bare.string());
    const auto bytes = [](const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_NE(bytes(out / "flowrate_vs_obstacle_diameter_theta26.png"),
              bytes(bare / "flowrate_vs_obstacle_diameter_theta26.png"));
    EXPECT_EQ(bytes(out / "flowrate_vs_obstacle_diameter_theta40.png"),
              bytes(bare / "flowrate_vs_obstacle_diameter_theta40.png"));
    if (!std::getenv("HOPPERLAB_KEEP_TEST_FIGURES")) fs::remove_all(out);
}

TEST(AngleStudy, AReferenceFileIsCheckedAsAnExperimentIs) {
    const ReferenceSet set = parseReferenceSet(
        "optimum: [{label: a, flowrate: 74.2, error: 0.1, x: 26}]\naperture: [{label: b, flowrate: 85.7}]\n", "r.yaml");
    ASSERT_EQ(set.optimum.size(), 1u);
    EXPECT_DOUBLE_EQ(*set.optimum[0].x, 26.0);
    ASSERT_EQ(set.aperture.size(), 1u);
    EXPECT_FALSE(set.aperture[0].x);
    EXPECT_TRUE(set.gain.empty());
    auto refusal = [](const std::string& text) {
        try {
            parseReferenceSet(text, "r.yaml");
        } catch (const std::exception& x) {
            return std::string(x.what());
        }
        return std::string();
    };
    EXPECT_EQ(refusal("optimm: []\n"), "r.yaml:1:1: optimm: unknown key; expected one of optimum, gain, aperture");
    EXPECT_EQ(refusal(""), "r.yaml:1:1: the file is empty; expected a map with keys optimum, gain, aperture");
    EXPECT_EQ(refusal("gain: [{label: a}]\n"), "r.yaml:1:8: gain[0]: missing 'flowrate': the value in 1/s");
}

}  // namespace
}  // namespace hopperlab
