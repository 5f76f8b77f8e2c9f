#include "gravity.H"
#include "dictionary.H"
#include "dimensions.H"

namespace packFoam
{

vector readGravity(const std::filesystem::path& caseDir)
{
    const Dictionary d = Dictionary::readFile(caseDir / "constant" / "g");
    if (d.found("dimensions"))
    {
        const Entry& e = d.lookupEntry("dimensions");
        if (e.tokens.size() != 1 || e.tokens[0].type != Token::Type::dimensions)
            d.fail("dimensions", "expected a dimension set [0 1 -2 0 0 0 0]");
        Unit u;
        try { u = parseUnit(e.tokens[0].text); }
        catch (const std::invalid_argument& ex) { d.fail("dimensions", ex.what()); }
        if (u.dimensions != dimAcceleration)
            d.fail("dimensions", "gravity must have dimensions of acceleration [0 1 -2 0 0 0 0]");
    }
    const vector g = d.getDimensioned<vector>("value", dimAcceleration);
    d.warnUnread();
    return g;
}

} // namespace packFoam
