#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "results/Export.h"
#include "MadeUpResults.h"
#include "sim/Random.h"
#include "results/ResultsFile.h"
#include "Launch.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

// `hopperlab export`: the CSV against values made up by hand
// (MadeUpResults.h), through a real results file, and the command's errors.
namespace hopperlab {
namespace {

namespace fs = std::filesystem;
using namespace testing;

// RFC 4180 rows: quoted fields may hold commas, quotes ("") and line breaks.
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows(1);
    std::string cell;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                cell += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                cell += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            rows.back().push_back(cell);
            cell.clear();
        } else if (c == '\n') {
            rows.back().push_back(cell);
            cell.clear();
            rows.emplace_back();
        } else {
            cell += c;
        }
    }
    if (rows.back().empty()) rows.pop_back();
    return rows;
}

// Column `name` of a parsed table, by its header.
std::vector<std::string> column(const std::vector<std::vector<std::string>>& t, const std::string& name) {
    std::size_t at = 0;
    while (at < t[0].size() && t[0][at] != name) ++at;
    EXPECT_LT(at, t[0].size()) << "no column " << name;
    std::vector<std::string> c;
    for (std::size_t r = 1; r < t.size(); ++r) c.push_back(at < t[r].size() ? t[r][at] : "<short row>");
    return c;
}

// An empty field is NaN; a number reads back exactly (17 digits).
double value(const std::string& field) { return field.empty() ? NAN : std::stod(field); }
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

class Export : public ::testing::Test {
protected:
    void SetUp() override {
        results = (dir / "results.h5").string();
        writeResults(results, tinyExperiment(), madeUpResult(tinyExperiment()));
    }
    testing::ScratchFolder dir{"export"};
    std::string results;
};

TEST_F(Export, OneRowPerSampleHoldsItsNumbersExactly) {
    const auto t = parseCsv(samplesCsv(readResults(results)));
    ASSERT_EQ(t.size(), std::size_t(1 + kP * kS));
    for (const auto& row : t) EXPECT_EQ(row.size(), t[0].size());
    const auto q = column(t, "flowrate"), rho = column(t, "band_density"), v = column(t, "band_velocity"),
               J = column(t, "J"), seed = column(t, "seed"), failed = column(t, "failed"),
               failure = column(t, "failure"), D = column(t, "obstacle.diameter"), A = column(t, "aperture"),
               label = column(t, "label");
    for (int k = 0; k < kP; ++k)
        for (int j = 0; j < kS; ++j) {
            const std::size_t r = std::size_t(k * kS + j);
            EXPECT_EQ(t[r + 1][0], std::to_string(k));
            EXPECT_EQ(t[r + 1][1], std::to_string(j));
            EXPECT_EQ(label[r], k == 0 ? "obstacle.diameter = none" : "obstacle.diameter = 2");
            EXPECT_TRUE(same(value(D[r]), k == 0 ? NAN : 2.0)) << D[r];
            EXPECT_NEAR(value(A[r]), k == 0 ? 2.0 : 1.3660254, 1e-6);
            EXPECT_EQ(seed[r], std::to_string(sampleSeed(5, std::uint64_t(k), std::uint64_t(j))));
            const bool f = failedSample(k, j);
            EXPECT_EQ(failed[r], f ? "1" : "0");
            EXPECT_EQ(failure[r], f ? "overlap, \"deep\", at t = 2 s" : "");
            if (f) {
                for (const auto* c : {&q, &rho, &v, &J}) EXPECT_EQ((*c)[r], "") << r;
                continue;
            }
            EXPECT_EQ(value(q[r]), flowrateOf(k, j));
            // This sample's <rho> over every snapshot, <V> over the non-empty ones, J = <rho><V>W.
            double rhoSum = 0, vSum = 0;
            int vCount = 0;
            for (int b = 0; b < kK; ++b) {
                rhoSum += densityOf(k, j, b);
                if (!std::isnan(velocityOf(k, j, b))) {
                    vSum += velocityOf(k, j, b);
                    ++vCount;
                }
            }
            EXPECT_NEAR(value(rho[r]), rhoSum / kK, 1e-12);
            EXPECT_NEAR(value(v[r]), vSum / vCount, 1e-12);
            EXPECT_NEAR(value(J[r]), rhoSum / kK * vSum / vCount * 2.0, 1e-11);
        }
}

TEST_F(Export, PerPointRowsAreWhatTheFileStores) {
    const StoredResults stored = readResults(results);
    const auto t = parseCsv(pointsCsv(stored));
    ASSERT_EQ(t.size(), std::size_t(1 + kP));
    const auto mean = column(t, "flowrate_mean"), se = column(t, "flowrate_stderr"), J = column(t, "J"),
               valid = column(t, "valid_samples"), rho = column(t, "band_density_mean"),
               v = column(t, "band_velocity_mean");
    for (int k = 0; k < kP; ++k) {
        EXPECT_EQ(value(mean[k]), stored.flowrateMean[k]);
        EXPECT_EQ(value(se[k]), stored.flowrateStderr[k]);
        EXPECT_EQ(value(J[k]), stored.hydrodynamicFlowrate[k]);
        EXPECT_EQ(value(rho[k]), stored.bandDensityMean[k]);
        EXPECT_EQ(value(v[k]), stored.bandVelocityMean[k]);
        EXPECT_EQ(valid[k], k == 1 ? "2" : "3");
    }
}

TEST_F(Export, TheCommandWritesTheTableAndRefusesWhatWouldLoseData) {
    Outcome o = runHopperlab({"export", results, "--csv"});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(o.out, samplesCsv(readResults(results)));
    o = runHopperlab({"export", results, "--per-point", "--out", (dir / "points.csv").string()});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(readFile((dir / "points.csv").string()), pointsCsv(readResults(results)));

    const std::string before = readFile(results);
    o = runHopperlab({"export", results, "--out", results});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err, "error: " + results + ": is an input of this command; choose another --out\n");
    EXPECT_EQ(readFile(results), before);

    fs::create_symlink(results, dir / "link.csv");
    o = runHopperlab({"export", results, "--out", (dir / "link.csv").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(readFile(results), before);

    std::ofstream(dir / "not.h5") << "not HDF5";
    o = runHopperlab({"export", (dir / "not.h5").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("not.h5"), std::string::npos) << o.err;
    o = runHopperlab({"export", (dir / "missing.h5").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
}

}  // namespace
}  // namespace hopperlab
