// Numbers written into formulas the engine records ("x = 2 + (8 − 2)·…"): four significant
// digits, a real minus sign, no "−0". Symbols only; words belong to the lessons.
#pragma once

#include <string>

namespace cg {

std::string formulaNumber(double v);

} // namespace cg
