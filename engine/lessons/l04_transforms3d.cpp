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

// What every step of a run shares: the house, the viewer of the screen view, the basic turns.
struct Run {
    Recorder& rec;
    const Params& p;
    const Viewer viewer{};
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
    r.drawHouse("transformed", seq, Role::Result);
}

// One basic transform on its own, applied to every vertex of the house.
void singleStep(Run& r, const char* step, const char* name, const Mat4& m, Symbolic sym)
{
    r.rec.beginStep(step);
    r.rec.matrix(name, m, std::move(sym));
    r.frame();
    r.drawHouse("house", Mat4::identity(), Role::Reference);
    r.drawHouse("transformed", m, Role::Result);
}

// A sequence, left factor first: turn about Z, then about X, then move.
void sequenceStep(Run& r)
{
    const Mat4 seq = r.Rz * r.Rx * r.Tt;
    r.rec.beginStep("sequence");
    r.rec.matrix("Rz", r.Rz, rotateZSymbolic("\u03b1"));
    r.rec.matrix("Rx", r.Rx, rotateXSymbolic("\u03b1"));
    r.rec.matrix("Tt", r.Tt, translate3Symbolic("L", "M", "N"));
    r.rec.product("M", seq, {"Rz", "Rx", "Tt"});
    r.rec.answer("M", seq);
    r.frame();
    r.drawHouse("house", Mat4::identity(), Role::Reference);
    r.drawHouse("after_rz", r.Rz, Role::Ghost);
    r.drawHouse("after_rzrx", r.Rz * r.Rx, Role::Ghost);
    r.drawHouse("transformed", seq, Role::Result);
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
        singleStep(r, "reflect_xy", "Rxy", reflectXY(), reflectXYSymbolic());
        singleStep(r, "reflect_yz", "Ryz", reflectYZ(), reflectYZSymbolic());
        singleStep(r, "reflect_xz", "Rxz", reflectXZ(), reflectXZSymbolic());
        singleStep(r, "rotate_z", "Rz", r.Rz, rotateZSymbolic("\u03b1"));
        singleStep(r, "rotate_x", "Rx", r.Rx, rotateXSymbolic("\u03b1"));
        singleStep(r, "rotate_y", "Ry", rotateY(p.at("angle")), rotateYSymbolic("\u03b1"));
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
