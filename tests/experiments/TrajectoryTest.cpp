#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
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

// One frame as read back from a file, rows in the file's order.
struct ReadFrame {
    long long step = 0;
    double time = 0.0;
    std::vector<long long> id;  // hopperlab's id (the LAMMPS dump's minus one)
    std::vector<double> x, y, vx, vy, omega, radius, mass;
    std::vector<long long> imageY;  // H5MD and LAMMPS: periods crossed in y
};

// The oracle: sample 1 of point 0 stepped here, frame by frame, compared
// disc by disc (found by id) with what the file holds, exactly. Row k of
// every frame is disc k (rows in id order), though the engine renumbers.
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
        for (int i = 0; i < p.size(); ++i) {
            row[p.id[i]] = i;
            if (p.id[i] != i) renumbered = true;
        }
        ASSERT_EQ(row.size(), f.id.size());
        for (std::size_t j = 0; j < f.id.size(); ++j) {
            ASSERT_EQ(f.id[j], (long long)j) << "frame " << k << ": rows not in id order";
            const int i = row[f.id[j]];
            EXPECT_EQ(f.x[j], p.x[i]) << "frame " << k << ", id " << f.id[j];
            EXPECT_EQ(f.y[j], p.y[i]);
            EXPECT_EQ(f.vx[j], p.vx[i]);
            EXPECT_EQ(f.vy[j], p.vy[i]);
            EXPECT_EQ(f.omega[j], p.omega[i]);
            EXPECT_EQ(f.radius[j], p.radius[i]);
            EXPECT_EQ(f.mass[j], p.mass[i]);
            if (!f.imageY.empty()) {
                EXPECT_EQ(double(f.imageY[j]), world.wraps()[std::size_t(i)]);
            }
        }
    }
    // Otherwise the id order would not have been put to the test.
    EXPECT_TRUE(renumbered) << "the engine never renumbered its discs in this sample";
}

// Discs have crossed y = 0 by the last frame, so the images are put to the test.
void expectSomeDiscsCrossedY(const ReadFrame& last) {
    EXPECT_NE(std::count(last.imageY.begin(), last.imageY.end(), 0LL), (std::ptrdiff_t)last.imageY.size());
}

double parsed(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

std::vector<std::string> words(const std::string& line) {
    std::istringstream in(line);
    return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

// ---- H5MD, read with the HDF5 C API as the H5MD 1.1 specification lays it out.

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

std::vector<int> integerAttribute(hid_t file, const char* object, const char* name) {
    const hid_t o = H5Oopen(file, object, H5P_DEFAULT);
    const hid_t attr = H5Aopen(o, name, H5P_DEFAULT);
    EXPECT_GE(attr, 0) << object << " " << name;
    const hid_t space = H5Aget_space(attr);
    std::vector<int> v(std::size_t(H5Sget_simple_extent_npoints(space)));
    H5Aread(attr, H5T_NATIVE_INT, v.data());
    H5Sclose(space);
    H5Aclose(attr);
    H5Oclose(o);
    return v;
}

// A string attribute and how it is typed.
struct StringAttribute {
    bool fixedLength = false, ascii = false, scalar = false;
    std::vector<std::string> values;
};

StringAttribute stringAttribute(hid_t file, const char* object, const char* name) {
    StringAttribute a;
    const hid_t o = H5Oopen(file, object, H5P_DEFAULT);
    const hid_t attr = o < 0 ? -1 : H5Aopen(o, name, H5P_DEFAULT);
    if (attr < 0) {
        ADD_FAILURE() << "no attribute " << object << "/" << name;
        if (o >= 0) H5Oclose(o);
        return a;
    }
    const hid_t type = H5Aget_type(attr);
    const hid_t space = H5Aget_space(attr);
    EXPECT_EQ(H5Tget_class(type), H5T_STRING) << object << "/" << name;
    a.fixedLength = H5Tis_variable_str(type) == 0;
    a.ascii = H5Tget_cset(type) == H5T_CSET_ASCII;
    a.scalar = H5Sget_simple_extent_type(space) == H5S_SCALAR;
    const std::size_t n = std::size_t(H5Sget_simple_extent_npoints(space));
    if (a.fixedLength) {
        const std::size_t size = H5Tget_size(type);
        std::vector<char> text(n * size);
        H5Aread(attr, type, text.data());
        for (std::size_t k = 0; k < n; ++k) a.values.emplace_back(&text[k * size], strnlen(&text[k * size], size));
    } else {
        std::vector<char*> text(n, nullptr);
        H5Aread(attr, type, text.data());
        for (char* t : text) a.values.emplace_back(t ? t : ""), H5free_memory(t);
    }
    H5Sclose(space);
    H5Tclose(type);
    H5Aclose(attr);
    H5Oclose(o);
    return a;
}

// H5MD 1.1's metadata: version, author and creator as fixed-length scalar strings.
void expectH5mdMetadata(hid_t file) {
    EXPECT_EQ(integerAttribute(file, "h5md", "version"), (std::vector<int>{1, 1}));
    for (const auto& [object, name] : {std::pair{"h5md/author", "name"}, std::pair{"h5md/creator", "name"},
                                       std::pair{"h5md/creator", "version"}}) {
        const StringAttribute a = stringAttribute(file, object, name);
        EXPECT_TRUE(a.fixedLength && a.scalar) << object << "/" << name << ": a fixed-length scalar string";
    }
    EXPECT_EQ(stringAttribute(file, "h5md/creator", "name").values, std::vector<std::string>{"hopperlab"});
    // The units module: its version, the system, and a unit on every dimensioned dataset.
    EXPECT_EQ(integerAttribute(file, "h5md/modules/units", "version"), (std::vector<int>{1, 0}));
    for (const auto& [object, unit] :
         {std::pair{"h5md/modules/units", "SI"}, std::pair{"particles/all/position/value", "m"},
          std::pair{"particles/all/position/time", "s"}, std::pair{"particles/all/velocity/value", "m s-1"},
          std::pair{"particles/all/angular_velocity/value", "rad s-1"}, std::pair{"particles/all/box/edges/value", "m"},
          std::pair{"particles/all/mass", "kg"}, std::pair{"particles/all/radius", "m"}}) {
        const StringAttribute a =
            stringAttribute(file, object, std::string(object) == "h5md/modules/units" ? "system" : "unit");
        // The units module's strings are variable-length ASCII scalars.
        EXPECT_TRUE(!a.fixedLength && a.ascii && a.scalar) << object;
        EXPECT_EQ(a.values, std::vector<std::string>{unit}) << object;
    }
}

TEST(Trajectory, H5mdFollowsTheSpecificationAndHoldsTheEngineState) {
    const Experiment e = trajectoryExperiment("h5md");
    const fs::path dir = freshFolder("trajectory_h5md");
    const std::vector<std::string> written = runWithTrajectories(e, dir);
    ASSERT_EQ(written, std::vector<std::string>{"trajectories/point000_sample001.h5"});
    const std::string path = (dir / "point000_sample001.h5").string();
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    expectH5mdMetadata(file);

    // The box: dimension, boundary as fixed-length strings, edges time-dependent as LAMMPS writes them.
    EXPECT_EQ(integerAttribute(file, "particles/all/box", "dimension"), std::vector<int>{2});
    const StringAttribute boundary = stringAttribute(file, "particles/all/box", "boundary");
    EXPECT_TRUE(boundary.fixedLength && !boundary.scalar);
    EXPECT_EQ(boundary.values, (std::vector<std::string>{"none", "periodic"}));
    std::vector<hsize_t> dims;
    const std::vector<double> edges = readDoubles(file, "particles/all/box/edges/value", dims);
    ASSERT_EQ(dims, (std::vector<hsize_t>{4, 2}));
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(edges[2 * k], e.scene.hopper.boxWidth);
        EXPECT_EQ(edges[2 * k + 1], e.scene.hopper.boxHeight);
    }

    // Every time-dependent element's step and time are position's (hard links).
    const std::vector<long long> step = readIntegers(file, "particles/all/position/step");
    const std::vector<double> time = readDoubles(file, "particles/all/position/time", dims);
    for (const char* element : {"velocity", "angular_velocity", "image", "box/edges"}) {
        const std::string at = std::string("particles/all/") + element;
        EXPECT_EQ(readIntegers(file, (at + "/step").c_str()), step) << element;
        EXPECT_EQ(readDoubles(file, (at + "/time").c_str(), dims), time) << element;
    }

    const std::vector<double> position = readDoubles(file, "particles/all/position/value", dims);
    ASSERT_EQ(dims.size(), 3u);
    const std::size_t F = dims[0], N = dims[1];
    ASSERT_EQ(dims[2], 2u);
    const std::vector<double> velocity = readDoubles(file, "particles/all/velocity/value", dims);
    const std::vector<double> omega = readDoubles(file, "particles/all/angular_velocity/value", dims);
    const std::vector<long long> image = readIntegers(file, "particles/all/image/value");
    ASSERT_EQ(image.size(), 2 * F * N);
    // id, species, mass and radius never change: time-independent, one per row.
    const std::vector<long long> id = readIntegers(file, "particles/all/id");
    const std::vector<long long> species = readIntegers(file, "particles/all/species");
    const std::vector<double> mass = readDoubles(file, "particles/all/mass", dims);
    ASSERT_EQ(dims, std::vector<hsize_t>{N});
    const std::vector<double> radius = readDoubles(file, "particles/all/radius", dims);
    ASSERT_EQ(id.size(), N);
    EXPECT_EQ(species, std::vector<long long>(N, 1));
    H5Fclose(file);

    std::vector<ReadFrame> frames(F);
    for (std::size_t k = 0; k < F; ++k) {
        ReadFrame& f = frames[k];
        f.step = step[k];
        f.time = time[k];
        f.id = id;
        f.mass = mass;
        f.radius = radius;
        for (std::size_t j = 0; j < N; ++j) {
            const std::size_t at = k * N + j;
            f.x.push_back(position[2 * at]);
            f.y.push_back(position[2 * at + 1]);
            f.vx.push_back(velocity[2 * at]);
            f.vy.push_back(velocity[2 * at + 1]);
            f.omega.push_back(omega[at]);
            EXPECT_EQ(image[2 * at], 0);  // x is not periodic
            f.imageY.push_back(image[2 * at + 1]);
        }
    }
    expectSomeDiscsCrossedY(frames.back());
    expectFramesAreTheEngineState(e, frames);
}

// ---- Extended XYZ, read as ASE 3.22's ase.io.extxyz reads it.

// The comment line as ASE's key_val_str_to_dict splits it: key=value or
// key="value with spaces", separated by spaces.
std::map<std::string, std::string> extxyzInfo(const std::string& line) {
    std::map<std::string, std::string> info;
    std::size_t at = 0;
    while (at < line.size()) {
        if (line[at] == ' ') {
            ++at;
            continue;
        }
        const std::size_t equals = line.find('=', at);
        EXPECT_NE(equals, std::string::npos) << line.substr(at);
        if (equals == std::string::npos) break;
        const std::string key = line.substr(at, equals - at);
        std::size_t end;
        if (line[equals + 1] == '"') {
            end = line.find('"', equals + 2);
            info[key] = line.substr(equals + 2, end - equals - 2);
            ++end;
        } else {
            end = std::min(line.find(' ', equals), line.size());
            info[key] = line.substr(equals + 1, end - equals - 1);
        }
        at = end;
    }
    return info;
}

// ASE's reading of a number on the comment line: a value without a '.' is int(float(text)).
double aseInfoNumber(const std::string& text) {
    const double value = parsed(text);
    return text.find('.') == std::string::npos ? std::trunc(value) : value;
}

// Properties=name:type:columns:... as ASE's parse_properties reads it: the
// first column of each property and its width.
std::map<std::string, std::pair<std::size_t, std::size_t>> extxyzColumns(const std::string& properties) {
    std::vector<std::string> fields;
    std::istringstream in(properties);
    for (std::string field; std::getline(in, field, ':');) fields.push_back(field);
    EXPECT_EQ(fields.size() % 3, 0u) << properties;
    std::map<std::string, std::pair<std::size_t, std::size_t>> columns;
    std::size_t next = 0;
    for (std::size_t k = 0; k + 2 < fields.size(); k += 3) {
        EXPECT_NE(std::string("RISL").find(fields[k + 1]), std::string::npos) << fields[k + 1];
        const std::size_t width = std::stoul(fields[k + 2]);
        columns[fields[k]] = {next, width};
        next += width;
    }
    return columns;
}

TEST(Trajectory, ExtendedXyzReadsAsAseReadsItAndHoldsTheEngineState) {
    const Experiment e = trajectoryExperiment("extxyz");
    const fs::path dir = freshFolder("trajectory_extxyz");
    const std::vector<std::string> written = runWithTrajectories(e, dir);
    ASSERT_EQ(written, std::vector<std::string>{"trajectories/point000_sample001.xyz"});
    std::ifstream in(dir / "point000_sample001.xyz");
    std::vector<ReadFrame> frames;
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t n = std::stoul(line);
        std::getline(in, line);
        std::map<std::string, std::string> info = extxyzInfo(line);
        EXPECT_EQ(info["pbc"], "F T F");
        // ASE's cell: the Lattice's three vectors, here the box and the slab.
        const std::vector<std::string> lattice = words(info["Lattice"]);
        ASSERT_EQ(lattice.size(), 9u) << line;
        EXPECT_EQ(aseInfoNumber(lattice[0]), e.scene.hopper.boxWidth);
        EXPECT_EQ(aseInfoNumber(lattice[4]), e.scene.hopper.boxHeight);
        EXPECT_GT(aseInfoNumber(lattice[8]), 0.0);
        // ASE reads the comment line's numbers as the writer meant them (dt is not truncated to 0).
        EXPECT_EQ(aseInfoNumber(info["dt"]), resolveTimeStep(e.sceneAt(0), e.run)) << info["dt"];
        // ASE's names where ASE has them (species, pos, momenta, masses), OVITO's for the rest.
        EXPECT_EQ(info["Properties"],
                  "species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:omega:R:3:radius:R:1:id:I:1");
        const auto columns = extxyzColumns(info["Properties"]);
        ReadFrame& f = frames.emplace_back();
        f.step = std::stoll(info["Step"]);
        f.time = aseInfoNumber(info["Time"]);
        for (std::size_t j = 0; j < n; ++j) {
            ASSERT_TRUE(std::getline(in, line));
            const std::vector<std::string> row = words(line);
            ASSERT_EQ(row.size(), 16u) << line;
            auto column = [&](const char* name, std::size_t k = 0) {
                return parsed(row[columns.at(name).first + k]);
            };
            EXPECT_EQ(row[columns.at("species").first], "X");
            EXPECT_EQ(column("pos", 2) + column("velo", 2) + column("momenta", 2), 0.0);
            EXPECT_EQ(column("omega", 0) + column("omega", 1), 0.0);
            const double m = column("masses");
            // ASE's momenta are mass x velocity; its get_velocities(), momenta / masses.
            EXPECT_EQ(column("momenta", 0), m * column("velo", 0));
            EXPECT_EQ(column("momenta", 1), m * column("velo", 1));
            EXPECT_NEAR(column("momenta", 0) / m, column("velo", 0), 1e-15 * std::abs(column("velo", 0)));
            f.x.push_back(column("pos", 0));
            f.y.push_back(column("pos", 1));
            f.vx.push_back(column("velo", 0));
            f.vy.push_back(column("velo", 1));
            f.omega.push_back(column("omega", 2));
            f.radius.push_back(column("radius"));
            f.mass.push_back(m);
            f.id.push_back(std::stoll(row[columns.at("id").first]));
        }
    }
    expectFramesAreTheEngineState(e, frames);
}

// ---- The LAMMPS text dump, read as MDAnalysis's DumpReader and OVITO read it.

// One frame: the four ITEMs in LAMMPS's order, the columns by name.
struct DumpFrame {
    long long step = 0;
    std::vector<std::string> boundary;  // BOX BOUNDS' flags
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    std::map<std::string, std::vector<double>> columns;
};

std::vector<DumpFrame> readLammpsDump(std::istream& in) {
    std::vector<DumpFrame> frames;
    std::string line;
    auto item = [&](const std::string& name) {
        EXPECT_TRUE(std::getline(in, line));
        EXPECT_EQ(line.rfind("ITEM: " + name, 0), 0u) << "expected ITEM: " << name << ", read " << line;
        return words(line.substr(6 + name.size()));
    };
    while (in.peek() != EOF) {
        DumpFrame& f = frames.emplace_back();
        item("TIMESTEP");
        std::getline(in, line);
        f.step = std::stoll(line);
        item("NUMBER OF ATOMS");
        std::getline(in, line);
        const std::size_t n = std::stoul(line);
        f.boundary = item("BOX BOUNDS");
        // Three flags: an orthogonal box (a triclinic one adds xy xz yz).
        EXPECT_EQ(f.boundary.size(), 3u);
        for (int d = 0; d < 3; ++d) {
            std::getline(in, line);
            const std::vector<std::string> bounds = words(line);
            EXPECT_EQ(bounds.size(), 2u) << line;
            f.lo[d] = parsed(bounds.at(0)), f.hi[d] = parsed(bounds.at(1));
        }
        const std::vector<std::string> names = item("ATOMS");
        for (std::size_t j = 0; j < n; ++j) {
            std::getline(in, line);
            const std::vector<std::string> row = words(line);
            EXPECT_EQ(row.size(), names.size()) << line;
            for (std::size_t c = 0; c < names.size() && c < row.size(); ++c)
                f.columns[names[c]].push_back(parsed(row[c]));
        }
    }
    return frames;
}

TEST(Trajectory, LammpsDumpReadsAsItsReadersReadItAndHoldsTheEngineState) {
    const Experiment e = trajectoryExperiment("lammps");
    const fs::path dir = freshFolder("trajectory_lammps");
    const std::vector<std::string> written = runWithTrajectories(e, dir);
    ASSERT_EQ(written, std::vector<std::string>{"trajectories/point000_sample001.lammpstrj"});
    std::ifstream in(dir / "point000_sample001.lammpstrj");
    const std::vector<DumpFrame> dump = readLammpsDump(in);
    const double dt = resolveTimeStep(e.sceneAt(0), e.run);
    std::vector<ReadFrame> frames;
    for (const DumpFrame& d : dump) {
        // x walled, y periodic, z the 2-D discs' periodic slab around z = 0.
        EXPECT_EQ(d.boundary, (std::vector<std::string>{"ff", "pp", "pp"}));
        EXPECT_EQ(d.lo[0], 0.0);
        EXPECT_EQ(d.hi[0], e.scene.hopper.boxWidth);
        EXPECT_EQ(d.lo[1], 0.0);
        EXPECT_EQ(d.hi[1], e.scene.hopper.boxHeight);
        EXPECT_GT(d.hi[2], 0.0);
        EXPECT_EQ(d.lo[2], -d.hi[2]);
        for (const char* name : {"id", "type", "x", "y", "z", "vx", "vy", "vz", "radius", "mass", "omegax", "omegay",
                                 "omegaz", "ix", "iy", "iz"})
            ASSERT_EQ(d.columns.count(name), 1u) << name;
        const std::size_t n = d.columns.at("id").size();
        ReadFrame& f = frames.emplace_back();
        f.step = d.step;
        f.time = double(d.step) * dt;
        for (std::size_t j = 0; j < n; ++j) {
            auto column = [&](const char* name) { return d.columns.at(name)[j]; };
            // Sorted by id, LAMMPS's ids from 1.
            EXPECT_EQ(column("id"), double(j + 1));
            EXPECT_EQ(column("type"), 1.0);
            EXPECT_EQ(column("z") + column("vz") + column("omegax") + column("omegay") + column("ix") + column("iz"),
                      0.0);
            f.id.push_back((long long)column("id") - 1);
            f.x.push_back(column("x"));
            f.y.push_back(column("y"));
            f.vx.push_back(column("vx"));
            f.vy.push_back(column("vy"));
            f.omega.push_back(column("omegaz"));
            f.radius.push_back(column("radius"));
            f.mass.push_back(column("mass"));
            f.imageY.push_back((long long)column("iy"));
        }
    }
    ASSERT_FALSE(frames.empty());
    expectSomeDiscsCrossedY(frames.back());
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
    // position, velocity (2 doubles each), omega, image (2 int32): 48 bytes of data per disc-frame,
    // plus chunk indexing; id, species, mass and radius are the file's, once.
    EXPECT_GE(h5md.bytesPerDiscFrame, 48.0);
    EXPECT_LT(h5md.bytesPerDiscFrame, 60.0);
    EXPECT_GT(h5md.bytesPerFile, 28.0 * 1000.0);
    EXPECT_GT(h5md.secondsPerDiscFrame, 0.0);
    EXPECT_LT(h5md.bytesPerDiscFrame, kSlowestTrajectory.bytesPerDiscFrame);
    e.outputs.trajectory->format = TrajectoryFormat::Extxyz;
    const TrajectoryCost xyz = measureTrajectoryCost(e);
    // 16 columns a disc, 9 of them numbers with 16-17 significant digits.
    EXPECT_GT(xyz.bytesPerDiscFrame, 150.0);
    EXPECT_LT(xyz.bytesPerDiscFrame, kSlowestTrajectory.bytesPerDiscFrame);
    e.outputs.trajectory->format = TrajectoryFormat::Lammps;
    const TrajectoryCost dump = measureTrajectoryCost(e);
    // 16 columns a disc, 7 of them numbers with 16-17 significant digits.
    EXPECT_GT(dump.bytesPerDiscFrame, 100.0);
    EXPECT_LT(dump.bytesPerDiscFrame, kSlowestTrajectory.bytesPerDiscFrame);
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
    testing::Outcome r = testing::runHopperlab({"run", yaml.string(), "--out", out, "--jobs", "2"});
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
    r = testing::runHopperlab({"run", yaml.string(), "--out", out, "--jobs", "2"});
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
