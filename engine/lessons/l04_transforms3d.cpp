// L04 · 3D coordinates and 4×4 transforms (§2.2, §2.2.1, fig 2.8): rectangular and spherical
// coordinates both ways; the 4×4 matrix in its three parts; translation, scaling, the three
// reflections, the three rotations and a sequence of them, each applied to the house.
#include "lessons/lessons.hpp"

#include "core/text.hpp"
#include "lessons/space_records.hpp"
#include "transforms/spherical.hpp"
#include "transforms/transform3d.hpp"

namespace cg {

namespace {

// The eye of the screen view: off the house's diagonal from vertex 0 to vertex 6 (θ ≈ 37°,
// φ ≈ 63°), which would put those two vertices on one point of the picture.
// Nearer than L06's default eye, so that the picture fills more of the screen.
constexpr Viewer kViewer{60, 60, 18, 6, 2};

// The walls and roof: vertices 0–9 are numbered on the drawings and listed in the table (the
// chimney's eight, 10–17, would crowd the numbers into a knot).
constexpr std::size_t kNumbered = 10;

// What every step of a run shares: the house, the viewer of the screen view, the basic turns.
struct Run {
    Recorder& rec;
    const Params& p;
    const Viewer viewer = kViewer;
    const Wireframe& h = cg::house();
    Mat4 Rz, Rx, Tt;

    Run(Recorder& r, const Params& params)
        : rec(r), p(params), Rz(rotateZ(params.at("angle"))), Rx(rotateX(params.at("angle"))),
          Tt(translate3(params.at("L"), params.at("M"), params.at("N")))
    {}
    // The world's axes and the screen's edge: on every step.
    void frame() const
    {
        recordWorldAxes(rec, 5);
        recordScreenEdge(rec, viewer.S);
    }
    void drawHouse(const char* name, const Mat4& m, Role e) const
    {
        recordWireframe(rec, name, h, applyAll(h.vertices, m), e, &viewer);
    }
    // The house moved by m, its vertex numbers in both views, and its vertices as the table
    // `vertices` beside the matrices (rows numbered as the drawing is).
    void drawResult(const Mat4& m) const
    {
        const std::vector<Vec3> at = applyAll(h.vertices, m);
        recordWireframe(rec, "transformed", h, at, Role::Result, &viewer);
        recordVertexNumbers(rec, "transformed_names", {at.begin(), at.begin() + kNumbered}, Role::Result, viewer);
        PointsRecord table{"vertices", 3, {}, Shape::Markers, Role::Result};
        table.table = true;
        for (std::size_t i = 0; i < kNumbered; ++i) table.points.emplace_back(at[i]);
        rec.points(std::move(table));
    }
    // What is drawn in both views: the world view's 3D record and the eye's picture of it.
    void seen(const std::string& name, const std::vector<Vec3>& pts, Shape shape, Role role,
              std::vector<std::string> texts = {}) const
    {
        recordSeen(rec, name, pts, shape, role, viewer, std::move(texts));
    }
};

// §2.2, fig 2.8: one point in both systems, and the way back.
void coordsStep(Run& r)
{
    const Spherical sph{r.p.at("D"), r.p.at("theta"), r.p.at("phi")};
    const Vec3 P = toRectangular(sph);
    const std::string D = formulaNumber(sph.D), phi = formulaNumber(sph.phiDeg) + "\u00b0",
                      theta = formulaNumber(sph.thetaDeg) + "\u00b0";
    r.rec.beginStep("coords");
    r.frame();
    r.rec.scalar("x", P.x, "x = D sin\u03c6 cos\u03b8 = " + D + " sin " + phi + " cos " + theta);
    r.rec.scalar("y", P.y, "y = D sin\u03c6 sin\u03b8 = " + D + " sin " + phi + " sin " + theta);
    r.rec.scalar("z", P.z, "z = D cos\u03c6 = " + D + " cos " + phi);
    const SphericalResult back = toSpherical(P);
    r.rec.scalar("D_back", back.s.D, "D = \u221a(x\u00b2 + y\u00b2 + z\u00b2)");
    r.rec.scalar("phi_back", back.s.phiDeg, "\u03c6 = atan2(\u221a(x\u00b2 + y\u00b2), z)", "\u00b0");
    r.rec.scalar("theta_back", back.s.thetaDeg, "\u03b8 = atan2(y, x)", "\u00b0");
    r.rec.decision("angles_back", {{"x", P.x}, {"y", P.y}, {"z", P.z}},
                   !back.phiDefined     ? "origin"
                   : !back.thetaDefined ? "pole"
                                        : "defined");
    record3(r.rec, "P", {P}, Shape::Markers, Role::Subject, {"P"});
    r.rec.answer("P", {P.x, P.y, P.z});
    const Vec3 foot{P.x, P.y, 0};
    record3(r.rec, "radius", {{0, 0, 0}, P}, Shape::Segments, Role::Result);
    record3(r.rec, "construction", {{0, 0, 0}, foot, foot, P}, Shape::Segments, Role::Reference);
    // θ from +X to the foot in the XY plane, φ from +Z down to P: points a third of D out at
    // the angles between, by the same conversion.
    std::vector<Vec3> theta_arc, phi_arc;
    for (int i = 0; i <= 32; ++i) {
        theta_arc.push_back(toRectangular({sph.D / 3, sph.thetaDeg * i / 32, 90}));
        phi_arc.push_back(toRectangular({sph.D / 3, sph.thetaDeg, sph.phiDeg * i / 32}));
    }
    record3(r.rec, "theta_arc", theta_arc, Shape::Polyline, Role::Result);
    record3(r.rec, "phi_arc", phi_arc, Shape::Polyline, Role::Result);
    record3(r.rec, "angle_names", {1.25 * theta_arc[16], 1.25 * phi_arc[16]}, Shape::Labels, Role::Result,
            {"\u03b8", "\u03c6"});
}

// §2.2.1: the three parts of a 4×4 matrix, shown on the sequence's composite.
void matrixPartsStep(Run& r)
{
    const Mat4 seq = r.Rz * r.Rx * r.Tt;
    r.rec.beginStep("matrix_parts");
    r.rec.product("M", seq, {"Rz", "Rx", "Tt"},
                  {"A", "B", "C", "0", "D", "E", "F", "0", "G", "H", "I", "0", "L", "M", "N", "1"});
    r.frame();
    r.drawHouse("house", Mat4::identity(), Role::Reference);
    r.drawResult(seq);
}

// One basic transform on its own, applied to every vertex of the house.
void singleStep(Run& r, const char* step, const char* name, const Mat4& m, Symbolic sym)
{
    r.rec.beginStep(step);
    r.rec.matrix(name, m, std::move(sym));
    r.frame();
    r.drawHouse("house", Mat4::identity(), Role::Reference);
    r.drawResult(m);
}

// A reflection, with its mirror drawn: the plane through the two axes it names, a little
// larger than the house's floor plan (or wall) on it, as the step's subject.
void reflectStep(Run& r, const char* step, const char* name, const Mat4& m, Symbolic sym,
                 const std::vector<Vec3>& mirror)
{
    singleStep(r, step, name, m, std::move(sym));
    r.seen("mirror", mirror, Shape::Polygon, Role::Subject);
}

// A rotation, with its axis (the subject) and the angle α drawn as the arc that one vertex runs
// along from where it was to where it goes, with the radii to both ends.
void rotateStep(Run& r, const char* step, const char* name, Mat4 (*turn)(double), Symbolic sym, Vec3 axis,
                int vertex)
{
    const double a = r.p.at("angle");
    singleStep(r, step, name, turn(a), std::move(sym));
    r.seen("rotation_axis", {-2 * axis, 6 * axis}, Shape::Segments, Role::Subject);
    const Vec3 v = r.h.vertices[static_cast<std::size_t>(vertex)];
    const Vec3 centre = dot(v, axis) * axis; // the foot of v on the axis
    const std::vector<Vec3> arc = arcOfTurn(v, turn, a);
    r.seen("angle_arc", arc, Shape::Polyline, Role::Result);
    r.seen("angle_radii", {centre, arc.front(), centre, arc.back()}, Shape::Segments, Role::Reference);
    const Vec3 mid = arc[arc.size() / 2];
    r.seen("angle_arc_name", {centre + 1.2 * (mid - centre)}, Shape::Labels, Role::Result, {"\u03b1"});
}

// A sequence, left factor first: turn about Z, then about X, then move.
void sequenceStep(Run& r)
{
    const Mat4 seq = r.Rz * r.Rx * r.Tt;
    r.rec.beginStep("sequence");
    r.rec.matrix("Rz", r.Rz, rotateZSymbolic("\u03b1"));
    r.rec.matrix("Rx", r.Rx, rotateXSymbolic("\u03b1"));
    r.rec.matrix("Tt", r.Tt, translate3Symbolic("L", "M", "N"));
    // Rz(α)·Rx(α) multiplied out, then Tt's bottom row: the closed form of M.
    r.rec.product("M", seq, {"Rz", "Rx", "Tt"},
                  {"cos \u03b1", "sin \u03b1 cos \u03b1", "sin\u00b2\u03b1", "0",
                   "\u2212sin \u03b1", "cos\u00b2\u03b1", "sin \u03b1 cos \u03b1", "0",
                   "0", "\u2212sin \u03b1", "cos \u03b1", "0", "L", "M", "N", "1"});
    r.rec.answer("M", seq);
    r.frame();
    r.drawHouse("house", Mat4::identity(), Role::Reference);
    r.drawHouse("after_rz", r.Rz, Role::Ghost);
    r.drawHouse("after_rzrx", r.Rz * r.Rx, Role::Ghost);
    r.drawResult(seq);
}

class Transforms3dLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L04"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"D", ParamKind::Real, 0, 20, 6, 0.5},    {"theta", ParamKind::Angle, -360, 360, 40, 5},
            {"phi", ParamKind::Angle, 0, 180, 60, 5}, {"L", ParamKind::Real, -10, 10, 2, 0.5},
            {"M", ParamKind::Real, -10, 10, 3, 0.5},  {"N", ParamKind::Real, -10, 10, 1, 0.5},
            {"A", ParamKind::Real, -3, 3, 1.5, 0.1},  {"E", ParamKind::Real, -3, 3, 1, 0.1},
            {"I", ParamKind::Real, -3, 3, 0.5, 0.1},  {"angle", ParamKind::Angle, -360, 360, 30, 5},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"coords",     "matrix_parts", "translate3", "scale3",   "reflect_xy", "reflect_yz",
                "reflect_xz", "rotate_z",     "rotate_x",   "rotate_y", "sequence"};
    }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        rec.setStepDefaults(spaceStep());
        Run r(rec, p);
        coordsStep(r);
        matrixPartsStep(r);
        singleStep(r, "translate3", "Tt", r.Tt, translate3Symbolic("L", "M", "N"));
        singleStep(r, "scale3", "Ts", scale3(p.at("A"), p.at("E"), p.at("I")), scale3Symbolic("A", "E", "I"));
        reflectStep(r, "reflect_xy", "Rxy", reflectXY(), reflectXYSymbolic(),
                    {{-1, -1, 0}, {5, -1, 0}, {5, 4, 0}, {-1, 4, 0}});
        reflectStep(r, "reflect_yz", "Ryz", reflectYZ(), reflectYZSymbolic(),
                    {{0, -1, -1}, {0, 4, -1}, {0, 4, 5}, {0, -1, 5}});
        reflectStep(r, "reflect_xz", "Rxz", reflectXZ(), reflectXZSymbolic(),
                    {{-1, 0, -1}, {5, 0, -1}, {5, 0, 5}, {-1, 0, 5}});
        rotateStep(r, "rotate_z", "Rz", rotateZ, rotateZSymbolic("\u03b1"), {0, 0, 1}, 1);
        rotateStep(r, "rotate_x", "Rx", rotateX, rotateXSymbolic("\u03b1"), {1, 0, 0}, 2);
        rotateStep(r, "rotate_y", "Ry", rotateY, rotateYSymbolic("\u03b1"), {0, 1, 0}, 1);
        sequenceStep(r);
    }
};

} // namespace

const LessonProgram& transforms3dLesson()
{
    static const Transforms3dLesson lesson;
    return lesson;
}

} // namespace cg
