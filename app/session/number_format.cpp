#include "session/number_format.hpp"

#include "core/text.hpp"

namespace cgstep {

QString formatNumber(double v, int decimals) { return QString::fromStdString(cg::formatNumber(v, decimals)); }

QString formatValue(const cg::Value& v, int decimals)
{
    if (auto d = std::get_if<double>(&v)) return formatNumber(*d, decimals);
    if (auto i = std::get_if<std::int64_t>(&v)) return formatNumber(static_cast<double>(*i), 0);
    if (auto b = std::get_if<bool>(&v)) return *b ? QStringLiteral("true") : QStringLiteral("false");
    return QString::fromStdString(std::get<std::string>(v));
}

} // namespace cgstep
