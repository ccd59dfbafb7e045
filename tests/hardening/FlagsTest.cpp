// Every numeric flag of every command is validated as a YAML field is:
// NaN, infinities, negatives, fractions of a count and absurd magnitudes
// stop with exit 2 and one line naming the flag and the accepted range,
// before anything is read or run.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "Launch.h"

namespace hopperlab::testing {
namespace {

struct NumericFlag {
    std::string command, flag;
    bool whole;  // a count: 2.5 is refused too
};

const std::vector<NumericFlag> kFlags = {
    {"run", "--jobs", true},         {"run", "--samples", true},       {"run", "--duration", false},
    {"run", "--budget", false},      {"check", "--jobs", true},        {"check", "--samples", true},
    {"check", "--duration", false},  {"check", "--budget", false},     {"check", "--probe", true},
    {"accuracy", "--jobs", true},    {"accuracy", "--samples", true},  {"accuracy", "--duration", false},
    {"optimize", "--budget", true},  {"optimize", "--samples-per-point", true},
    {"optimize", "--duration", false}, {"optimize", "--angle", false}, {"optimize", "--jobs", true},
    {"optimize", "--max-hours", false}, {"bench", "--duration", false},
};

TEST(Flags, EveryNumericFlagRefusesNonFiniteNegativeAndAbsurdValuesOnOneLine) {
    for (const NumericFlag& f : kFlags) {
        std::vector<std::string> bad = {"nan", "NaN", "inf", "-inf", "-1", "1e999", "1e300", "x", "0x10", ""};
        if (f.whole) bad.insert(bad.end(), {"2.5", "99999999999", "0"});
        for (const std::string& value : bad) {
            std::vector<std::string> args = {f.command};
            if (f.command != "bench") args.push_back("/nonexistent/experiment.yaml");
            args.insert(args.end(), {f.flag, value});
            const Outcome o = runHopperlab(args);
            const std::string what = f.command + " " + f.flag + " '" + value + "'";
            EXPECT_EQ(o.exitCode, 2) << what << "\n" << o.err;
            EXPECT_EQ(o.err.rfind("error: " + f.flag + ": expected ", 0), 0u) << what << "\n" << o.err;
            EXPECT_TRUE(o.err.find(" in [") != std::string::npos || o.err.find(" more than ") != std::string::npos)
                << what << "\n" << o.err;
            EXPECT_NE(o.err.find("got '" + value + "'"), std::string::npos) << what << "\n" << o.err;
            EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << what << ": one line\n" << o.err;
            EXPECT_TRUE(o.out.empty()) << what;
        }
    }
}

TEST(Flags, TheRangesAreReadable) {
    EXPECT_EQ(runHopperlab({"run", "x.yaml", "--jobs", "0"}).err,
              "error: --jobs: expected a whole number of threads in [1, 65536], got '0' (hopperlab run --help)\n");
    EXPECT_EQ(runHopperlab({"run", "x.yaml", "--budget", "nan"}).err,
              "error: --budget: expected a number of hours in [1e-9, 1000000], got 'nan' (hopperlab run --help)\n");
    const Outcome bench = runHopperlab({"bench", "--duration", "nan"});
    EXPECT_EQ(bench.exitCode, 2);
    EXPECT_EQ(bench.err, "error: --duration: expected a number of simulated seconds more than 5 and at most 3600, got 'nan' "
                         "(hopperlab bench --help)\n");
    // The bound a message states is the bound applied: 5 itself is refused
    // (the warm-up is 5 s), and the message says so in those words.
    EXPECT_EQ(runHopperlab({"bench", "--duration", "5"}).err,
              "error: --duration: expected a number of simulated seconds more than 5 and at most 3600, got '5' "
              "(hopperlab bench --help)\n");
}

TEST(Flags, AnUnknownCommandOrFlagGetsTheNearestKnownOne) {
    const Outcome command = runHopperlab({"rnu", "x.yaml"});
    EXPECT_EQ(command.exitCode, 2);
    EXPECT_EQ(command.err, "error: unknown command 'rnu'; did you mean 'run'? (commands: run, check, plot, accuracy, "
                           "optimize, bench, export, movie, factorial, angles; hopperlab --help)\n");
    const Outcome flag = runHopperlab({"run", "x.yaml", "--jbos", "2"});
    EXPECT_EQ(flag.exitCode, 2);
    EXPECT_EQ(flag.err, "error: hopperlab run: unknown flag '--jbos'; did you mean '--jobs'? (hopperlab run --help)\n");
    const Outcome withValue = runHopperlab({"check", "x.yaml", "--budegt=3"});
    EXPECT_EQ(withValue.exitCode, 2);
    EXPECT_NE(withValue.err.find("unknown flag '--budegt'; did you mean '--budget'?"), std::string::npos) << withValue.err;
    const Outcome nothingNear = runHopperlab({"frobnicate"});
    EXPECT_EQ(nothingNear.exitCode, 2);
    EXPECT_EQ(nothingNear.err.find("did you mean"), std::string::npos) << nothingNear.err;
    EXPECT_NE(nothingNear.err.find("unknown command 'frobnicate'"), std::string::npos) << nothingNear.err;
    // A missing value is a one-line error too.
    const Outcome missing = runHopperlab({"run", "x.yaml", "--out"});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_EQ(missing.err.find('\n'), missing.err.size() - 1) << missing.err;
}

// --help does not hide a typo in the command: it is named, with exit 2,
// instead of the main help and exit 0.
TEST(Flags, AnUnknownCommandIsAnErrorEvenWithHelp) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"study", "--help"},
                                                 std::vector<std::string>{"--help", "study"},
                                                 std::vector<std::string>{"study", "-h"}}) {
        const Outcome o = runHopperlab(args);
        EXPECT_EQ(o.exitCode, 2) << args[0];
        EXPECT_EQ(o.err.rfind("error: unknown command 'study' (commands: run, ", 0), 0u) << o.err;
        EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << o.err;
        EXPECT_EQ(o.out, "");
    }
    const Outcome known = runHopperlab({"run", "--help"});
    EXPECT_EQ(known.exitCode, 0) << known.err;
    EXPECT_NE(known.out.find("Usage"), std::string::npos) << known.out;
}

TEST(Flags, EveryCommandThatWritesTakesDashO) {
    for (const char* command : {"run", "check", "plot", "accuracy", "optimize", "factorial", "angles", "export", "movie"}) {
        const Outcome help = runHopperlab({command, "--help"});
        EXPECT_NE(help.out.find("-o,--out "), std::string::npos) << command << "\n" << help.out;
    }
}

TEST(Flags, VersionNamesTheBuild) {
    const Outcome o = runHopperlab({"--version"});
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(o.out.rfind("hopperlab ", 0), 0u) << o.out;
    for (const char* s : {" (git ", "compiler: ", "build type: ", "flags: ", "MPI: "})
        EXPECT_NE(o.out.find(s), std::string::npos) << s << "\n" << o.out;
    EXPECT_TRUE(o.out.find(", clean)") != std::string::npos || o.out.find(", dirty)") != std::string::npos ||
                o.out.find("(git unknown)") != std::string::npos)
        << o.out;
}

}  // namespace
}  // namespace hopperlab::testing
