// Dictionaries written by hand the way OpenFOAM users write them (banner, FoamFile
// header, macros, #include, dimensioned entries, regex keys), parsed to the values
// OpenFOAM's rules give. Files live in tests/unit/dictionary/data.
#include "dictionary.H"
#include "testCase.H"

using namespace packFoam;

TEST(OpenFOAMStyle, ControlDict)
{
    const Dictionary d = Dictionary::readFile(std::string(PACKFOAM_TEST_DATA) + "/case/system/controlDict");
    EXPECT_EQ(d.get<std::string>("application"), "packFoam");
    EXPECT_EQ(d.getWord("startFrom", {"firstTime", "startTime", "latestTime"}), "latestTime");
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("endTime", dimTime), 0.02);
    EXPECT_DOUBLE_EQ(d.get<double>("writeInterval"), 1e-3);
    EXPECT_EQ(d.get<std::string>("deltaT"), "auto");
    const Dictionary& f = d.subDict("functions");
    EXPECT_EQ(f.subDict("phi").get<std::string>("type"), "packingDensity");
    EXPECT_DOUBLE_EQ(f.subDict("phi").getDimensioned<double>("wallOffset", dimLength), 5e-6);
    // `z` copies phi's settings with $phi and overrides the type.
    EXPECT_EQ(f.subDict("z").get<std::string>("type"), "coordination");
    EXPECT_DOUBLE_EQ(f.subDict("z").getDimensioned<double>("wallOffset", dimLength), 5e-6);
}

TEST(OpenFOAMStyle, InteractionPropertiesWithIncludeAndMacros)
{
    const Dictionary d =
        Dictionary::readFile(std::string(PACKFOAM_TEST_DATA) + "/case/constant/interactionProperties");
    const Dictionary& n = d.subDict("normal");
    EXPECT_EQ(n.get<std::string>("type"), "hertzViscoelastic");
    EXPECT_DOUBLE_EQ(n.subDict("hertzViscoelasticCoeffs").getDimensioned<double>("gammaN", dimTime), 5e-9);
    EXPECT_DOUBLE_EQ(d.subDict("tangential").subDict("mindlinDeresiewiczCoeffs").get<double>("mu"), 0.3);
    // From the included materials file, through $ substitution.
    EXPECT_DOUBLE_EQ(d.subDict("walls").getDimensioned<double>("Y", dimPressure), 1e8);
    EXPECT_DOUBLE_EQ(d.subDict("cohesion").subDict("lennardJonesGapCoeffs").getDimensioned<double>("epsilon", dimEnergy), 10e-6);
    EXPECT_DOUBLE_EQ(d.subDict("pairs").subDict("small-large").get<double>("mu"), 0.25);
    EXPECT_DOUBLE_EQ(d.subDict("pairs").subDict("large-wall").get<double>("mu"), 0.4); // regex key
}
