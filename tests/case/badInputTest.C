// Bad input in constant/: packFoam stops before writing anything, with a
// message a user can act on (FatalIOError: file, line, keyword).
#include "tutorialCase.H"

#include <gtest/gtest.h>

using namespace packFoam;
using namespace packFoam::casetest;

namespace
{

// 1-based line of the first occurrence of `what` in `text`.
int lineOf(const std::string& text, const std::string& what)
{
    const auto at = text.find(what);
    if (at == std::string::npos) return -1;
    return 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
}

void makeCase(const TutorialCase& c)
{
    PileSpec spec;
    spec.nz = 2;
    const vector hi = writePile(c.path(), spec);
    c.writeFile("constant/geometry", geometryText(hi));
    c.set("system/controlDict", "endTime", "1e-6");
    c.set("system/controlDict", "reportInterval", "100000; nThreads 1");
}

} // namespace

// Fact: an unknown tangential type is refused: exit non-zero, the message lists the valid
// types (mindlinDeresiewicz, none), names constant/interactionProperties and the line of
// the `type` entry; the case's files are as before.
TEST(BadInput, unknownTangentialTypeListsTheValidTypes)
{
    TutorialCase c("badTangential");
    makeCase(c);
    c.replace("constant/interactionProperties", "type[ \\t]+mindlinDeresiewicz;", "type        coulombSpring;");
    const int line = lineOf(c.read("constant/interactionProperties"), "coulombSpring");
    ASSERT_GT(line, 0);

    const auto before = c.tree();
    const RunResult r = c.run(PACKFOAM_EXE);
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("coulombSpring"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("mindlinDeresiewicz"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("none"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("constant/interactionProperties"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("line " + std::to_string(line)), std::string::npos)
        << "expected line " << line << "\n" << r.output;
    EXPECT_EQ(c.tree(), before);
}

// Fact: a species of the cloud without a material in constant/particleProperties is refused:
// exit non-zero, the message names the species and the file; the case's files are as before.
TEST(BadInput, speciesWithoutMaterialNamesTheSpecies)
{
    TutorialCase c("badSpecies");
    makeCase(c);
    c.replace("constant/particleProperties", "small\\s*\\{\\s*\\$large;\\s*\\}", "");
    ASSERT_EQ(c.read("constant/particleProperties").find("small"), std::string::npos);

    const auto before = c.tree();
    const RunResult r = c.run(PACKFOAM_EXE);
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("'small'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("constant/particleProperties"), std::string::npos) << r.output;
    EXPECT_EQ(c.tree(), before);
}
