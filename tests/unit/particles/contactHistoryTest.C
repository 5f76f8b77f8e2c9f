// Contact history records (origId_i, origId_j, deltaT): exact round trip, wall convention.
#include "contactHistory.H"
#include "error.H"
#include "fileOps.H"
#include "testCase.H"

#include <gtest/gtest.h>
#include <cstring>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

// Fact: history written then read is bit-identical in ascii and binary, ids beyond 32 bits
// included (the restart must see the same springs).
TEST(ContactHistory, roundTripIsBitExact)
{
    ContactHistory h;
    h.push_back({3, 5, vector(1.0 / 3.0, -2e-10, 0.0)});
    h.push_back({(label(1) << 40) + 1, 7, vector(-0.0, 1e-300, 4.5e-9)});
    h.push_back({9, ContactHistoryRecord::wallId(4), vector(1e-12, 2e-12, 3e-12)});
    const TemporaryCase dirCase("history");
    const fs::path dir = dirCase.path();
    for (WriteFormat fmt : {WriteFormat::ascii, WriteFormat::binary})
    {
        const fs::path f = contactHistoryFile(dir / "0.1", "particles");
        writeContactHistory(f, h, fmt, "0.1/lagrangian/particles");
        const ContactHistory back = readContactHistory(f);
        ASSERT_EQ(back.size(), h.size());
        for (std::size_t i = 0; i < h.size(); ++i)
        {
            EXPECT_EQ(back[i].idI, h[i].idI);
            EXPECT_EQ(back[i].idJ, h[i].idJ);
            EXPECT_EQ(std::memcmp(back[i].deltaT.data(), h[i].deltaT.data(), 24), 0);
        }
        EXPECT_TRUE(back[2].isWall());
        EXPECT_EQ(back[2].wallIndex(), 4);
        EXPECT_FALSE(back[0].isWall());
    }
    // An empty history is a valid file.
    writeContactHistory(dir / "empty", {}, WriteFormat::binary);
    EXPECT_TRUE(readContactHistory(dir / "empty").empty());
}

// Fact: the class is not a ...Field (so per-particle field readers skip it), and a record
// count that disagrees with the records is an error naming the file.
TEST(ContactHistory, classAndCountChecked)
{
    const TemporaryCase dirCase("historyBad");
    const fs::path dir = dirCase.path();
    writeContactHistory(dir / "contactHistory", {{1, 2, vector(0, 0, 0)}}, WriteFormat::ascii);
    const FoamFileData f = readFoamFile(dir / "contactHistory");
    EXPECT_EQ(f.foamClass, "contactHistoryList");
    const std::string bad = f.text.substr(0, f.bodyStart) + "\n2\n(\n(1 2 (0 0 0))\n)\n";
    writeFileAtomic(dir / "contactHistory", bad);
    try { readContactHistory(dir / "contactHistory"); FAIL(); }
    catch (const FatalIOError& e) { EXPECT_EQ(e.file(), (dir / "contactHistory").string()); }
}
