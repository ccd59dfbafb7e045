#include "results/Trajectory.h"

#include <cstdio>

namespace hopperlab {

TrajectoryFrame trajectoryFrameOf(const World& world) {
    const Particles& p = world.particles();
    TrajectoryFrame f;
    f.step = world.steps();
    f.time = world.time();
    f.id.assign(p.id.begin(), p.id.end());
    f.x = p.x;
    f.y = p.y;
    f.vx = p.vx;
    f.vy = p.vy;
    f.omega = p.omega;
    f.radius = p.radius;
    for (double w : world.wraps()) f.image.push_back(std::int32_t(w));
    return f;
}

std::unique_ptr<TrajectoryWriter> openTrajectory(TrajectoryFormat format, const std::string& path,
                                                 const TrajectoryHeader& header) {
    return format == TrajectoryFormat::H5md ? openH5mdTrajectory(path, header) : openExtxyzTrajectory(path, header);
}

std::string trajectoryFileName(TrajectoryFormat format, int point, int sample) {
    char name[64];
    std::snprintf(name, sizeof name, "point%03d_sample%03d.%s", point, sample,
                  format == TrajectoryFormat::H5md ? "h5" : "xyz");
    return name;
}

SampleOrigin trajectoryNameOf(const Experiment& e, int point, int sample) {
    return e.replayOf ? *e.replayOf : SampleOrigin{point, sample};
}

std::string trajectoryPath(const Experiment& e, int point, int sample) {
    const SampleOrigin name = trajectoryNameOf(e, point, sample);
    return "trajectories/" + trajectoryFileName(e.outputs.trajectory->format, name.point, name.sample);
}

}  // namespace hopperlab
