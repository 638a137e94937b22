// L09 · Which polygon hides which (§2.3.2, figs 2.16–2.20): back faces first, then for each
// pair of front faces the chain of fig 2.17 (minimax, intersections in both forms, containment
// in both forms, depth by plane equations), a decision table of every pair, and at the end each
// front edge drawn only where it is visible, split where a face pierces another.
#include "lessons/lessons.hpp"

#include "algorithms/hidden_lines.hpp"
#include "algorithms/pair_chain.hpp"
#include "lessons/face_records.hpp"
#include "lessons/face_view.hpp"

#include <algorithm>
#include <string>

namespace cg {

namespace {

// The pair steps show the screen alone, fitted to the two faces.
StepOptions pairStep()
{
    StepOptions o;
    o.view = ViewKind::Plane;
    return o;
}

// What every step of a run shares: the scene, the eye, the faces on the screen, the verdicts.
struct Run {
    Recorder& rec;
    PolygonScene scene;
    SeenScene seen;
    EyeFrame f;
    std::vector<BackfaceTest> sides;
    std::vector<int> front;         // the front faces in front of the near plane, by scene index
    std::vector<Face> onScreen;     // every face as (xs, ys, Z′), by scene index
    std::vector<ScreenFace> screen; // the same as the screen tests use them

    Run(Recorder& r, const PolygonScene& s, const Viewer& eye)
        : rec(r), scene(s), seen(seeScene(s, eye)), f(eyeFrame(seen.v))
    {
        for (std::size_t i = 0; i < scene.polygons.size(); ++i) {
            sides.push_back(backfaceTest(scene.polygons[i], f.at));
            onScreen.push_back(seen.faces[i].onScreen);
            if (sides[i].side == FaceSide::Front && seen.faces[i].screen.size() >= 3) front.push_back(static_cast<int>(i));
        }
        // A face behind the near plane has no outline; it is never front, so a blank stands in.
        for (const Face& face : onScreen) screen.push_back(face.vertices.size() >= 3 ? screenFaceOf(face) : ScreenFace{});
    }
    bool isFront(std::size_t i) const { return std::find(front.begin(), front.end(), static_cast<int>(i)) != front.end(); }
    void common(const FaceRoles& roles) const
    {
        recordWorldAxes(rec, 2);
        recordScreenEdge(rec, seen.eye.S);
        record3(rec, "eye_position", {f.at}, Shape::Markers, Role::Reference, {"E"});
        recordFaces(rec, scene, seen, roles);
    }
};

// Every edge drawn (fig 2.16): which parts should not be seen?
void sceneStep(Run& r)
{
    r.rec.beginStep("scene");
    r.rec.scalar("face_count", static_cast<double>(r.scene.polygons.size()));
    r.common(FaceRoles(r.scene.polygons.size(), Role::Result));
    recordFaceNumbers(r.rec, r.scene, r.seen);
}

// L08's test on every face at once: the back faces go and hide nothing afterwards.
void backfacesStep(Run& r)
{
    r.rec.beginStep("backfaces");
    FaceRoles roles(r.scene.polygons.size(), Role::Result);
    for (std::size_t i = 0; i < roles.size(); ++i) {
        if (r.seen.faces[i].cut == NearCut::Behind) continue;
        backfaceTest(r.scene.polygons[i], r.f.at, r.rec.tracer(), static_cast<int>(i));
        if (!r.isFront(i)) roles[i] = Role::Discarded;
    }
    r.rec.scalar("front_count", static_cast<double>(r.front.size()));
    r.common(roles);
    recordFaceNumbers(r.rec, r.scene, r.seen);
}

// Under each pair's steps: the other front faces, faint, and every face's number.
std::vector<Record> pairContext(const Run& r, Role role = Role::Reference)
{
    Recorder under;
    std::vector<Vec2> edges;
    PointsRecord numbers{"face_numbers", 2, {}, Shape::Labels, Role::Reference};
    for (int i : r.front) {
        const auto& s = r.seen.faces[static_cast<std::size_t>(i)].screen;
        Vec2 c;
        for (std::size_t k = 0; k < s.size(); ++k) {
            edges.insert(edges.end(), {s[k], s[(k + 1) % s.size()]});
            c = c + (1.0 / static_cast<double>(s.size())) * s[k];
        }
        numbers.points.emplace_back(Vec3{c.x, c.y, 0});
        numbers.texts.push_back(std::to_string(i));
    }
    under.points("front_faces", edges, Shape::Segments, role);
    under.points(std::move(numbers));
    return under.steps().empty() ? std::vector<Record>{} : under.steps().front().records;
}

// One row of the decision table: a step's deciding decision, linked to that step.
void tableRows(const Step& s, std::vector<DecisionRecord>& rows)
{
    for (const Record& rec : s.records)
        if (const auto* d = std::get_if<DecisionRecord>(&rec)) {
            // The slope form and the angle sum are shown beside the deciding forms, not in the table.
            if (d->test == "intersection_slope" || d->test == "containment_angle") continue;
            if (d->test == "intersection" && d->outcome != "cross") continue;
            DecisionRecord row = *d;
            row.link = s.id;
            rows.push_back(std::move(row));
        }
}

// The chain of fig 2.17 for every pair of front faces, each test a step.
std::vector<DecisionRecord> pairSteps(Run& r)
{
    std::vector<DecisionRecord> rows;
    const std::vector<Record> context = r.rec.tracing() ? pairContext(r) : std::vector<Record>{};
    r.rec.setStepDefaults(pairStep());
    for (std::size_t i = 0; i < r.front.size(); ++i)
        for (std::size_t j = i + 1; j < r.front.size(); ++j) {
            const int a = r.front[i], b = r.front[j];
            const std::size_t first = r.rec.steps().size();
            pairChain(r.screen[static_cast<std::size_t>(a)], r.screen[static_cast<std::size_t>(b)], r.rec.tracer(), a, b);
            r.rec.underlay(first, context);
            for (std::size_t k = first; k < r.rec.steps().size(); ++k) tableRows(r.rec.steps()[k], rows);
        }
    r.rec.setStepDefaults(spaceStep());
    return rows;
}

// Every pair, test and outcome in one list; a row goes to its step.
void tableStep(Run& r, std::vector<DecisionRecord> rows)
{
    r.rec.beginStep("table");
    r.rec.options().view = ViewKind::Plane;
    r.rec.scalar("pair_count", static_cast<double>(r.front.size() * (r.front.size() - 1) / 2));
    for (DecisionRecord& d : rows) r.rec.decision(std::move(d));
    for (const Record& c : pairContext(r, Role::Result))
        if (const auto* q = std::get_if<PointsRecord>(&c)) r.rec.points(*q);
}

// Each front edge only where it is visible; the hidden parts are what is left of the dashed edges.
void visibleStep(Run& r)
{
    r.rec.beginStep("visible");
    FaceRoles roles(r.scene.polygons.size(), Role::Discarded);
    for (int i : r.front) roles[static_cast<std::size_t>(i)] = Role::Ghost;
    r.common(roles);
    const std::vector<EdgePieces> edges = hiddenLines(r.onScreen, r.front, r.rec.tracer());
    double pieces = 0;
    for (const EdgePieces& e : edges) pieces += static_cast<double>(e.pieces.size());
    r.rec.scalar("visible_pieces", pieces);
    r.rec.answer("visible_pieces", {pieces});
}

class HiddenLinesLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L09"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"theta", ParamKind::Angle, -360, 360, -60, 5}, {"phi", ParamKind::Angle, 0, 180, 65, 5},
            {"D", ParamKind::Real, 0.5, 100, 15, 0.5},      {"d", ParamKind::Real, 0.1, 50, 6, 0.1},
            {"S", ParamKind::Real, 0.1, 50, 2, 0.1},
            {"model", ParamKind::Choice, 0, 4, 0, 1, {"squares", "triangles", "piercing", "two_boxes", "box"}},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"scene",          "near_plane",         "backfaces", "pair_minimax", "pair_intersections",
                "pair_containment", "pair_depth",       "table",     "visible"};
    }

    Scene defaultScene() const override { return PolygonScene{}; }

    void run(const Params& p, const Scene& scene, Recorder& rec) const override
    {
        rec.setStepDefaults(spaceStep());
        Run r(rec, sceneToShow(scene, *this, p), viewerOf(p));
        sceneStep(r);
        nearPlaneStep(rec, r.scene, r.seen);
        backfacesStep(r);
        std::vector<DecisionRecord> rows = pairSteps(r);
        if (rec.tracing()) tableStep(r, std::move(rows));
        visibleStep(r);
    }
};

} // namespace

const LessonProgram& hiddenLinesLesson()
{
    static const HiddenLinesLesson lesson;
    return lesson;
}

} // namespace cg
