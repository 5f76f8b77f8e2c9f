// packDict round trip: query, set, add, remove through the built executable.
#include "testCase.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sys/wait.h>

using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

namespace
{
const char* controlDictText = R"(/*--------------------------------*- C++ -*----------------------------------*\
| written by hand                                                             |
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      controlDict;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

application     packFoam;
dt              1e-9;
deltaT          $dt;
endTime         0.01;   // s, a comment that stays
functions
{
    rdf
    {
        type            rdf;
        nBins           100;
    }
}

// ************************************************************************* //
)";

struct Result
{
    int status;
    std::string out;
    std::string err;
};

std::string slurp(const fs::path& p)
{
    std::ifstream is(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
}

Result packDict(const TemporaryCase& c, const std::string& args)
{
    const fs::path out = c.path() / "out.txt", err = c.path() / "err.txt";
    const std::string cmd = "cd '" + c.path().string() + "' && '" + PACKDICT_EXE + "' " + args + " > '"
        + out.string() + "' 2> '" + err.string() + "'";
    const int rc = std::system(cmd.c_str());
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(out), slurp(err)};
}
} // namespace

// Fact: -entry/-value print an entry (scoped with / or .), macros expanded; -keywords
// lists keywords.
TEST(PackDict, Queries)
{
    TemporaryCase c("packDict");
    c.writeFile("system/controlDict", controlDictText);
    EXPECT_EQ(packDict(c, "system/controlDict -entry endTime").out, "endTime 0.01;\n");
    EXPECT_EQ(packDict(c, "system/controlDict -entry endTime -value").out, "0.01\n");
    EXPECT_EQ(packDict(c, "system/controlDict -entry deltaT -value").out, "1e-9\n");
    EXPECT_EQ(packDict(c, "system/controlDict -entry functions/rdf/nBins -value").out, "100\n");
    EXPECT_EQ(packDict(c, "system/controlDict -entry functions.rdf.type -value").out, "rdf\n");
    EXPECT_EQ(packDict(c, "system/controlDict -keywords").out, "application\ndt\ndeltaT\nendTime\nfunctions\n");
    EXPECT_EQ(packDict(c, "system/controlDict -entry functions/rdf -keywords").out, "type\nnBins\n");
    const Result all = packDict(c, "system/controlDict");
    EXPECT_EQ(all.status, 0);
    EXPECT_NE(all.out.find("deltaT          1e-9;"), std::string::npos) << all.out;
}

// Fact: -set of a one-line entry changes only that value in the text (comments, $macros
// and the header stay byte for byte); a second identical -set changes nothing; -add adds
// (creating sub-dictionaries) and -remove removes, and the results read back.
TEST(PackDict, EditsRoundTrip)
{
    TemporaryCase c("packDict");
    c.writeFile("system/controlDict", controlDictText);
    ASSERT_EQ(packDict(c, "system/controlDict -entry endTime -set 0.02").status, 0);
    std::string expected = controlDictText;
    expected.replace(expected.find("0.01;"), 4, "0.02");
    const std::string once = slurp(c.path() / "system/controlDict");
    EXPECT_EQ(once, expected);
    EXPECT_EQ(packDict(c, "system/controlDict -entry endTime -value").out, "0.02\n");
    ASSERT_EQ(packDict(c, "system/controlDict -entry endTime -set 0.02").status, 0);
    EXPECT_EQ(slurp(c.path() / "system/controlDict"), once);
    ASSERT_EQ(packDict(c, "system/controlDict -entry functions/rdf/nBins -set 200").status, 0);
    EXPECT_EQ(packDict(c, "system/controlDict -entry functions/rdf/nBins -value").out, "200\n");
    EXPECT_NE(slurp(c.path() / "system/controlDict").find("deltaT          $dt;"), std::string::npos);

    const std::string header(controlDictText, std::string(controlDictText).find("application"));
    ASSERT_EQ(packDict(c, "system/controlDict -entry functions/g6/nBins -add 50").status, 0);
    EXPECT_EQ(slurp(c.path() / "system/controlDict").substr(0, header.size()), header);
    EXPECT_EQ(packDict(c, "system/controlDict -entry functions.g6.nBins -value").out, "50\n");
    ASSERT_EQ(packDict(c, "system/controlDict -entry gravity -add '(0 0 -9.81)'").status, 0);
    EXPECT_EQ(packDict(c, "system/controlDict -entry gravity -value").out, "(0 0 -9.81)\n");
    ASSERT_EQ(packDict(c, "system/controlDict -entry functions/rdf -remove").status, 0);
    EXPECT_EQ(packDict(c, "system/controlDict -entry functions -keywords").out, "g6\n");
    ASSERT_EQ(packDict(c, "system/controlDict -entry application -remove").status, 0);
    EXPECT_EQ(packDict(c, "system/controlDict -entry application").status, 1);
    EXPECT_EQ(packDict(c, "system/controlDict -entry endTime -value").out, "0.02\n");
    // No staging file is left next to it.
    for (const auto& e : fs::directory_iterator(c.path() / "system"))
        EXPECT_EQ(e.path().filename(), "controlDict");
}

// Fact: an entry that others copy through a $macro is edited in the text, so the copies
// follow it as the file says (OpenFOAM's foamDictionary does the same): dt -> deltaT $dt,
// and large/Y -> small { $large; }. The macros stay in the text; a note says they follow.
// (Before, the whole file was rewritten with the macros expanded: small kept the old Y.)
TEST(PackDict, MacroCopiesFollowTheEdit)
{
    TemporaryCase c("packDict");
    c.writeFile("system/controlDict", controlDictText);
    const Result r = packDict(c, "system/controlDict -entry dt -set 2e-9");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("through a $macro follow the edit"), std::string::npos) << r.err;
    EXPECT_EQ(packDict(c, "system/controlDict -entry deltaT -value").out, "2e-9\n");
    EXPECT_NE(slurp(c.path() / "system/controlDict").find("deltaT          $dt;"), std::string::npos);
    EXPECT_NE(slurp(c.path() / "system/controlDict").find("// s, a comment that stays"), std::string::npos);

    c.writeFile("constant/particleProperties", "species\n{\n    large\n    {\n        Y 1e6 [Pa];\n        nu 0.3;\n    }\n"
                                           "    small\n    {\n        $large;\n    }\n}\n");
    ASSERT_EQ(packDict(c, "constant/particleProperties -entry species/large/Y -set '1e8 [Pa]'").status, 0);
    EXPECT_EQ(packDict(c, "constant/particleProperties -entry species/small/Y -value").out, "1e8 [Pa]\n");
    EXPECT_NE(slurp(c.path() / "constant/particleProperties").find("$large;"), std::string::npos);
    // Editing the copy itself (small/Y does not sit on a line of its own) rewrites the file
    // expanded, and only small changes.
    ASSERT_EQ(packDict(c, "constant/particleProperties -entry species/small/Y -set '1e7 [Pa]'").status, 0);
    EXPECT_EQ(packDict(c, "constant/particleProperties -entry species/small/Y -value").out, "1e7 [Pa]\n");
    EXPECT_EQ(packDict(c, "constant/particleProperties -entry species/large/Y -value").out, "1e8 [Pa]\n");
}

// Fact: errors exit non-zero with a message and leave the file untouched.
TEST(PackDict, ErrorsExitNonZero)
{
    TemporaryCase c("packDict");
    c.writeFile("system/controlDict", controlDictText);
    const std::string before = slurp(c.path() / "system/controlDict");
    Result r = packDict(c, "system/controlDict -entry endTim -set 3");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("did you mean 'endTime'"), std::string::npos) << r.err;
    r = packDict(c, "system/controlDict -entry nothing -value");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("nothing"), std::string::npos) << r.err;
    r = packDict(c, "system/noSuchDict");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("noSuchDict"), std::string::npos) << r.err;
    r = packDict(c, "system/controlDict -entry endTime -set '(0 0'");
    EXPECT_NE(r.status, 0);
    r = packDict(c, "system/controlDict -bogus");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(slurp(c.path() / "system/controlDict"), before);
    EXPECT_EQ(packDict(c, "-help").status, 0);
}
