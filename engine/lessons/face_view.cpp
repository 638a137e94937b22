#include "lessons/face_view.hpp"

#include "algorithms/image_space.hpp"
#include "models/face_scenes.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <iterator>

namespace cg {

Viewer viewerOf(const Params& p) { return {p.at("theta"), p.at("phi"), p.at("D"), p.at("d"), p.at("S")}; }

std::vector<ParamSpec> viewParams(double D, double S, std::vector<ParamSpec> more)
{
    std::vector<ParamSpec> specs = {
        {"theta", ParamKind::Angle, -360, 360, -60, 5}, {"phi", ParamKind::Angle, 0, 180, 65, 5},
        {"D", ParamKind::Real, 0.5, 100, D, 0.5},       {"d", ParamKind::Real, 0.1, 50, 6, 0.1},
        {"S", ParamKind::Real, 0.1, 50, S, 0.1},
    };
    specs.insert(specs.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
    return specs;
}

std::optional<PolygonScene> builtInModel(std::string_view id)
{
    if (id == "box") return boxScene();
    if (id == "two_boxes") return twoBoxesScene();
    if (id == "squares") return overlappingSquaresScene();
    if (id == "triangles") return boxesOverlapScene();
    if (id == "piercing") return piercingScene();
    return std::nullopt;
}

PolygonScene sceneToShow(const Scene& given, const LessonProgram& lesson, const Params& p)
{
    if (const auto* s = std::get_if<PolygonScene>(&given); s && !s->polygons.empty()) return *s;
    const ParamSpec* model = lesson.param("model");
    if (!model || model->choices.empty()) return {};
    const auto i = static_cast<std::size_t>(p.at("model"));
    return builtInModel(model->choices[std::min(i, model->choices.size() - 1)]).value_or(PolygonScene{});
}

SeenScene seeScene(const PolygonScene& scene, const Viewer& eye)
{
    SeenScene s{eye, eye.v(), {}, {}};
    double farthest = eye.near();
    for (std::size_t i = 0; i < scene.polygons.size(); ++i) {
        const Face& f = scene.polygons[i];
        NearCutFace cut = cutAtNearPlane(applyAll(f.vertices, s.v.T), eye.near());
        SeenFace seen{i, cut.outcome, {}, {}, {{}, f.rgb}};
        if (cut.outcome != NearCut::Behind) seen.eye = std::move(cut.vertices);
        for (const Vec3& e : seen.eye) farthest = std::max(farthest, e.z);
        s.faces.push_back(std::move(seen));
    }
    // Z' from 0 at the near plane to 1 at the farthest vertex (a flat scene still gets a range).
    s.depth = {eye.near(), std::max(farthest, 2 * eye.near())};
    for (SeenFace& f : s.faces)
        for (const Vec3& e : f.eye) {
            const Vec2 q{eye.d * e.x / e.z, eye.d * e.y / e.z}; // Ze ≥ near > 0 after the cut
            f.screen.push_back(q);
            f.onScreen.vertices.push_back({q.x, q.y, s.depth.normalised(e.z)});
        }
    return s;
}

std::vector<Face> eyeFaces(const SeenScene& s, std::vector<std::size_t>* polygon)
{
    std::vector<Face> out;
    for (const SeenFace& f : s.faces) {
        if (f.eye.size() < 3) continue;
        out.push_back({f.eye, f.onScreen.rgb});
        if (polygon) polygon->push_back(f.polygon);
    }
    return out;
}

FrameImage FaceLessonProgram::frame(const Params& p, const Scene& scene, std::string_view method, int width,
                                    int height) const
{
    const Viewer eye = viewerOf(p);
    const std::vector<Face> faces = eyeFaces(seeScene(sceneToShow(scene, *this, p), eye));
    const FrameSpec spec{width, height, eye.S, eye.d};
    const FaceFrame shown = method == "raycast" ? raycastFrame(faces, spec) : zbufferFrame(faces, spec);
    FrameImage im{width, height, false, {}};
    im.pixels.reserve(shown.size());
    for (const int k : shown)
        im.pixels.push_back(k >= 0 && static_cast<std::size_t>(k) < faces.size() ? faces[static_cast<std::size_t>(k)].rgb : 0u);
    return im;
}

} // namespace cg
