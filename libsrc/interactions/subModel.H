// What every contact sub-model (normal, tangential, rolling; folders normal/, tangential/,
// rolling/) provides, in the style of LAMMPS GRANULAR's sub-models and OpenFOAM's run-time
// selected models:
//
//   struct Coeffs { scalar ...; static constexpr auto fields(); }
//       its per-pair parameters, SI, scalars only; fields() lists every member as a
//       pointer-to-member (std::make_tuple(&Coeffs::a, &Coeffs::b)): the contact pass packs
//       exactly these into its lane rows (laneRows.H), and checkFields<Coeffs>() refuses a
//       struct with a member that is not listed.
//   static constexpr const char* typeName;            its `type` in interactionProperties
//   capability flags: normal `cohesive` (pulls with noAttraction off is not cohesion: false
//       for both normal models), tangential `needsHistory` and `makesTorque`, rolling
//       `makesTorque` and `usesInverseSpin` (ContactModel combines them);
//   void read(const Dictionary& coeffs, const ContactPairs& species, Notes& notes);
//       its <typeName>Coeffs dictionary: settings and the defaults of its parameters
//   Coeffs coefficients(const ContactPair& p, const ContactPairs& species, Notes& notes) const;
//       the parameters of one species pair or species-wall (mixed from the two materials,
//       p.override: that pair's entry of `pairs`, or nullptr)
//   std::string describe(const Coeffs&) const;        one pair's parameters for the log
//   the force (normal), the force and its history (tangential), the torque (rolling), and
//   normal: NormalLimits limits(const Coeffs&, scalar R, scalar m, scalar v) const, the
//       stable-step facts of an impact at v (timeStepAdvisor.H),
//       scalar restitution(const Coeffs&, R, m, v) const, e of an isolated head-on impact,
//       bool noAttraction (the clamp) and contactLabel (the advisor's name for its t_c);
//   rolling: scalar timeStepLimit(const Coeffs&, Rmin, Imin, Fmax) const.
#pragma once

#include "material.H"
#include "primitives.H"

#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace packFoam
{

class Dictionary;

using Notes = std::vector<std::string>; // lines for the log (how a parameter was derived)

// One species pair, or one species and the walls, for reading parameters.
struct ContactPair
{
    std::string name;                // "large-small", "large-wall"
    const Material* a = nullptr;     // species i
    const Material* b = nullptr;     // species j, or the walls' material
    scalar R = 0;                    // effective radius of the mean radii (a wall: Ri) [m]
    scalar m = 0;                    // effective mass (a wall: mi) [kg]
    bool wall = false;
    const Dictionary* override = nullptr; // its entry of `pairs`, or nullptr
};

// The species of a case (materials, mean radii, the walls' material) and the optional
// `pairs` dictionary of constant/interactionProperties: the pairs to parameterise.
class ContactPairs
{
public:
    ContactPairs(std::vector<std::string> names, std::vector<Material> materials, std::vector<scalar> meanRadius,
                 const Material* wallMaterial, const Dictionary* pairs);

    int nTypes() const { return int(names_.size()); }
    ContactPair between(int i, int j) const;
    ContactPair withWall(int i) const;
    // The reference pair of a calibration dictionary: its `pair (A B)` (B may be `wall`),
    // default the first species with itself.
    ContactPair reference(const Dictionary& calibration) const;

private:
    std::vector<std::string> names_;
    std::vector<Material> materials_;
    std::vector<scalar> meanRadius_;
    bool haveWallMaterial_ = false;
    Material wallMaterial_;
    const Dictionary* pairs_ = nullptr;
    scalar mass(int s) const;
};

// The normal model's facts for the time-step advisor, for a head-on impact at speed v.
struct NormalLimits
{
    scalar contactTime = 0; // duration of the impact (elastic, or damped where exact) [s]
    scalar damping = 0;     // explicit stability limit of the damped normal oscillator [s]
    scalar peakForce = 0;   // largest normal force of the impact [N]
};

// ---- Parameter fields ---------------------------------------------------------------------
template<class C>
constexpr std::size_t fieldCount()
{
    return std::tuple_size<decltype(C::fields())>::value;
}

// Every member of a parameter struct is a listed scalar: a member left out of fields() would
// not be packed into the lane rows and would stay 0 in the kernel.
template<class C>
constexpr bool checkFields()
{
    return std::is_empty<C>::value ? fieldCount<C>() == 0 : sizeof(C) == fieldCount<C>() * sizeof(scalar);
}

// Parameters without fields (the `none` models).
struct NoCoeffs
{
    static constexpr auto fields() { return std::tuple<>(); }
};

} // namespace packFoam
