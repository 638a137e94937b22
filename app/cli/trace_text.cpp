#include "cli/trace_text.hpp"

#include "session/number_format.hpp"

#include <QStringList>

namespace cgstep {

namespace {

QString matrixText(const cg::MatrixRecord& m)
{
    QStringList cells;
    int width = 1;
    for (double v : m.values) width = std::max<int>(width, static_cast<int>(formatNumber(v).size()));
    QString out = QStringLiteral("  matrix %1").arg(QString::fromStdString(m.name));
    if (m.isProduct()) {
        QStringList f;
        for (const auto& n : m.factors) f << QString::fromStdString(n);
        out += QStringLiteral(" = ") + f.join(QStringLiteral(" \u00b7 "));
    }
    out += u'\n';
    for (int r = 0; r < m.rows; ++r) {
        out += QStringLiteral("    [");
        for (int c = 0; c < m.cols; ++c) out += u' ' + formatNumber(m.at(r, c)).rightJustified(width);
        out += QStringLiteral(" ]");
        if (!m.symbolic.empty()) {
            out += QStringLiteral("   [");
            for (int c = 0; c < m.cols; ++c)
                out += u' ' + QString::fromStdString(m.symbolic[static_cast<std::size_t>(r * m.cols + c)]);
            out += QStringLiteral(" ]");
        }
        out += u'\n';
    }
    return out;
}

QString pointsText(const cg::PointsRecord& p)
{
    QStringList pts;
    for (const auto& q : p.points) {
        if (!q) {
            pts << QStringLiteral("(none)");
            continue;
        }
        QString s = u'(' + formatNumber(q->x) + QStringLiteral(", ") + formatNumber(q->y);
        if (p.dim == 3) s += QStringLiteral(", ") + formatNumber(q->z);
        pts << s + u')';
    }
    return QStringLiteral("  points %1: %2\n").arg(QString::fromStdString(p.name), pts.join(u' '));
}

} // namespace

QString traceToText(const QString& lessonId, const cg::Params& params, const std::vector<cg::Step>& steps, int onlyStep)
{
    QStringList ps;
    for (const auto& [name, value] : params) ps << QString::fromStdString(name) + u'=' + formatNumber(value, 6);
    QString out = QStringLiteral("%1  %2\n").arg(lessonId, ps.join(u' '));
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (onlyStep >= 0 && static_cast<std::size_t>(onlyStep) != i) continue;
        const cg::Step& s = steps[i];
        out += QStringLiteral("\nstep %1/%2  %3\n").arg(i + 1).arg(steps.size()).arg(QString::fromStdString(s.id));
        for (const cg::Record& r : s.records) {
            std::visit(
                [&](const auto& rec) {
                    using T = std::decay_t<decltype(rec)>;
                    if constexpr (std::is_same_v<T, cg::MatrixRecord>) {
                        out += matrixText(rec);
                    } else if constexpr (std::is_same_v<T, cg::PointsRecord>) {
                        out += pointsText(rec);
                    } else if constexpr (std::is_same_v<T, cg::ScalarRecord>) {
                        out += QStringLiteral("  %1 = %2   %3\n")
                                   .arg(QString::fromStdString(rec.name), formatNumber(rec.value, 6) + QString::fromStdString(rec.unit),
                                        QString::fromStdString(rec.formula));
                    } else if constexpr (std::is_same_v<T, cg::SegmentRecord>) {
                        QStringList parts;
                        for (const auto& [a, b] : rec.parts())
                            parts << QStringLiteral("(%1, %2) \u2013 (%3, %4)")
                                         .arg(formatNumber(a.x), formatNumber(a.y), formatNumber(b.x), formatNumber(b.y));
                        QStringList in;
                        for (const auto& [k, v] : rec.inputs) in << QString::fromStdString(k) + u'=' + formatValue(v);
                        out += QStringLiteral("  segment %1 (%2): %3\n")
                                   .arg(QString::fromStdString(rec.name), in.join(QStringLiteral(", ")),
                                        parts.isEmpty() ? QStringLiteral("nothing visible")
                                                        : parts.join(QStringLiteral(", ")));
                    } else if constexpr (std::is_same_v<T, cg::ImageRecord>) {
                        out += QStringLiteral("  image %1: %2\u00d7%3 pixels\n")
                                   .arg(QString::fromStdString(rec.name))
                                   .arg(rec.width)
                                   .arg(rec.height);
                    } else {
                        QStringList in;
                        for (const auto& [k, v] : rec.inputs) in << QString::fromStdString(k) + u'=' + formatValue(v);
                        out += QStringLiteral("  decision %1 (%2) \u2192 %3\n")
                                   .arg(QString::fromStdString(rec.test), in.join(QStringLiteral(", ")),
                                        QString::fromStdString(rec.outcome));
                    }
                },
                r);
        }
    }
    return out;
}

} // namespace cgstep
