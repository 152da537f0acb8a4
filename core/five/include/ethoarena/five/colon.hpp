#pragma once
/// @file
/// MATLAB's range constructors, built exactly as MATLAB builds them so that grids and action lists
/// are bit-identical to the reference toolboxes (docs/five.md, "The colon operator"):
/// `first:step:last` (colon) and `linspace(first, last, n)`. Every universe, action list and
/// possible-position grid of FIVE and FRIQ is made by these two functions.

#include <cstddef>
#include <vector>

namespace ethoarena::five {

/// MATLAB's `first:step:last` for step > 0: the number of intervals n is round((last-first)/step),
/// less one if first + n*step overshoots last by more than 2 eps max(|first|, |last|); the end
/// point c = first + n*step snaps to last when within that tolerance; the first half of the values
/// is first + k*step, the second half c - k*step (mirrored from the end), and an even n puts
/// (first + c)/2 in the middle. Integer first and step use MATLAB's integer formulas for n.
/// last < first gives an empty vector (as MATLAB). Throws ethoarena::Error (kValidation) for
/// non-finite arguments, a step that is not > 0, or more than 1e8 values.
[[nodiscard]] std::vector<double> colon(double first, double step, double last);

/// MATLAB's `linspace(first, last, n)`, operation for operation as linspace.m computes it:
/// `first + (k*(last-first))/(n-1)` (the product is rounded before the division; this differs by
/// one ulp from `first + k*((last-first)/(n-1))` on about 14 % of a 1001-point [0, 1] grid), the
/// overflow branches of linspace.m, then the first value exactly `first` and the last exactly
/// `last`; n = 1 gives {last}, n = 0 an empty vector.
[[nodiscard]] std::vector<double> linspace(double first, double last, std::size_t n);

}  // namespace ethoarena::five
