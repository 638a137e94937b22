#include "session/scene_file.hpp"

#include "session/json_locate.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <cmath>

namespace cgstep {

namespace {

struct SceneText {
    Q_DECLARE_TR_FUNCTIONS(SceneFile)
};

// `path` one key or index further in.
JsonPath under(JsonPath path, std::variant<QString, int> step)
{
    path << std::move(step);
    return path;
}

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
                return fail(at,
                            SceneText::tr("is %1, beyond ±1e12, the largest coordinate a scene may have").arg(x)),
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
            return fail(path, SceneText::tr("is %1 × %2, too small: a width and a height of at least 1e-9, "
                                            "or 1e-9 of its coordinates when they are larger than 1")
                                  .arg(r.width())
                                  .arg(r.height())),
                   std::nullopt;
        return r;
    }

    // The list at `key` of `o` (itself at `at`), of at most `most` entries.
    std::optional<QJsonArray> list(const QJsonObject& o, const QString& key, std::size_t most, const JsonPath& at = {})
    {
        const QJsonValue v = o.value(key);
        const JsonPath path = under(at, key);
        if (!v.isArray())
            return fail(path, v.isUndefined() ? SceneText::tr("is missing") : SceneText::tr("must be a list")),
                   std::nullopt;
        const QJsonArray a = v.toArray();
        if (static_cast<std::size_t>(a.size()) > most)
            return fail(path, SceneText::tr("has %1 entries; a scene may have at most %2")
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

// Why a face is refused, in words.
QString faceProblemText(cg::FaceProblem p)
{
    switch (p) {
    case cg::FaceProblem::None: break;
    case cg::FaceProblem::TooFewVertices: return SceneText::tr("has fewer than 3 vertices");
    case cg::FaceProblem::TooManyVertices:
        return SceneText::tr("has more than %1 vertices").arg(static_cast<qulonglong>(cg::maxFaceVertices));
    case cg::FaceProblem::RepeatedVertex: return SceneText::tr("repeats a vertex: an edge of zero length");
    case cg::FaceProblem::Collinear: return SceneText::tr("has all its vertices on one line: no plane");
    case cg::FaceProblem::NotPlanar: return SceneText::tr("is not flat: a vertex lies off the plane of the others");
    case cg::FaceProblem::NotConvex: return SceneText::tr("is not convex");
    }
    return {};
}

// "#rrggbb" as 0xRRGGBB.
std::optional<std::uint32_t> colour(const QJsonValue& v)
{
    static const QRegularExpression re(QStringLiteral("^#[0-9a-fA-F]{6}$"));
    if (!v.isString() || !re.match(v.toString()).hasMatch()) return std::nullopt;
    return v.toString().mid(1).toUInt(nullptr, 16);
}

std::optional<cg::Face> parseFace(SceneReader& r, const QJsonValue& v, const JsonPath& path)
{
    if (!v.isObject()) return r.fail(path, SceneText::tr("must be an object with \"vertices\"")), std::nullopt;
    const QJsonObject o = v.toObject();
    const auto vertices = r.list(o, QStringLiteral("vertices"), cg::maxFaceVertices, path);
    if (!vertices) return std::nullopt;
    cg::Face f;
    for (int i = 0; i < vertices->size(); ++i) {
        const auto n =
            r.numbers((*vertices)[i], under(under(path, QStringLiteral("vertices")), i), 3, QStringLiteral("[x, y, z]"));
        if (!n) return std::nullopt;
        f.vertices.push_back({(*n)[0], (*n)[1], (*n)[2]});
    }
    if (const QJsonValue c = o.value(QLatin1String("color")); !c.isUndefined()) {
        const auto rgb = colour(c);
        if (!rgb)
            return r.fail(under(path, QStringLiteral("color")), SceneText::tr("is not a colour #rrggbb")),
                   std::nullopt;
        f.rgb = *rgb;
    }
    if (const cg::FaceProblem p = cg::checkFace(f.vertices); p != cg::FaceProblem::None)
        return r.fail(path, faceProblemText(p)), std::nullopt;
    return f;
}

// The scene's own starting view: some of L06's theta, phi, D, d, S.
bool parseView(SceneReader& r, const QJsonValue& v, std::map<std::string, double, std::less<>>& view)
{
    static const QStringList names = {QStringLiteral("theta"), QStringLiteral("phi"), QStringLiteral("D"),
                                      QStringLiteral("d"), QStringLiteral("S")};
    if (v.isUndefined()) return true;
    const JsonPath path{QStringLiteral("view")};
    if (!v.isObject()) return r.fail(path, SceneText::tr("must be an object such as {\"theta\": 35}")), false;
    const QJsonObject o = v.toObject();
    for (auto it = o.begin(); it != o.end(); ++it) {
        const JsonPath at = under(path, it.key());
        if (!names.contains(it.key()))
            return r.fail(at, SceneText::tr("is not one of %1").arg(names.join(QStringLiteral(", ")))), false;
        if (!it.value().isDouble()) return r.fail(at, SceneText::tr("is not a number")), false;
        view[it.key().toStdString()] = it.value().toDouble();
    }
    return true;
}

std::optional<cg::Scene> parsePolygons(SceneReader& r, const QJsonObject& root)
{
    const auto polygons = r.list(root, QStringLiteral("polygons"), cg::SceneLimits::maxPolygons);
    if (!polygons) return std::nullopt;
    cg::PolygonScene s;
    for (int i = 0; i < polygons->size(); ++i) {
        const auto f = parseFace(r, (*polygons)[i], {QStringLiteral("polygons"), i});
        if (!f) return std::nullopt;
        s.polygons.push_back(*f);
    }
    if (!parseView(r, root.value(QLatin1String("view")), s.view)) return std::nullopt;
    return s;
}

QJsonArray rectJson(const cg::Rect& r) { return {r.xmin, r.ymin, r.xmax, r.ymax}; }

QJsonObject polygonsJson(const cg::PolygonScene& p)
{
    QJsonArray faces;
    for (const cg::Face& f : p.polygons) {
        QJsonArray vs;
        for (const cg::Vec3& v : f.vertices) vs.append(QJsonArray{v.x, v.y, v.z});
        faces.append(
            QJsonObject{{"vertices", vs}, {"color", QStringLiteral("#%1").arg(f.rgb, 6, 16, QLatin1Char('0'))}});
    }
    QJsonObject o{{"polygons", faces}};
    if (!p.view.empty()) {
        QJsonObject view;
        for (const auto& [k, v] : p.view) view.insert(QString::fromStdString(k), v);
        o.insert(QStringLiteral("view"), view);
    }
    return o;
}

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
        else if (std::holds_alternative<cg::PolygonScene>(like))
            out = parsePolygons(r, *root);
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
    } else if (const auto* p = std::get_if<cg::PolygonScene>(&scene)) {
        o = polygonsJson(*p);
    } else if (const auto* z = std::get_if<cg::ZoomScene>(&scene)) {
        QJsonArray zs;
        for (const auto& r : z->zooms) zs.append(rectJson(r));
        o = {{"zooms", zs}};
    }
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

} // namespace cgstep
