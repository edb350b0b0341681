#pragma once

// Small geometry on outlines shared by the tracer, the SVG reader and the hull maker.

#include <array>
#include <span>

#include "meko/import/outlines.hpp"

namespace meko::import {

// Signed area (counter-clockwise positive) of a closed outline.
double signed_area(std::span<const Vec2> outline);
// Bounding box {min, max} of every point of the outlines.
std::array<Vec2, 2> bounds_of(std::span<const Outline> outlines);
// Drops consecutive points closer than `epsilon` (and a last point equal to the first).
Outline without_repeats(Outline outline, double epsilon);
// Sorts outlines by decreasing absolute area.
void sort_largest_first(std::vector<Outline>& outlines);
// Sorts outlines largest first, then moves the chosen one to the front: of those whose area is
// within equal_area_share of the largest, the topmost (highest point, y up, within `row` of the
// highest), then the leftmost (smallest x).
void sort_chosen_first(std::vector<Outline>& outlines, double row);

} // namespace meko::import
