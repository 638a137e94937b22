#include "core/text.hpp"

#include <cstdio>

namespace cg {

std::string formulaNumber(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v == 0 ? 0.0 : v);
    std::string s = buf;
    if (s[0] == '-') s.replace(0, 1, "\u2212");
    return s;
}

} // namespace cg
