// Writing: the layout OpenFOAM writes (keyword padded to column 16, 4-space indent,
// braces on their own lines) and a byte-stable round trip: write(read(write(d))) == write(d).
#include "dictionary.H"
#include "testCase.H"
#include "fileOps.H"

#include <filesystem>

using namespace packFoam;

TEST(DictionaryWrite, OpenFOAMLayout)
{
    Dictionary d;
    d.set("endTime", 0.02);
    d.set("writeFormat", "ascii");
    d.subDictOrAdd("sub").set("n", label(3));
    EXPECT_EQ(d.str(), "endTime         0.02;\n"
                       "writeFormat     ascii;\n"
                       "sub\n{\n    n               3;\n}\n\n");
}

TEST(DictionaryWrite, RoundTripIsByteStable)
{
    const std::string source = R"(
        a        1;
        b        -2.5e-06;       // comment dropped
        s        "two words";
        v        (1 2 3);
        l        3(1 2 3);
        u        5{0};
        nested   ((1 2) (3 4));
        dims     [0 1 0 0 0 0 0] 2e-6;
        units    2 [um];
        "(a|b)Coeffs" { x 1; }
        sub { inner { deep yes; } w word; }
        emptyEntry;
    )";
    const Dictionary d1 = Dictionary::parse(source);
    const std::string w1 = d1.str();
    const Dictionary d2 = Dictionary::parse(w1);
    const std::string w2 = d2.str();
    EXPECT_EQ(w1, w2);
    // And the values survive.
    EXPECT_EQ(d2.get<std::vector<label>>("u"), std::vector<label>(5, 0));
    EXPECT_DOUBLE_EQ(d2.getDimensioned<double>("units", dimLength), 2e-6);
    EXPECT_EQ(d2.subDict("aCoeffs").get<label>("x"), 1);
    EXPECT_TRUE(d2.subDict("sub").subDict("inner").get<bool>("deep"));
}

TEST(DictionaryWrite, FileRoundTripWithHeaderIsByteStable)
{
    const packFoam::test::TemporaryCase c("dictWrite");
    const std::filesystem::path dir = c.path();
    c.mkdir("system");
    Dictionary d;
    d.set("application", "packFoam");
    d.set("deltaT", "auto");
    d.set("endTime", 1e-9);
    d.set("g", vector(0, 0, -9.81));
    d.set("radii", std::vector<double>{2e-6, 4e-6});
    const auto f1 = dir / "system" / "controlDict";
    d.writeFile(f1);
    const std::string t1 = readFile(f1);
    const Dictionary back = Dictionary::readFile(f1);
    EXPECT_EQ(back.subDict("FoamFile").get<std::string>("object"), "controlDict");
    EXPECT_EQ(back.subDict("FoamFile").get<std::string>("location"), "system");
    EXPECT_DOUBLE_EQ(back.get<double>("endTime"), 1e-9);
    back.writeFile(f1);
    EXPECT_EQ(readFile(f1), t1);
    // No staging file is left behind by the atomic write.
    int n = 0;
    for (auto& p : std::filesystem::directory_iterator(dir / "system")) { (void)p; ++n; }
    EXPECT_EQ(n, 1);
}

TEST(DictionaryWrite, DoublesRoundTripToFullPrecision)
{
    Dictionary d;
    const double x = 0.1 + 0.2; // not representable in short decimal
    d.setTokens("x", toTokens(x, 17));
    EXPECT_EQ(Dictionary::parse(d.str()).get<double>("x"), x);
}
