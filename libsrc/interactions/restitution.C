#include "restitution.H"
#include "error.H"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_gamma.h>

#include <cmath>
#include <string>

namespace packFoam
{

scalar hertzRateConstant(scalar E, scalar R, scalar m) { return 2.0 / 3.0 * E * std::sqrt(R) / m; }

scalar restitutionBeta(scalar gammaN, scalar E, scalar R, scalar m)
{
    return 1.5 * gammaN * std::pow(hertzRateConstant(E, R, m), 0.4);
}

scalar gammaNFromBeta(scalar beta, scalar E, scalar R, scalar m)
{
    return beta / (1.5 * std::pow(hertzRateConstant(E, R, m), 0.4));
}

namespace
{

struct Params
{
    double b;
};

int rhs(double, const double y[], double dydt[], void* p)
{
    const double b = static_cast<Params*>(p)->b;
    const double x = y[0] > 0 ? y[0] : 0.0;
    dydt[0] = y[1];
    dydt[1] = -x * std::sqrt(x) - b * std::sqrt(x) * y[1];
    return GSL_SUCCESS;
}

// Collision over when: (clamp) the total force x^(3/2) + b sqrt(x) x' <= 0 while x' < 0,
// i.e. x + b x' <= 0; (no clamp) x <= 0.
double endFunction(const double y[], double b, bool clamp)
{
    return clamp ? y[0] + b * y[1] : y[0];
}

} // namespace

scalar restitution(scalar b, bool noAttraction)
{
    if (b < 0) throw FatalError("restitution: b must be >= 0, got " + std::to_string(b));
    Params p{b};
    gsl_odeiv2_system sys{rhs, nullptr, 2, &p};
    gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4, 1e-13, 1e-13);

    double s = 0;
    double y[2] = {0.0, 1.0};
    const double h = 0.01; // output step in s; the elastic contact lasts ~2.94
    double sPrev = s, yPrev[2] = {y[0], y[1]};
    bool found = false;
    for (int k = 0; k < 200000; ++k)
    {
        sPrev = s;
        yPrev[0] = y[0];
        yPrev[1] = y[1];
        const int status = gsl_odeiv2_driver_apply(d, &s, s + h, y);
        if (status != GSL_SUCCESS)
        {
            gsl_odeiv2_driver_free(d);
            throw FatalError("restitution: GSL integration failed");
        }
        if (y[1] < 0 && endFunction(y, b, noAttraction) <= 0) { found = true; break; }
        if (y[1] >= 0 && y[0] <= 0 && k > 0) break; // overdamped: stopped inside (e = 0)
    }
    if (!found)
    {
        gsl_odeiv2_driver_free(d);
        return 0.0;
    }
    // Bisection on the end time between sPrev and s.
    double lo = sPrev, hi = s;
    double yEnd[2] = {y[0], y[1]};
    for (int it = 0; it < 60; ++it)
    {
        const double mid = 0.5 * (lo + hi);
        double t = sPrev;
        double yy[2] = {yPrev[0], yPrev[1]};
        gsl_odeiv2_driver_reset(d);
        gsl_odeiv2_driver_apply(d, &t, mid, yy);
        if (endFunction(yy, b, noAttraction) <= 0) { hi = mid; yEnd[0] = yy[0]; yEnd[1] = yy[1]; }
        else lo = mid;
    }
    gsl_odeiv2_driver_free(d);
    return -yEnd[1];
}

scalar restitutionAtSpeed(scalar gammaN, scalar E, scalar R, scalar m, scalar v, bool noAttraction)
{
    return restitution(restitutionBeta(gammaN, E, R, m) * std::pow(v, 0.2), noAttraction);
}

namespace
{
struct RootParams
{
    double e;
    bool clamp;
};
double residual(double b, void* p)
{
    const auto* r = static_cast<RootParams*>(p);
    return restitution(b, r->clamp) - r->e;
}
} // namespace

scalar gammaNForRestitution(scalar e, scalar v, scalar E, scalar R, scalar m, bool noAttraction)
{
    if (!(e > 0 && e < 1)) throw FatalError("restitution target e must lie in (0, 1), got " + std::to_string(e));
    if (!(v > 0)) throw FatalError("restitution reference speed must be positive");
    RootParams rp{e, noAttraction};
    gsl_function F{residual, &rp};
    // e(b) falls from 1 at b = 0; bracket the root.
    double lo = 0, hi = 0.1;
    while (restitution(hi, noAttraction) > e && hi < 1e3) hi *= 2;
    gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &F, lo, hi);
    double b = 0.5 * (lo + hi);
    for (int it = 0; it < 200; ++it)
    {
        gsl_root_fsolver_iterate(s);
        b = gsl_root_fsolver_root(s);
        lo = gsl_root_fsolver_x_lower(s);
        hi = gsl_root_fsolver_x_upper(s);
        if (gsl_root_test_interval(lo, hi, 0, 1e-12) == GSL_SUCCESS) break;
    }
    gsl_root_fsolver_free(s);
    const double beta = b / std::pow(v, 0.2);
    return gammaNFromBeta(beta, E, R, m);
}

scalar restitutionC1()
{
    return std::sqrt(pi) * gsl_sf_gamma(0.6) / (std::pow(2.0, 0.2) * std::pow(5.0, 0.4) * gsl_sf_gamma(2.1));
}

scalar restitutionC2() { const double c = restitutionC1(); return 0.6 * c * c; }

} // namespace packFoam
