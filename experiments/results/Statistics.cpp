#include "results/Statistics.h"

#include <cmath>

namespace hopperlab {

MeanError meanAndError(const std::vector<double>& values) {
    MeanError m;
    double sum = 0.0;
    for (double v : values)
        if (std::isfinite(v)) {
            sum += v;
            ++m.count;
        }
    if (m.count == 0) return {NAN, NAN, 0};
    m.mean = sum / m.count;
    if (m.count < 2) {
        m.stderror = NAN;
        return m;
    }
    double ss = 0.0;
    for (double v : values)
        if (std::isfinite(v)) ss += (v - m.mean) * (v - m.mean);
    m.stderror = std::sqrt(ss / (m.count - 1)) / std::sqrt(double(m.count));
    return m;
}

PointSummary summarize(const std::vector<SampleResult>& samples, double neckWidth) {
    PointSummary s;
    std::vector<double> q;
    double densitySum = 0.0, velocitySum = 0.0;
    int densityCount = 0, velocityCount = 0;
    for (const SampleResult& r : samples) {
        s.time.add(r.wallSeconds);
        if (r.failed) {
            ++s.failed;
            continue;
        }
        q.push_back(r.flowrate);
        for (double d : r.bandDensity) {
            densitySum += d;
            ++densityCount;
        }
        for (double v : r.bandVelocity)
            if (std::isfinite(v)) {
                velocitySum += v;
                ++velocityCount;
            }
    }
    s.flowrate = meanAndError(q);
    s.bandDensity = densityCount ? densitySum / densityCount : NAN;
    s.bandVelocity = velocityCount ? velocitySum / velocityCount : NAN;
    s.hydrodynamicFlowrate = s.bandDensity * s.bandVelocity * neckWidth;
    return s;
}

int samplesForError(const MeanError& m, double target) {
    if (!(m.count >= 2) || !std::isfinite(m.stderror) || target <= 0.0) return -1;
    const double ratio = m.stderror / target;
    // The product lands a few ulps above an integer when the target is
    // reachable exactly (a residue of the square root in the error); ceil
    // would then ask one sample more than needed.
    const double samples = m.count * ratio * ratio;
    return int(std::ceil(samples * (1.0 - 1e-12)));
}

void SampleTime::add(double wallSeconds) {
    if (!std::isfinite(wallSeconds)) return;
    seconds += wallSeconds;
    ++timed;
}

SampleTime& SampleTime::operator+=(const SampleTime& other) {
    seconds += other.seconds;
    timed += other.timed;
    return *this;
}

SampleTime sampleTime(const std::vector<double>& wallSeconds) {
    SampleTime t;
    for (double s : wallSeconds) t.add(s);
    return t;
}

}  // namespace hopperlab
