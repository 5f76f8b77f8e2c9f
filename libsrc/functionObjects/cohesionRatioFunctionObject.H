// The function object `cohesionRatio`: zeta = <|F_LJ|> / <m g> (the paper's Eq 14b).
// Columns and keys: functionObjects.H, doc/functionObjects.md.
#pragma once

#include "functionObject.H"
#include "observables.H"

#include <cmath>

namespace packFoam
{

class CohesionRatioFO : public FunctionObject
{
public:
    using FunctionObject::FunctionObject;
    static constexpr const char* typeName = "cohesionRatio";
    std::string type() const override { return typeName; }
    std::string description() const override
    {
        return "zeta = <|F_LJ|> / <m g> over all particles (Eq 14b), |F_LJ| of each particle's net Lennard-Jones "
               "force; zetaPairSum with the sum of its pair magnitudes";
    }
    std::vector<std::string> columns(const FunctionObjectState&) const override
    {
        return {"zeta [-]", "zetaPairSum [-]", "meanFLJ [N]", "meanWeight [N]", "bonded [-]"};
    }
    std::vector<scalar> values(const FunctionObjectState& s) override
    {
        CohesionRatio z;
        if (s.cohesion) z.compute(*s.cloud, s.gravity, *s.cohesion);
        else if (s.evaluateCohesion)
        {
            CohesionField field;
            (*s.evaluateCohesion)(*s.cloud, *s.box, s.gravity, field);
            z.compute(*s.cloud, s.gravity, field);
        }
        else
        {
            CohesionField none;
            none.force.assign(s.cloud->size(), vector::Zero());
            none.magnitude.assign(s.cloud->size(), 0);
            z.compute(*s.cloud, s.gravity, none);
        }
        return {z.zeta(), z.zetaPairSum(), z.meanForce(), z.meanWeight(), scalar(z.bondedParticles())};
    }
};

} // namespace packFoam
