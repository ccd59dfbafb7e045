#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "experiment/ExperimentLoader.h"
#include "Launch.h"
#include "sim/Hopper.h"
#include "execution/Runner.h"
#include "sim/TimeStep.h"
#include "results/TrajectoryCapture.h"
#include "results/TrajectoryCost.h"

// outputs.trajectory (experiments/README.md, "Trajectories"): a frame
// written is the engine's state at its step, disc by disc through the ids,
// checked against a World stepped here on its own (not against the
// writer's input), in both formats, read back with the HDF5 C API and a
// text parser written here.
namespace hopperlab {
namespace {

namespace fs = std::filesystem;

// 1000 discs (the engine renumbers them from 1000 on, World.h), frames
// every second of a 3 s sample: 4 frames, the first at the placement, the
// later ones after the discs were renumbered, the last after the first
// discs have left through y = 0 and come back at the top (their image).
Experiment trajectoryExperiment(const char* format) {
    const std::string yaml = std::string(R"(
name: trajectory
scene:
  particles: {count: 1000}
run: {duration: 3, warmup: 1, samples: 2, seed: 11, band: {snapshots: 5}}
outputs:
  trajectory: {every: 1, samples: [1], format: )") + format + "}\n";
    return parseExperiment(yaml, "trajectory.yaml");
}

fs::path freshFolder(const std::string& name) {
    const fs::path dir = fs::path(HOPPERLAB_TEST_OUTPUT_DIR) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Runs the experiment's samples with the capture's hooks; returns the files.
std::vector<std::string> runWithTrajectories(const Experiment& e, const fs::path& dir) {
    TrajectoryCapture capture(e, dir.string(), Provenance{});
    RunOptions options;
    options.jobs = 2;
    options.progress = false;
    options.configureHooks = [&](int point, int sample, SampleHooks& hooks) { capture.configure(point, sample, hooks); };
    runExperiment(e, options);
    return capture.finish();
}

// One frame as read back from a file.
struct ReadFrame {
    long long step = 0;
    double time = 0.0;
    std::vector<long long> id;
    std::vector<double> x, y, vx, vy, omega, radius;
    std::vector<long long> imageY;  // H5MD only: periods crossed in y
};

// The oracle: sample 1 of point 0 stepped here, frame by frame, compared
// disc by disc (found by id) with what the file holds, exactly.
void expectFramesAreTheEngineState(const Experiment& e, const std::vector<ReadFrame>& frames) {
    const SceneDef scene = e.sceneAt(0);
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, e.run);
    World world = makeWorld(scene, hopper, dt, e.seedOf(0, 1), e.run.integrator);
    ASSERT_EQ(frames.size(), 4u);
    bool renumbered = false;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const ReadFrame& f = frames[k];
        const long long step = stepsFor(1.0 * double(k), dt);
        ASSERT_EQ(f.step, step) << "frame " << k;
        EXPECT_DOUBLE_EQ(f.time, double(step) * dt);
        while (world.steps() < step) world.step();
        const Particles& p = world.particles();
        ASSERT_EQ(f.id.size(), std::size_t(p.size()));
        std::map<long long, int> row;
        for (int i = 0; i < p.size(); ++i) row[p.id[i]] = i;
        ASSERT_EQ(row.size(), f.id.size());
        for (std::size_t j = 0; j < f.id.size(); ++j) {
            ASSERT_TRUE(row.count(f.id[j])) << "frame " << k << ": no disc with id " << f.id[j];
            const int i = row[f.id[j]];
            if (f.id[j] != (long long)j) renumbered = true;
            EXPECT_EQ(f.x[j], p.x[i]) << "frame " << k << ", id " << f.id[j];
            EXPECT_EQ(f.y[j], p.y[i]);
            EXPECT_EQ(f.vx[j], p.vx[i]);
            EXPECT_EQ(f.vy[j], p.vy[i]);
            EXPECT_EQ(f.omega[j], p.omega[i]);
            EXPECT_EQ(f.radius[j], p.radius[i]);
            if (!f.imageY.empty()) {
                EXPECT_EQ(double(f.imageY[j]), world.wraps()[std::size_t(i)]);
            }
        }
    }
    // Otherwise the ids would not have been put to the test.
    EXPECT_TRUE(renumbered) << "the engine never renumbered its discs in this sample";
}

std::vector<double> readDoubles(hid_t file, const char* path, std::vector<hsize_t>& dims) {
    const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
    EXPECT_GE(set, 0) << path;
    const hid_t space = H5Dget_space(set);
    dims.resize(std::size_t(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    std::size_t n = 1;
    for (hsize_t d : dims) n *= d;
    std::vector<double> v(n);
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(set);
    return v;
}

std::vector<long long> readIntegers(hid_t file, const char* path) {
    const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
    EXPECT_GE(set, 0) << path;
    const hid_t space = H5Dget_space(set);
    std::vector<long long> v(std::size_t(H5Sget_simple_extent_npoints(space)));
    H5Dread(set, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(set);
    return v;
}

std::string stringAttribute(hid_t object, const char* name) {
    const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
    if (attr < 0) return "<missing>";
    const hid_t type = H5Aget_type(attr);
    char* text = nullptr;
    H5Aread(attr, type, &text);
    std::string value = text ? text : "";
    H5free_memory(text);
    H5Tclose(type);
    H5Aclose(attr);
    return value;
}

TEST(Trajectory, H5mdFramesAreTheEngineStateIdsIncluded) {
    const Experiment e = trajectoryExperiment("h5md");
    const fs::path dir = freshFolder("trajectory_h5md");
    const std::vector<std::string> written = runWithTrajectories(e, dir);
    ASSERT_EQ(written, std::vector<std::string>{"trajectories/point000_sample001.h5"});
    const std::string path = (dir / "point000_sample001.h5").string();
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);

    // H5MD 1.1's required parts.
    const hid_t h5md = H5Gopen2(file, "h5md", H5P_DEFAULT);
    int version[2] = {0, 0};
    const hid_t versionAttr = H5Aopen(h5md, "version", H5P_DEFAULT);
    H5Aread(versionAttr, H5T_NATIVE_INT, version);
    H5Aclose(versionAttr);
    EXPECT_EQ(version[0], 1);
    EXPECT_EQ(version[1], 1);
    const hid_t creator = H5Gopen2(h5md, "creator", H5P_DEFAULT);
    EXPECT_EQ(stringAttribute(creator, "name"), "hopperlab");
    H5Gclose(creator);
    EXPECT_GT(H5Lexists(h5md, "author", H5P_DEFAULT), 0);
    H5Gclose(h5md);
    const hid_t box = H5Gopen2(file, "particles/all/box", H5P_DEFAULT);
    int dimension = 0;
    const hid_t dimAttr = H5Aopen(box, "dimension", H5P_DEFAULT);
    H5Aread(dimAttr, H5T_NATIVE_INT, &dimension);
    H5Aclose(dimAttr);
    EXPECT_EQ(dimension, 2);
    {
        const hid_t attr = H5Aopen(box, "boundary", H5P_DEFAULT);
        const hid_t type = H5Aget_type(attr);
        char* text[2] = {nullptr, nullptr};
        H5Aread(attr, type, text);
        EXPECT_STREQ(text[0], "none");
        EXPECT_STREQ(text[1], "periodic");
        H5free_memory(text[0]);
        H5free_memory(text[1]);
        H5Tclose(type);
        H5Aclose(attr);
    }
    H5Gclose(box);
    std::vector<hsize_t> dims;
    const std::vector<double> edges = readDoubles(file, "particles/all/box/edges", dims);
    EXPECT_EQ(edges, (std::vector<double>{e.scene.hopper.boxWidth, e.scene.hopper.boxHeight}));

    // Every element's step and time are position's (hard links).
    for (const char* element : {"velocity", "angular_velocity", "radius", "id", "image"})
        EXPECT_EQ(readIntegers(file, (std::string("particles/all/") + element + "/step").c_str()),
                  readIntegers(file, "particles/all/position/step"))
            << element;

    const std::vector<double> position = readDoubles(file, "particles/all/position/value", dims);
    ASSERT_EQ(dims.size(), 3u);
    const std::size_t F = dims[0], N = dims[1];
    ASSERT_EQ(dims[2], 2u);
    const std::vector<double> velocity = readDoubles(file, "particles/all/velocity/value", dims);
    const std::vector<double> omega = readDoubles(file, "particles/all/angular_velocity/value", dims);
    const std::vector<double> radius = readDoubles(file, "particles/all/radius/value", dims);
    const std::vector<double> time = readDoubles(file, "particles/all/position/time", dims);
    const std::vector<long long> id = readIntegers(file, "particles/all/id/value");
    const std::vector<long long> image = readIntegers(file, "particles/all/image/value");
    ASSERT_EQ(image.size(), 2 * F * N);
    const std::vector<long long> step = readIntegers(file, "particles/all/position/step");
    H5Fclose(file);

    std::vector<ReadFrame> frames(F);
    for (std::size_t k = 0; k < F; ++k) {
        ReadFrame& f = frames[k];
        f.step = step[k];
        f.time = time[k];
        for (std::size_t j = 0; j < N; ++j) {
            const std::size_t at = k * N + j;
            f.id.push_back(id[at]);
            f.x.push_back(position[2 * at]);
            f.y.push_back(position[2 * at + 1]);
            f.vx.push_back(velocity[2 * at]);
            f.vy.push_back(velocity[2 * at + 1]);
            f.omega.push_back(omega[at]);
            f.radius.push_back(radius[at]);
            EXPECT_EQ(image[2 * at], 0);  // x is not periodic
            f.imageY.push_back(image[2 * at + 1]);
        }
    }
    // Discs have crossed y = 0 by the last frame, so the images are put to the test.
    EXPECT_NE(std::count(frames.back().imageY.begin(), frames.back().imageY.end(), 0LL),
              (std::ptrdiff_t)frames.back().imageY.size());
    expectFramesAreTheEngineState(e, frames);
}

TEST(Trajectory, ExtendedXyzFramesAreTheEngineStateIdsIncluded) {
    const Experiment e = trajectoryExperiment("extxyz");
    const fs::path dir = freshFolder("trajectory_extxyz");
    const std::vector<std::string> written = runWithTrajectories(e, dir);
    ASSERT_EQ(written, std::vector<std::string>{"trajectories/point000_sample001.xyz"});
    std::ifstream in(dir / "point000_sample001.xyz");
    std::vector<ReadFrame> frames;
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t n = std::stoul(line);
        std::string comment;
        std::getline(in, comment);
        // The keys OVITO and ASE need, and the frame's own time and step.
        EXPECT_NE(comment.find("pbc=\"F T F\""), std::string::npos) << comment;
        EXPECT_NE(comment.find("Properties=species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1:id:I:1"),
                  std::string::npos);
        std::ostringstream lattice;
        lattice << "Lattice=\"" << e.scene.hopper.boxWidth << " 0 0 0 " << e.scene.hopper.boxHeight << " 0 0 0 ";
        EXPECT_NE(comment.find(lattice.str()), std::string::npos) << comment;
        ReadFrame& f = frames.emplace_back();
        f.step = std::stoll(comment.substr(comment.find(" Step=") + 6));
        f.time = std::strtod(comment.c_str() + comment.find(" Time=") + 6, nullptr);
        for (std::size_t j = 0; j < n; ++j) {
            ASSERT_TRUE(std::getline(in, line));
            std::istringstream row(line);
            std::string species, x, y, z, vx, vy, vz, wx, wy, wz, r;
            long long id = -1;
            row >> species >> x >> y >> z >> vx >> vy >> vz >> wx >> wy >> wz >> r >> id;
            ASSERT_TRUE(bool(row)) << line;
            EXPECT_EQ(species, "X");
            EXPECT_EQ(z + vz + wx + wy, "0000");
            // strtod reads the shortest round-trip text back to the same double.
            f.x.push_back(std::strtod(x.c_str(), nullptr));
            f.y.push_back(std::strtod(y.c_str(), nullptr));
            f.vx.push_back(std::strtod(vx.c_str(), nullptr));
            f.vy.push_back(std::strtod(vy.c_str(), nullptr));
            f.omega.push_back(std::strtod(wz.c_str(), nullptr));
            f.radius.push_back(std::strtod(r.c_str(), nullptr));
            f.id.push_back(id);
        }
    }
    expectFramesAreTheEngineState(e, frames);
}

TEST(Trajectory, CountAndMeasuredCostFollowTheOutputs) {
    Experiment e = trajectoryExperiment("h5md");
    // One file (point 0, sample 1), frames at 0, 1, 2, 3 s of 1000 discs.
    TrajectoryCount c = countTrajectories(e);
    EXPECT_EQ(c.files, 1.0);
    EXPECT_EQ(c.frames, 4.0);
    EXPECT_EQ(c.discFrames, 4000.0);
    const TrajectoryCost h5md = measureTrajectoryCost(e);
    // position, velocity (2 doubles each), omega, radius, id: 56 bytes of data per disc-frame, plus chunk indexing.
    EXPECT_GE(h5md.bytesPerDiscFrame, 56.0);
    EXPECT_LT(h5md.bytesPerDiscFrame, 70.0);
    EXPECT_GT(h5md.secondsPerDiscFrame, 0.0);
    EXPECT_LT(h5md.bytesPerDiscFrame, kSlowestTrajectory.bytesPerDiscFrame);
    e.outputs.trajectory->format = TrajectoryFormat::Extxyz;
    const TrajectoryCost xyz = measureTrajectoryCost(e);
    // 11 numbers a disc, most with 16-17 significant digits.
    EXPECT_GT(xyz.bytesPerDiscFrame, 100.0);
    EXPECT_LT(xyz.bytesPerDiscFrame, kSlowestTrajectory.bytesPerDiscFrame);
    e.outputs.trajectory->points = {0};
    e.outputs.trajectory->samples = {0, 1};
    c = countTrajectories(e);
    EXPECT_EQ(c.files, 2.0);
    EXPECT_EQ(c.discFrames, 8000.0);
}

TEST(Trajectory, ReplayOfAChosenSampleWritesItUnderItsOwnName) {
    const Experiment whole = trajectoryExperiment("extxyz");
    const Experiment replay = replaySample(whole, 0, 1);
    ASSERT_TRUE(replay.outputs.trajectory.has_value());
    const fs::path dir = freshFolder("trajectory_replay"), wholeDir = freshFolder("trajectory_replay_whole");
    EXPECT_EQ(runWithTrajectories(replay, dir), std::vector<std::string>{"trajectories/point000_sample001.xyz"});
    runWithTrajectories(whole, wholeDir);
    // The same discs, step for step, and the same header (point, sample, seed).
    auto text = [](const fs::path& path) {
        std::ifstream in(path);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string replayed = text(dir / "point000_sample001.xyz");
    EXPECT_FALSE(replayed.empty());
    EXPECT_EQ(replayed, text(wholeDir / "point000_sample001.xyz"));
    // A sample the whole run writes no trajectory of gets none in its replay either.
    EXPECT_FALSE(replaySample(whole, 0, 0).outputs.trajectory.has_value());
}

}  // namespace
}  // namespace hopperlab

namespace hopperlab {
namespace {

// Through the real binary: the files land in trajectories/ only when the
// run commits (no staging folder left), `run` names them, and a later run
// that writes other samples removes the earlier run's, saying so.
TEST(Trajectory, RunWritesThemBesideTheResultsAndReplacesAnEarlierRunsSet) {
    const fs::path dir = freshFolder("trajectory_run");
    const fs::path yaml = dir / "t.yaml";
    auto writeYaml = [&](const char* samples) {
        std::ofstream(yaml) << "name: t\nscene:\n  particles: {count: 120}\n"
                               "run: {duration: 0.4, warmup: 0.2, samples: 2, seed: 3, band: {snapshots: 4}}\n"
                               "outputs:\n  trajectory: {every: 0.1, samples: "
                            << samples << "}\n";
    };
    const std::string out = (dir / "out").string();
    writeYaml("[0, 1]");
    testing::Outcome r = testing::runHopperlab({"run", yaml.string(), "--out", out, "--quiet", "--jobs", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("trajectory: " + out + "/trajectories/point000_sample000.h5"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_regular_file(fs::path(out) / "trajectories/point000_sample001.h5"));
    for (const auto& entry : fs::directory_iterator(out))
        EXPECT_EQ(entry.path().filename().string().rfind(".hopperlab-staging", 0), std::string::npos) << entry.path();
    // report.md links them.
    const std::string report = testing::readFile((fs::path(out) / "report.md").string());
    EXPECT_NE(report.find("## Trajectories"), std::string::npos) << report;
    EXPECT_NE(report.find("(trajectories/point000_sample001.h5)"), std::string::npos) << report;

    writeYaml("[1]");
    r = testing::runHopperlab({"run", yaml.string(), "--out", out, "--quiet", "--jobs", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(fs::exists(fs::path(out) / "trajectories/point000_sample000.h5"));
    EXPECT_TRUE(fs::is_regular_file(fs::path(out) / "trajectories/point000_sample001.h5"));
    EXPECT_NE(r.err.find("note: removed 1 snapshot, panel or trajectory file(s) of an earlier run"), std::string::npos)
        << r.err;

    // `check` states the trajectories' cost and disk.
    r = testing::runHopperlab({"check", yaml.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("trajectories: 1 h5md file(s), 5 frame(s), 600 disc-frames"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hopperlab
