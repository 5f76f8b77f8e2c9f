// The case tests' fixtures: TutorialCase, a TemporaryCase (tests/common/testCase.H) made
// from the files of the binarySettling tutorial (constant/, system/) whose values the tests
// edit and on which they run the built executables; and a dense time-0 pile written directly
// (many contacts within a few steps, so a short run exercises contact history,
// neighbour-list rebuilds and re-sorting), with its brute-force overlap count.
#pragma once

#include "fileOps.H"
#include "lagrangianIO.H"
#include "particleCloud.H"
#include "testCase.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>

namespace packFoam
{
namespace casetest
{

namespace fs = std::filesystem;

using test::num;
using test::numberAfter;
using test::RunResult;
using test::TemporaryCase;

inline fs::path tutorialDir()
{
    return fs::path(PACKFOAM_SOURCE_DIR) / "tutorials" / "packFoam" / "binarySettling";
}

// A temporary case holding the tutorial's constant/ and system/ (no time directories).
class TutorialCase : public TemporaryCase
{
public:
    explicit TutorialCase(const std::string& tag) : TemporaryCase(tag)
    {
        for (const char* sub : {"constant", "system"})
            fs::copy(tutorialDir() / sub, path() / sub, fs::copy_options::recursive);
    }
};

// -- Deterministic numbers (portable: no std:: distributions) -----------------------------
class SplitMix
{
public:
    explicit SplitMix(std::uint64_t seed) : s_(seed) {}
    std::uint64_t next()
    {
        std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }

private:
    std::uint64_t s_;
};

// A dense binary pile on the floor of a walled box: a simple cubic lattice of small spheres
// (radius rs) nearly touching (surface gaps `gap`, jittered by less than half of it), with
// some blocks of B x B x B lattice sites replaced by one large sphere of radius B rs (size
// ratio 1/B); random velocities (components up to `speed`) and spins (up to `speed / R`), so
// contacts open within a few steps everywhere. No overlap at t = 0 (no stored elastic
// energy). Species: 0 large, 1 small (the tutorial's names). Returns the box's upper corner
// (the lattice, a gap at the sides, as much room again above the pile).
struct PileSpec
{
    int nx = 10, ny = 10, nz = 4; // lattice sites (multiples of largeBlock)
    int largeBlock = 2;           // B: large radius B rs
    double rs = 2e-6;
    double gap = 4e-9;
    double speed = 5e-3;
    std::uint64_t seed = 12345;
};

inline vector writePile(const fs::path& caseDir, const PileSpec& s, WriteFormat format = WriteFormat::binary)
{
    SplitMix rng(s.seed);
    const int B = s.largeBlock;
    const double a = 2 * s.rs + s.gap;     // lattice spacing
    const double j = 0.4 * s.gap;          // jitter per coordinate (< gap / 2)
    auto site = [&](double i, double k, double l) {
        return vector(s.rs + s.gap + i * a, s.rs + s.gap + k * a, s.rs + s.gap + l * a);
    };
    ParticleCloud c;
    c.speciesNames() = {"large", "small"};
    label id = 0;
    auto add = [&](const vector& p, double r, int type) {
        const vector jit(rng.uniform(-j, j), rng.uniform(-j, j), rng.uniform(-j, j));
        const vector U(rng.uniform(-s.speed, s.speed), rng.uniform(-s.speed, s.speed), rng.uniform(-s.speed, s.speed));
        const double w = s.speed / r;
        const vector omega(rng.uniform(-w, w), rng.uniform(-w, w), rng.uniform(-w, w));
        c.addParticle(p + jit, r, type, id++, U, omega);
    };
    const double centre = 0.5 * (B - 1);
    for (int bk = 0; bk < s.nz / B; ++bk)
        for (int bj = 0; bj < s.ny / B; ++bj)
            for (int bi = 0; bi < s.nx / B; ++bi)
            {
                if ((bi + 2 * bj + 3 * bk) % 4 == 0)
                {
                    add(site(B * bi + centre, B * bj + centre, B * bk + centre), B * s.rs, 0);
                    continue;
                }
                for (int l = 0; l < B; ++l)
                    for (int k = 0; k < B; ++k)
                        for (int i = 0; i < B; ++i) add(site(B * bi + i, B * bj + k, B * bk + l), s.rs, 1);
            }
    LagrangianWriteOptions o;
    o.format = format;
    o.precision = 17;
    writeLagrangianCloud(caseDir / "0", c, o);
    return vector(s.nx * a + s.gap, s.ny * a + s.gap, 2 * s.nz * a);
}

// The geometry file for a walled box [0, hi].
inline std::string geometryText(const vector& hi)
{
    std::ostringstream os;
    os.precision(17);
    os << "FoamFile { version 2.0; format ascii; class dictionary; object geometry; }\n"
       << "type box;\nname box;\nmin (0 0 0);\nmax (" << hi.x() << ' ' << hi.y() << ' ' << hi.z() << ");\n";
    return os.str();
}

// The contact pairs of a cloud by brute force: overlap deltaN = Ri + Rj - |ri - rj| > 0.
struct Overlaps
{
    long contacts = 0;
    long contactsLargeSmall = 0;
    long wallContacts = 0;
    double maxPairRatio = 0; // deltaN / min(Ri, Rj)
    double maxWallRatio = 0; // deltaN / Ri against the six walls of [lo, hi]
};

inline Overlaps bruteForceOverlaps(const ParticleCloud& c, const vector& lo, const vector& hi)
{
    Overlaps o;
    const auto& p = c.position();
    const auto& r = c.radius();
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        for (std::size_t k = i + 1; k < c.size(); ++k)
        {
            const double d = r[i] + r[k] - (p[i] - p[k]).norm();
            if (d > 0)
            {
                ++o.contacts;
                if (c.typeId()[i] != c.typeId()[k]) ++o.contactsLargeSmall;
                o.maxPairRatio = std::max(o.maxPairRatio, d / std::min(r[i], r[k]));
            }
        }
        for (int a = 0; a < 3; ++a)
        {
            for (double d : {r[i] - (p[i][a] - lo[a]), r[i] - (hi[a] - p[i][a])})
            {
                if (d > 0)
                {
                    ++o.wallContacts;
                    o.maxWallRatio = std::max(o.maxWallRatio, d / r[i]);
                }
            }
        }
    }
    return o;
}

// Every position, velocity and spin finite.
inline bool allFinite(const ParticleCloud& c, std::string& why)
{
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        if (!c.position()[i].allFinite() || !c.U()[i].allFinite() || !c.omega()[i].allFinite())
        {
            why = "particle origId " + std::to_string(c.origId()[i]) + " is not finite";
            return false;
        }
    }
    return true;
}

} // namespace casetest
} // namespace packFoam
