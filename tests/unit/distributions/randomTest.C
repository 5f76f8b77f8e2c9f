// The RNG is the standard MT19937 (so it is the same on every machine), seeded per stream.
#include "random.H"

#include <gtest/gtest.h>

#include <random>

using namespace packFoam;

// Fact: GSL's mt19937 is the reference MT19937: the C++ standard library engine with the
// same seed gives the same 32-bit outputs (uniform01 = output / 2^32).
TEST(Random, IsReferenceMersenneTwister)
{
    Random r(12345, Random::radii);
    std::mt19937 ref(std::uint32_t(r.engineSeed()));
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(r.uniform01(), double(ref()) / 4294967296.0) << i;
    // std::mt19937 (C++11 [rand.predef]): the 10000th output with the default seed.
    std::mt19937 def;
    def.discard(9999);
    EXPECT_EQ(def(), 4123659995u);
}

// Fact: streams of one seed are distinct engines; one seed reproduces its stream.
TEST(Random, StreamsAreIndependent)
{
    Random a(7, Random::radii), b(7, Random::positions), c(7, Random::radii);
    EXPECT_NE(a.engineSeed(), b.engineSeed());
    for (int i = 0; i < 10; ++i) EXPECT_EQ(a.uniform01(), c.uniform01());
}
