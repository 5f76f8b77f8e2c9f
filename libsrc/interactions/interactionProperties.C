#include "interactionProperties.H"
#include "restitution.H"

#include <sstream>

namespace packFoam
{

namespace
{

const Dictionary& coeffsOf(const Dictionary& modelDict, const std::string& type)
{
    return modelDict.optionalSubDict(type + "Coeffs");
}

const Dictionary* pairOverride(const Dictionary* pairs, const std::string& a, const std::string& b)
{
    if (!pairs) return nullptr;
    if (const Dictionary* d = pairs->findDict(a + "-" + b)) return d;
    return pairs->findDict(b + "-" + a);
}

} // namespace

InteractionProperties::InteractionProperties(const Dictionary& pp, const Dictionary& ip,
                                             const std::vector<std::string>& names,
                                             const std::vector<scalar>& meanRadius,
                                             const std::vector<scalar>& minRadius)
: names_(names), minRadius_(minRadius)
{
    const int n = int(names.size());
    const Dictionary& speciesDict = pp.subDict("species");
    for (const auto& s : names)
    {
        if (!speciesDict.findDict(s))
            speciesDict.fail(s, "no material for species '" + s + "' in sub-dictionary species (the cloud's species are "
                                    + [&] { std::string l; for (const auto& x : names) l += " " + x; return l; }() + ")");
        materials_.push_back(Material::fromDict(speciesDict.subDict(s)));
    }

    const Dictionary& normalDict = ip.subDict("normal");
    const Dictionary& tangentialDict = ip.subDict("tangential");
    const Dictionary& rollingDict = ip.subDict("rolling");
    normal_ = selectModel<NormalModel>(normalDict);
    tangential_ = selectModel<TangentialModel>(tangentialDict);
    rolling_ = selectModel<RollingModel>(rollingDict);

    const Dictionary* wallDict = ip.findDict("walls");
    const Dictionary* pairs = ip.findDict("pairs");
    const bool haveWallMaterial = wallDict && (wallDict->found("Y") || wallDict->found("nu"));
    Material wallMaterial;
    if (haveWallMaterial)
    {
        wallMaterial.rho = 1; // walls do not move; only Y and nu enter
        wallMaterial.Y = wallDict->getDimensioned<scalar>("Y", dimPressure);
        wallMaterial.xi = wallDict->get<scalar>("nu");
        if (!(wallMaterial.Y > 0) || !std::isfinite(wallMaterial.Y))
            wallDict->fail("Y", "the walls' Young's modulus must be positive and finite");
        if (!(wallMaterial.xi > -1 && wallMaterial.xi < 0.5))
            wallDict->fail("nu", "the walls' Poisson ratio must lie in (-1, 0.5)");
    }

    // Each sub-model reads its <type>Coeffs and mixes its parameters per pair (subModel.H).
    const ContactPairs contactPairs(names, materials_, meanRadius, haveWallMaterial ? &wallMaterial : nullptr, pairs);
    normalTable_ = readModel(normal_, normalDict, contactPairs, notes_);
    tangentialTable_ = readModel(tangential_, tangentialDict, contactPairs, notes_);
    rollingTable_ = readModel(rolling_, rollingDict, contactPairs, notes_);

    // -- Cohesion (optional) --------------------------------------------------------------
    cohesion_ = NoCohesion();
    if (const Dictionary* cd = ip.findDict("cohesion"))
    {
        cohesion_ = selectModel<CohesionModel>(*cd);
        if (auto* lj = std::get_if<LennardJonesGap>(&cohesion_))
        {
            const Dictionary& cc = coeffsOf(*cd, LennardJonesGap::typeName);
            lj->readSettings(cc);
            const scalar scale = cc.getOrDefault<scalar>("epsilonScale", 1);
            if (!(scale > 0)) cc.fail("epsilonScale", "epsilonScale (the calibration factor kappa) must be > 0");
            auto strength = [&](const Dictionary& d, const CohesionCoefficients* deflt) -> CohesionCoefficients {
                CohesionCoefficients c;
                const bool e = d.found("epsilon"), b = d.found("bondNumber");
                if (e && b) d.fail("bondNumber", "give the cohesion strength as epsilon or as bondNumber, not both");
                if (!e && !b)
                {
                    if (deflt) return *deflt;
                    d.fail("epsilon", "give the cohesion strength as epsilon [J] (e.g. 10 [uJ], times epsilonScale) or as "
                                      "bondNumber (max attraction / weight of the lighter sphere)");
                }
                if (e)
                {
                    c.epsilon = scale * d.getDimensioned<scalar>("epsilon", dimEnergy);
                    if (c.epsilon < 0) d.fail("epsilon", "epsilon must be >= 0");
                }
                else
                {
                    c.byBondNumber = true;
                    c.bondNumber = d.get<scalar>("bondNumber");
                    if (c.bondNumber < 0) d.fail("bondNumber", "bondNumber must be >= 0");
                }
                return c;
            };
            const CohesionCoefficients base = strength(cc, nullptr);
            cohesionTable_.nTypes = n;
            cohesionTable_.pair.assign(std::size_t(n * n), base);
            cohesionTable_.wall.assign(std::size_t(n), base);
            for (int i = 0; i < n; ++i)
            {
                for (int j = i; j < n; ++j)
                {
                    const Dictionary* over = pairOverride(pairs, names[std::size_t(i)], names[std::size_t(j)]);
                    const CohesionCoefficients c = over ? strength(*over, &base) : base;
                    cohesionTable_.pair[std::size_t(i * n + j)] = cohesionTable_.pair[std::size_t(j * n + i)] = c;
                }
                const Dictionary* over = pairOverride(pairs, names[std::size_t(i)], "wall");
                cohesionTable_.wall[std::size_t(i)] = over ? strength(*over, &cohesionTable_.between(i, i)) : cohesionTable_.between(i, i);
            }
            // A scene pays only for what it turns on: zero strength on every pair (and on the
            // walls, where they attract) is no cohesion, with no second list and no pass. This
            // is how a sweep's eps = 0 case costs what a contact-only run costs.
            bool any = false;
            for (const auto& c : cohesionTable_.pair) any = any || c.active();
            if (lj->walls) for (const auto& c : cohesionTable_.wall) any = any || c.active();
            if (!any)
            {
                cohesion_ = NoCohesion();
                cohesionTable_ = CohesionTable();
                cohesionNote_ = "Cohesion: lennardJonesGap with zero strength on every pair: off (no cohesion list, no pass)\n";
            }
        }
    }
}

InteractionProperties InteractionProperties::read(const std::filesystem::path& caseDir,
                                                  const std::vector<std::string>& names,
                                                  const std::vector<scalar>& meanRadius,
                                                  const std::vector<scalar>& minRadius)
{
    const Dictionary pp = Dictionary::readFile(caseDir / "constant" / "particleProperties");
    const Dictionary ip = Dictionary::readFile(caseDir / "constant" / "interactionProperties");
    InteractionProperties p(pp, ip, names, meanRadius, minRadius);
    pp.warnUnread();
    ip.warnUnread();
    return p;
}

std::vector<SpeciesProperties> InteractionProperties::species() const
{
    std::vector<SpeciesProperties> s;
    for (std::size_t i = 0; i < names_.size(); ++i) s.push_back({names_[i], minRadius_[i], materials_[i]});
    return s;
}

std::string InteractionProperties::describe() const
{
    std::ostringstream os;
    os.precision(5);
    os << "Contact models: normal " << std::visit([](auto m) { return std::string(m.typeName); }, normal_)
       << ", tangential " << std::visit([](auto m) { return std::string(m.typeName); }, tangential_)
       << ", rolling " << std::visit([](auto m) { return std::string(m.typeName); }, rolling_) << "\n";
    const int n = int(names_.size());
    auto line = [&](int i, int j) {
        const std::string who = names_[std::size_t(i)] + "-" + (j < 0 ? std::string("wall") : names_[std::size_t(j)]);
        std::string parts;
        auto add = [&](const auto& model, const auto& tables) {
            std::visit(
                [&](const auto& m) {
                    using Table = TypePairTable<typename std::decay_t<decltype(m)>::Coeffs>;
                    const Table& t = std::get<Table>(tables);
                    const std::string d = m.describe(j < 0 ? t.withWall(i) : t.between(i, j));
                    if (!d.empty()) parts += (parts.empty() ? "" : ", ") + d;
                },
                model);
        };
        add(normal_, normalTable_);
        add(tangential_, tangentialTable_);
        add(rolling_, rollingTable_);
        os << "    " << who << ": " << parts << "\n";
    };
    for (int i = 0; i < n; ++i)
    {
        for (int j = i; j < n; ++j) line(i, j);
        line(i, -1);
    }
    os << cohesionNote_;
    if (hasCohesion())
    {
        os << cohesionModel().describe() << "\n";
        auto str = [](const CohesionCoefficients& c) {
            std::ostringstream o;
            o.precision(5);
            if (c.byBondNumber) o << "bondNumber " << c.bondNumber;
            else o << "epsilon " << c.epsilon << " J";
            return o.str();
        };
        for (int i = 0; i < cohesionTable_.nTypes; ++i)
        {
            for (int j = i; j < cohesionTable_.nTypes; ++j)
                os << "    " << names_[std::size_t(i)] << "-" << names_[std::size_t(j)] << ": " << str(cohesionTable_.between(i, j)) << "\n";
            if (cohesionModel().walls)
                os << "    " << names_[std::size_t(i)] << "-wall: " << str(cohesionTable_.withWall(i)) << "\n";
        }
    }
    for (const auto& n : notes_) os << "    " << n << "\n";
    return os.str();
}

} // namespace packFoam
