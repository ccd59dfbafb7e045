#include "figures/FactorialReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "execution/DurableFile.h"
#include "experiment/SceneParameters.h"
#include "figures/FactorialFigures.h"
#include "figures/PlotWriter.h"
#include "results/FactorialRecord.h"
#include "results/NumberText.h"

namespace hopperlab {

// The files writeFactorialReport writes into its folder.
constexpr const char* kReport = "factorial.md";
constexpr const char* kTable = "factorial.csv";
constexpr const char* kEffectsFigure = "gain_effects.png";
constexpr const char* kInteractionFigure = "gain_interaction.png";

namespace fs = std::filesystem;

namespace {

std::string cellTable(const std::vector<GainCell>& cells) {
    std::ostringstream md;
    md << "| cell | Q open (1/s) | best D (m) | Q there, scan | best H (m) | Q there, scan | confirmed: Q open | "
          "G_D = Q(best D) - Q open | G_H = Q(best H) - Q open |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const GainCell& c : cells)
        md << "| " << c.label << " | " << withError(c.open.mean, c.open.stderror) << " | " << plainNumber(c.bestD) << " | "
           << withError(c.scanBestD.mean, c.scanBestD.stderror) << " | " << plainNumber(c.bestH) << " | "
           << withError(c.scanBestH.mean, c.scanBestH.stderror) << " | "
           << (c.confirmed ? withError(c.openFresh.mean, c.openFresh.stderror) : "not yet") << " | "
           << withError(c.gainD, c.gainDError) << " | " << withError(c.gainH, c.gainHError) << " |\n";
    return md.str();
}

std::string effectsTable(const char* title, const FactorialEffects& e) {
    std::ostringstream md;
    md << "\n### " << title << "\n\n| effect | estimate (1/s) | in standard errors |\n|---|---|---|\n";
    for (const std::vector<Effect>* list : {&e.main, &e.interactions})
        for (const Effect& x : *list)
            md << "| " << effectName(x) << " | " << withError(x.estimate, x.stderror) << " | "
               << plainNumber(std::round(10.0 * x.estimate / x.stderror) / 10.0) << " |\n";
    return md.str();
}

}  // namespace

std::string factorialCellTable(const std::vector<GainCell>& cells) { return cellTable(cells); }

std::string writeFactorialReport(const FactorialReportInput& in, const std::string& outDir) {
    const fs::path out(outDir);
    PlotWriter plots(outDir, "");
    const std::vector<GainCell>& cells = in.cells;
    std::ostringstream md;
    const long recorded = std::count_if(cells.begin(), cells.end(), [](const GainCell& c) { return c.recorded; });
    md << "# Verdict factorial\n\n" << cells.size() << " cell(s)"
       << (recorded ? ": " + std::to_string(cells.size() - std::size_t(recorded)) : "") << " from " << in.scanFiles
       << " scan file(s) and " << in.confirmationFiles << " confirmation file(s)";
    if (recorded)
        md << ", " << recorded << " recorded in " << in.recordedTables
           << " (an earlier summary's table, its numbers taken as they are: their results files are not at hand)";
    md << ". Scan: the samples that chose the best D and H (biased upward). Gains: "
          "from the confirmation's fresh seeds, with the combined standard error.\n\n";
    if (!in.fraction.empty())
        md << "The cells of the half fraction " << in.fraction << ", a resolution-V design: every main effect and "
           << "two-factor interaction is estimated, aliased only with four- and three-factor interactions.\n\n";
    md << cellTable(cells);
    if (!in.outside.empty())
        md << "\nMeasured, outside the fraction (not in the effects):\n\n" << cellTable(in.outside);
    std::string summary;
    try {
        const FactorialEffects open = gainEffects(cells, GainResponse::OpenFlowrate);
        const FactorialEffects gd = gainEffects(cells, GainResponse::GainOverD);
        const FactorialEffects gh = gainEffects(cells, GainResponse::GainOverH);
        std::string values;  // the held factors' settings, "" when every factor varies
        for (int f : heldFactors(cells))
            values += (values.empty() ? "" : ", ") + factorSetting(f, cells.front().values[std::size_t(f)]);
        if (!values.empty())
            md << "\nHeld over these cells: " << values
               << ". The effects below are those of the other factors at these values, not averages over them.\n";
        md << effectsTable("Effects on the flowrate without obstacle", open);
        md << effectsTable("Effects on the gain over D", gd) << effectsTable("Effects on the gain over H", gh);
        drawEffectsOnGain(plots, gd, values, kEffectsFigure);
        const Effect* largest = &gd.interactions.front();
        for (const Effect& x : gd.interactions)
            if (std::fabs(x.estimate) > std::fabs(largest->estimate)) largest = &x;
        drawLargestInteraction(plots, cells, *largest, kInteractionFigure);
        md << "\n![effects](" << kEffectsFigure << ")\n\n![largest interaction](" << kInteractionFigure << ")\n";
    } catch (const std::invalid_argument& e) {
        md << "\nEffects not estimated yet: " << e.what() << ".\n";
        summary = std::string("effects not estimated yet: ") + e.what();
    }
    std::vector<GainCell> every = cells;
    every.insert(every.end(), in.outside.begin(), in.outside.end());
    writeFileReplacing((out / kReport).string(), md.str());
    writeFileReplacing((out / kTable).string(), factorialCsv(every));
    return summary;
}

std::vector<std::string> factorialReportFiles() { return {kReport, kTable, kEffectsFigure, kInteractionFigure}; }

}  // namespace hopperlab
