#pragma once

// The parabola a bent hull spring is drawn as, behind shape keeping. Internal: not installed.

namespace meko {

// A hull spring drawn bent (the source paper's section 6, docs/paper.md): the parabola
// y = a (b^2 - x^2) over the spring's chord of length 2b, x in [-b, b]. `height` = a b^2 is the bend
// at the middle (the sagitta); it stays finite when the chord shrinks to zero, where `a` does not.
struct ParabolaBend {
    double a = 0.0;      // curvature coefficient (1/m); +infinity for a zero-length chord
    double height = 0.0; // a b^2, distance from the chord's middle to the curve's apex (m)
};

// The parabola over a chord of length `chord` (2b, m) whose arc length is `arc_length` (d, m), i.e.
// the root of the source paper's eq. (2) (docs/paper.md, section 6), to 1e-9 relative or better. A
// chord at least as long as the arc, or non-finite input, gives a straight spring ({0, 0}); a zero
// chord gives a spike of height d/2.
ParabolaBend parabola_for_arc_length(double chord, double arc_length);

// The relative arc-length excess d / 2b - 1 of a parabola with end slope t = 2ab (dimensionless):
// (1/t) Integral_0^t sqrt(1 + s^2) ds - 1, accurate to a few ulps relative even for tiny t.
double parabola_arc_excess(double end_slope);

// Area between the chord and the parabola, (4/3) a b^3 = (2/3) * chord * height (m^2).
constexpr double parabola_area(double chord, double height)
{
    return (2.0 / 3.0) * chord * height;
}

// The height of the parabola over `chord` (m) that encloses `area` (m^2): a = 3 area / (4 b^3),
// height = a b^2. Zero for a zero chord (such a spring cannot hold area).
constexpr double parabola_height_for_area(double chord, double area)
{
    return chord > 0.0 ? 1.5 * area / chord : 0.0;
}

} // namespace meko
