// L08 · Back faces (§2.3.1, fig 2.15): a one-sided face whose normal n = u × v points away
// from the eye (n · l > 0, l from the eye to the face) cannot be seen. One step per face, the
// faces found to be back ones dashed until the step that removes them. For one convex object
// that alone removes the hidden lines (figs 3.2, 3.3); for two objects it does not (fig 3.4).
#include "lessons/lessons.hpp"

#include "algorithms/backface.hpp"
#include "core/text.hpp"
#include "lessons/face_records.hpp"
#include "lessons/face_view.hpp"

#include <algorithm>
#include <string>

namespace cg {

namespace {

// "nx·lx + ny·ly + nz·lz" with the numbers, a negative factor in brackets.
std::string dotFormula(Vec3 a, Vec3 b)
{
    auto f = [](double v) {
        std::string s = formulaNumber(v);
        if (v < 0) s.insert(0, 1, '(').push_back(')');
        return s;
    };
    return f(a.x) + "\u00b7" + f(b.x) + " + " + f(a.y) + "\u00b7" + f(b.y) + " + " + f(a.z) + "\u00b7" + f(b.z);
}

// What every step of a run shares: the scene, the eye, each face's test once decided.
struct Run {
    Recorder& rec;
    PolygonScene scene;
    SeenScene seen;
    EyeFrame f;
    std::vector<BackfaceTest> tests;
    std::vector<bool> decided;

    Run(Recorder& r, const PolygonScene& s, const Viewer& eye)
        : rec(r), scene(s), seen(seeScene(s, eye)), f(eyeFrame(seen.v)), decided(s.polygons.size(), false)
    {
        for (const Face& face : scene.polygons) tests.push_back(backfaceTest(face, f.at));
    }
    // The faces by what the walk knows of them: back ones dashed once decided.
    FaceRoles roles(int subject) const
    {
        FaceRoles out(scene.polygons.size(), Role::Reference);
        for (std::size_t i = 0; i < out.size(); ++i)
            if (decided[i] && tests[i].side == FaceSide::Back) out[i] = Role::Ghost;
        if (subject >= 0) out[static_cast<std::size_t>(subject)] = Role::Subject;
        return out;
    }
    void common(const FaceRoles& roles) const { recordFaceScene(rec, scene, seen, roles); }
};

// u, v, n = u × v on the face, l from the eye to its first vertex, and the sign of n · l.
void faceStep(Run& r, std::size_t i)
{
    const std::string n = std::to_string(i);
    const Face& face = r.scene.polygons[i];
    r.rec.beginStep("face_" + n, "face", {{"polygon", n}});
    const BackfaceTest t = backfaceTest(face, r.f.at, r.rec.tracer(), static_cast<int>(i));
    recordVectorTable(r.rec, "vectors", {t.u, t.v, t.n, t.l});
    r.rec.scalar("n_dot_l", t.nDotL, "n \u00b7 l = " + dotFormula(t.n, t.l));
    r.common(r.roles(static_cast<int>(i)));
    recordFaceVectors(r.rec, face, t, r.f.at);
    const std::string outcome = std::string("{outcome.") + backfaceOutcome(t.side) + "}";
    recordVerdict(r.rec, face, r.seen.faces[i], "n \u00b7 l = " + formulaNumber(t.nDotL) + " \u2192 " + outcome, outcome);
    r.decided[i] = true;
}

// The back faces go; what is left is what the eye can see of one convex object (fig 3.3).
void removedStep(Run& r)
{
    r.rec.beginStep("removed");
    int front = 0, back = 0, edgeOn = 0;
    FaceRoles roles(r.scene.polygons.size(), Role::Result);
    for (std::size_t i = 0; i < roles.size(); ++i) {
        const FaceSide s = r.tests[i].side;
        (s == FaceSide::Front ? front : s == FaceSide::Back ? back : edgeOn) += 1;
        if (s != FaceSide::Front) roles[i] = Role::Discarded;
    }
    r.rec.scalar("face_count", static_cast<double>(r.scene.polygons.size()));
    r.rec.scalar("front_count", front);
    r.rec.scalar("back_count", back);
    r.rec.scalar("edge_on_count", edgeOn);
    r.rec.answer("front_count", {static_cast<double>(front)});
    r.rec.answer("back_count", {static_cast<double>(back)});
    r.common(roles);
}

class BackfaceLesson final : public FaceLessonProgram {
public:
    std::string_view id() const override { return "L08"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs =
            viewParams(15, 2, {{"model", ParamKind::Choice, 0, 1, 0, 1, {"box", "two_boxes"}}});
        return specs;
    }

    std::vector<std::string> stepKinds() const override { return {"scene", "near_plane", "face", "removed"}; }


    void run(const Params& p, const Scene& scene, Recorder& rec) const override
    {
        rec.setStepDefaults(faceSpaceStep());
        Run r(rec, sceneToShow(scene, *this, p), viewerOf(p));
        everyEdgeStep(rec, r.scene, r.seen);
        nearPlaneStep(rec, r.scene, r.seen);
        for (std::size_t i = 0; i < r.scene.polygons.size(); ++i)
            if (r.seen.faces[i].cut != NearCut::Behind) faceStep(r, i);
        removedStep(r);
    }
};

} // namespace

const LessonProgram& backfaceLesson()
{
    static const BackfaceLesson lesson;
    return lesson;
}

} // namespace cg
