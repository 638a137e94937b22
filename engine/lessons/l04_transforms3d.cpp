// L04 · 3D coordinates and 4×4 transforms (§2.2, §2.2.1, fig 2.8): rectangular and spherical
// coordinates both ways; the 4×4 matrix in its three parts; translation, scaling, the three
// reflections, the three rotations and a sequence of them, each applied to the house.
#include "lessons/lessons.hpp"
#include "core/text.hpp"

#include "transforms/spherical.hpp"
#include "transforms/transform3d.hpp"
#include "lessons/space_records.hpp"

#include <cmath>
#include <cstdio>

namespace cg {

namespace {

const std::string kMinus = "\u2212";


class Transforms3dLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L04"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"D", ParamKind::Real, 0, 20, 6, 0.5},
            {"theta", ParamKind::Angle, -360, 360, 40, 5},
            {"phi", ParamKind::Angle, 0, 180, 60, 5},
            {"L", ParamKind::Real, -10, 10, 2, 0.5},
            {"M", ParamKind::Real, -10, 10, 3, 0.5},
            {"N", ParamKind::Real, -10, 10, 1, 0.5},
            {"A", ParamKind::Real, -3, 3, 1.5, 0.1},
            {"E", ParamKind::Real, -3, 3, 1, 0.1},
            {"I", ParamKind::Real, -3, 3, 0.5, 0.1},
            {"angle", ParamKind::Angle, -360, 360, 30, 5},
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
        const Viewer viewer;
        const Wireframe& h = house();
        const std::vector<Vec3>& V = h.vertices;

        // §2.2, fig 2.8: one point in both systems, and the way back.
        const Spherical sph{p.at("D"), p.at("theta"), p.at("phi")};
        const Vec3 P = toRectangular(sph);
        rec.beginStep("coords");
        recordWorldAxes(rec, 5);
        recordScreenEdge(rec, viewer.S);
        rec.scalar("x", P.x, "x = D sin\u03c6 cos\u03b8 = " + formulaNumber(sph.D) + " sin " + formulaNumber(sph.phiDeg) + "\u00b0 cos " + formulaNumber(sph.thetaDeg) + "\u00b0");
        rec.scalar("y", P.y, "y = D sin\u03c6 sin\u03b8 = " + formulaNumber(sph.D) + " sin " + formulaNumber(sph.phiDeg) + "\u00b0 sin " + formulaNumber(sph.thetaDeg) + "\u00b0");
        rec.scalar("z", P.z, "z = D cos\u03c6 = " + formulaNumber(sph.D) + " cos " + formulaNumber(sph.phiDeg) + "\u00b0");
        const SphericalResult back = toSpherical(P);
        rec.scalar("D_back", back.s.D, "D = \u221a(x\u00b2 + y\u00b2 + z\u00b2)");
        rec.scalar("phi_back", back.s.phiDeg, "\u03c6 = atan2(\u221a(x\u00b2 + y\u00b2), z)");
        rec.scalar("theta_back", back.s.thetaDeg, "\u03b8 = atan2(y, x)");
        rec.decision("angles_back", {{"x", P.x}, {"y", P.y}, {"z", P.z}},
                     !back.phiDefined ? "origin" : !back.thetaDefined ? "pole" : "defined");
        record3(rec, "P", {P}, Shape::Markers, Emphasis::Highlight, {"P"});
        const Vec3 foot{P.x, P.y, 0};
        record3(rec, "radius", {{0, 0, 0}, P}, Shape::Segments, Emphasis::Result);
        record3(rec, "construction", {{0, 0, 0}, foot, foot, P}, Shape::Segments, Emphasis::Intermediate);

        // §2.2.1: the three parts of a 4×4 matrix, shown on the sequence's composite.
        const double a = p.at("angle");
        const Mat4 Rz = rotateZ(a), Rx = rotateX(a), Tt = translate3(p.at("L"), p.at("M"), p.at("N"));
        const Mat4 seq = Rz * Rx * Tt;
        rec.beginStep("matrix_parts");
        rec.product("M", seq, {"Rz", "Rx", "Tt"},
                    {"A", "B", "C", "0", "D", "E", "F", "0", "G", "H", "I", "0", "L", "M", "N", "1"});
        recordWorldAxes(rec, 5);
        recordScreenEdge(rec, viewer.S);
        recordWireframe(rec, "house", h, V, Emphasis::Reference, &viewer);
        recordWireframe(rec, "transformed", h, applyAll(V, seq), Emphasis::Result, &viewer);

        // Each basic transform on its own, applied to every vertex of the house.
        auto single = [&](const char* step, const char* name, const Mat4& m, Symbolic sym) {
            rec.beginStep(step);
            rec.matrix(name, m, std::move(sym));
            recordWorldAxes(rec, 5);
        recordScreenEdge(rec, viewer.S);
            recordWireframe(rec, "house", h, V, Emphasis::Reference, &viewer);
            recordWireframe(rec, "transformed", h, applyAll(V, m), Emphasis::Result, &viewer);
        };
        single("translate3", "Tt", Tt, translate3Symbolic("L", "M", "N"));
        single("scale3", "Ts", scale3(p.at("A"), p.at("E"), p.at("I")), scale3Symbolic("A", "E", "I"));
        single("reflect_xy", "Rxy", reflectXY(), reflectXYSymbolic());
        single("reflect_yz", "Ryz", reflectYZ(), reflectYZSymbolic());
        single("reflect_xz", "Rxz", reflectXZ(), reflectXZSymbolic());
        single("rotate_z", "Rz", Rz, rotateZSymbolic("\u03b1"));
        single("rotate_x", "Rx", Rx, rotateXSymbolic("\u03b1"));
        single("rotate_y", "Ry", rotateY(a), rotateYSymbolic("\u03b1"));

        // A sequence, left factor first: turn about Z, then about X, then move.
        rec.beginStep("sequence");
        rec.matrix("Rz", Rz, rotateZSymbolic("\u03b1"));
        rec.matrix("Rx", Rx, rotateXSymbolic("\u03b1"));
        rec.matrix("Tt", Tt, translate3Symbolic("L", "M", "N"));
        rec.product("M", seq, {"Rz", "Rx", "Tt"});
        recordWorldAxes(rec, 5);
        recordScreenEdge(rec, viewer.S);
        recordWireframe(rec, "house", h, V, Emphasis::Reference, &viewer);
        recordWireframe(rec, "after_rz", h, applyAll(V, Rz), Emphasis::Intermediate, &viewer);
        recordWireframe(rec, "after_rzrx", h, applyAll(V, Rz * Rx), Emphasis::Intermediate, &viewer);
        recordWireframe(rec, "transformed", h, applyAll(V, seq), Emphasis::Result, &viewer);
    }
};

} // namespace

const LessonProgram& transforms3dLesson()
{
    static const Transforms3dLesson lesson;
    return lesson;
}

} // namespace cg
