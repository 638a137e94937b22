#include "core/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cg {

std::string formatNumber(double v, int decimals)
{
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "\u221e" : "\u2212\u221e";
    // A small number keeps three significant digits: 0.00625, not 0.0063.
    if (v != 0 && std::abs(v) < 1)
        decimals = std::clamp(2 - static_cast<int>(std::floor(std::log10(std::abs(v)))), decimals, 12);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    if (s[0] == '-') s.replace(0, 1, "\u2212");
    return s;
}

std::string formulaNumber(double v) { return formatNumber(v); }

std::string formulaTerm(double v)
{
    const std::string s = formatNumber(v);
    return s.rfind("\u2212", 0) == 0 ? "(" + s + ")" : s;
}

} // namespace cg
