// Numbers as a student reads them: a real minus sign, no "−0", no trailing zeros.
#pragma once

#include "core/record.hpp"

#include <QString>

namespace cgstep {

// At most `decimals` places, trailing zeros dropped: 0.8660, −0.5, 3.
QString formatNumber(double v, int decimals = 4);

// A decision input or a variable: numbers as above, booleans and strings as they are.
QString formatValue(const cg::Value& v, int decimals = 4);

} // namespace cgstep
