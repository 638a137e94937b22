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
    void common(const FaceRoles& roles) const { recordFaceScene(rec, scene, seen, roles); }
};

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

// A pair's row of the decision table: how its chain ended, who hides whom where they overlap,
// linked to the step that decided it.
DecisionRecord tableRow(const PairChain& c, int a, int b, std::size_t tests, const std::string& link)
{
    std::string outcome = overlapName(c.overlap);
    if (c.depth)
        outcome = *c.depth == DepthOrder::ANearer   ? "a_hides_b"
                  : *c.depth == DepthOrder::BNearer ? "b_hides_a"
                  : *c.depth == DepthOrder::Same    ? "same"
                                                    : "edge_on";
    return {"pair_result",
            {{"a", std::int64_t{a}}, {"b", std::int64_t{b}}, {"tests", static_cast<std::int64_t>(tests)}},
            outcome,
            link};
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
            const PairChain c =
                pairChain(r.screen[static_cast<std::size_t>(a)], r.screen[static_cast<std::size_t>(b)], r.rec.tracer(), a, b);
            if (!r.rec.tracing()) continue;
            r.rec.underlay(first, context);
            rows.push_back(tableRow(c, a, b, r.rec.steps().size() - first, r.rec.steps().back().id));
        }
    r.rec.setStepDefaults(faceSpaceStep());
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

// A point of a projected edge back on the edge in space: 1/Ze runs linearly across the screen,
// so the screen's fraction u along s0–s1 is t = u·z0 / ((1 − u)·z1 + u·z0) along a–b.
Vec3 onEdgeInSpace(Vec3 a, Vec3 b, double z0, double z1, Vec2 s0, Vec2 s1, Vec2 q)
{
    const Vec2 d = s1 - s0;
    const double len2 = d.x * d.x + d.y * d.y;
    const double u = len2 > 0 ? ((q.x - s0.x) * d.x + (q.y - s0.y) * d.y) / len2 : 0;
    const double t = u * z0 / ((1 - u) * z1 + u * z0);
    return a + t * (b - a);
}

// The visible pieces drawn solid in the world view too, on the faces that were not cut.
void recordVisibleInWorld(const Run& r, const std::vector<EdgePieces>& edges)
{
    std::vector<Vec3> world;
    for (const EdgePieces& e : edges) {
        const SeenFace& f = r.seen.faces[static_cast<std::size_t>(e.face)];
        if (f.cut != NearCut::Whole) continue;
        const auto& v = r.scene.polygons[f.polygon].vertices;
        const std::size_t i = static_cast<std::size_t>(e.edge), j = (i + 1) % v.size();
        for (const Piece& p : e.pieces)
            for (Vec2 q : p) world.push_back(onEdgeInSpace(v[i], v[j], f.eye[i].z, f.eye[j].z, f.screen[i], f.screen[j], q));
    }
    record3(r.rec, "visible", world, Shape::Segments, Role::Result);
}

// Where a visible piece ends inside its edge: a crossing or a piercing, the cuts of the walk.
void recordSplitPoints(Run& r, const std::vector<EdgePieces>& edges)
{
    PointsRecord cuts{"split_points", 2, {}, Shape::Markers, Role::Subject};
    for (const EdgePieces& e : edges) {
        const auto& s = r.seen.faces[static_cast<std::size_t>(e.face)].screen;
        const Vec2 a = s[static_cast<std::size_t>(e.edge)], b = s[(static_cast<std::size_t>(e.edge) + 1) % s.size()];
        for (const Piece& p : e.pieces)
            for (Vec2 q : p)
                if (manhattan(Vec3{q.x, q.y, 0}, Vec3{a.x, a.y, 0}) > 1e-9 && manhattan(Vec3{q.x, q.y, 0}, Vec3{b.x, b.y, 0}) > 1e-9) {
                    cuts.points.emplace_back(Vec3{q.x, q.y, 0});
                    cuts.texts.emplace_back(); // marked, not labelled: the values list them
                }
    }
    if (!cuts.points.empty()) r.rec.points(std::move(cuts));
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
    if (!r.rec.tracing()) return;
    recordVisibleInWorld(r, edges);
    recordSplitPoints(r, edges);
}

class HiddenLinesLesson final : public FaceLessonProgram {
public:
    std::string_view id() const override { return "L09"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = viewParams(
            15, 2, {{"model", ParamKind::Choice, 0, 4, 0, 1, {"squares", "triangles", "piercing", "two_boxes", "box"}}});
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"scene",          "near_plane",         "backfaces", "pair_minimax", "pair_intersections",
                "pair_containment", "pair_depth",       "table",     "visible"};
    }


    void run(const Params& p, const Scene& scene, Recorder& rec) const override
    {
        rec.setStepDefaults(faceSpaceStep());
        Run r(rec, sceneToShow(scene, *this, p), viewerOf(p));
        everyEdgeStep(rec, r.scene, r.seen);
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
