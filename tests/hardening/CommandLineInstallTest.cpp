// The command line where users already work: an installed copy that runs
// from anywhere, the man page and bash completion generated from the
// command definitions, the experiment from standard input, and --quiet.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

// A tiny run with one snapshot and one plot, so that figures are drawn.
const char* kTinyWithFigures = R"(name: tiny-installed
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 1.5, warmup: 1, samples: 1, seed: 5, band: {snapshots: 10}}
sweep: {parameter: obstacle.diameter, values: [none, 2]}
outputs:
  snapshots: {every: 1, samples: [0], points: [0], size: [200, 400]}
  plots: [{type: flowrate_vs_parameter, x: obstacle.diameter}]
)";

const char* kTinyPlain = R"(name: tiny-piped
scene:
  particles: {count: 120}
run: {duration: 1.5, warmup: 1, samples: 1, seed: 5, band: {snapshots: 10}}
)";

std::string write(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
    return path.string();
}

// `exe args < input` through the shell, in `folder` (Launch.h always gives
// /dev/null as standard input); stdout and stderr kept apart.
Outcome runWithInput(const std::string& exe, const std::string& args, const fs::path& input, const fs::path& folder) {
    const fs::path out = folder / "stdout.txt", err = folder / "stderr.txt";
    const std::string command = "cd '" + folder.string() + "' && '" + exe + "' " + args + " < '" + input.string() +
                                "' > '" + out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(out.string()), readFile(err.string())};
}

// The names of the commands `hopperlab --help` lists.
std::vector<std::string> commandNames() {
    std::istringstream help(runHopperlab({"--help"}).out);
    std::vector<std::string> names;
    bool inList = false;
    for (std::string line; std::getline(help, line);) {
        if (line.rfind("Subcommands:", 0) == 0) inList = true;
        else if (inList && line.size() > 2 && line[0] == ' ' && line[2] != ' ')
            names.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
    return names;
}

// Every flag spelling `hopperlab COMMAND --help` lists: "-o", "--out".
std::vector<std::string> flagNames(const std::string& command) {
    std::istringstream help(runHopperlab({command, "--help"}).out);
    std::vector<std::string> names;
    for (std::string line; std::getline(help, line);) {
        const std::size_t start = line.find_first_not_of(' ');
        if (start == std::string::npos || line[start] != '-') continue;
        std::istringstream spellings(line.substr(start, line.find(' ', start) - start));
        for (std::string name; std::getline(spellings, name, ',');) names.push_back(name);
    }
    return names;
}

// How roff spells a flag: every hyphen "\-".
std::string roffSpelling(const std::string& flag) {
    std::string out;
    for (char c : flag) out += c == '-' ? std::string("\\-") : std::string(1, c);
    return out;
}

TEST(CommandLineInstall, TheManPageAndTheCompletionNameEveryCommandAndFlag) {
    const Outcome man = runHopperlab({"--man"}), completion = runHopperlab({"--bash-completion"});
    ASSERT_EQ(man.exitCode, 0) << man.err;
    ASSERT_EQ(completion.exitCode, 0) << completion.err;
    const std::vector<std::string> commands = commandNames();
    ASSERT_EQ(commands.size(), 10u) << runHopperlab({"--help"}).out;
    for (const std::string& command : commands) {
        EXPECT_NE(man.out.find(".SS " + command + "\n"), std::string::npos) << command;
        EXPECT_NE(completion.out.find("        " + command + ") flags=\""), std::string::npos) << command;
        const std::vector<std::string> flags = flagNames(command);
        EXPECT_GE(flags.size(), 2u) << command;
        for (const std::string& flag : flags) {
            EXPECT_NE(man.out.find(roffSpelling(flag)), std::string::npos) << command << " " << flag;
            EXPECT_NE(completion.out.find(" " + flag), std::string::npos) << command << " " << flag;
        }
    }
}

TEST(CommandLineInstall, TheManPageIsValidRoffAndTheCompletionValidBash) {
    ScratchFolder dir("manpage");
    const std::string page = write(dir / "hopperlab.1", runHopperlab({"--man"}).out);
    const std::string script = write(dir / "hopperlab.bash", runHopperlab({"--bash-completion"}).out);
    // groff's warnings (-ww) are what man would render badly.
    if (std::system("command -v groff >/dev/null") == 0) {
        const Outcome g = runWithInput("groff", "-man -Tutf8 -ww -z '" + page + "'", "/dev/null", dir.path());
        EXPECT_EQ(g.exitCode, 0) << g.err;
        EXPECT_EQ(g.err, "");
    }
    // Sourced, it completes a command and one of its flags.
    const std::string complete = "source '" + script + "'; COMP_WORDS=(hopperlab ru); COMP_CWORD=1; _hopperlab; "
                                 "echo \"${COMPREPLY[@]}\"; COMP_WORDS=(hopperlab run x.yaml --ou); COMP_CWORD=3; "
                                 "_hopperlab; echo \"${COMPREPLY[@]}\"";
    write(dir / "complete.sh", complete);
    const Outcome b = runWithInput("bash", "complete.sh", "/dev/null", dir.path());
    EXPECT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(b.out, "run\n--out\n") << b.err;
}

// `cmake --install` puts the program, its module, assets, man page and
// completion under the prefix; the installed program then draws figures
// from an unrelated folder, loading the module from the prefix.
TEST(CommandLineInstall, TheInstalledProgramRunsFromAnyFolder) {
    ScratchFolder prefix("prefix"), elsewhere("elsewhere");
    const std::string install = std::string("'") + HOPPERLAB_CMAKE + "' --install '" + HOPPERLAB_BUILD_DIR +
                                "' --prefix '" + prefix.path().string() + "' > '" +
                                (elsewhere.path() / "install.log").string() + "' 2>&1";
    ASSERT_EQ(std::system(install.c_str()), 0) << readFile((elsewhere.path() / "install.log").string());
    const fs::path p = prefix.path();
    for (const char* file : {"bin/hopperlab", "share/man/man1/hopperlab.1", "share/bash-completion/completions/hopperlab",
                             "share/hopperlab/assets/fonts/DejaVuSans.ttf"})
        EXPECT_TRUE(fs::is_regular_file(p / file)) << file;
    EXPECT_FALSE(fs::is_empty(p / "share/hopperlab/assets/colormaps"));
    EXPECT_EQ(readFile((p / "share/man/man1/hopperlab.1").string()), runHopperlab({"--man"}).out);

    write(elsewhere.path() / "tiny.yaml", kTinyWithFigures);
    const Outcome o = runWithInput((p / "bin/hopperlab").string(), "run tiny.yaml -o out", "/dev/null",
                                   elsewhere.path());
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_TRUE(fs::is_regular_file(elsewhere.path() / "out/flowrate_vs_obstacle_diameter.png")) << o.out;
    EXPECT_TRUE(fs::is_regular_file(elsewhere.path() / "out/snapshots/point000_sample000_t0001.000.png")) << o.out;
    // The module loaded is the installed one, found relative to the program.
    setenv("HOPPERLAB_REPORT_LIBRARIES", "1", 1);
    const Outcome again = runWithInput((p / "bin/hopperlab").string(), "run tiny.yaml -o out", "/dev/null",
                                       elsewhere.path());
    unsetenv("HOPPERLAB_REPORT_LIBRARIES");
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.err.find("loaded: " + fs::canonical(p).string() + "/lib"), std::string::npos) << again.err;
    EXPECT_EQ(again.err.find("loaded: " + std::string(HOPPERLAB_BUILD_DIR)), std::string::npos) << again.err;
}

TEST(CommandLineInstall, RunAndCheckReadTheExperimentFromStandardInput) {
    ScratchFolder dir("stdin");
    const fs::path yaml = dir.path() / "piped.yaml";
    write(yaml, kTinyPlain);
    const Outcome check = runWithInput(HOPPERLAB_EXE, "check -", yaml, dir.path());
    EXPECT_EQ(check.exitCode, 0) << check.err;
    EXPECT_NE(check.out.find("# <stdin>: valid"), std::string::npos) << check.out;
    const Outcome run = runWithInput(HOPPERLAB_EXE, "run - --quiet", yaml, dir.path());
    EXPECT_EQ(run.exitCode, 0) << run.err;
    // The default folder is out/<name>, as for a file.
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/tiny-piped/results.h5"));

    // accuracy and optimize take their experiment the same way: its errors
    // name <stdin> too.
    write(yaml, "name: broken\nrun: {duration: -1}\n");
    for (const char* command : {"check -", "run -", "run - --quiet", "accuracy -", "optimize -"}) {
        const Outcome bad = runWithInput(HOPPERLAB_EXE, command, yaml, dir.path());
        EXPECT_EQ(bad.exitCode, 2) << command;
        EXPECT_EQ(bad.err.rfind("error: <stdin>:2:", 0), 0u) << command << "\n" << bad.err;
    }
}

TEST(CommandLineInstall, AResultsFileCannotComeFromStandardInput) {
    for (const char* command : {"plot", "export", "movie"}) {
        const Outcome o = runHopperlab({command, "-"});
        EXPECT_EQ(o.exitCode, 2) << command;
        EXPECT_NE(o.err.find("it cannot be read from standard input ('-')"), std::string::npos) << command << o.err;
        EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << o.err;
    }
    const Outcome help = runHopperlab({"plot", "--help"});
    EXPECT_NE(help.out.find("HDF5 is not read from standard input"), std::string::npos) << help.out;
}

TEST(CommandLineInstall, QuietPrintsNothingOnSuccessAndEverythingOnFailure) {
    ScratchFolder dir("quiet");
    const std::string yaml = write(dir.path() / "tiny.yaml", kTinyWithFigures);
    const Outcome quiet = runHopperlab({"run", yaml, "-q", "-o", (dir.path() / "out").string()});
    EXPECT_EQ(quiet.exitCode, 0) << quiet.err;
    EXPECT_EQ(quiet.out, "");
    EXPECT_EQ(quiet.err, "");
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/results.h5"));
    // A failure says as much as without --quiet.
    const std::vector<std::string> bad = {"run", (dir.path() / "missing.yaml").string(), "-o",
                                          (dir.path() / "out").string()};
    std::vector<std::string> badQuiet = bad;
    badQuiet.push_back("--quiet");
    const Outcome loud = runHopperlab(bad), held = runHopperlab(badQuiet);
    EXPECT_EQ(held.exitCode, 2);
    EXPECT_EQ(held.err, loud.err);
    EXPECT_NE(held.err.find("missing.yaml"), std::string::npos) << held.err;
}

}  // namespace
}  // namespace hopperlab::testing
