// L12 · The sphere experiment (§3.1, §3.2, figs 3.5–3.16): the authors' own program, routine by
// routine, for the facet the user picks — New_System's T1, T2, T3; Reflect_Z_Axis;
// Vector_Reflect; Viewpoint; Find_Angle as printed and corrected, with a check that R lands on
// +Y; Viewpoint_Rotate_X_and_Z_New; Projection_and_Adjust beside the direct R̂ · V̂ — then what
// the literal reading gets wrong over all 600 facets, the thesis's normal, a facet lit from
// behind, and routines 8 and 9: the Hercules screen, TonePtr, and the DigiImage card's port
// writes and frame memory.
#include "lessons/lessons.hpp"

#include "algorithms/sphere_experiment.hpp"
#include "algorithms/backface.hpp"
#include "core/angles.hpp"
#include "transforms/transform3d.hpp"
#include "lessons/l12_parts.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace cg {

namespace {

constexpr double kArrow = 1.3; // the length of a direction drawn from endpoint 1

// A direction in a facet's system back in the world: p_new = (p − e)·M, so p − e = p_new·Mᵀ.
Vec3 toWorld(Vec3 v, const Mat4& M)
{
    return {M(0, 0) * v.x + M(0, 1) * v.y + M(0, 2) * v.z, M(1, 0) * v.x + M(1, 1) * v.y + M(1, 2) * v.z,
            M(2, 0) * v.x + M(2, 1) * v.y + M(2, 2) * v.z};
}

// What every step shares: the experiment for all facets and the chosen one.
struct Run {
    Recorder& rec;
    SphereExperiment e;
    int index; // 1…600
    const SphereFacet& f;
    const FindAngleResult& s;
    NewSystem ns;
    Mat4 turn; // T2 · T3: the facet's axes in the world are its columns
    Viewer eye;

    Run(Recorder& r, const SphereExperimentInput& in, int facet)
        : rec(r), e(runSphereExperiment(in)), index(facet), f(e.facets[static_cast<std::size_t>(facet - 1)]),
          s(e.steps[static_cast<std::size_t>(facet - 1)]), ns(newSystem(f)), turn(ns.T2 * ns.T3),
          eye{in.viewTheta, in.viewPhi, in.viewD, e.view.d, e.view.S}
    {}

    void sphere(Role chosen = Role::Subject) const { l12::drawSphere(rec, e, index, eye, chosen, true); }
    // New_System's axes at endpoint 1, in the world.
    void worldAxes(const std::string& name, Role role) const
    {
        recordAxes(rec, name, f.endpoint1, {toWorld({1, 0, 0}, turn), toWorld({0, 1, 0}, turn), toWorld({0, 0, 1}, turn)},
                   0.7, 0.8, role, {"X\u2032", "Y\u2032", "Z\u2032"});
    }
    // Routines 2–6 are drawn as figs 3.8–3.12 draw them, in the facet's own system: its axes from
    // endpoint 1 at the origin and the facet around it; the screen view keeps the sphere.
    void facetSystem(Role axesRole = Role::Reference) const
    {
        l12::drawSphere(rec, e, index, eye, Role::Result, false);
        recordAxes(rec, "facet_axes", {}, {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}, 1.4, 1.55, axesRole,
                   {"X\u2032", "Y\u2032", "Z\u2032"});
        std::vector<Vec3> here;
        for (Vec3 p : f.face.vertices) here.push_back(apply(p, ns.composite()));
        record3(rec, "facet_here", here, Shape::Polygon, Role::Result);
    }
    // The axes after a Find_Angle chain C, in the facet's system: C's columns.
    void turnedAxes(const std::string& name, const Mat4& C, Role role, std::vector<std::string> names) const
    {
        recordAxes(rec, name, {}, {toWorld({1, 0, 0}, C), toWorld({0, 1, 0}, C), toWorld({0, 0, 1}, C)}, 1.0, 1.12, role,
                   std::move(names));
    }
    // An arrow from the origin (endpoint 1) along a direction of the facet's system.
    void arrow(const std::string& name, Vec3 dir, Role role, const std::string& text) const
    {
        record3(rec, name, {{}, kArrow * unitOrZero(dir)}, Shape::Arrows, role);
        record3(rec, name + "_name", {1.12 * kArrow * unitOrZero(dir)}, Shape::Labels, role, {text});
    }
    Vec3 lightHere() const { return apply(e.light, ns.composite()); }
};

void points3(Recorder& rec, const std::string& name, std::vector<Vec3> pts)
{
    PointsRecord p{name, 3, {}, Shape::Labels, Role::Reference};
    for (Vec3 v : pts) p.points.push_back(v);
    p.table = true;
    rec.points(std::move(p));
}

// Fig 3.7: the 600 facets, the chosen one's ring, segment, endpoint 1 and corners.
void modelStep(Run& r)
{
    r.rec.beginStep("model");
    r.rec.scalar("ring", r.f.ring, "\u230a(i \u2212 1) / 20\u230b");
    r.rec.scalar("segment", r.f.segment, "(i \u2212 1) \u2212 20\u00b7r");
    r.rec.scalar("polar", r.f.polarDeg, "180 \u2212 6\u00b7r", "\u00b0");
    r.rec.scalar("azimuth", r.f.azimuthDeg, "\u221290 + 18\u00b7s", "\u00b0");
    points3(r.rec, "corners", r.f.face.vertices);
    const BackfaceTest side = backfaceTest(r.f.face, r.e.view.eye);
    r.rec.decision("facet_side", {{"facet", std::int64_t{r.index}}}, backfaceOutcome(side.side));
    r.sphere();
    record3(r.rec, "endpoint1", {r.f.endpoint1}, Shape::Markers, Role::Subject, {"1"});
    recordWorldAxes(r.rec, 1.5);
}

// Routine 1, figs 3.7–3.9: T1 moves endpoint 1 to the origin, T2 and T3 turn the radius onto +Z.
void newSystemStep(Run& r)
{
    r.rec.beginStep("new_system");
    r.rec.matrix("T1", r.ns.T1, newSystemT1Symbolic());
    r.rec.matrix("T2", r.ns.T2, newSystemT2Symbolic());
    r.rec.matrix("T3", r.ns.T3, newSystemT3Symbolic());
    r.rec.product("T1\u00b7T2\u00b7T3", r.ns.composite(), {"T1", "T2", "T3"});
    r.rec.scalar("theta", r.f.azimuthDeg, "\u221290 + 18\u00b7s", "\u00b0");
    r.rec.scalar("phi", r.f.polarDeg, "180 \u2212 6\u00b7r", "\u00b0");
    // The centre goes to (0, 0, −1) exactly when the radius through endpoint 1 lies along +Z.
    const Vec3 centre = apply(Vec3{}, r.ns.composite()), radius = Vec3{} - centre;
    points3(r.rec, "moved", {apply(r.f.endpoint1, r.ns.composite()), centre});
    const Vec3 u = unitOrZero(radius);
    const bool onZ = std::abs(u.x) <= 1e-9 && std::abs(u.y) <= 1e-9 && u.z > 0;
    r.rec.decision("radius_on_z", {{"x", radius.x}, {"y", radius.y}, {"z", radius.z}}, onZ ? "on_z" : "off_z");
    r.sphere(Role::Result);
    recordWorldAxes(r.rec, 1.5);
    r.worldAxes("facet_axes", Role::Subject);
}

// Routines 2 and 3: the light in the facet's system, its mirror about Z, and R.
void reflectStep(Run& r)
{
    r.rec.beginStep("reflect_z_axis");
    points3(r.rec, "light_points", {r.e.light, apply(r.e.light, r.ns.composite()), r.s.reflectedLight});
    r.facetSystem();
    r.arrow("to_light", r.lightHere(), Role::Ghost, "L");
    r.arrow("mirrored", r.s.R, Role::Subject, "L*");
}

void vectorReflectStep(Run& r)
{
    r.rec.beginStep("vector_reflect");
    points3(r.rec, "R_vector", {r.s.R});
    r.rec.scalar("LdotN", r.s.direct.lightDotN, "L\u0302 \u00b7 N\u0302");
    r.rec.decision("lit_side", {{"facet", std::int64_t{r.index}}}, r.s.direct.lightDotN >= 0 ? "lit" : "behind");
    r.facetSystem();
    r.arrow("to_light", r.lightHere(), Role::Ghost, "L");
    r.arrow("R_arrow", r.s.R, Role::Subject, "R");
}

// Routine 4: the viewpoint from spherical to rectangular, then into the facet's system.
void viewpointStep(Run& r)
{
    r.rec.beginStep("viewpoint");
    const Vec3 v = r.e.view.eye;
    r.rec.scalar("view_x", v.x, "D sin\u03c6 cos\u03b8");
    r.rec.scalar("view_y", v.y, "D sin\u03c6 sin\u03b8");
    r.rec.scalar("view_z", v.z, "D cos\u03c6");
    points3(r.rec, "view_points", {v, r.s.view});
    r.facetSystem();
    r.arrow("R_arrow", r.s.R, Role::Result, "R");
    r.arrow("to_view", r.s.view, Role::Subject, "V");
}

// Routine 5: θ1, θ2, T4, T5 of one reading, and whether the chain takes R onto +Y.
void findAngleStep(Run& r, const FindAngleChain& c, bool corrected)
{
    r.rec.beginStep(corrected ? "find_angle_corrected" : "find_angle");
    const std::string tag = corrected ? "_corrected" : "";
    r.rec.scalar("theta1" + tag, c.angles.theta1Deg, corrected ? "atan2(z, \u221a(x\u00b2 + y\u00b2))" : "atan(z / \u221a(x\u00b2 + y\u00b2))", "\u00b0");
    r.rec.scalar("theta2" + tag, c.angles.theta2Deg, corrected ? "atan2(x, y)" : "atan(x / y)", "\u00b0");
    if (corrected) {
        r.rec.matrix("T5" + tag, c.angles.T5, thesisT5Symbolic());
        r.rec.matrix("T4" + tag, c.angles.T4, thesisT4Symbolic());
        r.rec.product("T5\u00b7T4", c.angles.chain, {"T5", "T4"});
    } else {
        r.rec.matrix("T4", c.angles.T4, thesisT4Symbolic());
        r.rec.matrix("T5", c.angles.T5, thesisT5Symbolic());
        r.rec.product("T4\u00b7T5", c.angles.chain, {"T4", "T5"});
    }
    points3(r.rec, "R_turned" + tag, {r.s.R, c.R});
    const Vec3 u = unitOrZero(c.R);
    const char* outcome = length(c.R) == 0 ? "no_direction" : c.landsOnY() ? "lands" : "misses";
    r.rec.decision("lands_on_y" + tag, {{"x", u.x}, {"y", u.y}, {"z", u.z}}, outcome);
    r.facetSystem(Role::Ghost);
    r.arrow("R_arrow", r.s.R, Role::Result, "R");
    r.turnedAxes("turned_axes" + tag, c.angles.chain, Role::Subject, {"X\u2033", "Y\u2033", "Z\u2033"});
}

// Routine 6: the viewpoint through T1·T2·T3 and each chain.
void viewpointRotateStep(Run& r)
{
    r.rec.beginStep("viewpoint_rotate");
    points3(r.rec, "view_turned", {r.s.view, r.s.thesis.view, r.s.corrected.view});
    r.facetSystem(Role::Ghost);
    r.arrow("R_arrow", r.s.R, Role::Reference, "R");
    r.arrow("to_view", r.s.view, Role::Subject, "V");
    // Only the Y″ of each reading: the axis the level is measured along.
    r.arrow("y_thesis", toWorld({0, 1, 0}, r.s.thesis.angles.chain), Role::Ghost, "Y\u2033");
    r.arrow("y_corrected", toWorld({0, 1, 0}, r.s.corrected.angles.chain), Role::Result, "Y\u2033");
}

// Three grey swatches side by side, each with its name under it.
void swatches(Recorder& rec, const std::string& name, const std::vector<int>& levels, std::vector<std::string> names)
{
    const int n = static_cast<int>(levels.size());
    // Each swatch one pixel, two white ones between them (room for the names under them):
    // 3n − 2 pixels over x from 0 to 3n − 2.
    constexpr int kStep = 3;
    ImageRecord im{name, kStep * n - 2, 1, {}, {0, 0, kStep * n - 2.0, 1}, Role::Result};
    for (int k = 0; k < n; ++k) {
        if (k) im.rgb.insert(im.rgb.end(), kStep - 1, 0xffffff);
        im.rgb.push_back(static_cast<std::uint32_t>(std::clamp(levels[static_cast<std::size_t>(k)], 0, 255)) * 0x010101u);
    }
    rec.image(std::move(im));
    PointsRecord p{name + "_names", 2, {}, Shape::Labels, Role::Subject};
    // Under its swatch's middle, below the axis's tick numbers.
    for (int k = 0; k < n; ++k) p.points.push_back(Vec3{kStep * k + 0.5, -0.65, 0});
    p.texts = std::move(names);
    rec.points(std::move(p));
    const double right = kStep * n - 1.0;
    const std::vector<Vec2> edge = {{-1, -1.1}, {right, -1.1}, {right, 1.3}, {-1, 1.3}, {-1, -1.1}};
    rec.points(name + "_edge", edge, Shape::Polyline, Role::Reference);
    rec.options().fit = {name + "_edge"};
}

// Routine 7: the new Y component of the viewpoint over its length, as a level; and the direct R̂ · V̂.
void projectionStep(Run& r)
{
    r.rec.beginStep("projection_and_adjust");
    r.rec.options().view = ViewKind::Plane;
    r.rec.options().frame = {};
    r.rec.options().fit = {};
    r.rec.scalar("cos_thesis", r.s.thesis.projection.cosine, "y\u2033 / |V\u2033|");
    r.rec.scalar("level_thesis", r.s.thesis.projection.level, "\u230a255\u00b7max(0, cos) + \u00bd\u230b");
    r.rec.scalar("cos_corrected", r.s.corrected.projection.cosine, "y\u2033 / |V\u2033|");
    r.rec.scalar("level_corrected", r.s.corrected.projection.level, "\u230a255\u00b7max(0, cos) + \u00bd\u230b");
    r.rec.scalar("cos_direct", r.s.direct.cosine, "R\u0302 \u00b7 V\u0302");
    r.rec.scalar("level_direct", r.s.direct.level, "\u230a255\u00b7max(0, R\u0302 \u00b7 V\u0302) + \u00bd\u230b");
    r.rec.scalar("level_error", r.s.thesis.projection.level - r.s.direct.level, "");
    const std::vector<int> levels = {r.s.thesis.projection.level, r.s.corrected.projection.level, r.s.direct.level};
    r.rec.answer("level_thesis", {double(levels[0])});
    r.rec.answer("level_corrected", {double(levels[1])});
    r.rec.answer("level_direct", {double(levels[2])});
    swatches(r.rec, "levels", levels,
             {"{swatch.thesis}: " + std::to_string(levels[0]), "{swatch.corrected}: " + std::to_string(levels[1]),
              "{swatch.direct}: " + std::to_string(levels[2])});
}

} // namespace


namespace {

SphereExperimentInput inputOf(const Params& p)
{
    return {p.at("view_theta"), p.at("view_phi"), p.at("view_D"), p.at("light_theta"), p.at("light_phi"),
            p.at("light_D"), p.at("hidden") == 0};
}

class SphereLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L12"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"view_theta", ParamKind::Angle, -360, 360, 0, 1},   {"view_phi", ParamKind::Angle, 0, 180, 90, 1},
            {"view_D", ParamKind::Real, 1.5, 100, 10, 0.5},      {"light_theta", ParamKind::Angle, -360, 360, -45, 1},
            {"light_phi", ParamKind::Angle, 0, 180, 135, 1},     {"light_D", ParamKind::Real, 1.5, 100, 10, 0.5},
            {"facet", ParamKind::Integer, 1, 600, 284, 1},       {"hidden", ParamKind::Choice, 0, 1, 0, 1, {"yes", "no"}},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"model",        "new_system",    "reflect_z_axis", "vector_reflect", "viewpoint", "find_angle",
                "find_angle_corrected", "viewpoint_rotate", "projection_and_adjust", "all_facets", "normals",
                "lit_from_behind", "hercules_screen", "tone_ptr", "port_select", "clear_memory", "copy_tone",
                "show_frame"};
    }

    std::vector<Preset> presets() const override
    {
        auto view = [](double t, double p, double hidden) {
            return Params{{"view_theta", t}, {"view_phi", p}, {"hidden", hidden}};
        };
        auto both = [](double vt, double vp, double lt, double lp) {
            return Params{{"view_theta", vt}, {"view_phi", vp}, {"light_theta", lt}, {"light_phi", lp}, {"hidden", 0}};
        };
        return {{"fig3_5a", view(0, 135, 1)},         {"fig3_5b", view(0, 56, 1)},
                {"fig3_5c", view(0, 135, 0)},         {"fig3_5d", view(0, 56, 0)},
                {"fig3_13a", both(0, 90, -45, 135)},  {"fig3_13b", both(56, 56, 60, 50)},
                {"fig3_13c", both(0, 90, -45, 45)},   {"fig3_13d", both(-45, 120, -45, 135)},
                {"backlit", both(0, 90, 180, 90)}}; // not the thesis's: the light straight behind the sphere
    }

    FrameMethods frameMethods() const override
    {
        return {{"thesis", "corrected", "direct"}, DigiImageCard::side, DigiImageCard::side};
    }

    FrameImage frame(const Params& p, const Scene&, std::string_view method, int, int) const override
    {
        const SphereExperiment e = runSphereExperiment(inputOf(p));
        const std::vector<std::uint8_t> memory = digiImageFrame(e, levelMethodOf(method).value_or(LevelMethod::Thesis));
        return {DigiImageCard::side, DigiImageCard::side, true, {memory.begin(), memory.end()}};
    }

    std::optional<Params> click(const Params& p, const Step& step, Vec2 at) const override
    {
        const auto facet = l12::facetAtClick(runSphereExperiment(inputOf(p)), step, at);
        if (!facet) return std::nullopt;
        Params next = p;
        next["facet"] = *facet;
        return next;
    }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        rec.setStepDefaults(spaceStep());
        const SphereExperimentInput in = inputOf(p);
        Run r(rec, in, static_cast<int>(p.at("facet")));
        modelStep(r);
        newSystemStep(r);
        reflectStep(r);
        vectorReflectStep(r);
        viewpointStep(r);
        findAngleStep(r, r.s.thesis, false);
        findAngleStep(r, r.s.corrected, true);
        viewpointRotateStep(r);
        projectionStep(r);
        l12::allFacetsStep(rec, r.e);
        l12::normalsStep(rec, r.e, r.index, r.eye);
        l12::litFromBehindStep(rec, r.e, in, r.eye);
        l12::herculesStep(rec, r.e, r.index);
        l12::toneStep(rec, r.e, r.index);
        l12::cardSteps(rec, r.e, r.index);
    }
};

} // namespace

const LessonProgram& sphereLesson()
{
    static const SphereLesson lesson;
    return lesson;
}

} // namespace cg
