#include "cli/trace_json.hpp"

#include <QJsonArray>

namespace cgstep {

namespace {

// −0 becomes 0 so that the output does not depend on how a zero was reached.
double clean(double v) { return v == 0 ? 0.0 : v; }

QJsonValue toJson(const cg::Value& v)
{
    if (auto d = std::get_if<double>(&v)) return clean(*d);
    if (auto i = std::get_if<std::int64_t>(&v)) return static_cast<qint64>(*i);
    if (auto b = std::get_if<bool>(&v)) return *b;
    return QString::fromStdString(std::get<std::string>(v));
}

QString shapeName(cg::Shape s)
{
    switch (s) {
    case cg::Shape::Polygon: return QStringLiteral("polygon");
    case cg::Shape::Polygons: return QStringLiteral("polygons");
    case cg::Shape::Polyline: return QStringLiteral("polyline");
    case cg::Shape::Markers: return QStringLiteral("markers");
    case cg::Shape::Arrows: return QStringLiteral("arrows");
    case cg::Shape::Segments: return QStringLiteral("segments");
    case cg::Shape::Labels: return QStringLiteral("labels");
    }
    return {};
}

QString roleName(cg::Role r)
{
    switch (r) {
    case cg::Role::Subject: return QStringLiteral("subject");
    case cg::Role::Result: return QStringLiteral("result");
    case cg::Role::Reference: return QStringLiteral("reference");
    case cg::Role::Ghost: return QStringLiteral("ghost");
    case cg::Role::Discarded: return QStringLiteral("discarded");
    }
    return {};
}

QJsonArray strings(const std::vector<std::string>& v)
{
    QJsonArray a;
    for (const auto& s : v) a.append(QString::fromStdString(s));
    return a;
}

QJsonObject matrixJson(const cg::MatrixRecord& m)
{
    QJsonArray rows, symbolic;
    for (int r = 0; r < m.rows; ++r) {
        QJsonArray row, sym;
        for (int c = 0; c < m.cols; ++c) {
            row.append(clean(m.at(r, c)));
            if (!m.symbolic.empty())
                sym.append(QString::fromStdString(m.symbolic[static_cast<std::size_t>(r * m.cols + c)]));
        }
        rows.append(row);
        if (!m.symbolic.empty()) symbolic.append(sym);
    }
    QJsonObject o{{"type", "matrix"}, {"name", QString::fromStdString(m.name)}, {"rows", rows}};
    if (!m.symbolic.empty()) o.insert(QStringLiteral("symbolic"), symbolic);
    if (m.isProduct()) o.insert(QStringLiteral("product_of"), strings(m.factors));
    return o;
}

QJsonObject pointsJson(const cg::PointsRecord& p)
{
    QJsonArray pts;
    for (const auto& q : p.points) {
        if (!q) {
            pts.append(p.dim == 3 ? QJsonArray{QJsonValue::Null, QJsonValue::Null, QJsonValue::Null}
                                  : QJsonArray{QJsonValue::Null, QJsonValue::Null});
            continue;
        }
        QJsonArray xy{clean(q->x), clean(q->y)};
        if (p.dim == 3) xy.append(clean(q->z));
        pts.append(xy);
    }
    QJsonObject o{{"type", "points"},
                  {"name", QString::fromStdString(p.name)},
                  {"points", pts},
                  {"shape", shapeName(p.shape)},
                  {"role", roleName(p.role)}};
    if (p.shape == cg::Shape::Polygons) o.insert(QStringLiteral("group"), p.group);
    if (!p.texts.empty()) o.insert(QStringLiteral("texts"), strings(p.texts));
    return o;
}

QJsonObject inputsJson(const cg::Inputs& inputs)
{
    QJsonObject o;
    for (const auto& [k, v] : inputs) o.insert(QString::fromStdString(k), toJson(v));
    return o;
}

} // namespace

QJsonObject recordToJson(const cg::Record& record, const QString& stepId)
{
    QJsonObject o = std::visit(
        [](const auto& r) -> QJsonObject {
            using T = std::decay_t<decltype(r)>;
            if constexpr (std::is_same_v<T, cg::MatrixRecord>) {
                return matrixJson(r);
            } else if constexpr (std::is_same_v<T, cg::PointsRecord>) {
                return pointsJson(r);
            } else if constexpr (std::is_same_v<T, cg::ScalarRecord>) {
                QJsonObject s{{"type", "scalar"}, {"name", QString::fromStdString(r.name)}, {"value", clean(r.value)}};
                if (!r.formula.empty()) s.insert(QStringLiteral("formula"), QString::fromStdString(r.formula));
                if (!r.unit.empty()) s.insert(QStringLiteral("unit"), QString::fromStdString(r.unit));
                return s;
            } else if constexpr (std::is_same_v<T, cg::DecisionRecord>) {
                return {{"type", "decision"},
                        {"test", QString::fromStdString(r.test)},
                        {"inputs", inputsJson(r.inputs)},
                        {"outcome", QString::fromStdString(r.outcome)}};
            } else if constexpr (std::is_same_v<T, cg::SegmentRecord>) {
                // The visible part as "points" (a clipped segment has one), and every visible
                // part as "pieces"; no "points" at all when nothing is visible.
                QJsonObject s{{"type", "segment"},
                              {"name", QString::fromStdString(r.name)},
                              {"inputs", inputsJson(r.inputs)},
                              {"visible", r.visible}};
                QJsonArray pieces;
                for (const auto& [a, b] : r.parts())
                    pieces.append(QJsonArray{QJsonArray{clean(a.x), clean(a.y)}, QJsonArray{clean(b.x), clean(b.y)}});
                if (r.visible && r.pieces.empty()) s.insert(QStringLiteral("points"), pieces.first());
                s.insert(QStringLiteral("pieces"), pieces);
                return s;
            } else {
                // The picture's size and place; its pixels are what `cgstep frame` writes.
                return {{"type", "image"},
                        {"name", QString::fromStdString(r.name)},
                        {"width", r.width},
                        {"height", r.height},
                        {"at", QJsonArray{clean(r.at.xmin), clean(r.at.ymin), clean(r.at.xmax), clean(r.at.ymax)}}};
            }
        },
        record);
    o.insert(QStringLiteral("step"), stepId);
    return o;
}

QJsonObject traceToJson(const QString& lessonId, const cg::Params& params, const std::vector<cg::Step>& steps,
                        int onlyStep)
{
    QJsonObject p;
    const cg::LessonProgram* program = cg::findLessonProgram(lessonId.toStdString());
    for (const auto& [name, value] : params) {
        // A choice is shown by its id ("hercules"), not its index.
        const cg::ParamSpec* spec = program ? program->param(name) : nullptr;
        if (spec && spec->kind == cg::ParamKind::Choice && value >= 0 &&
            value < static_cast<double>(spec->choices.size()))
            p.insert(QString::fromStdString(name),
                     QString::fromStdString(spec->choices[static_cast<std::size_t>(value)]));
        else
            p.insert(QString::fromStdString(name), clean(value));
    }
    QJsonArray stepList, records;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (onlyStep >= 0 && static_cast<std::size_t>(onlyStep) != i) continue;
        const cg::Step& s = steps[i];
        const QString id = QString::fromStdString(s.id);
        QJsonObject step{{"id", id}, {"kind", QString::fromStdString(s.kind)}};
        if (!s.vars.empty()) {
            QJsonObject vars;
            for (const auto& [k, v] : s.vars) vars.insert(QString::fromStdString(k), QString::fromStdString(v));
            step.insert(QStringLiteral("vars"), vars);
        }
        stepList.append(step);
        for (const cg::Record& r : s.records) records.append(recordToJson(r, id));
    }
    return {{"lesson", lessonId}, {"params", p}, {"steps", stepList}, {"records", records}};
}

} // namespace cgstep
