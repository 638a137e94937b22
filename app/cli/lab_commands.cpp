#include "cli/lab_commands.hpp"

#include "cli/cli_checks.hpp"
#include "cli/lab_rows.hpp"
#include "cli/ui_bench.hpp"
#include "lab/stages.hpp"

#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

namespace cgstep {

namespace {

const QString kShadingAccepted = QStringLiteral("flat_centre, gouraud, per_pixel");
const QString kMeshSizeAccepted =
    QStringLiteral("a whole number of pixels from %1 to %2").arg(limits::kMinMeshSize).arg(limits::kMaxMeshSize);
const QString kCoverageAccepted = QStringLiteral("a fraction of the pixels from 0 to 1");
const QString kLevelAccepted = QStringLiteral("grey levels from 0 to 255");

// A number option of `mesh` within [lo, hi], or its refusal.
QString readBound(const Options& o, const QCommandLineOption& option, double lo, double hi, const QString& accepted,
                  double* value)
{
    const QString name = QStringLiteral("--") + option.names().constLast();
    if (!o.parser.isSet(option)) return QStringLiteral("mesh needs %1 (accepted: %2)").arg(name, accepted);
    const QString text = o.parser.value(option);
    const NumberText t = readNumber(text, value);
    if (t != NumberText::Finite) return refusal(name, text, numberFault(t), accepted);
    if (!(*value >= lo && *value <= hi)) return refusal(name, text, QStringLiteral("is out of range"), accepted);
    return {};
}

QString readMeshSize(const Options& o, int* size)
{
    if (!o.parser.isSet(o.size)) return QStringLiteral("mesh needs --size N (accepted: %1)").arg(kMeshSizeAccepted);
    static const QRegularExpression whole(QStringLiteral("^\\d{1,9}$"));
    const QString text = o.parser.value(o.size);
    if (!whole.match(text.trimmed()).hasMatch())
        return refusal(QStringLiteral("--size"), text, QStringLiteral("is not a whole number"), kMeshSizeAccepted);
    *size = text.trimmed().toInt();
    if (*size < limits::kMinMeshSize || *size > limits::kMaxMeshSize)
        return refusal(QStringLiteral("--size"), text, QStringLiteral("is out of range"), kMeshSizeAccepted);
    return {};
}

QString readShading(const Options& o, cg::SphereShading* how)
{
    if (!o.parser.isSet(o.shading)) return QStringLiteral("mesh needs --shading (accepted: %1)").arg(kShadingAccepted);
    const QString text = o.parser.value(o.shading).trimmed();
    if (text == QLatin1String("flat_centre"))
        *how = cg::SphereShading::FlatCentre;
    else if (text == QLatin1String("gouraud"))
        *how = cg::SphereShading::Gouraud;
    else if (text == QLatin1String("per_pixel"))
        *how = cg::SphereShading::PerPixel;
    else
        return refusal(QStringLiteral("--shading"), o.parser.value(o.shading),
                       QStringLiteral("is not a shading of mesh"), kShadingAccepted);
    return {};
}

QString noPositional(const QStringList& args)
{
    return args.size() > 1 ? QStringLiteral("%1 takes no argument; unexpected %2").arg(args[0], quoted(args[1]))
                           : QString();
}

} // namespace

QString checkMeshOptions(const Options& o, MeshOptions* m)
{
    if (QString r = readMeshSize(o, &m->size); !r.isEmpty()) return r;
    if (QString r = readShading(o, &m->shading); !r.isEmpty()) return r;
    if (QString r = readBound(o, o.maxCoverage, 0, 1, kCoverageAccepted, &m->bounds.coverage); !r.isEmpty()) return r;
    return readBound(o, o.maxLevel, 0, 255, kLevelAccepted, &m->bounds.level);
}

QString checkBenchOptions(const Options& o)
{
    if (o.parser.isSet(o.ui)) return {};
    for (const QCommandLineOption* option : {&o.lesson, &o.lang})
        if (o.parser.isSet(*option))
            return QStringLiteral(
                       "bench --%1 needs --ui, whose steps it chooses (accepted without --ui: --json, --quick)")
                .arg(option->names().constLast());
    return {};
}

int runBench(const Options& o, const QStringList& args, void (*print)(const QString&), QString* error)
{
    if (*error = noPositional(args); !error->isEmpty()) return 2;
    if (o.parser.isSet(o.ui)) return runUiBench(o, print, error);
    const bool quick = o.parser.isSet(o.quick);
    const lab::Rows rows = lab::runStages({quick, quick ? lab::quickTiming() : lab::fullTiming(), {}, 0});
    if (o.parser.isSet(o.json))
        print(QString::fromUtf8(QJsonDocument(rowsToJson(rows)).toJson(QJsonDocument::Indented)));
    else
        print(rowsToTable(rows));
    return 0;
}

int runMesh(const Options& o, const QStringList& args, const MeshOptions& m, void (*print)(const QString&),
            QString* error)
{
    if (*error = noPositional(args); !error->isEmpty()) return 2;
    const auto choice = lab::coarsestMesh(m.size, m.shading, m.bounds);
    if (!choice) {
        const lab::Tessellation finest = lab::searchTessellations().back();
        *error = QStringLiteral("no mesh up to %1x%2 meets both bounds at %3x%3 (search rings 6 to 180 by 3, "
                                "segments 2/3 of the rings)")
                     .arg(finest.rings)
                     .arg(finest.segments)
                     .arg(m.size);
        return 1;
    }
    const QJsonObject j{{QStringLiteral("rings"), choice->mesh.rings},
                        {QStringLiteral("segments"), choice->mesh.segments},
                        {QStringLiteral("facets"), choice->mesh.facets()},
                        {QStringLiteral("coverage_error"), choice->error.coverage},
                        {QStringLiteral("level_error"), choice->error.level}};
    if (o.parser.isSet(o.json))
        print(QString::fromUtf8(QJsonDocument(j).toJson(QJsonDocument::Indented)));
    else
        print(QStringLiteral("%1x%2 (%3 facets): coverage error %4, level error %5\n")
                  .arg(choice->mesh.rings)
                  .arg(choice->mesh.segments)
                  .arg(choice->mesh.facets())
                  .arg(choice->error.coverage, 0, 'g', 4)
                  .arg(choice->error.level, 0, 'g', 4));
    return 0;
}

} // namespace cgstep
