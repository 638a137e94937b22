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

std::string scientificNumber(double v)
{
    if (v == 0 || !std::isfinite(v)) return formatNumber(v);
    int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
    double m = std::round(v / std::pow(10.0, e) * 10) / 10;
    if (std::abs(m) >= 10) m /= 10, ++e; // 9.96 rounds to 10: 1.0×10^(e+1)
    std::string out = formatNumber(m, 1) + "\u00d710";
    static const char* const superscript[10] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                                "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
    if (e < 0) out += "\u207b";
    for (char d : std::to_string(std::abs(e))) out += superscript[d - '0'];
    return out;
}

} // namespace cg
