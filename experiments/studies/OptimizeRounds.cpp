#include "studies/OptimizeRounds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "experiment/ExperimentLoader.h"

namespace hopperlab {

Experiment roundExperiment(const OptimizeStudy& st, const std::vector<SweepValue>& values, int samples) {
    Experiment round = st.experiment;
    SweepAxis axis;
    axis.parameter = st.parameter->path;
    axis.values = values;
    round.sweep = {axis};
    round.run.samples = samples;
    return round;
}

std::string describeRound(const std::vector<SweepValue>& values, int samples) {
    std::string text = std::to_string(samples) + "\n";
    char number[64];
    for (const SweepValue& v : values) {
        if (v)
            std::snprintf(number, sizeof number, "%a\n", *v);
        else
            std::snprintf(number, sizeof number, "none\n");
        text += number;
    }
    return text;
}

Experiment roundFromDescription(const OptimizeStudy& st, const std::string& text) {
    std::istringstream in(text);
    int samples = 0;
    in >> samples;
    std::vector<SweepValue> values;
    for (std::string word; in >> word;)
        values.push_back(word == "none" ? SweepValue() : SweepValue(std::strtod(word.c_str(), nullptr)));
    return roundExperiment(st, values, samples);
}

std::string journalHeader(const OptimizeStudy& st) {
    return resolvedYaml(st.experiment) + "\n# " + st.commandLine + "\n";
}

std::vector<std::vector<double>> RoundRunner::operator()(const std::vector<EvaluationRequest>& requests) {
    int samples = 0;
    RunOptions options;
    for (const EvaluationRequest& q : requests) {
        if (q.point >= int(values_.size())) values_.resize(std::size_t(q.point) + 1);
        values_[std::size_t(q.point)] = q.value;
        samples = std::max(samples, q.firstSample + q.count);
        for (int s = q.firstSample; s < q.firstSample + q.count; ++s) options.tasks.push_back({q.point, s});
    }
    const Experiment round = roundExperiment(st_, values_, samples);
    options.jobs = jobs_;
    options.progress = progress_;
    options.restore = [&](int point, int sample, SampleResult& out) {
        return journal_.restore(point, sample, out);
    };
    options.onSampleDone = [&](int point, int sample, const SampleResult& r) {
        journal_.record(point, sample, r);
        ++computed_;
    };
    if (coordinate) options.remote = coordinate(round, describeRound(values_, samples));
    const ExperimentResult result = runExperiment(round, options);
    std::vector<std::vector<double>> out;
    for (const EvaluationRequest& q : requests) {
        std::vector<double>& flowrates = out.emplace_back();
        for (int s = q.firstSample; s < q.firstSample + q.count; ++s) {
            const SampleResult& r = result.points[std::size_t(q.point)].samples[std::size_t(s)];
            flowrates.push_back(r.failed ? NAN : r.flowrate);
            st_.samples[{q.point, s}] = r;
        }
    }
    return out;
}

}  // namespace hopperlab
