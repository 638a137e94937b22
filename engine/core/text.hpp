// Numbers as a student reads them, the one format of text, values panel, canvas and formulas:
// up to four decimals with trailing zeros dropped (0.866, −0.5, 3), more for a small number so
// that it keeps three significant digits (0.00625), a real minus sign, no "−0".
#pragma once

#include <string>

namespace cg {

std::string formatNumber(double v, int decimals = 4);

// A number inside a formula: as above, in parentheses when negative, so that "2 − −1" reads
// "2 − (−1)".
std::string formulaNumber(double v);
std::string formulaTerm(double v);
// Two significant digits and a power of ten, for amounts too small for formatNumber: 5.6×10⁻¹⁷.
std::string scientificNumber(double v);

} // namespace cg
