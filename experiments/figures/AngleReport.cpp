#include "figures/AngleReport.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "execution/DurableFile.h"
#include "figures/AngleFigures.h"
#include "figures/PlotWriter.h"
#include "results/NumberText.h"

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

std::string csvOf(const std::vector<AnglePart>& parts) {
    std::ostringstream csv;
    csv.precision(10);
    csv << "reading,theta,q_open,q_open_stderr,best_d,a_over_d_best_d,q_best_d,q_best_d_stderr,gain_d,gain_d_stderr,"
           "verdict_d,best_h,a_over_d_best_h,q_best_h,q_best_h_stderr,gain_h,gain_h_stderr,verdict_h,part\n";
    for (const AnglePart& p : parts) {
        const GainCell& c = p.cell;
        csv << p.slug << "," << p.angle << "," << c.openFresh.mean << "," << c.openFresh.stderror << "," << c.bestD
            << "," << p.apertureBestD << "," << c.bestDFresh.mean << "," << c.bestDFresh.stderror << "," << c.gainD
            << "," << c.gainDError << "," << gainVerdict(c.gainD, c.gainDError) << "," << c.bestH << ","
            << p.apertureBestH << "," << c.bestHFresh.mean << "," << c.bestHFresh.stderror << "," << c.gainH << ","
            << c.gainHError << "," << gainVerdict(c.gainH, c.gainHError) << "," << p.name << "\n";
    }
    return csv.str();
}

std::string apertureFigureName(const std::string& slug) { return "flowrate_vs_aperture_" + slug + ".png"; }

std::string scansFigureName(double angle, bool overDiameter) {
    return std::string(overDiameter ? "flowrate_vs_obstacle_diameter" : "flowrate_vs_obstacle_height") + "_theta" +
           plainNumber(angle) + ".png";
}

// The parts' angles, each once, in order.
std::vector<double> anglesOf(const std::vector<AnglePart>& parts) {
    std::vector<double> angles;
    for (const AnglePart& p : parts) angles.push_back(p.angle);
    std::sort(angles.begin(), angles.end());
    angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
    return angles;
}

}  // namespace

std::vector<std::string> angleReportFiles(const std::vector<AnglePart>& parts) {
    std::vector<std::string> files = {"angles.md", "angles.csv", "optimum_vs_angle.png", "gain_vs_angle.png"};
    for (const AngleReading& r : angleReadings(parts)) files.push_back(apertureFigureName(r.slug));
    for (double angle : anglesOf(parts))
        for (const bool overDiameter : {true, false}) files.push_back(scansFigureName(angle, overDiameter));
    return files;
}

void writeAngleReport(const std::vector<AnglePart>& parts, const ReferenceSet& references,
                      const std::string& outDir) {
    const fs::path out(outDir);
    const std::vector<AngleReading> readings = angleReadings(parts);
    PlotWriter plots(outDir, "");
    std::ostringstream md;
    md << "# The best obstacle against the hopper angle\n\n"
       << parts.size() << " part(s): one reading of the scene at one angle each, its open hopper, best D and best "
          "H measured again with fresh seeds (the numbers below; the scans chose the points). A gain \"raises\" the "
          "flowrate when it is more than two combined standard errors above 0.\n";
    for (const AngleReading& r : readings) {
        const AnglePart& first = *r.parts.front();
        md << "\n## " << first.reading << "\n\nD scan at " << "H = " << plainNumber(first.heldH)
           << " m, H scan at D = " << plainNumber(first.heldD) << " m.\n\n"
           << "| θ (°) | Q open (1/s) | best D (m) | A/d there | Q there (1/s) | G_D | over D | best H (m) | "
              "A/d there "
              "| Q there (1/s) | G_H | over H |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const AnglePart* p : r.parts) {
            const GainCell& c = p->cell;
            md << "| " << plainNumber(p->angle) << " | " << withError(c.openFresh.mean, c.openFresh.stderror) << " | "
               << plainNumber(c.bestD) << " | " << numberText(p->apertureBestD, "%.2f") << " | "
               << withError(c.bestDFresh.mean, c.bestDFresh.stderror) << " | " << withError(c.gainD, c.gainDError) << " | "
               << gainVerdict(c.gainD, c.gainDError) << " | " << plainNumber(c.bestH) << " | "
               << numberText(p->apertureBestH, "%.2f") << " | " << withError(c.bestHFresh.mean, c.bestHFresh.stderror) << " | "
               << withError(c.gainH, c.gainHError) << " | " << gainVerdict(c.gainH, c.gainHError) << " |\n";
        }
    }
    md << "\nRecords:";
    for (std::size_t k = 0; k < parts.size(); ++k) md << (k ? ", " : " ") << parts[k].record;
    md << ".\n\n![best flowrate against the angle](optimum_vs_angle.png)\n\n"
          "![gain against the angle](gain_vs_angle.png)\n";
    drawOptimumVsAngle(plots, readings, references, "optimum_vs_angle.png");
    drawGainVsAngle(plots, readings, references, "gain_vs_angle.png");
    for (const AngleReading& r : readings) {
        const std::string name = apertureFigureName(r.slug);
        drawFlowrateVsAperture(plots, r, references, name);
        md << "\n![flowrate against A/d, " << r.parts.front()->reading << "](" << name << ")\n";
    }
    for (double angle : anglesOf(parts))
        for (const bool overDiameter : {true, false}) {
            const std::string name = scansFigureName(angle, overDiameter);
            if (drawScansAtAngle(plots, readings, angle, overDiameter, references, name))
                md << "\n![flowrate against " << (overDiameter ? "D" : "H") << " at θ = " << plainNumber(angle) << "°]("
                   << name << ")\n";
        }
    writeFileReplacing((out / "angles.md").string(), md.str());
    writeFileReplacing((out / "angles.csv").string(), csvOf(parts));
}

}  // namespace hopperlab
