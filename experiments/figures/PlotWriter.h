#pragma once
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "render/RenderApi.h"

namespace hopperlab {

// Draws plot specs into PNG files of one output folder. Every title gets
// `missingNote` in parentheses when it is not empty: points without a valid
// sample are not drawn, and the figure says so.
class PlotWriter {
public:
    PlotWriter(std::string outDir, std::string missingNote);
    // Throws std::runtime_error naming the file when drawing or writing fails.
    void save(render::PlotSpec spec, const std::string& name);
    // The files saved so far, relative to the output folder, in order.
    const std::vector<std::string>& written() const { return written_; }

private:
    std::string outDir_, missingNote_;
    std::vector<std::string> written_;
};

// For a plot against a swept parameter: data at a few x values only (one to
// four) tick the x axis at those values, so it shows what was measured
// instead of a scale that suggests a range (one point drawn on 1.8-2.2 m) or
// ticks between the points (30, 32.5, ..., 50 deg for three angles). Values
// closer than a tenth of their span keep the round ticks, whose labels
// cannot collide; given xTicks or a log axis are left alone.
void tickSweptValues(render::PlotSpec& spec);

// An empty plot spec of the plot entry's size.
render::PlotSpec plotSpecOf(const PlotOutputs& plot);
// The unit of a scene parameter as an axis label shows it ("m", "°"); "" if none.
std::string parameterUnit(const std::string& parameter);
// "Flowrate Q" -> "flowrate Q", for a title that continues a sentence.
std::string lowerFirst(std::string s);

}  // namespace hopperlab
