// The lane rows carry every parameter of every sub-model (laneRows.H): each model
// combination of the registry is packed with a distinct value in every scalar of its
// parameter structs (filled as raw storage, not through the field lists under test), unpacked
// into a zeroed copy, and compared byte for byte. A member missing from a Coeffs::fields()
// would come back 0.
#include "laneRows.H"
#include "modelRegistry.H"

#include <gtest/gtest.h>
#include <cstring>
#include <type_traits>

using namespace packFoam;

namespace
{

// Distinct values in every scalar of c's storage: base + 1, base + 2, ...
template<class C>
void fillDistinct(C& c, scalar base)
{
    static_assert(std::is_trivially_copyable<C>::value, "parameters are plain scalars");
    if constexpr (!std::is_empty<C>::value)
    {
        constexpr std::size_t n = sizeof(C) / sizeof(scalar);
        scalar v[n];
        for (std::size_t k = 0; k < n; ++k) v[k] = base + scalar(k + 1);
        std::memcpy(static_cast<void*>(&c), v, sizeof(C));
    }
}

template<class C>
bool sameBytes(const C& a, const C& b)
{
    return std::is_empty<C>::value || std::memcmp(static_cast<const void*>(&a), static_cast<const void*>(&b), sizeof(C)) == 0;
}

template<class N, class T, class R>
void roundTrip(const std::string& who)
{
    using Coefficients = ContactCoefficients<N, T, R>;
    using Rows = LaneRows<Coefficients>;
    EXPECT_EQ(Rows::nIn, int(Rows::nGeometry + fieldCount<typename N::Coeffs>() + fieldCount<typename T::Coeffs>()
                             + fieldCount<typename R::Coeffs>()))
        << who;
    Rows rows{};
    Coefficients in[contactLanes];
    for (int l = 0; l < contactLanes; ++l)
    {
        fillDistinct(in[l].normal, 100 * l);
        fillDistinct(in[l].tangential, 100 * l + 30);
        fillDistinct(in[l].rolling, 100 * l + 60);
        rows.setCoefficients(l, in[l]);
    }
    for (int l = 0; l < contactLanes; ++l)
    {
        Coefficients out;
        std::memset(static_cast<void*>(&out), 0, sizeof out);
        rows.takeCoefficients(out, l);
        EXPECT_TRUE(sameBytes(out.normal, in[l].normal)) << who << " normal parameters, lane " << l;
        EXPECT_TRUE(sameBytes(out.tangential, in[l].tangential)) << who << " tangential parameters, lane " << l;
        EXPECT_TRUE(sameBytes(out.rolling, in[l].rolling)) << who << " rolling parameters, lane " << l;
    }
}

} // namespace

TEST(LaneRows, EveryParameterOfEveryModelCombinationRoundTrips)
{
    int combinations = 0;
    for (const auto& n : modelNames<NormalModel>())
        for (const auto& t : modelNames<TangentialModel>())
            for (const auto& r : modelNames<RollingModel>())
            {
                std::visit(
                    [&](auto normal, auto tangential, auto rolling) {
                        roundTrip<decltype(normal), decltype(tangential), decltype(rolling)>(n + "/" + t + "/" + r);
                    },
                    detail::byName<NormalModel>(n), detail::byName<TangentialModel>(t),
                    detail::byName<RollingModel>(r));
                ++combinations;
            }
    EXPECT_EQ(combinations, int(modelNames<NormalModel>().size() * modelNames<TangentialModel>().size()
                                * modelNames<RollingModel>().size()));
}
