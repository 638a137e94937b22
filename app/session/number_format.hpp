// Numbers as a student reads them, in the engine's one format (cg::formatNumber): a real minus
// sign, no "−0", no trailing zeros, three significant digits kept for a small number.
#pragma once

#include "core/record.hpp"

#include <QString>

namespace cgstep {

// At most `decimals` places (more for a number under 1 that needs them), trailing zeros
// dropped: 0.866, −0.5, 3, 0.00625.
QString formatNumber(double v, int decimals = 4);

// A decision input or a variable: numbers as above, booleans and strings as they are.
QString formatValue(const cg::Value& v, int decimals = 4);

} // namespace cgstep
