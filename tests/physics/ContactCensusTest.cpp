#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "sim/TimeStep.h"

namespace hopperlab {
namespace {

constexpr double kR = 0.1585, kM = 7.89;

// Four discs on a floor at y = 1: A and B rest on it pressed 1 mm in and
// overlap each other by 2 mm; C and D float apart, 2 cm between their
// surfaces (within the Verlet skin, so a candidate pair, but open).
World censusWorld() {
    Boundary floor;
    floor.segments.push_back({{-1000.0, 1.0}, {1000.0, 1.0}});
    Particles p;
    const double rest = 1.0 + kR - 0.001;
    p.add(2.0, rest, kR, kM);
    p.add(2.0 + 2 * kR - 0.002, rest, kR, kM);
    p.add(5.0, 3.0, kR, kM);
    p.add(5.0 + 2 * kR + 0.02, 3.0, kR, kM);
    return World(testing::quietWorldDef(1e-5), floor, p);
}

TEST(ContactCensus, CountsClosedContactsAmongTheCandidates) {
    const World w = censusWorld();
    const ContactCensus c = w.census();
    EXPECT_EQ(c.discs, 4);
    EXPECT_EQ(c.candidatePairs, 2);  // A-B and C-D
    EXPECT_EQ(c.touchingPairs, 1);   // A-B only
    EXPECT_EQ(c.touchingWalls, 2);   // A and B on the floor
    EXPECT_DOUBLE_EQ(c.perDisc(), (2.0 * 1 + 2) / 4);
}

TEST(ContactCensus, ContactEnergySeesTheSameClosedContacts) {
    // No spring has built up before the first step: the energy is the
    // normal springs' 1/2 kn delta^2 of exactly the contacts the census counts.
    const World w = censusWorld();
    const double kn = w.def().contact.kn;
    EXPECT_NEAR(w.contactEnergy(), 0.5 * kn * (0.001 * 0.001 * 2 + 0.002 * 0.002), 1e-9);
}

}  // namespace
}  // namespace hopperlab
