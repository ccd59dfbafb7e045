// The loader's pre-scan and cost caps: what they refuse, quickly, and the
// ordinary YAML they must let through.
#include <gtest/gtest.h>

#include <chrono>

#include "experiment/ExperimentLoader.h"
#include "LoadError.h"

namespace hopperlab {
namespace {

using testing::loadErrorOf;

TEST(LoaderLimits, OrdinaryYamlPassesThePreScan) {
    for (const char* ok : {
             "name: a[b]\n",
             "description: commas, brackets [ and { and # are text here\n",
             "description: 'it''s, [quoted] # not a comment'\nname: x\n",
             "description: \"a \\\" quote, then [\"\nname: x\n",
             "description: |\n  a block scalar, with [ and ,\n    and deeper lines, {\n\nname: x\n",
             "# a comment, with , and [\nname: x  # another, ]\n",
             "sweep:\n  - parameter: hopper.angle\n    values: [26,\n             30]\n",
             "\xEF\xBB\xBFname: caf\xC3\xA9-\xE2\x9C\x93\n",
             "name: x\r\nscene: {gravity: 9.81}\r\n",
             "---\nname: x\n...\n",
             "name: &n x\ndescription: *n\n",
         })
        EXPECT_EQ(loadErrorOf(ok).find("bad.yaml:"), std::string::npos) << ok << " -> " << loadErrorOf(ok);
}

TEST(LoaderLimits, NestingIsRefusedAtTheFirstTooDeepOpener) {
    EXPECT_EQ(loadErrorOf("name: " + std::string(64, '[') + std::string(64, ']') + "\n").find("nesting"), std::string::npos);
    EXPECT_EQ(loadErrorOf("name: " + std::string(65, '[') + std::string(65, ']') + "\n"),
              "bad.yaml:1:71: nesting deeper than 64 levels");
    std::string block;
    for (int k = 0; k < 70; ++k) block += std::string(k, ' ') + "a:\n";
    EXPECT_EQ(loadErrorOf(block), "bad.yaml:65:65: nesting deeper than 64 levels");
}

TEST(LoaderLimits, ACommaOutsideAListIsRefusedNotLoopedOn) {
    // yaml-cpp 0.7 never returns from these.
    for (const char* yaml : {",\n", "  , 1400]}\n", "\"a\",\n", "{a: 1},\n", "- &0,\n", "--- ,\n", "%: {\n,\n"})
        EXPECT_NE(loadErrorOf(yaml).find("',' outside a [...] or {...} list"), std::string::npos) << yaml;
}

TEST(LoaderLimits, ATagOrAnchorOnATopLevelNodeIsRefusedNotLoopedOn) {
    // yaml-cpp 0.7 never returns from the first five (the fuzzer found
    // "! 7]sa \t \n?  :\n "); the top level of an experiment file is a plain map.
    for (const char* yaml : {"! x\n? :\n", "&a a\n?\n", "!!str a\n?\n", "# c\n!<t> a\n?\n",
                             "name: x\n---\n! a\n?\n", "--- &a\nname: x\n", "&0,\n"})
        EXPECT_NE(loadErrorOf(yaml).find("a tag or anchor on the document's top-level node"), std::string::npos)
            << yaml << " -> " << loadErrorOf(yaml);
    // Below the top level both stay what YAML makes them.
    for (const char* yaml : {"name: !t x\n", "scene: &s {gravity: 10}\n"})
        EXPECT_EQ(loadErrorOf(yaml).find("top-level node"), std::string::npos) << yaml;
}

TEST(LoaderLimits, MalformedBytesAreRefusedWithTheirPlace) {
    EXPECT_EQ(loadErrorOf("name: x\nscene: {gravity: 1\xC0\xAF}\n"),
              "bad.yaml:2:19: byte 0xC0 is not UTF-8; experiment files must be UTF-8 text");
    EXPECT_EQ(loadErrorOf("name: \xED\xA0\x80\n"), "bad.yaml:1:7: byte 0xED is not UTF-8; experiment files must be UTF-8 text");
    EXPECT_EQ(loadErrorOf("name: x\x1B[0m\n"), "bad.yaml:1:8: control character U+001B is not allowed in an experiment file");
    EXPECT_EQ(loadErrorOf(std::string("name: x") + char(0xE2)), "bad.yaml:1:8: byte 0xE2 is not UTF-8; experiment files must be UTF-8 text");
}

TEST(LoaderLimits, ValidationOfAHugeSweepIsCappedNotRun) {
    const auto start = std::chrono::steady_clock::now();
    const std::string e = loadErrorOf("sweep: {parameter: box.width, from: 3, to: 1000, step: 0.01}\n");
    EXPECT_EQ(e, "bad.yaml:1:8: sweep: checking where the discs of every point fit would lay out 1.5349e+10 lattice "
                 "sites; at most 4e+07: sweep fewer or smaller boxes");
    // Points that differ only in what placement ignores share one capacity.
    const Experiment masses = parseExperiment("sweep: {parameter: particles.mass, from: 1, to: 100, step: 0.01}\n", "bad.yaml");
    EXPECT_EQ(masses.pointCount(), 9901);
    // A guard against minutes, not a benchmark: well under 1 s normally, a few under the sanitizers.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
}

TEST(LoaderLimits, ManyAxesAreRefusedBeforeAllAreRead) {
    std::string yaml = "sweep:\n";
    for (const char* p : {"hopper.angle", "gravity", "contact.friction", "contact.kn"})
        yaml += std::string("  - {parameter: ") + p + ", from: 1, to: 80, step: 0.001}\n";
    EXPECT_EQ(loadErrorOf(yaml), "bad.yaml:2:3: sweep: the axes nest to 6241158001 points; at most 100000 are allowed");
}

TEST(LoaderLimits, ADurationOverrideIsCheckedForItsSteps) {
    Experiment e = parseExperiment("name: x\n", "bad.yaml");
    EXPECT_THROW(applyOverrides(e, {std::nullopt, 1e300}), InputError);
}

}  // namespace
}  // namespace hopperlab
