#include "session/scene_file.hpp"

#include "session/json_locate.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace cgstep {

namespace {

struct SceneText {
    Q_DECLARE_TR_FUNCTIONS(SceneFile)
};

class SceneReader {
public:
    SceneReader(const QByteArray& text, const QString& file) : text_(text), file_(file) {}

    QString error() const { return error_; }

    std::optional<QJsonObject> root()
    {
        QJsonParseError err;
        const QJsonDocument doc = QJsonDocument::fromJson(text_, &err);
        if (err.error != QJsonParseError::NoError) {
            error_ = QStringLiteral("%1:%2: %3")
                         .arg(file_)
                         .arg(lineAtOffset(text_, err.offset))
                         .arg(SceneText::tr("JSON syntax: %1").arg(err.errorString()));
            return std::nullopt;
        }
        if (!doc.isObject()) return fail({}, SceneText::tr("a scene is one JSON object")), std::nullopt;
        return doc.object();
    }

    // Exactly `n` finite numbers at `path`; `what` names them for the message ("[x1, y1, x2, y2]").
    std::optional<std::vector<double>> numbers(const QJsonValue& v, const JsonPath& path, int n, const QString& what)
    {
        if (!v.isArray() || v.toArray().size() != n) {
            if (v.isArray())
                fail(path, SceneText::tr("needs %1 numbers %2, not %3").arg(n).arg(what).arg(v.toArray().size()));
            else
                fail(path,
                     SceneText::tr("needs %1 numbers %2; %3")
                         .arg(n)
                         .arg(what, v.isUndefined() ? SceneText::tr("it is missing") : SceneText::tr("found no list")));
            return std::nullopt;
        }
        std::vector<double> out;
        const QJsonArray a = v.toArray();
        for (int i = 0; i < n; ++i) {
            JsonPath at = path;
            at << i;
            if (!a[i].isDouble()) return fail(at, SceneText::tr("is not a number")), std::nullopt;
            const double x = a[i].toDouble();
            if (!std::isfinite(x)) return fail(at, SceneText::tr("is not a finite number")), std::nullopt;
            if (!cg::withinCoordinateLimit(x))
                return fail(at, SceneText::tr("is %1, beyond \u00b11e12, the largest coordinate a scene may have")
                                    .arg(x)),
                       std::nullopt;
            out.push_back(x);
        }
        return out;
    }

    // A rectangle [xmin, ymin, xmax, ymax] with some width and height.
    std::optional<cg::Rect> rect(const QJsonValue& v, const JsonPath& path)
    {
        const auto n = numbers(v, path, 4, QStringLiteral("[xmin, ymin, xmax, ymax]"));
        if (!n) return std::nullopt;
        const cg::Rect r{(*n)[0], (*n)[1], (*n)[2], (*n)[3]};
        if (!(r.xmin < r.xmax))
            return fail(path, SceneText::tr("xmin (%1) must be less than xmax (%2)").arg(r.xmin).arg(r.xmax)),
                   std::nullopt;
        if (!(r.ymin < r.ymax))
            return fail(path, SceneText::tr("ymin (%1) must be less than ymax (%2)").arg(r.ymin).arg(r.ymax)),
                   std::nullopt;
        if (!cg::hasExtent(r))
            return fail(path, SceneText::tr("is %1 \u00d7 %2, too small: a width and a height of at least 1e-9, "
                                            "or 1e-9 of its coordinates when they are larger than 1")
                                  .arg(r.width())
                                  .arg(r.height())),
                   std::nullopt;
        return r;
    }

    // The list at `key`, of at most `most` entries.
    std::optional<QJsonArray> list(const QJsonObject& o, const QString& key, std::size_t most)
    {
        const QJsonValue v = o.value(key);
        if (!v.isArray())
            return fail({key}, v.isUndefined() ? SceneText::tr("is missing") : SceneText::tr("must be a list")),
                   std::nullopt;
        const QJsonArray a = v.toArray();
        if (static_cast<std::size_t>(a.size()) > most)
            return fail({key}, SceneText::tr("has %1 entries; a scene may have at most %2")
                                   .arg(a.size())
                                   .arg(static_cast<qulonglong>(most))),
                   std::nullopt;
        return a;
    }

    void fail(const JsonPath& path, const QString& message)
    {
        const QString where = jsonPathText(path);
        error_ = QStringLiteral("%1:%2: %3")
                     .arg(file_)
                     .arg(jsonLine(text_, path))
                     .arg(where.isEmpty() ? message : where + QStringLiteral(": ") + message);
    }

private:
    const QByteArray& text_;
    QString file_;
    QString error_;
};

std::optional<cg::Scene> parseClip(SceneReader& r, const QJsonObject& root)
{
    const auto window = r.rect(root.value(QLatin1String("window")), {QStringLiteral("window")});
    if (!window) return std::nullopt;
    const auto segments = r.list(root, QStringLiteral("segments"), cg::SceneLimits::maxSegments);
    if (!segments) return std::nullopt;
    cg::ClipScene s{*window, {}};
    for (int i = 0; i < segments->size(); ++i) {
        const auto n =
            r.numbers((*segments)[i], {QStringLiteral("segments"), i}, 4, QStringLiteral("[x1, y1, x2, y2]"));
        if (!n) return std::nullopt;
        s.segments.push_back({{(*n)[0], (*n)[1]}, {(*n)[2], (*n)[3]}});
    }
    return s;
}

std::optional<cg::Scene> parseZoom(SceneReader& r, const QJsonObject& root)
{
    const auto zooms = r.list(root, QStringLiteral("zooms"), cg::SceneLimits::maxZooms);
    if (!zooms) return std::nullopt;
    cg::ZoomScene s;
    for (int i = 0; i < zooms->size(); ++i) {
        const auto z = r.rect((*zooms)[i], {QStringLiteral("zooms"), i});
        if (!z) return std::nullopt;
        s.zooms.push_back(*z);
    }
    return s;
}

QJsonArray rectJson(const cg::Rect& r) { return {r.xmin, r.ymin, r.xmax, r.ymax}; }

} // namespace

std::optional<cg::Scene> parseScene(const QByteArray& text, const cg::Scene& like, const QString& file, QString* error)
{
    SceneReader r(text, file);
    std::optional<cg::Scene> out;
    if (const auto root = r.root()) {
        if (std::holds_alternative<cg::ClipScene>(like))
            out = parseClip(r, *root);
        else if (std::holds_alternative<cg::ZoomScene>(like))
            out = parseZoom(r, *root);
        else
            r.fail({}, SceneText::tr("this lesson takes no scene"));
    }
    if (!out) *error = r.error();
    return out;
}

std::optional<cg::Scene> readSceneFile(const QString& path, const cg::Scene& like, QString* error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: %2").arg(path, SceneText::tr("cannot be read: %1").arg(f.errorString()));
        return std::nullopt;
    }
    // Read no more than a scene can need: 1000 segments are about 100 KB (and /dev/zero never ends).
    constexpr qint64 kMostBytes = 4 << 20;
    const QByteArray text = f.read(kMostBytes + 1);
    if (text.size() > kMostBytes) {
        *error = QStringLiteral("%1: %2").arg(path, SceneText::tr("is larger than 4 MB, the most a scene file may be"));
        return std::nullopt;
    }
    return parseScene(text, like, path, error);
}

QByteArray sceneToJson(const cg::Scene& scene)
{
    QJsonObject o;
    if (const auto* c = std::get_if<cg::ClipScene>(&scene)) {
        QJsonArray segs;
        for (const auto& s : c->segments) segs.append(QJsonArray{s.a.x, s.a.y, s.b.x, s.b.y});
        o = {{"window", rectJson(c->window)}, {"segments", segs}};
    } else if (const auto* z = std::get_if<cg::ZoomScene>(&scene)) {
        QJsonArray zs;
        for (const auto& r : z->zooms) zs.append(rectJson(r));
        o = {{"zooms", zs}};
    }
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

} // namespace cgstep
