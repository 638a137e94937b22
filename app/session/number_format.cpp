#include "session/number_format.hpp"

#include <cmath>

namespace cgstep {

QString formatNumber(double v, int decimals)
{
    if (std::isnan(v)) return QStringLiteral("NaN");
    if (std::isinf(v)) return v > 0 ? QStringLiteral("\u221e") : QStringLiteral("\u2212\u221e");
    QString s = QString::number(v, 'f', decimals);
    if (s.contains(u'.')) {
        while (s.endsWith(u'0')) s.chop(1);
        if (s.endsWith(u'.')) s.chop(1);
    }
    if (s == QLatin1String("-0")) s = QStringLiteral("0");
    if (s.startsWith(u'-')) s.replace(0, 1, QChar(0x2212));
    return s;
}

QString formatValue(const cg::Value& v, int decimals)
{
    if (auto d = std::get_if<double>(&v)) return formatNumber(*d, decimals);
    if (auto i = std::get_if<std::int64_t>(&v)) return formatNumber(static_cast<double>(*i), 0);
    if (auto b = std::get_if<bool>(&v)) return *b ? QStringLiteral("true") : QStringLiteral("false");
    return QString::fromStdString(std::get<std::string>(v));
}

} // namespace cgstep
