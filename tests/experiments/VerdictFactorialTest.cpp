#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiment/ExperimentLoader.h"
#include "figures/FactorialReport.h"
#include "results/FactorialRecord.h"
#include "results/Statistics.h"
#include "results/VerdictFactorial.h"

// The verdict factorial end to end on synthetic results with known effects:
// scans whose best points are known, confirmations written by
// confirmationYaml and filled with known flowrates, effects recovered.
namespace hopperlab {
namespace {

// Levels of the five factors at one scene.
std::vector<int> levelsOf(const SceneDef& s) {
    return {s.hopper.wallThickness > 0 ? 1 : -1, s.contact.wallFrictionValue() > 0.45 ? 1 : -1,
            s.refill == RefillMode::Rest ? 1 : -1, s.contact.friction > 0.25 ? 1 : -1,
            s.contact.dampingMass == DampingMass::Particle ? 1 : -1};
}

// Open flowrate 80 + 5 x_thickness; the obstacle's gain over D is
// 2 x_refill x_friction (an interaction alone) plus a bump at D = 1.9.
double truth(const SceneDef& s, bool fresh) {
    const std::vector<int> x = levelsOf(s);
    const double open = 80.0 + 5.0 * x[0];
    if (!s.hopper.obstacle) return open;
    const ObstacleDef& o = *s.hopper.obstacle;
    if (o.height == 3.0) {  // the D scan
        const double bump = std::fabs(o.diameter - 1.9) < 1e-9 ? 0.0 : -3.0 - o.diameter;
        // The scan's samples favour the chosen point by +1.5 (selection bias);
        // the fresh seeds do not.
        return open + 2.0 * x[2] * x[3] + bump + (fresh ? 0.0 : 1.5 * (bump == 0.0));
    }
    return open - 4.0 + (o.height == 4.0 ? 1.0 : 0.0);  // the H scan peaks at H = 4 m
}

// Each point's 4 samples: truth +- 0.5 (mean exact, standard error 0.25 / sqrt(4/3)).
StoredResults synthetic(const Experiment& e, bool fresh) {
    StoredResults r;
    r.experiment = e;
    r.points = e.pointCount();
    r.samples = 4;
    for (int k = 0; k < r.points; ++k) {
        const double q = truth(e.sceneAt(k), fresh);
        for (double d : {-0.5, 0.5, -0.5, 0.5}) r.flowrateSamples.push_back(q + d);
        const MeanError m = meanAndError({q - 0.5, q + 0.5, q - 0.5, q + 0.5});
        r.flowrateMean.push_back(m.mean);
        r.flowrateStderr.push_back(m.stderror);
    }
    return r;
}

// Confirms every cell from the file confirmationYaml writes for it, filled
// with the fresh seeds' known flowrates.
void confirmAll(std::vector<GainCell>& cells) {
    std::vector<StoredResults> confirmations;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < cells.size(); ++k) {
        confirmations.push_back(synthetic(parseExperiment(confirmationYaml(cells[k], "c"), "c.yaml"), true));
        names.push_back("c" + std::to_string(k) + ".h5");
    }
    applyConfirmations(cells, confirmations, names);
}

Experiment scanFile(const std::string& thickness) {
    return parseExperiment(R"(
name: scan
scene:
  hopper: {angle: 26, wall_thickness: )" + thickness + R"(}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 100}
run: {duration: 20, warmup: 5, samples: 4, seed: 1}
sweep:
  - {parameter: contact.wall_friction, values: [0.4, 0.5]}
  - {parameter: refill, values: [keep, rest]}
  - {parameter: contact.friction, values: [0.2, 0.3]}
  - {parameter: contact.damping_mass, values: [effective, particle]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.8, 1.9, 2.0]}
      - {parameter: obstacle.height, values: [3.5, 4.0, 5.0]}
)",
                           "scan.yaml");
}

TEST(VerdictFactorial, FindsEachCellsBestPointsAndRecoversTheEffectsFromFreshSeeds) {
    const std::vector<StoredResults> scans = {synthetic(scanFile("0"), false), synthetic(scanFile("0.1585"), false)};
    std::vector<GainCell> cells = gainCells(scans, {"thin.h5", "thick.h5"});
    ASSERT_EQ(cells.size(), 32u);
    for (const GainCell& c : cells) {
        EXPECT_DOUBLE_EQ(c.bestD, 1.9);
        EXPECT_DOUBLE_EQ(c.bestH, 4.0);
        EXPECT_EQ(c.slug.rfind(c.levels[0] > 0 ? "rw0.1585_wall" : "rw0_wall", 0), 0u) << c.slug;
        EXPECT_FALSE(c.confirmed);
        EXPECT_TRUE(std::isnan(c.gainD));
    }
    // Unconfirmed: the open flowrate's effects are known, the gains' are not.
    const FactorialEffects open = gainEffects(cells, GainResponse::OpenFlowrate);
    EXPECT_NEAR(open.main[0].estimate, 10.0, 1e-9);
    EXPECT_NEAR(open.main[2].estimate, 0.0, 1e-9);
    EXPECT_THROW(gainEffects(cells, GainResponse::GainOverD), std::invalid_argument);

    // Confirm every cell from the file confirmationYaml writes for it.
    std::vector<StoredResults> confirmations;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const Experiment e = parseExperiment(confirmationYaml(cells[k], "c" + std::to_string(k)), "c.yaml");
        EXPECT_EQ(e.run.seed, 1001u);
        confirmations.push_back(synthetic(e, true));
        names.push_back("c" + std::to_string(k) + ".h5");
    }
    applyConfirmations(cells, confirmations, names);
    for (const GainCell& c : cells) {
        ASSERT_TRUE(c.confirmed);
        const int x2 = c.levels[2], x3 = c.levels[3];
        // Fresh seeds: no selection bias in the gain.
        EXPECT_NEAR(c.gainD, 2.0 * x2 * x3, 1e-9) << c.label;
        EXPECT_NEAR(c.gainH, -3.0, 1e-9);
        EXPECT_NEAR(c.scanBestD.mean - c.open.mean, 2.0 * x2 * x3 + 1.5, 1e-9);
    }
    const FactorialEffects gd = gainEffects(cells, GainResponse::GainOverD);
    for (const Effect& m : gd.main) EXPECT_NEAR(m.estimate, 0.0, 1e-9);
    for (const Effect& x : gd.interactions) {
        const bool refillFriction = x.factors == std::vector<int>{2, 3};
        EXPECT_NEAR(x.estimate, refillFriction ? 4.0 : 0.0, 1e-9) << x.factors[0] << x.factors[1];
    }
    // Each cell's gain carries sqrt(2) point errors; an effect averages 16 against 16.
    const double pointError = meanAndError({-0.5, 0.5, -0.5, 0.5}).stderror;
    EXPECT_NEAR(gd.main[0].stderror, std::sqrt(2.0) * pointError / std::sqrt(8.0), 1e-12);
}

// The half fraction I = -ABCDE of the same synthetic design: 16 cells, and
// the same effects (no three-factor or higher interaction exists to alias
// with), each from 8 cells against 8.
TEST(VerdictFactorial, AHalfFractionRecoversEveryMainEffectAndInteraction) {
    const std::vector<StoredResults> scans = {synthetic(scanFile("0"), false), synthetic(scanFile("0.1585"), false)};
    std::vector<GainCell> cells = gainCells(scans, {"thin.h5", "thick.h5"});
    confirmAll(cells);
    std::vector<GainCell> outside;
    const std::vector<GainCell> half = halfFraction(cells, -1, &outside);
    ASSERT_EQ(half.size(), 16u);
    ASSERT_EQ(outside.size(), 16u);
    for (const GainCell& c : half) EXPECT_EQ(c.levels[0] * c.levels[1] * c.levels[2] * c.levels[3] * c.levels[4], -1);
    const FactorialEffects gd = gainEffects(half, GainResponse::GainOverD);
    ASSERT_EQ(gd.main.size(), 5u);
    ASSERT_EQ(gd.interactions.size(), 10u);
    for (const Effect& m : gd.main) EXPECT_NEAR(m.estimate, 0.0, 1e-9);
    for (const Effect& x : gd.interactions)
        EXPECT_NEAR(x.estimate, (x.factors == std::vector<int>{2, 3}) ? 4.0 : 0.0, 1e-9) << x.factors[0] << x.factors[1];
    const FactorialEffects open = gainEffects(half, GainResponse::OpenFlowrate);
    EXPECT_NEAR(open.main[0].estimate, 10.0, 1e-9);
    const double pointError = meanAndError({-0.5, 0.5, -0.5, 0.5}).stderror;
    EXPECT_NEAR(gd.main[0].stderror, std::sqrt(2.0) * pointError / std::sqrt(4.0), 1e-12);
    // The other half is the complement, and a quarter is not resolution V.
    EXPECT_EQ(halfFraction(cells, +1).size(), 16u);
    const std::vector<GainCell> quarter = halfFraction(std::vector<GainCell>(half.begin(), half.begin() + 8), -1);
    EXPECT_THROW(gainEffects(quarter, GainResponse::GainOverD), std::invalid_argument);
    EXPECT_THROW(halfFraction(cells, 0), std::invalid_argument);
    EXPECT_EQ(halfFractionName(-1).rfind("I = -ABCDE (A ", 0), 0u) << halfFractionName(-1);
}

// factorial.md tables the effects with the interaction built in (refill x
// friction on G_D: +4, as the synthetic gain 2 x_refill x_friction makes
// it), and both figures are drawn.
TEST(VerdictFactorial, TheReportTablesTheEffectsAndDrawsTheirFigures) {
    const std::vector<StoredResults> scans = {synthetic(scanFile("0"), false), synthetic(scanFile("0.1585"), false)};
    FactorialReportInput input;
    input.cells = gainCells(scans, {"thin.h5", "thick.h5"});
    confirmAll(input.cells);
    input.scanFiles = 2;
    input.confirmationFiles = 32;
    namespace fs = std::filesystem;
    const fs::path out = fs::temp_directory_path() / ("hopperlab_factorial_report_" + std::to_string(::getpid()));
    fs::remove_all(out);
    fs::create_directories(out);
    EXPECT_EQ(writeFactorialReport(input, out.string()), "");
    std::ifstream in(out / "factorial.md");
    std::stringstream md;
    md << in.rdbuf();
    EXPECT_NE(md.str().find("32 cell(s) from 2 scan file(s) and 32 confirmation file(s)"), std::string::npos);
    EXPECT_NE(md.str().find("| refill x friction coefficient μ | 4.00 +- 0.14 |"), std::string::npos) << md.str();
    for (const char* png : {"gain_effects.png", "gain_interaction.png"})
        EXPECT_GT(fs::file_size(out / png), 1000u) << png;
    if (!std::getenv("HOPPERLAB_KEEP_TEST_FIGURES")) fs::remove_all(out);
}

TEST(VerdictFactorial, ConfirmationsMustMatchTheScans) {
    const std::vector<StoredResults> scans = {synthetic(scanFile("0"), false)};
    std::vector<GainCell> cells = gainCells(scans, {"thin.h5"});
    ASSERT_EQ(cells.size(), 16u);
    GainCell other = cells[0];
    other.bestD = 2.0;  // not the scan's best
    const Experiment e = parseExperiment(confirmationYaml(other, "c"), "c.yaml");
    try {
        applyConfirmations(cells, {synthetic(e, true)}, {"c.h5"});
        FAIL();
    } catch (const std::invalid_argument& err) {
        EXPECT_NE(std::string(err.what()).find("not the scan's best"), std::string::npos) << err.what();
    }
    // One scan: the wall thickness is held (r_w = 0), and the effects are
    // those of the other four factors there, named by their own indices.
    EXPECT_EQ(heldFactors(cells), std::vector<int>{0});
    EXPECT_EQ(factorSetting(0, cells[0].values[0]), "r_w = 0 m");
    EXPECT_EQ(factorValue(0, 0.1585), "0.1585 m");
    const FactorialEffects open = gainEffects(cells, GainResponse::OpenFlowrate);
    ASSERT_EQ(open.main.size(), 4u);
    for (int f = 0; f < 4; ++f) EXPECT_EQ(open.main[std::size_t(f)].factors, std::vector<int>{f + 1});
    ASSERT_EQ(open.interactions.size(), 6u);
    EXPECT_EQ(open.interactions.front().factors, (std::vector<int>{1, 2}));
    EXPECT_EQ(open.interactions.back().factors, (std::vector<int>{3, 4}));
    // Fewer than two varying factors: nothing to contrast.
    std::vector<GainCell> two(cells.begin(), cells.begin() + 2);
    for (GainCell& c : two) c.levels = {0, 0, 0, 0, c.levels[4]};
    try {
        gainEffects(two, GainResponse::OpenFlowrate);
        FAIL();
    } catch (const std::invalid_argument& err) {
        EXPECT_NE(std::string(err.what()).find("fewer than two factors take two values"), std::string::npos)
            << err.what();
    }
    EXPECT_THROW(gainCells({scans[0], scans[0]}, {"a.h5", "b.h5"}), std::invalid_argument);  // a cell twice
}

// A scan whose best D and H need 17 digits: the confirmation file and
// factorial.csv hold them exactly, so the confirmation run made from the
// file is accepted and a recorded cell is the scan's (with six digits, the
// confirmation's D was 1.835 and was refused as "not the scan's best").
TEST(VerdictFactorial, AConfirmationHoldsTheBestPointsToTheLastBit) {
    const Experiment scan = parseExperiment(R"(
name: scan
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 100}
run: {duration: 20, warmup: 5, samples: 4, seed: 1}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.8350000000000002, 1.9]}
      - {parameter: obstacle.height, values: [3.5, 4.000000000000001]}
)",
                           "scan.yaml");
    StoredResults r = synthetic(scan, false);
    r.flowrateMean[1] = 99.0;  // D = 1.8350000000000002 is the best
    r.flowrateMean[4] = 99.0;  // H = 4.000000000000001
    std::vector<GainCell> cells = gainCells({r}, {"scan.h5"});
    ASSERT_EQ(cells.size(), 1u);
    ASSERT_EQ(cells[0].bestD, 1.8350000000000002);
    ASSERT_EQ(cells[0].bestH, 4.000000000000001);
    const std::string yaml = confirmationYaml(cells[0], "c");
    EXPECT_NE(yaml.find("values: [none, 1.8350000000000002]"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("values: [4.000000000000001]"), std::string::npos) << yaml;
    applyConfirmations(cells, {synthetic(parseExperiment(yaml, "c.yaml"), true)}, {"c.h5"});
    EXPECT_TRUE(cells[0].confirmed);
    const std::vector<GainCell> back = parseFactorialCsv(factorialCsv(cells), "factorial.csv");
    EXPECT_EQ(back[0].bestD, 1.8350000000000002);
    EXPECT_EQ(back[0].bestH, 4.000000000000001);
    EXPECT_EQ(back[0].gainD, cells[0].gainD);
    EXPECT_EQ(back[0].open.stderror, cells[0].open.stderror);
}

// A confirmation must re-measure its cell's scan: the same scene in every
// detail, not only the five factors, and the scan's best points; otherwise
// the error names both files.
TEST(VerdictFactorial, AConfirmationOfAnotherSceneOrPointIsRefusedNamingBothFiles) {
    std::vector<GainCell> cells = gainCells({synthetic(scanFile("0"), false)}, {"thin.h5"});
    const std::string yaml = confirmationYaml(cells[0], "c");
    const auto refusal = [&](const std::string& text) {
        try {
            applyConfirmations(cells, {synthetic(parseExperiment(text, "c.yaml"), true)}, {"c.h5"});
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    std::string otherAngle = yaml;
    const std::size_t at = otherAngle.find("angle: 26");
    ASSERT_NE(at, std::string::npos) << yaml;
    otherAngle.replace(at, 9, "angle: 30");
    EXPECT_EQ(refusal(otherAngle), "c.h5: cell " + cells[0].label +
                                       ": its scene without obstacle is not that of thin.h5 (the same five factors, "
                                       "another detail): not a confirmation of it");
    GainCell other = cells[0];
    other.bestD = 1.8;
    EXPECT_EQ(refusal(confirmationYaml(other, "c")),
              "c.h5: cell " + cells[0].label +
                  " confirms D = 1.8 (at H = 3), H = 4 (at D = 2), not the scan's best in thin.h5: D = 1.9 (at H = "
                  "3), H = 4 (at D = 2)");
    EXPECT_EQ(refusal(yaml), "accepted");
}

// A summary's factorial.csv read back: the same cells, and with the thin
// walls' scans at hand and the thick walls' cells from the table, the same
// effects as from every scan.
TEST(VerdictFactorial, ARecordedTableStandsInForTheScansNoLongerAtHand) {
    const std::vector<StoredResults> scans = {synthetic(scanFile("0"), false), synthetic(scanFile("0.1585"), false)};
    std::vector<GainCell> cells = gainCells(scans, {"thin.h5", "thick.h5"});
    confirmAll(cells);
    cells[5].confirmed = false;  // one row as a summary writes a cell still to confirm
    cells[5].gainD = cells[5].gainDError = cells[5].gainH = cells[5].gainHError = NAN;
    const std::string csv = factorialCsv(cells);
    const std::vector<GainCell> table = parseFactorialCsv(csv, "factorial.csv");
    ASSERT_EQ(table.size(), cells.size());
    EXPECT_EQ(factorialCsv(table), csv);  // written again, byte for byte
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const GainCell &a = cells[k], &b = table[k];
        EXPECT_TRUE(b.recorded);
        EXPECT_EQ(b.label, a.label);
        EXPECT_EQ(b.slug, a.slug);
        EXPECT_EQ(b.source, a.source);
        EXPECT_EQ(b.confirmed, a.confirmed);
        EXPECT_NEAR(b.open.mean, a.open.mean, 1e-7);
        EXPECT_NEAR(b.open.stderror, a.open.stderror, 1e-9);
        EXPECT_DOUBLE_EQ(b.bestD, a.bestD);
        EXPECT_DOUBLE_EQ(b.bestH, a.bestH);
        if (a.confirmed) {
            EXPECT_NEAR(b.gainD, a.gainD, 1e-7) << a.label;
            EXPECT_NEAR(b.gainHError, a.gainHError, 1e-9) << a.label;
        } else {
            EXPECT_TRUE(std::isnan(b.gainD)) << a.label;
        }
    }
    cells[5] = table[5];
    cells[5].recorded = false;

    // The thin walls scanned here; the table's 16 thin rows are replaced, its 16 thick ones added.
    std::vector<GainCell> merged = gainCells({scans[0]}, {"thin.h5"});
    std::vector<StoredResults> thinConfirmations;
    std::vector<std::string> thinNames;
    for (std::size_t k = 0; k < merged.size(); ++k) {
        thinConfirmations.push_back(synthetic(parseExperiment(confirmationYaml(merged[k], "c"), "c.yaml"), true));
        thinNames.push_back("t" + std::to_string(k) + ".h5");
    }
    std::vector<GainCell> thickRows;
    for (const GainCell& c : table)
        if (c.values[0] > 0 && c.confirmed) thickRows.push_back(c);
    ASSERT_EQ(thickRows.size(), 16u);
    EXPECT_EQ(addRecordedCells(merged, table), 16);  // every thick row, the unconfirmed one too
    ASSERT_EQ(addRecordedCells(merged = gainCells({scans[0]}, {"thin.h5"}), thickRows), 16);
    applyConfirmations(merged, thinConfirmations, thinNames);
    ASSERT_EQ(merged.size(), 32u);
    for (const GainCell& c : merged) {
        EXPECT_EQ(c.recorded, c.values[0] > 0) << c.label;
        EXPECT_EQ(c.levels.size(), 5u);
        EXPECT_NE(c.levels[0], 0);
    }
    const FactorialEffects gd = gainEffects(halfFraction(merged, -1), GainResponse::GainOverD);
    for (const Effect& x : gd.interactions)
        EXPECT_NEAR(x.estimate, (x.factors == std::vector<int>{2, 3}) ? 4.0 : 0.0, 1e-7) << x.factors[0] << x.factors[1];
    const FactorialEffects open = gainEffects(merged, GainResponse::OpenFlowrate);
    EXPECT_NEAR(open.main[0].estimate, 10.0, 1e-7);

    // A recorded cell has no scan to check a confirmation against; a cell in two tables is refused.
    try {
        // The last cell is a thick wall's, recorded in `merged`.
        applyConfirmations(merged, {synthetic(parseExperiment(confirmationYaml(cells.back(), "c"), "c.yaml"), true)},
                           {"again.h5"});
        FAIL();
    } catch (const std::invalid_argument& err) {
        EXPECT_NE(std::string(err.what()).find("is recorded, not scanned here"), std::string::npos) << err.what();
    }
    std::vector<GainCell> twice = gainCells({scans[0]}, {"thin.h5"});
    std::vector<GainCell> doubled = thickRows;
    doubled.push_back(thickRows[0]);
    EXPECT_THROW(addRecordedCells(twice, doubled), std::invalid_argument);
}

// What does not parse is refused with its file, line and column.
TEST(VerdictFactorial, ARecordedTableThatDoesNotParseIsRefusedWhereItIsWrong) {
    const std::vector<GainCell> cells = gainCells({synthetic(scanFile("0"), false)}, {"thin.h5"});
    const std::string csv = factorialCsv(cells);
    const std::string header = csv.substr(0, csv.find('\n') + 1);
    const std::string row = csv.substr(header.size(), csv.find('\n', header.size()) + 1 - header.size());
    auto refusal = [&](const std::string& text) {
        try {
            parseFactorialCsv(text, "t.csv");
        } catch (const std::invalid_argument& err) {
            return std::string(err.what());
        }
        return std::string("accepted");
    };
    auto replaced = [](std::string s, const std::string& from, const std::string& to) {
        return s.replace(s.find(from), from.size(), to);
    };
    EXPECT_EQ(refusal("a,b\n" + row).rfind("t.csv: line 1: not a verdict-factorial table", 0), 0u);
    EXPECT_EQ(refusal(header + replaced(row, "0,", "thin,")),
              "t.csv: line 2: hopper.wall_thickness: 'thin' is not a value of it");
    EXPECT_EQ(refusal(header + replaced(row, ",keep,", ",kept,")), "t.csv: line 2: refill: 'kept' is not a value of it");
    const std::string unconfirmed = ",0,0,0,0,0,0,0,nan,";  // confirmed 0, no fresh numbers, no gains
    EXPECT_EQ(refusal(header + row + "\n" + replaced(row, unconfirmed, ",0,x,0,0,0,0,0,nan,")),
              "t.csv: line 4: q_open_fresh: 'x' is not a number");
    EXPECT_EQ(refusal(header + replaced(row, unconfirmed, ",1,0,0,0,0,0,0,nan,")),
              "t.csv: line 2: confirmed, but its gains are not numbers");
    EXPECT_EQ(refusal(header + replaced(row, unconfirmed, ",2,0,0,0,0,0,0,nan,")),
              "t.csv: line 2: confirmed: expected 0 or 1, got '2'");
    EXPECT_EQ(refusal(header + row + row).rfind("t.csv: line 3: cell r_w = 0 m", 0), 0u);
    EXPECT_NE(refusal(header + row + row).find("is in the table twice"), std::string::npos);
    EXPECT_EQ(refusal(header + "0,0.4,keep\n"), "t.csv: line 2: 3 column(s), expected 25");
    EXPECT_EQ(parseFactorialCsv(header, "t.csv").size(), 0u);
    EXPECT_THROW(readFactorialCsv("/nonexistent/factorial.csv"), std::invalid_argument);
}

}  // namespace
}  // namespace hopperlab
