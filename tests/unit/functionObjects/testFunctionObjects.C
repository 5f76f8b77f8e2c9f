// Function objects: selected from a controlDict-style `functions` dictionary, writing
// postProcessing/<name>/<startTime>/<name>.dat with a `#` header; runTime and timeStep
// intervals; a restart opens a new start-time folder and leaves the old one; the values
// from the solver's own lists and cohesion field (run time) equal those the objects compute
// by themselves (after the fact).
#include "functionObjects.H"
#include "cohesionForces.H"
#include "interactionProperties.H"
#include "postProcessTimes.H"
#include "stateIO.H"
#include "dictionary.H"
#include "scene.H"
#include "testCase.H"

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

using namespace packFoam;
using namespace packFoam::test;
namespace fs = std::filesystem;

namespace
{

std::vector<std::string> lines(const fs::path& f)
{
    std::ifstream is(f);
    std::vector<std::string> out;
    for (std::string l; std::getline(is, l);) out.push_back(l);
    return out;
}

using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, NoRolling>;

struct Pile
{
    ParticleCloud cloud;
    Box box = test::box(40e-6, true, 60e-6);
    vector g = vector(0, 0, -9.81);
    CohesionSetup cohesion;
    std::unique_ptr<Stepper<Model>> stepper;

    Pile()
    {
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<scalar> u(0, 1);
        while (cloud.size() < 120)
        {
            const scalar R = u(rng) < 0.5 ? 2e-6 : 3e-6;
            const vector x(R + u(rng) * (40e-6 - 2 * R), R + u(rng) * (40e-6 - 2 * R), R + u(rng) * (50e-6 - 2 * R));
            bool free = true;
            for (std::size_t k = 0; k < cloud.size(); ++k)
                free = free && (x - cloud.position()[k]).norm() > 1.02 * (R + cloud.radius()[k]);
            if (free) cloud.addParticle(x, R, R < 2.5e-6 ? 1 : 0, label(cloud.size()));
        }
        cloud.speciesNames() = {"large", "small"};
        cloud.setMassFromDensity({paperMaterial().rho, paperMaterial().rho});
        CohesionCoefficients cc;
        cc.byBondNumber = true;
        cc.bondNumber = 0.5;
        cohesion.table.nTypes = 2;
        cohesion.table.pair.assign(4, cc);
        cohesion.table.wall.assign(2, cc);
        StepperSettings st;
        st.skin = 0.4e-6;
        stepper = std::make_unique<Stepper<Model>>(Model(), table<Model>({hertz(5e-9), mindlin(0.3), {}}, 2), box, g, st,
                                                   cloud, &cohesion);
        stepper->initialise(cloud, 0, 2e-9, false);
    }
    FunctionObjectState runTimeState() const
    {
        FunctionObjectState s;
        s.cloud = &cloud;
        s.box = &box;
        s.gravity = g;
        s.contactList = &stepper->list();
        s.contactStatistics = &stepper->lastStatistics();
        s.cohesion = stepper->cohesionField(cloud);
        s.speciesNames = cloud.speciesNames();
        return s;
    }
    const CohesionEvaluator evaluateCohesion = [this](const ParticleCloud& c, const Box& b, const vector& gr,
                                                      CohesionField& f) {
        evaluateCohesionField(cohesion.model, cohesion.table, c, b, gr, f);
    };
    FunctionObjectState afterTheFactState() const
    {
        FunctionObjectState s;
        s.cloud = &cloud;
        s.box = &box;
        s.gravity = g;
        s.evaluateCohesion = &evaluateCohesion;
        s.speciesNames = cloud.speciesNames();
        return s;
    }
};

const char* functionsText = R"(
functions
{
    phi      { type packingDensity; writeControl runTime; writeInterval 1 [us]; wallOffset 5 [um]; }
    z        { type coordination; writeInterval 10; }
    energy   { type energy; writeInterval 10; }
    zeta     { type cohesionRatio; writeInterval 10; }
    contacts { type contactStatistics; writeInterval 10; }
    off      { type energy; enabled no; }
}
)";

} // namespace

TEST(FunctionObjects, WriteSeriesWithHeadersAndRestartFolders)
{
    const TemporaryCase scratch("functionObjects-series");
    const fs::path caseDir = scratch.path();
    const Dictionary d = Dictionary::parse(functionsText);
    Pile pile;
    const scalar dt = 3e-7; // phi every 1 us: at the steps nearest 1, 2, 3 us
    {
        FunctionObjectList f(d.findDict("functions"));
        ASSERT_EQ(f.size(), 5u);
        f.start(caseDir, "0", 0, pile.runTimeState());
        scalar t = 0;
        for (label n = 1; n <= 40; ++n)
        {
            pile.stepper->step(pile.cloud, dt);
            t = n * dt;
            if (f.due(n, t, dt)) f.execute(t, pile.runTimeState());
        }
    }
    const auto phi = lines(caseDir / "postProcessing/phi/0/phi.dat");
    ASSERT_GE(phi.size(), 4u);
    EXPECT_EQ(phi[0].rfind("# packingDensity 'phi'", 0), 0u);
    EXPECT_NE(phi[2].find("# Time [s]\tphi [-]\tsolidVolume [m^3]"), std::string::npos);
    // rows at 0 and the steps nearest k us (t = 0.9, 2.1, 3.0, 3.9, ... us)
    EXPECT_EQ(phi.size(), 3u + 1u + 12u);
    std::istringstream row(phi[4]);
    scalar t1 = 0;
    row >> t1;
    EXPECT_NEAR(t1, 9e-7, 1e-15);
    const auto z = lines(caseDir / "postProcessing/z/0/z.dat");
    EXPECT_EQ(z.size(), 3u + 1u + 4u);
    EXPECT_NE(z[2].find("z_large-small [-]"), std::string::npos);
    EXPECT_TRUE(fs::exists(caseDir / "postProcessing/zeta/0/zeta.dat"));
    EXPECT_TRUE(fs::exists(caseDir / "postProcessing/contacts/0/contacts.dat"));
    EXPECT_FALSE(fs::exists(caseDir / "postProcessing/off"));
    // A restart at 1.2e-5 s: a new folder; the first run's file is untouched.
    {
        FunctionObjectList f(d.findDict("functions"));
        f.start(caseDir, "1.2e-05", 1.2e-5, pile.runTimeState());
    }
    EXPECT_EQ(lines(caseDir / "postProcessing/phi/0/phi.dat").size(), phi.size());
    EXPECT_EQ(lines(caseDir / "postProcessing/phi/1.2e-05/phi.dat").size(), 4u);
    fs::remove_all(caseDir);
}

TEST(FunctionObjects, RunTimeAndAfterTheFactValuesAgree)
{
    const Dictionary d = Dictionary::parse(functionsText);
    Pile pile;
    for (int n = 0; n < 300; ++n) pile.stepper->step(pile.cloud, 2e-9);
    for (const std::string name : {"phi", "z", "energy", "zeta", "contacts"})
    {
        auto a = newFunctionObject(name, d.subDict("functions").subDict(name));
        auto b = newFunctionObject(name, d.subDict("functions").subDict(name));
        const std::vector<scalar> rt = a->values(pile.runTimeState());
        const std::vector<scalar> af = b->values(pile.afterTheFactState());
        ASSERT_EQ(rt.size(), af.size()) << name;
        for (std::size_t k = 0; k < rt.size(); ++k)
        {
            if (name == "contacts" && k == 2) continue; // sliding: needs the solver's history
            EXPECT_NEAR(rt[k], af[k], 1e-12 * std::max(std::abs(rt[k]), 1e-300)) << name << " column " << k;
        }
    }
    // the pile does interact: contacts and cohesion
    auto zeta = newFunctionObject("zeta", d.subDict("functions").subDict("zeta"));
    EXPECT_GT(zeta->values(pile.runTimeState())[0], 0);
}

// The table is the one list of types: every row constructs an object that answers to its
// row's name (a row pointing at the wrong class, or a name listed twice, fails here).
TEST(FunctionObjects, EveryListedTypeConstructsAsItself)
{
    ASSERT_FALSE(functionObjectTable().empty());
    std::vector<std::string> seen;
    for (const auto& row : functionObjectTable())
    {
        const Dictionary d = Dictionary::parse(std::string("type ") + row.name + "; writeInterval 2;");
        const auto fo = newFunctionObject("probe", d);
        EXPECT_EQ(fo->type(), row.name);
        EXPECT_EQ(fo->name(), "probe");
        EXPECT_FALSE(fo->description().empty()) << row.name;
        EXPECT_EQ(std::count(seen.begin(), seen.end(), row.name), 0) << row.name << " listed twice";
        seen.push_back(row.name);
    }
    EXPECT_EQ(functionObjectTypes(), seen);
    // The types doc/functionObjects.md documents are all there.
    for (const char* t : {"packingDensity", "coordination", "energy", "cohesionRatio", "contactStatistics", "settleControl"})
        EXPECT_EQ(std::count(seen.begin(), seen.end(), t), 1) << t;
}

TEST(FunctionObjects, UnknownTypeIsAnError)
{
    const Dictionary d = Dictionary::parse("functions { x { type rdf; } }");
    EXPECT_ANY_THROW(FunctionObjectList(d.findDict("functions")));
}

// format csv (per entry, or as the `functions` default): <name>.csv with one plain header
// row and comma-separated rows holding the same numbers as the .dat; a bad format names the
// valid choices.
TEST(FunctionObjects, CsvFormatWritesTheSameRowsWithOneHeaderRow)
{
    const TemporaryCase scratch("functionObjects-csv");
    const fs::path caseDir = scratch.path();
    const Dictionary d = Dictionary::parse(R"(
functions
{
    format csv;
    zDat { type coordination; writeInterval 10; format dat; }
    zCsv { type coordination; writeInterval 10; }
}
)");
    Pile pile;
    {
        FunctionObjectList f(d.findDict("functions"));
        ASSERT_EQ(f.size(), 2u);
        EXPECT_EQ(f[0].format(), FunctionObject::Format::dat);
        EXPECT_EQ(f[1].format(), FunctionObject::Format::csv);
        f.start(caseDir, "0", 0, pile.runTimeState());
        for (label n = 1; n <= 30; ++n)
        {
            pile.stepper->step(pile.cloud, 3e-7);
            if (f.due(n, n * 3e-7, 3e-7)) f.execute(n * 3e-7, pile.runTimeState());
        }
    }
    EXPECT_FALSE(fs::exists(caseDir / "postProcessing/zCsv/0/zCsv.dat"));
    const auto dat = lines(caseDir / "postProcessing/zDat/0/zDat.dat");
    const auto csv = lines(caseDir / "postProcessing/zCsv/0/zCsv.csv");
    ASSERT_EQ(dat.size(), 3u + 4u);
    ASSERT_EQ(csv.size(), 1u + 4u);
    auto commas = [](std::string l) {
        std::replace(l.begin(), l.end(), '\t', ',');
        return l;
    };
    EXPECT_EQ(csv[0], commas(dat[2].substr(2))); // "# Time [s]\tz [-]..." without "# "
    EXPECT_EQ(csv[0].rfind("Time [s],z [-],N [-],z_large-large [-]", 0), 0u);
    for (std::size_t k = 1; k < csv.size(); ++k) EXPECT_EQ(csv[k], commas(dat[k + 2]));
    // -postProcess -func NAME: the functions-level default holds for the one selected.
    EXPECT_EQ(selectFunctionObjects(d.findDict("functions"), "zCsv")[0].format(), FunctionObject::Format::csv);
    EXPECT_EQ(selectFunctionObjects(d.findDict("functions"), "zDat")[0].format(), FunctionObject::Format::dat);
    EXPECT_EQ(selectFunctionObjects(d.findDict("functions"), "energy")[0].format(), FunctionObject::Format::csv);

    const Dictionary bad = Dictionary::parse("functions { z { type coordination; format xlsx; } }");
    try
    {
        FunctionObjectList f(bad.findDict("functions"));
        ADD_FAILURE() << "format xlsx was accepted";
    }
    catch (const std::exception& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("format"), std::string::npos) << what;
        EXPECT_NE(what.find("xlsx"), std::string::npos) << what;
        EXPECT_NE(what.find("dat"), std::string::npos) << what;
        EXPECT_NE(what.find("csv"), std::string::npos) << what;
    }
    fs::remove_all(caseDir);
}

TEST(FunctionObjects, PostProcessOverTimeDirectoriesMatchesRunTime)
{
    const TemporaryCase scratch("functionObjects-post");
    const fs::path caseDir = scratch.path();
    const Dictionary d = Dictionary::parse(functionsText);
    Pile pile;
    for (int n = 0; n < 200; ++n) pile.stepper->step(pile.cloud, 2e-9);
    writeSolverState(caseDir / "4e-07", "4e-07", pile.cloud, pile.stepper->exportHistory(pile.cloud), WriteFormat::binary);
    const Dictionary pp = Dictionary::parse("species { large { rho 795.7747154594767 [kg/m^3]; Y 1e8 [Pa]; nu 0.3; } small { $large; } }");
    const Dictionary ip = Dictionary::parse(
        "normal { type hertzViscoelastic; hertzViscoelasticCoeffs { gammaN 5e-9 [s]; } }\n"
        "tangential { type mindlinDeresiewicz; mindlinDeresiewiczCoeffs { mu 0.3; } } rolling { type none; }\n"
        "cohesion { type lennardJonesGap; lennardJonesGapCoeffs { bondNumber 0.5; } }");
    const InteractionProperties props(pp, ip, {"large", "small"}, {3e-6, 2e-6}, {3e-6, 2e-6});
    FunctionObjectList all = selectFunctionObjects(d.findDict("functions"), "");
    std::vector<scalar> density;
    for (const auto& m : props.materials()) density.push_back(m.rho);
    const CohesionEvaluator evaluate = [&](const ParticleCloud& c, const Box& b, const vector& gr, CohesionField& f) {
        evaluateCohesionField(props.cohesionModel(), props.cohesionTable(), c, b, gr, f);
    };
    EXPECT_EQ(postProcessTimes(caseDir, {{"4e-07", 4e-7}}, all, pile.box, pile.g, density, &evaluate), 1);
    for (const std::string name : {"phi", "z", "energy", "zeta", "contacts"})
    {
        const auto l = lines(caseDir / "postProcessing" / name / "4e-07" / (name + "_postProcess.dat"));
        ASSERT_EQ(l.size(), 4u) << name;
        std::istringstream row(l[3]);
        scalar t;
        row >> t;
        EXPECT_NEAR(t, 4e-7, 1e-18);
        auto fo = newFunctionObject(name, d.subDict("functions").subDict(name));
        const std::vector<scalar> rt = fo->values(pile.runTimeState());
        for (std::size_t k = 0; k < rt.size(); ++k)
        {
            std::string word;
            row >> word;
            if (name == "contacts" && k == 2) { EXPECT_EQ(word, "nan"); continue; }
            EXPECT_NEAR(std::stod(word), rt[k], 1e-9 * std::max(std::abs(rt[k]), 1e-300)) << name << " column " << k;
        }
    }
    // -func by type name, with defaults
    FunctionObjectList one = selectFunctionObjects(d.findDict("functions"), "energy");
    EXPECT_EQ(one.size(), 1u);
    EXPECT_ANY_THROW(selectFunctionObjects(d.findDict("functions"), "nonsense"));
    fs::remove_all(caseDir);
}

// settleControl: K/U_g by hand for two spheres (K = 1/2 m v^2 per particle, U_g = m g h with h
// the centre's height above the floor), the stop only after `duration` below the threshold
// at every sample, a sample above resetting the run.
TEST(FunctionObjects, SettleControlStopsAfterDurationBelowThreshold)
{
    const TemporaryCase scratch("functionObjects-settle");
    const fs::path caseDir = scratch.path();
    const Dictionary d = Dictionary::parse(
        "functions { settle { type settleControl; writeControl runTime; writeInterval 1 [us]; KUgBelow 1e-3; "
        "duration 3 [us]; } }");
    ParticleCloud cloud;
    cloud.addParticle(vector(10e-6, 10e-6, 5e-6), 2e-6, 0, 0);
    cloud.addParticle(vector(20e-6, 10e-6, 5e-6), 2e-6, 0, 1);
    cloud.setMassFromDensity({1000});
    const Box box = test::box(40e-6, true, 60e-6);
    FunctionObjectState s;
    s.cloud = &cloud;
    s.box = &box;
    s.gravity = vector(0, 0, -10);
    s.speciesNames = {"large"};
    // U_g per particle = g h = 10 * 5e-6 (per unit mass); K/U_g = v^2 / (2 g h).
    const scalar gh = 10 * 5e-6;
    auto setSpeed = [&](scalar KUg) {
        const scalar v = std::sqrt(2 * gh * KUg);
        for (auto& u : cloud.U()) u = vector(v, 0, 0);
    };
    FunctionObjectList f(d.findDict("functions"));
    setSpeed(0.5); // moving at the start
    f.start(caseDir, "0", 0, s);
    EXPECT_FALSE(f.stopRequested());
    const scalar dt = 1e-7;
    label n = 0;
    auto advanceTo = [&](scalar tEnd, scalar KUg) {
        setSpeed(KUg);
        while ((n + 1) * dt <= tEnd + 1e-15)
        {
            ++n;
            if (f.due(n, n * dt, dt)) f.execute(n * dt, s);
            if (f.stopRequested()) return;
        }
    };
    advanceTo(2e-6, 1e-4);   // below from the 1 us sample on
    advanceTo(3e-6, 2e-3);   // one sample above: the run restarts
    EXPECT_FALSE(f.stopRequested());
    advanceTo(20e-6, 1e-4);  // below from 4 us: stop at the 7 us sample
    ASSERT_TRUE(f.stopRequested());
    EXPECT_NEAR(n * dt, 7e-6, 1e-12);
    EXPECT_NE(f.stopMessage().find("since t = 4e-06"), std::string::npos) << f.stopMessage();
    const auto rows = lines(caseDir / "postProcessing/settle/0/settle.dat");
    std::istringstream last(rows.back());
    scalar t = 0, KUg = 0, since = 0, settled = 0;
    last >> t >> KUg >> since >> settled;
    EXPECT_NEAR(t, 7e-6, 1e-12);
    EXPECT_NEAR(KUg, 1e-4, 1e-10); // the hand value of v^2 / (2 g h)
    EXPECT_NEAR(since, 4e-6, 1e-12);
    EXPECT_EQ(settled, 1);
    fs::remove_all(caseDir);
}
