// What L08–L10 share: a polygon scene seen by L06's eye. Every face in eye coordinates, cut at
// the near plane Ze = d/10 (a face partly behind it would project through the eye, turned
// over), projected to the screen, and with L07's normalised depth Z' at each vertex, so that a
// face stays a plane in (xs, ys, Z') and the thesis's plane equations apply on the screen.
#pragma once

#include "algorithms/near_cut.hpp"
#include "core/face.hpp"
#include "core/program.hpp"
#include "lessons/space_records.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace cg {

struct SeenFace {
    std::size_t polygon = 0;   // its index in the scene
    NearCut cut = NearCut::Whole;
    std::vector<Vec3> eye;     // the part kept, in eye coordinates (empty when behind)
    std::vector<Vec2> screen;  // (d·Xe/Ze, d·Ye/Ze) of each kept vertex
    Face onScreen;             // (xs, ys, Z') of each kept vertex, in the face's colour
};

struct SeenScene {
    Viewer eye;
    ViewingTransform v;
    DepthMap depth;              // K1 = the near plane, K2 = the farthest kept vertex
    std::vector<SeenFace> faces; // every polygon, in scene order
};

// The eye of the parameters theta, phi, D, d, S.
Viewer viewerOf(const Params& p);

// L06's parameters theta, phi, D, d, S, starting at the eye's distance D and the screen's half
// width S, followed by `more` (a lesson's model and its own).
std::vector<ParamSpec> viewParams(double D, double S, std::vector<ParamSpec> more);

// A built-in scene by its id (box, two_boxes, squares, triangles, piercing: models/face_scenes),
// or nothing for an unknown id.
std::optional<PolygonScene> builtInModel(std::string_view id);

// What a lesson of L08–L10 shows: the scene given when it has polygons (a file's), otherwise
// the built-in model its Choice parameter `model` names.
PolygonScene sceneToShow(const Scene& given, const LessonProgram& lesson, const Params& p);

SeenScene seeScene(const PolygonScene& scene, const Viewer& eye);

// The kept faces in eye coordinates, for image space (the faces behind the near plane are left
// out); `polygon` gets, for each, its index in the scene.
std::vector<Face> eyeFaces(const SeenScene& s, std::vector<std::size_t>* polygon = nullptr);

// A lesson of L08–L10: its scene is made of polygons, and its frame is that scene as the eye
// sees it, filled by the z-buffer or the ray cast (§2.3.3), each pixel in its face's colour
// and black where there is none.
class FaceLessonProgram : public LessonProgram {
public:
    Scene defaultScene() const override { return PolygonScene{}; }
    FrameMethods frameMethods() const override { return {{"zbuffer", "raycast"}}; }
    FrameImage frame(const Params& p, const Scene& scene, std::string_view method, int width,
                     int height) const override;
};

} // namespace cg
