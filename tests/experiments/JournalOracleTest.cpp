#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "execution/SampleJournal.h"
#include "ScratchFolder.h"

// The journal checked against literal values, field by field, and its
// layout against the documented one (SampleJournal.h), so that a field the
// serializer forgets on both sides, or a wrong byte order, is seen: the
// older tests compare the serializer's output with itself.
namespace hopperlab {
namespace {

namespace fs = std::filesystem;

SampleResult literalSample() {
    SampleResult s;
    s.flowrate = 91.25;
    s.refills = 42;
    s.bandDensity = {5.0, 10.0, 0.0};
    s.bandVelocity = {6.5, NAN, -7.25};
    s.refillsAtSecond = {0, 3, 9, 14};
    s.wallSeconds = 1.5;
    s.steps = 1000;
    s.dt = 1.25e-5;
    s.refillsAtSnapshot = {2, 5, 11};
    return s;
}

TEST(JournalOracle, RestoredSampleHasEveryLiteralField) {
    const testing::ScratchFolder dir("journal-oracle");
    const std::string path = (dir / "j").string();
    {
        SampleJournal j(path, "experiment A", false);
        j.record(3, 7, literalSample());
        SampleResult failed;
        failed.failed = true;
        failed.failure = "energy grew 10x";
        failed.wallSeconds = 0.25;
        j.record(0, 2, failed);
    }
    // Layout: the 20-byte magic, an 8-byte hash, then [u32 point, u32 sample,
    // u64 length, payload, u64 checksum] per record.
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    ASSERT_GE(bytes.size(), 28u + 16u);
    EXPECT_EQ(bytes.substr(0, 20), "HOPPERLAB-JOURNAL 1\n");
    std::uint32_t point = 0, sample = 0;
    std::uint64_t length = 0;
    std::memcpy(&point, bytes.data() + 28, 4);
    std::memcpy(&sample, bytes.data() + 32, 4);
    std::memcpy(&length, bytes.data() + 36, 8);
    EXPECT_EQ(point, 3u);
    EXPECT_EQ(sample, 7u);
    // Payload: u8 failed, failure (u64 length + 0 bytes), flowrate, refills,
    // 3 densities, 3 velocities, 4 refill counts (each vector u64 + values),
    // wall seconds, steps, dt, 3 refill counts at the band snapshots.
    EXPECT_EQ(length, 1u + 8u + 8u + 8u + (8u + 24u) + (8u + 24u) + (8u + 32u) + 8u + 8u + 8u + (8u + 24u));
    std::uint64_t curveLength = 0;
    long long lastCount = 0;
    std::memcpy(&curveLength, bytes.data() + 44 + length - 32, 8);
    std::memcpy(&lastCount, bytes.data() + 44 + length - 8, 8);
    EXPECT_EQ(curveLength, 3u);
    EXPECT_EQ(lastCount, 11);
    double flowrate = 0.0;
    std::memcpy(&flowrate, bytes.data() + 44 + 1 + 8, 8);
    EXPECT_EQ(flowrate, 91.25);
    const std::size_t second = 44 + length + 8;  // the next record
    ASSERT_GE(bytes.size(), second + 16u);
    std::memcpy(&point, bytes.data() + second, 4);
    EXPECT_EQ(point, 0u);

    SampleJournal j(path, "experiment A", true);
    ASSERT_EQ(j.restoredCount(), 2u);
    SampleResult s;
    ASSERT_TRUE(j.restore(3, 7, s));
    EXPECT_FALSE(s.failed);
    EXPECT_EQ(s.failure, "");
    EXPECT_EQ(s.flowrate, 91.25);
    EXPECT_EQ(s.refills, 42);
    EXPECT_EQ(s.bandDensity, (std::vector<double>{5.0, 10.0, 0.0}));
    ASSERT_EQ(s.bandVelocity.size(), 3u);
    EXPECT_EQ(s.bandVelocity[0], 6.5);
    EXPECT_TRUE(std::isnan(s.bandVelocity[1]));
    EXPECT_EQ(s.bandVelocity[2], -7.25);
    EXPECT_EQ(s.refillsAtSecond, (std::vector<long long>{0, 3, 9, 14}));
    EXPECT_EQ(s.wallSeconds, 1.5);
    EXPECT_EQ(s.steps, 1000);
    EXPECT_EQ(s.dt, 1.25e-5);
    EXPECT_EQ(s.refillsAtSnapshot, (std::vector<long long>{2, 5, 11}));
    SampleResult f;
    ASSERT_TRUE(j.restore(0, 2, f));
    EXPECT_TRUE(f.failed);
    EXPECT_EQ(f.failure, "energy grew 10x");
    EXPECT_EQ(f.wallSeconds, 0.25);
    EXPECT_TRUE(f.bandDensity.empty());
    EXPECT_TRUE(f.refillsAtSecond.empty());
    EXPECT_FALSE(j.restore(7, 3, s));
}

// A record of hopperlab 0.15 (no discharge curve after dt) still restores,
// with an empty curve, so --resume keeps samples an older build finished.
TEST(JournalOracle, ARecordWithoutTheDischargeCurveRestores) {
    SampleResult s = literalSample();
    std::vector<std::uint8_t> bytes = serializeSample(s);
    bytes.resize(bytes.size() - (8 + 3 * 8));  // drop the curve: the 0.15 payload
    SampleResult back;
    ASSERT_TRUE(deserializeSample(bytes.data(), bytes.size(), back));
    EXPECT_EQ(back.flowrate, 91.25);
    EXPECT_EQ(back.dt, 1.25e-5);
    EXPECT_TRUE(back.refillsAtSnapshot.empty());
    bytes.resize(bytes.size() - 1);  // but a record cut inside dt is damaged
    EXPECT_FALSE(deserializeSample(bytes.data(), bytes.size(), back));
}

}  // namespace
}  // namespace hopperlab
