#include "sphereBoxVolume.H"

#include <algorithm>
#include <cmath>

namespace packFoam
{

namespace
{

inline scalar sqrtPos(scalar v) { return v > 0 ? std::sqrt(v) : 0.0; }

// The primitives below take s = sqrt(q^2 - x^2) computed without cancellation (at the
// upper limit x = xe it is exactly b or c), and use atan2 rather than asin near 1, so the
// result keeps full relative precision for thin caps and corners.

// integral of sqrt(q^2 - x^2) dx, s = sqrt(q^2 - x^2)
inline scalar circleSegmentPrimitive(scalar q2, scalar x, scalar s)
{
    return 0.5 * (x * s + q2 * std::atan2(x, s));
}

// integral of (R^2 - x^2) asin(c / sqrt(R^2 - x^2)) dx for c > 0 (by parts; see header),
// s = sqrt(R^2 - c^2 - x^2)
scalar asinTermPrimitive(scalar R, scalar c, scalar x, scalar s)
{
    if (c <= 0) return 0;
    const scalar R2 = R * R;
    const scalar q2 = R2 - c * c;
    const scalar u = std::atan2(c, s);      // asin(c / sqrt(R^2 - x^2))
    const scalar v = R2 * x - x * x * x / 3.0;
    return v * u + c / 3.0 * ((2.0 * R2 - 0.5 * q2) * std::atan2(x, s) + 0.5 * x * s)
         - 2.0 * R2 * R / 3.0 * std::atan2(c * x, R * s);
}

// Primitive in x of the area of the disc radius sqrt(R^2-x^2) cut by y > b, z > c;
// sc = sqrt(R^2 - c^2 - x^2), sb = sqrt(R^2 - b^2 - x^2).
scalar cornerPrimitive(scalar R, scalar b, scalar c, scalar x, scalar sc, scalar sb)
{
    const scalar R2 = R * R;
    return b * c * x
         - 0.5 * c * circleSegmentPrimitive(R2 - c * c, x, sc)
         - 0.5 * b * circleSegmentPrimitive(R2 - b * b, x, sb)
         + 0.25 * pi * (R2 * x - x * x * x / 3.0)
         - 0.5 * asinTermPrimitive(R, c, x, sc)
         - 0.5 * asinTermPrimitive(R, b, x, sb);
}

// G(a,b,c) for a, b, c >= 0.
scalar cornerPositive(scalar R, scalar a, scalar b, scalar c)
{
    const scalar e2 = R * R - b * b - c * c;
    if (e2 <= 0) return 0;
    const scalar xe = std::sqrt(e2);
    if (a >= xe) return 0;
    const scalar R2 = R * R;
    const scalar upper = cornerPrimitive(R, b, c, xe, b, c);
    const scalar lower = cornerPrimitive(R, b, c, a, sqrtPos(R2 - c * c - a * a),
                                         sqrtPos(R2 - b * b - a * a));
    return std::max(0.0, upper - lower);
}

// vol{ y > b, z > c } (two cuts, any signs)
scalar twoCutVolume(scalar R, scalar b, scalar c)
{
    if (b >= R || c >= R) return 0;
    if (b <= -R) return sphereCapVolume(R, c);
    if (c <= -R) return sphereCapVolume(R, b);
    if (b < 0) return sphereCapVolume(R, c) - twoCutVolume(R, -b, c);
    if (c < 0) return sphereCapVolume(R, b) - twoCutVolume(R, b, -c);
    return 2.0 * cornerPositive(R, 0.0, b, c);
}

} // namespace

scalar sphereCapVolume(scalar R, scalar c)
{
    if (c >= R) return 0;
    if (c <= -R) return sphereVolume(R);
    const scalar h = R - c;
    return pi * h * h * (3.0 * R - h) / 3.0;
}

scalar sphereCornerVolume(scalar R, scalar a, scalar b, scalar c)
{
    if (R <= 0 || a >= R || b >= R || c >= R) return 0;
    if (a <= -R) return twoCutVolume(R, b, c);
    if (b <= -R) return twoCutVolume(R, a, c);
    if (c <= -R) return twoCutVolume(R, a, b);
    if (a < 0) return twoCutVolume(R, b, c) - sphereCornerVolume(R, -a, b, c);
    if (b < 0) return twoCutVolume(R, a, c) - sphereCornerVolume(R, a, -b, c);
    if (c < 0) return twoCutVolume(R, a, b) - sphereCornerVolume(R, a, b, -c);
    return cornerPositive(R, a, b, c);
}

scalar sphereBoxVolume(const vector& centre, scalar R, const vector& lo, const vector& hi)
{
    if (R <= 0) return 0;
    scalar b[3][2];
    bool inside = true;
    for (int k = 0; k < 3; ++k)
    {
        b[k][0] = std::max(lo[k] - centre[k], -R);
        b[k][1] = std::min(hi[k] - centre[k], R);
        if (b[k][0] >= b[k][1]) return 0;
        if (b[k][0] > -R || b[k][1] < R) inside = false;
    }
    const scalar V = sphereVolume(R);
    if (inside) return V;
    scalar sum = 0;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k)
            {
                const scalar sign = ((i + j + k) % 2) ? -1.0 : 1.0;
                sum += sign * sphereCornerVolume(R, b[0][i], b[1][j], b[2][k]);
            }
    return std::clamp(sum, 0.0, V);
}

} // namespace packFoam
