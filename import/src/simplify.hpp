#pragma once

// Outline simplification: as few vertices as possible within a tolerance of the input.

#include "meko/import/outlines.hpp"

namespace meko::import {

// Removes vertices of a closed outline while every removed vertex stays within `tolerance` of the
// simplified outline, which keeps a subset of the input vertices and does not cross itself
// (CGAL's Polyline_simplification_2, squared distance cost). Outlines of fewer than 4 vertices are
// returned as they are.
Outline simplified(const Outline& outline, double tolerance);

} // namespace meko::import
