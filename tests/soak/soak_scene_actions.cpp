// The walk's scene files: File → Open scene with a random scene of the lesson's kind, or with a
// file that must be refused (missing, a folder, broken, cut off) and the scene on screen kept.
#include "models/face_scenes.hpp"
#include "soak_fixture.hpp"

#include "session/scene_file.hpp"

#include <cstdio>

namespace cgstep {

namespace {

std::string hex6(std::uint32_t rgb)
{
    char b[8];
    std::snprintf(b, sizeof b, "%06x", static_cast<unsigned>(rgb & 0xffffff));
    return b;
}

QByteArray rectJson(const cg::Rect& r)
{
    return QByteArray::fromStdString("[" + num(r.xmin) + ", " + num(r.ymin) + ", " + num(r.xmax) + ", " + num(r.ymax) +
                                     "]");
}

QByteArray sceneJson(const cg::Scene& scene)
{
    QByteArray out;
    if (const auto* c = std::get_if<cg::ClipScene>(&scene)) {
        out = "{\"window\": " + rectJson(c->window) + ",\n \"segments\": [";
        for (std::size_t i = 0; i < c->segments.size(); ++i) {
            const auto& s = c->segments[i];
            out += (i ? ",\n  " : "") + rectJson({s.a.x, s.a.y, s.b.x, s.b.y});
        }
        out += "]}\n";
    } else if (const auto* z = std::get_if<cg::ZoomScene>(&scene)) {
        out = "{\"zooms\": [";
        for (std::size_t i = 0; i < z->zooms.size(); ++i) out += (i ? ",\n  " : "") + rectJson(z->zooms[i]);
        out += "]}\n";
    } else if (const auto* p = std::get_if<cg::PolygonScene>(&scene)) {
        out = "{\"polygons\": [";
        for (std::size_t i = 0; i < p->polygons.size(); ++i) {
            out += i ? ",\n  {\"vertices\": [" : "{\"vertices\": [";
            const auto& v = p->polygons[i].vertices;
            for (std::size_t k = 0; k < v.size(); ++k)
                out += QByteArray::fromStdString((k ? ", [" : "[") + num(v[k].x) + ", " + num(v[k].y) + ", " + num(v[k].z) + "]");
            out += QByteArray::fromStdString("], \"color\": \"#" + hex6(p->polygons[i].rgb) + "\"}");
        }
        out += "]";
        for (std::size_t k = 0; const auto& [name, value] : p->view)
            out += QByteArray::fromStdString((k++ ? ", \"" : ", \"view\": {\"") + name + "\": " + num(value));
        out += p->view.empty() ? "}\n" : "}}\n";
    }
    return out;
}

// Scene files every lesson must refuse: not JSON, the wrong shape, empty or upside-down
// rectangles, numbers that are not numbers or not finite, cut off, not text, nested too deep.
const std::vector<QByteArray>& brokenScenes()
{
    static const std::vector<QByteArray> broken = {
        "",
        "[1, 2, 3]",
        "{\"window\": [0, 0, 4, 4],\n \"segments\": [[1, 1, 2]]}",
        "{\"window\": [4, 0, 0, 4], \"segments\": []}",
        "{\"window\": [0, 0, 0, 4], \"segments\": []}",
        "{\"window\": [0, 0, 4, 4], \"segments\": [[1, \"a\", 2, 2]]}",
        "{\"window\": [0, 0, 4, 4], \"segments\": [[1, 1e999, 2, 2]]}",
        "{\"window\": [0, 0, 4, 4]}",
        "{\"window\": null, \"segments\": []}",
        "{\"segments\": [[0, 0, 1, 1]]}",
        "{\"zooms\": [[0, 0, 1]]}",
        "{\"zooms\": [[1, 1, 0, 0]]}",
        "{\"zooms\": 5}",
        "{\"zooms\": [[0, 0, 1, \"x\"]]}",
        "{\"zooms\": [[0, 0, -1e999, 1]]}",
        "{\"zooms\": [[0, 0, 1, 1]],",
        "\xff\xfe\x00garbage",
        QByteArray(20000, '['),
    };
    return broken;
}

} // namespace

// A scene of the lesson's kind: ordinary, or extreme but within what a user may give (far
// away, tiny, degenerate, many).
cg::Scene Soak::randomScene()
{
    const cg::Scene like = window->session()->lesson()->program->defaultScene();
    const double scale = oneOf(std::vector<double>{1, 1, 1, 1e-3, 1e3, 1e6});
    const double offset = chance(0.2) ? uniform(-1e6, 1e6) : 0;
    auto coord = [&] { return offset + scale * uniform(-5, 15); };
    auto rect = [&] {
        const double x = coord(), y = coord();
        const double w = scale * (chance(0.1) ? 1e-3 : uniform(0.01, 12)),
                     h = scale * (chance(0.1) ? 1e-3 : uniform(0.01, 10));
        return cg::Rect{x, y, x + w, y + h};
    };
    if (std::holds_alternative<cg::PolygonScene>(like)) {
        cg::PolygonScene p;
        for (int k = 1 + pick(3); k > 0; --k) {
            const cg::Vec3 lo{coord(), coord(), coord()};
            for (const cg::Face& f : cg::box(lo, lo + scale * cg::Vec3{uniform(0.1, 5), uniform(0.1, 5), uniform(0.1, 5)}))
                p.polygons.push_back(f);
        }
        if (chance(0.3)) p.view = {{"theta", uniform(-360, 360)}, {"phi", uniform(0, 180)}};
        return p;
    }
    if (std::holds_alternative<cg::ZoomScene>(like)) {
        cg::ZoomScene z;
        for (int k = pick(6); k > 0; --k) z.zooms.push_back(rect());
        return z;
    }
    cg::ClipScene c;
    c.window = rect();
    for (int k = pick(chance(0.1) ? 40 : 9); k > 0; --k) {
        cg::ClipScene::Segment seg{{coord(), coord()}, {coord(), coord()}};
        switch (pick(8)) {
        case 0: seg.b = seg.a; break;                     // a point
        case 1: seg.b.x = seg.a.x; break;                 // vertical
        case 2: seg.b.y = seg.a.y; break;                 // horizontal
        case 3: seg.a.y = seg.b.y = c.window.ymin; break; // along an edge
        default: break;
        }
        c.segments.push_back(seg);
    }
    return c;
}

// File → Open scene with a good file, or a broken one that must be refused with the scene kept.
Action Soak::sceneAction()
{
    const Lesson* lesson = window->session()->lesson();
    const bool takes = lesson->program->takesScene();
    if (takes && chance(0.4)) return goodSceneAction();
    const QByteArray good =
        takes ? sceneJson(randomScene()) : QByteArray("{\"window\": [0, 0, 4, 4], \"segments\": []}");
    SceneFile file = refusedSceneFile(takes, good);
    if (file.text.size() < 400) file.what += ": " + file.text.toStdString();
    return {file.what, [this, path = file.path] {
                const cg::Scene before = window->session()->scene();
                const QString error = window->loadScene(path);
                if (error.isEmpty()) pending.push_back("a broken scene was opened");
                if (!(window->session()->scene() == before)) pending.push_back("a refused scene changed the scene");
            }};
}

Action Soak::goodSceneAction()
{
    const cg::Scene scene = randomScene();
    const QByteArray text = sceneJson(scene);
    const QString path = writeFile(text);
    return {"open scene " + str(path) + ":\n" + text.toStdString(), [this, path, scene] {
                const QString error = window->loadScene(path);
                if (!error.isEmpty())
                    pending.push_back("a good scene was refused: " + str(error));
                else if (!(window->session()->scene() == scene))
                    pending.push_back("the scene opened is not the file's");
            }};
}

// A file the lesson must refuse; `good` is a scene it would take, for the cut-off file and for
// a lesson that takes none.
Soak::SceneFile Soak::refusedSceneFile(bool takes, const QByteArray& good)
{
    SceneFile file;
    switch (pick(takes ? 4 : 2)) {
    case 0:
        file.path = dir.filePath(QStringLiteral("missing%1.json").arg(++files));
        file.what = "open a missing scene file";
        break;
    case 1:
        file.path = dir.path();
        file.what = "open a folder as a scene";
        if (!takes) {
            file.text = good;
            file.path = writeFile(file.text);
            file.what = "open a scene in a lesson that takes none";
        }
        break;
    case 2: {
        const auto& broken = brokenScenes();
        const int k = pick(static_cast<int>(broken.size()));
        file.text = broken[static_cast<std::size_t>(k)];
        file.path = writeFile(file.text);
        file.what = "open broken scene #" + std::to_string(k);
        break;
    }
    default: {
        const QByteArray trimmed = good.trimmed();
        const int cut = pick(static_cast<int>(trimmed.size()));
        file.text = trimmed.left(cut);
        file.path = writeFile(file.text);
        file.what = "open a scene cut off after byte " + std::to_string(cut);
    }
    }
    return file;
}

} // namespace cgstep
