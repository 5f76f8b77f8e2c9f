// Unit words and dimension sets convert to SI by the SI prefix definitions
// (1 um = 1e-6 m, 1 uJ = 1e-6 J, 1 g = 1e-3 kg); mismatched dimensions are errors.
#include "dictionary.H"
#include "testCase.H"

using namespace packFoam;
using packFoam::test::contains;
using packFoam::test::expectIOError;

TEST(Units, UnitWordsToSI)
{
    const Dictionary d = Dictionary::parse(R"(
        a        2 [um];
        eps      [uJ] 10;
        Y        1e8 [Pa];
        E        0.1 [GPa];
        dt       5e-9 [s];
        t        20 [ms];
        rho      2.5 [g/cm^3];
        rho2     2500 [kg m^-3];
        g        (0 0 -9.81) [m/s^2];
        radii    (2 4) [um];
        angle    90 [deg];
        F        3 [nN];
    )");
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("a", dimLength), 2e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("eps", dimEnergy), 10e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("Y", dimPressure), 1e8);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("E", dimPressure), 1e8);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("dt", dimTime), 5e-9);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("t", dimTime), 0.02);
    EXPECT_NEAR(d.getDimensioned<double>("rho", dimDensity), 2500, 1e-9);
    EXPECT_NEAR(d.getDimensioned<double>("rho2", dimDensity), 2500, 1e-9);
    EXPECT_EQ(d.getDimensioned<vector>("g", dimAcceleration), vector(0, 0, -9.81));
    const auto r = d.getDimensioned<std::vector<double>>("radii", dimLength);
    EXPECT_DOUBLE_EQ(r[0], 2e-6);
    EXPECT_DOUBLE_EQ(r[1], 4e-6);
    EXPECT_NEAR(d.get<double>("angle"), 3.14159265358979 / 2, 1e-12);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("F", dimForce), 3e-9);
}

TEST(Units, OpenFOAMDimensionSets)
{
    const Dictionary d = Dictionary::parse(R"(
        Y        [1 -1 -2 0 0 0 0] 1e8;
        nu       nu [0 2 -1 0 0 0 0] 1e-6;
        five     [0 1 0 0 0] 3;
        plain    4e-6;
    )");
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("Y", dimPressure), 1e8);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("nu", Dimensions::make(0, 2, -1)), 1e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("five", dimLength), 3);
    // No annotation: the number is SI, as in OpenFOAM.
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("plain", dimLength), 4e-6);
}

TEST(Units, MismatchIsAnError)
{
    const Dictionary d = Dictionary::parse("a 1;\nradius 2 [uJ];\nY [0 1 0 0 0 0 0] 1e8;\n", "f");
    auto e = expectIOError([&] { d.getDimensioned<double>("radius", dimLength); });
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "energy")) << e.what();
    EXPECT_TRUE(contains(e.what(), "expected length")) << e.what();
    e = expectIOError([&] { d.getDimensioned<double>("Y", dimPressure); });
    EXPECT_EQ(e.line(), 3);
}

TEST(Units, UnknownUnitSuggests)
{
    const Dictionary d = Dictionary::parse("a 2 [umm];\n", "f");
    const auto e = expectIOError([&] { d.getDimensioned<double>("a", dimLength); });
    EXPECT_TRUE(contains(e.what(), "unknown unit 'umm'"));
    EXPECT_TRUE(contains(e.what(), "did you mean"));
}

TEST(Units, DimensionedValueWhereDimensionlessExpected)
{
    const Dictionary d = Dictionary::parse("p 0.5 [um];\n", "f");
    const auto e = expectIOError([&] { d.get<double>("p"); });
    EXPECT_TRUE(contains(e.what(), "expected dimensionless"));
}

TEST(Units, ParseUnitAlgebra)
{
    // Independent check: J = kg m^2 s^-2, Pa = kg m^-1 s^-2.
    EXPECT_EQ(parseUnit("J").dimensions, Dimensions::make(1, 2, -2));
    EXPECT_EQ(parseUnit("N/m^2").dimensions, dimPressure);
    EXPECT_DOUBLE_EQ(parseUnit("N/m^2").toSI, 1.0);
    EXPECT_NEAR(parseUnit("kJ/kg").toSI, 1e3, 1e-9);
    EXPECT_NEAR(parseUnit("um^3").toSI, 1e-18, 1e-30);
    EXPECT_EQ(parseUnit("um^3").dimensions, dimVolume);
}
