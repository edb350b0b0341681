#pragma once

#include <cmath>

namespace meko {

// A 2D vector or point in scene units (metres by convention).
struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    // Component-wise in-place arithmetic, and exact equality of both components.
    constexpr Vec2& operator+=(Vec2 o)
    {
        x += o.x;
        y += o.y;
        return *this;
    }
    constexpr Vec2& operator-=(Vec2 o)
    {
        x -= o.x;
        y -= o.y;
        return *this;
    }
    constexpr Vec2& operator*=(double s)
    {
        x *= s;
        y *= s;
        return *this;
    }
    friend constexpr bool operator==(Vec2, Vec2) = default;
};

// Component-wise sum, difference, negation, and scaling by a number.
constexpr Vec2 operator+(Vec2 a, Vec2 b)
{
    return {a.x + b.x, a.y + b.y};
}
constexpr Vec2 operator-(Vec2 a, Vec2 b)
{
    return {a.x - b.x, a.y - b.y};
}
constexpr Vec2 operator-(Vec2 a)
{
    return {-a.x, -a.y};
}
constexpr Vec2 operator*(Vec2 a, double s)
{
    return {a.x * s, a.y * s};
}
constexpr Vec2 operator*(double s, Vec2 a)
{
    return {a.x * s, a.y * s};
}
constexpr Vec2 operator/(Vec2 a, double s)
{
    return {a.x / s, a.y / s};
}

// Dot product.
constexpr double dot(Vec2 a, Vec2 b)
{
    return a.x * b.x + a.y * b.y;
}
// z component of the 3D cross product: positive when b is counter-clockwise from a.
constexpr double cross(Vec2 a, Vec2 b)
{
    return a.x * b.y - a.y * b.x;
}
// Euclidean length (a square root, not std::hypot: several times faster, and coordinates are far
// below the 1e154 where the squares would overflow).
inline double length(Vec2 a)
{
    return std::sqrt(a.x * a.x + a.y * a.y);
}
// Squared length.
constexpr double length_squared(Vec2 a)
{
    return dot(a, a);
}
// Counter-clockwise perpendicular.
constexpr Vec2 perp(Vec2 a)
{
    return {-a.y, a.x};
}

} // namespace meko
