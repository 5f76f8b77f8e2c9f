// The function object `contactStatistics`: contacts, wall contacts, the sliding fraction and the largest overlap.
// Columns and keys: functionObjects.H, doc/functionObjects.md.
#pragma once

#include "functionObject.H"
#include "observables.H"

#include <cmath>

namespace packFoam
{

class ContactStatisticsFO : public FunctionObject
{
public:
    using FunctionObject::FunctionObject;
    static constexpr const char* typeName = "contactStatistics";
    std::string type() const override { return typeName; }
    std::string description() const override
    {
        return "particle-particle and wall contacts, sliding fraction of all contacts, max deltaN / min(Ri, Rj) "
               "(the last step's; sliding needs the solver: NaN after the fact)";
    }
    std::vector<std::string> columns(const FunctionObjectState&) const override
    {
        return {"contacts [-]", "wallContacts [-]", "slidingFraction [-]", "maxOverlap/R [-]"};
    }
    std::vector<scalar> values(const FunctionObjectState& s) override
    {
        if (s.contactStatistics)
        {
            const ContactStatistics& c = *s.contactStatistics;
            const long total = c.contacts + c.wallContacts;
            return {scalar(c.contacts), scalar(c.wallContacts), total ? scalar(c.sliding) / scalar(total) : 0,
                    c.maxOverlapRatio};
        }
        ContactAnalysis a;
        if (s.contactList) a.compute(*s.cloud, *s.box, *s.contactList);
        else a.compute(*s.cloud, *s.box);
        return {scalar(a.contacts()), scalar(a.wallContacts()), std::nan(""), a.maxOverlapRatio()};
    }
};

} // namespace packFoam
