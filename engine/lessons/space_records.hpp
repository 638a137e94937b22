// What the 3D lessons (L04–L06) draw on every step: the world's axes, a wireframe in world
// space (for the world view) and as the eye sees it on the screen (for the screen view), moved
// axes with their names.
#pragma once

#include "core/record.hpp"
#include "models/wireframe.hpp"
#include "transforms/viewing.hpp"

#include <array>
#include <string>
#include <vector>

namespace cg {

// An eye that draws the screen view: the viewing transform, d, and the near plane at which
// edges that reach behind the eye are cut.
struct Viewer {
    double theta = 35, phi = 65, D = 25, d = 6, S = 2;
    ViewingTransform v() const { return eyeFromWorld(theta, phi, D); }
    double near() const { return 0.1 * d; } // Ze = d/10: nothing nearer the eye is drawn
};

// The options of a 3D step: the world view beside the screen view, which fits the screen's edge.
StepOptions spaceStep();

// The X, Y, Z axes from the origin, `length` long, with their names at the tips.
void recordWorldAxes(Recorder& rec, double length);

// `points` as a 3D record (unless not `inWorld`), and, with a viewer, as its 2D screen picture
// under the same name: each edge through T, cut at the near plane, then (d·Xe/Ze, d·Ye/Ze).
void recordEdges(Recorder& rec, const std::string& name, const std::vector<Vec3>& edgePoints, Role role,
                 const Viewer* viewer, bool inWorld = true);

// The same for a wireframe whose vertices are at `at` (the house moved by some matrix).
void recordWireframe(Recorder& rec, const std::string& name, const Wireframe& w, const std::vector<Vec3>& at,
                     Role role, const Viewer* viewer);

// The screen's edge, ±S about the centre in screen units: what the screen view fits.
void recordScreenEdge(Recorder& rec, double S);

// Three arrows from `at` along `axes`, `length` long, named at their tips by `names`
// (`tip` lengths out): the moved axes of L05, the eye's axes of L06.
void recordAxes(Recorder& rec, const std::string& name, Vec3 at, const std::array<Vec3, 3>& axes, double length,
                double tip, Role e, std::vector<std::string> names);

// A 3D point record (markers, arrows, a polygon) with `texts` when given.
void record3(Recorder& rec, const std::string& name, const std::vector<Vec3>& pts, Shape shape, Role role,
             std::vector<std::string> texts = {});

// `pts` in the world view and, as the viewer's eye sees each of them, on the screen under the
// same name (a point at or nearer than the near plane is left out there, with its text): for
// markers, labels and short polylines (an arc) that stay well in front of the eye.
void recordSeen(Recorder& rec, const std::string& name, const std::vector<Vec3>& pts, Shape shape, Role role,
                const Viewer& viewer, std::vector<std::string> texts = {});

// The numbers 0, 1, … of the points `at` (a wireframe's vertices, in the order of its table),
// in both views, as `name` (NAME_names: written in the colour of the drawing NAME).
void recordVertexNumbers(Recorder& rec, const std::string& name, const std::vector<Vec3>& at, Role role,
                         const Viewer& viewer);

// The arc that `p` runs along as `turn(t)` (L04's rotateZ, rotateX, rotateY) turns it from
// t = 0 to t = deg degrees, in `pieces` pieces: the angle of a rotation, drawn.
std::vector<Vec3> arcOfTurn(Vec3 p, Mat4 (*turn)(double), double deg, int pieces = 32);

} // namespace cg
