// The lesson programs: parameters, steps and L01's records for the default values.
#include "lessons/lessons.hpp"
#include "transforms/transform2d.hpp"
#include "records.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <gtest/gtest.h>

namespace cg {

using namespace test;

TEST(LessonPrograms, RegistryFindsL01)
{
    ASSERT_NE(findLessonProgram("L01"), nullptr);
    EXPECT_EQ(findLessonProgram("L99"), nullptr);
}

TEST(LessonPrograms, EveryStepOfARunIsOfADeclaredKind)
{
    for (const LessonProgram* p : lessonPrograms()) {
        Recorder rec;
        p->run(p->defaults(), p->defaultScene(), rec);
        const auto kinds = p->stepKinds();
        ASSERT_FALSE(rec.steps().empty()) << p->id();
        for (const Step& s : rec.steps())
            EXPECT_NE(std::find(kinds.begin(), kinds.end(), s.kind), kinds.end()) << p->id() << " " << s.kind;
        for (const ParamSpec& spec : p->params()) {
            EXPECT_LE(spec.min, spec.defaultValue) << spec.name;
            EXPECT_LE(spec.defaultValue, spec.max) << spec.name;
            if (spec.log) EXPECT_GT(spec.min, 0) << spec.name; // a slider in equal ratios starts above 0
        }
    }
}

TEST(LessonPrograms, ParameterChecks)
{
    const LessonProgram& p = transforms2dLesson();
    EXPECT_EQ(p.check("theta", 45), ParamProblem::None);
    EXPECT_EQ(p.check("theta", 361), ParamProblem::OutOfRange);
    EXPECT_EQ(p.check("count", 2.5), ParamProblem::NotAnInteger);
    EXPECT_EQ(p.check("mu", 1.0), ParamProblem::OutOfRange);
    EXPECT_EQ(p.check("mu", std::nan("")), ParamProblem::NotFinite);
    EXPECT_EQ(p.check("nothing", 1), ParamProblem::Unknown);
    const Params given = p.withDefaults({{"theta", 90}, {"bogus", 1}});
    EXPECT_EQ(given.at("theta"), 90);
    EXPECT_EQ(given.at("L"), 3);
    EXPECT_EQ(given.count("bogus"), 0u);
}

TEST(L01, CompositeStepHasT1T2T3AndTheirProduct)
{
    // θ = 90, L = 3, M = 2, worked by hand: T1 = translate(3, 2), T2 = [[0, 1], [−1, 0]],
    // T3 = translate(−3, −2), T's bottom row (L cosθ − M sinθ − L, L sinθ + M cosθ − M) = (−5, 1).
    Recorder rec;
    const LessonProgram& p = transforms2dLesson();
    p.run(p.withDefaults({{"theta", 90}, {"L", 3}, {"M", 2}}), NoScene{}, rec);
    const Step* s = findStep(rec.steps(), "composite_t3");
    ASSERT_NE(s, nullptr);
    const MatrixRecord *T1 = findMatrix(*s, "T1"), *T2 = findMatrix(*s, "T2"), *T3 = findMatrix(*s, "T3"),
                       *T = findMatrix(*s, "T");
    ASSERT_TRUE(T1 && T2 && T3 && T);
    EXPECT_EQ(T1->values, (std::vector<double>{1, 0, 0, 0, 1, 0, 3, 2, 1}));
    EXPECT_EQ(T2->values, (std::vector<double>{0, 1, 0, -1, 0, 0, 0, 0, 1}));
    EXPECT_EQ(T3->values, (std::vector<double>{1, 0, 0, 0, 1, 0, -3, -2, 1}));
    EXPECT_EQ(T->values, (std::vector<double>{0, 1, 0, -1, 0, 0, -5, 1, 1}));
    EXPECT_EQ(T->factors, (std::vector<std::string>{"T1", "T2", "T3"}));
    EXPECT_EQ(T1->symbolic.at(6), "L");
    EXPECT_EQ(T3->symbolic.at(6), "\u2212L");
}

TEST(L01, FixedPointDecisionsNameMinusLMAsFixed)
{
    Recorder rec;
    const LessonProgram& p = transforms2dLesson();
    p.run(p.withDefaults({{"theta", 30}, {"L", 3}, {"M", 2}}), NoScene{}, rec);
    const Step* s = findStep(rec.steps(), "fixed_point");
    ASSERT_NE(s, nullptr);
    std::vector<std::string> outcomes;
    for (const Record& r : s->records)
        if (const auto* d = std::get_if<DecisionRecord>(&r)) outcomes.push_back(d->outcome);
    EXPECT_EQ(outcomes, (std::vector<std::string>{"fixed", "moved"}));
}

TEST(L01, NestManyDrawsCountPlusOneSquares)
{
    Recorder rec;
    const LessonProgram& p = transforms2dLesson();
    p.run(p.withDefaults({{"count", 7}}), NoScene{}, rec);
    const Step* s = findStep(rec.steps(), "nest_many");
    ASSERT_NE(s, nullptr);
    const PointsRecord* squares = pointsOf(*s, "squares");
    ASSERT_NE(squares, nullptr);
    EXPECT_EQ(squares->group, 4);
    EXPECT_EQ(squares->points.size(), 8u * 4u);
    // The followed corner p, p·N, …, p·N⁷: one point per square, each a square's first corner.
    const PointsRecord* path = pointsOf(*s, "corner_path");
    ASSERT_NE(path, nullptr);
    ASSERT_EQ(path->points.size(), 8u);
    for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(path->points[k], squares->points[4 * k]);
}

TEST(L01, EveryStepFollowsTheFirstVertexAsARow)
{
    // θ = 90, L = 3, M = 2, sx = 2, sy = 0.5, worked by hand for p = (1, 1):
    // S: (2, 0.5); RefY: (−1, 1); RefX: (1, −1); R: (−1, 1); +(L, M): (4, 3); T1·T2: (4, 3) turned
    // 90° = (−3, 4); T: (−6, 2); A = turn about (3, 2): (1, 1) − (3, 2) = (−2, −1) turned 90° is
    // (1, −2), so (4, 0); scaling about (−3, −2): (−3 + 2·4, −2 + 0.5·3) = (5, −0.5).
    const auto steps = runLesson("L01", {{"theta", 90}, {"L", 3}, {"M", 2}, {"sx", 2}, {"sy", 0.5}});
    const std::vector<std::tuple<std::string, double, double, std::vector<std::string>>> want = {
        {"scale", 2, 0.5, {"p", "S"}},          {"reflect_y", -1, 1, {"p", "RefY"}},
        {"reflect_x", 1, -1, {"p", "RefX"}},    {"rotate", -1, 1, {"p", "R"}},
        {"translate_add", 4, 3, {}},            {"homogeneous", 4, 3, {"p", "Tt"}},
        {"composite_t1", 4, 3, {"p", "T1"}},    {"composite_t2", -3, 4, {"p", "T1", "T2"}},
        {"composite_t3", -6, 2, {"p", "T"}},    {"fixed_point", -6, 2, {"p", "T"}},
        {"about_lm", 4, 0, {"p", "A"}},         {"scale_about", 5, -0.5, {"p", "T"}},
    };
    for (const auto& [id, x, y, factors] : want) {
        const Step* s = findStep(steps, id);
        ASSERT_NE(s, nullptr) << id;
        const MatrixRecord *p = findMatrix(*s, "p"), *q = findMatrix(*s, "p\u2032");
        ASSERT_TRUE(p && q) << id;
        EXPECT_EQ(p->rows, 1);
        EXPECT_EQ(p->values[0], 1);
        EXPECT_EQ(p->values[1], 1);
        EXPECT_EQ(q->factors, factors) << id;
        EXPECT_EQ(q->symbolic.size(), q->values.size()) << id;
        EXPECT_NEAR(q->values[0], x, 1e-12) << id;
        EXPECT_NEAR(q->values[1], y, 1e-12) << id;
        // The 3×3 steps write p as [x y 1].
        const bool homogeneous = !factors.empty() && factors[1] != "S" && factors[1] != "R" && factors[1].rfind("Ref", 0) != 0;
        EXPECT_EQ(p->cols, homogeneous ? 3 : 2) << id;
    }
    // The nest follows the first square's corner (−3, −3): μ = 0.1 takes it 0.1 along the edge
    // to (5, −3), to (−2.2, −3).
    const Step* nest = findStep(steps, "nest_one");
    EXPECT_EQ(findMatrix(*nest, "p")->values, (std::vector<double>{-3, -3, 1}));
    EXPECT_NEAR(findMatrix(*nest, "p\u2032")->values[0], -2.2, 1e-12);
    EXPECT_NEAR(findMatrix(*nest, "p\u2032")->values[1], -3, 1e-12);
    EXPECT_EQ(findMatrix(*findStep(steps, "nest_many"), "p\u2032")->factors,
              (std::vector<std::string>{"p", "N\u00b9\u2075"})); // N¹⁵ for count = 15
}

TEST(L01, ReflectionsNumberTheVerticesAndReverseTheOutline)
{
    // The F's area is 7 (stem 1 × 4, middle arm 1 × 1, top arm 2 × 1): +7 counter-clockwise.
    const auto steps = runLesson("L01");
    for (const char* id : {"reflect_y", "reflect_x"}) {
        const Step* s = findStep(steps, id);
        ASSERT_NE(s, nullptr);
        auto flat = [](const PointsRecord& r) {
            std::vector<Vec2> out;
            for (const auto& q : r.points) out.push_back({q->x, q->y});
            return out;
        };
        EXPECT_NEAR(signedArea(flat(*pointsOf(*s, "figure"))), 7, 1e-12) << id;
        EXPECT_NEAR(signedArea(flat(*pointsOf(*s, "reflected"))), -7, 1e-12) << id;
        for (const char* names : {"figure_names", "reflected_names"}) {
            const PointsRecord* n = pointsOf(*s, names);
            ASSERT_NE(n, nullptr) << id << " " << names;
            ASSERT_EQ(n->texts.size(), 10u);
            EXPECT_EQ(n->texts[1], "2");
            EXPECT_EQ(n->texts[9], "10");
        }
        EXPECT_EQ(pointsOf(*s, "figure_names")->texts[0], "1 (p)");
        EXPECT_EQ(pointsOf(*s, "reflected_names")->texts[0], "1 (p\u2032)");
        // And the way each runs, in words, decided by the sign of its area.
        EXPECT_EQ(pointsOf(*s, "figure_name")->texts, (std::vector<std::string>{"\u21ba {winding.ccw}"}));
        EXPECT_EQ(pointsOf(*s, "reflected_name")->texts, (std::vector<std::string>{"\u21bb {winding.cw}"}));
        // One direction arrow per edge, on each outline: ten pairs, drawn under the outline's name.
        int arrows = 0;
        for (const Record& r : s->records)
            if (const auto* p = std::get_if<PointsRecord>(&r); p && p->shape == Shape::Arrows) {
                EXPECT_EQ(p->points.size(), 20u);
                EXPECT_TRUE(p->name == "figure" || p->name == "reflected");
                ++arrows;
            }
        EXPECT_EQ(arrows, 2);
    }
}

TEST(L01, TheTurnsAreDrawnWithTheirArcAndRadii)
{
    // θ = 30, L = 3, M = 2. Rotate: (1, 1) about the origin, radius √2. composite_t2: (4, 3) about
    // the origin, radius 5. fixed_point: (1, 1) about (−3, −2), radius 5, to (1, 1)·T.
    const auto steps = runLesson("L01", {{"theta", 30}, {"L", 3}, {"M", 2}});
    const double c = std::sqrt(3.0) / 2, s = 0.5;
    const std::vector<std::tuple<std::string, Vec2, Vec2, Vec2>> want = {
        {"rotate", {0, 0}, {1, 1}, {c - s, s + c}},
        {"composite_t2", {0, 0}, {4, 3}, {4 * c - 3 * s, 4 * s + 3 * c}},
        {"fixed_point", {-3, -2}, {1, 1}, {-3 + 4 * c - 3 * s, -2 + 4 * s + 3 * c}},
        {"about_lm", {3, 2}, {1, 1}, {3 - 2 * c + s, 2 - 2 * s - c}},
    };
    for (const auto& [id, centre, from, to] : want) {
        const Step* st = findStep(steps, id);
        const PointsRecord *arc = pointsOf(*st, "turn"), *radii = pointsOf(*st, "radii");
        ASSERT_TRUE(arc && radii) << id;
        EXPECT_EQ(arc->role, Role::Subject);
        EXPECT_EQ(arc->shape, Shape::Polyline);
        const double r = length(from - centre);
        for (const auto& q : arc->points) EXPECT_NEAR(length(Vec2{q->x, q->y} - centre), r, 1e-12) << id;
        EXPECT_NEAR(arc->points.front()->x, from.x, 1e-12) << id;
        EXPECT_NEAR(arc->points.back()->x, to.x, 1e-12) << id;
        EXPECT_NEAR(arc->points.back()->y, to.y, 1e-12) << id;
        ASSERT_EQ(radii->points.size(), 4u);
        EXPECT_NEAR(radii->points[0]->x, centre.x, 1e-12);
        EXPECT_NEAR(radii->points[3]->y, to.y, 1e-12);
        EXPECT_EQ(pointsOf(*st, "turn_name")->texts, (std::vector<std::string>{"\u03b8 = 30\u00b0"}));
    }
}

TEST(L05, MovedAxesGiveTheInverseAndThePrintedMatrixLosesX)
{
    const auto steps = runLesson("L05", {});
    const Step* move = findStep(steps, "move_axes");
    ASSERT_NE(move, nullptr);
    EXPECT_EQ(outcomeOf(*move, "printed_matrix"), "loses_x");
    // P = (5, 4, 2), origin moved to (3, 2, 1): P's new coordinates (2, 2, 1).
    const DecisionRecord* d = decisionOf(*move, "new_coordinates");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(inputOf(*d, "x_new"), 2);
    EXPECT_EQ(inputOf(*d, "y_new"), 2);
    EXPECT_EQ(inputOf(*d, "z_new"), 1);
    EXPECT_EQ(outcomeOf(*findStep(steps, "turn_points"), "same_numbers"), "equal");
}

// Every record of `name` on step s (a drawing has one in the world view, one on the screen).
static std::vector<const PointsRecord*> allPoints(const Step& s, const std::string& name)
{
    std::vector<const PointsRecord*> out;
    for (const Record& r : s.records)
        if (const auto* p = std::get_if<PointsRecord>(&r); p && p->name == name) out.push_back(p);
    return out;
}

TEST(L04, SequenceMatrixHasItsClosedFormAndFactors)
{
    // α = 90, L = M = N = 0, worked by hand: Rz then Rx sends (x, y, z) to (−y, −z, x), so
    // M's rows are (0, 0, 1), (−1, 0, 0), (0, −1, 0); the closed form's rows at sin = 1, cos = 0.
    const auto steps = runLesson("L04", {{"angle", 90}, {"L", 0}, {"M", 0}, {"N", 0}});
    const MatrixRecord* M = findMatrix(*findStep(steps, "sequence"), "M");
    ASSERT_NE(M, nullptr);
    EXPECT_EQ(M->factors, (std::vector<std::string>{"Rz", "Rx", "Tt"}));
    ASSERT_EQ(M->symbolic.size(), 16u);
    EXPECT_EQ(M->symbolic[1], "sin \u03b1 cos \u03b1");
    EXPECT_EQ(M->symbolic[2], "sin\u00b2\u03b1");
    EXPECT_EQ(M->symbolic[5], "cos\u00b2\u03b1");
    EXPECT_EQ(M->symbolic[12], "L");
    const double want[12] = {0, 0, 1, 0, -1, 0, 0, 0, 0, -1, 0, 0};
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(M->values[static_cast<std::size_t>(i)], want[i], 1e-12) << i;
    // α = 30, (L, M, N) = (2, 3, 1): sin α cos α = √3/4, sin²α = 1/4, bottom row (2, 3, 1).
    const auto at30 = runLesson("L04", {{"angle", 30}, {"L", 2}, {"M", 3}, {"N", 1}});
    const MatrixRecord* M30 = findMatrix(*findStep(at30, "sequence"), "M");
    EXPECT_NEAR(M30->at(0, 1), std::sqrt(3.0) / 4, 1e-12);
    EXPECT_NEAR(M30->at(0, 2), 0.25, 1e-12);
    EXPECT_NEAR(M30->at(3, 0), 2, 1e-12);
    EXPECT_NEAR(M30->at(3, 1), 3, 1e-12);
}

TEST(L04, RotationStepsDrawTheAxisTheArcAndNumberedVertices)
{
    const auto steps = runLesson("L04", {{"angle", 90}});
    const Step* z = findStep(steps, "rotate_z");
    ASSERT_NE(z, nullptr);
    // The axis: the subject, along Z only.
    const auto axis = allPoints(*z, "rotation_axis");
    ASSERT_EQ(axis.size(), 2u);
    EXPECT_EQ(axis[0]->role, Role::Subject);
    for (const auto& q : axis[0]->points) EXPECT_TRUE(q->x == 0 && q->y == 0);
    // The arc: vertex 1, (4, 0, 0), to (0, 4, 0) by hand, 4 from the axis all the way.
    const PointsRecord* arc = pointsOf(*z, "angle_arc");
    ASSERT_TRUE(arc && arc->dim == 3 && arc->shape == Shape::Polyline);
    EXPECT_NEAR(manhattan(*arc->points.front(), {4, 0, 0}), 0, 1e-12);
    EXPECT_NEAR(manhattan(*arc->points.back(), {0, 4, 0}), 0, 1e-12);
    for (const auto& q : arc->points) EXPECT_NEAR(std::hypot(q->x, q->y), 4, 1e-12);
    // The table: vertex 1 at (0, 4, 0); vertex 9, the ridge end (4, 1.5, 4), at (−1.5, 4, 4).
    const PointsRecord* table = pointsOf(*z, "vertices");
    ASSERT_TRUE(table && table->table);
    ASSERT_EQ(table->points.size(), 10u);
    EXPECT_NEAR(manhattan(*table->points[1], {0, 4, 0}), 0, 1e-12);
    EXPECT_NEAR(manhattan(*table->points[9], {-1.5, 4, 4}), 0, 1e-12);
    // The numbers: 0 … 9 at the table's points in the world view, and on the screen where the
    // drawing's edges end (edge 0 runs from vertex 0 to vertex 1).
    const auto numbers = allPoints(*z, "transformed_names");
    ASSERT_EQ(numbers.size(), 2u);
    const PointsRecord *world = numbers[0]->dim == 3 ? numbers[0] : numbers[1],
                       *screen = numbers[0]->dim == 3 ? numbers[1] : numbers[0];
    ASSERT_EQ(world->texts.size(), 10u);
    EXPECT_EQ(world->texts[9], "9");
    EXPECT_EQ(screen->texts, world->texts);
    for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(*world->points[i], *table->points[i]);
    const auto edges = allPoints(*z, "transformed");
    const PointsRecord* flat = edges[0]->dim == 2 ? edges[0] : edges[1];
    EXPECT_NEAR(manhattan(*screen->points[1], *flat->points[1]), 0, 1e-12);
    // About X the arc is vertex 2's, (4, 3, 0) to (4, 0, 3); about Y vertex 1's, to (0, 0, −4).
    const PointsRecord* arcX = pointsOf(*findStep(steps, "rotate_x"), "angle_arc");
    EXPECT_NEAR(manhattan(*arcX->points.back(), {4, 0, 3}), 0, 1e-12);
    const PointsRecord* arcY = pointsOf(*findStep(steps, "rotate_y"), "angle_arc");
    EXPECT_NEAR(manhattan(*arcY->points.back(), {0, 0, -4}), 0, 1e-12);
}

TEST(L04, EachReflectionDrawsItsMirrorPlane)
{
    const auto steps = runLesson("L04", {});
    const std::pair<const char*, int> planes[] = {{"reflect_xy", 2}, {"reflect_yz", 0}, {"reflect_xz", 1}};
    for (auto [step, zero] : planes) {
        const PointsRecord* mirror = pointsOf(*findStep(steps, step), "mirror");
        ASSERT_TRUE(mirror) << step;
        EXPECT_EQ(mirror->role, Role::Subject);
        EXPECT_EQ(mirror->shape, Shape::Polygon);
        for (const auto& q : mirror->points) {
            const double c[3] = {q->x, q->y, q->z};
            EXPECT_EQ(c[zero], 0) << step;
        }
    }
}

TEST(L04, TheEyeIsOffTheHousesDiagonal)
{
    // From the old eye (θ = 35°, φ = 65°) vertices 0 and 6 fell within 0.1 of each other on the
    // screen; the eye now keeps every two vertices of the walls and roof apart.
    const auto steps = runLesson("L04", {{"angle", 0}, {"A", 1}, {"E", 1}, {"I", 1}});
    const auto numbers = allPoints(*findStep(steps, "rotate_z"), "transformed_names");
    const PointsRecord* screen = numbers[0]->dim == 2 ? numbers[0] : numbers[1];
    for (std::size_t i = 0; i < 10; ++i)
        for (std::size_t j = i + 1; j < 10; ++j)
            EXPECT_GT(std::hypot(screen->points[i]->x - screen->points[j]->x, screen->points[i]->y - screen->points[j]->y),
                      0.15)
                << i << " " << j;
}

TEST(L05, OriginArrowTablesAndArcs)
{
    const auto steps = runLesson("L05", {});
    const Step* move = findStep(steps, "move_axes");
    // O to O′ = (3, 2, 1); the house on the new axes: vertex 0 at (−3, −2, −1), vertex 9
    // (4, 1.5, 4) at (1, −0.5, 3).
    const PointsRecord* arrow = pointsOf(*move, "origin_move");
    ASSERT_TRUE(arrow && arrow->shape == Shape::Arrows);
    EXPECT_EQ(*arrow->points[0], (Vec3{0, 0, 0}));
    EXPECT_EQ(*arrow->points[1], (Vec3{3, 2, 1}));
    const PointsRecord* moved = pointsOf(*move, "vertices");
    ASSERT_TRUE(moved && moved->table);
    EXPECT_EQ(*moved->points[0], (Vec3{-3, -2, -1}));
    EXPECT_EQ(*moved->points[9], (Vec3{1, -0.5, 3}));
    // The axes turned by −α read the house as the points turned by +α do, row for row.
    const PointsRecord* onTurned = pointsOf(*findStep(steps, "turn_axes"), "vertices");
    const PointsRecord* turned = pointsOf(*findStep(steps, "turn_points"), "vertices");
    ASSERT_TRUE(onTurned && turned);
    ASSERT_EQ(onTurned->points.size(), turned->points.size());
    for (std::size_t i = 0; i < turned->points.size(); ++i)
        EXPECT_NEAR(manhattan(*onTurned->points[i], *turned->points[i]), 0, 1e-12) << i;
    // Vertex 1 (4, 0, 0) at α = 30: (4 cos 30°, 4 sin 30°, 0) = (2√3, 2, 0).
    EXPECT_NEAR(manhattan(*turned->points[1], {2 * std::sqrt(3.0), 2, 0}), 0, 1e-12);
    // The arc of −α ends on X′ = (cos 30°, −sin 30°, 0), 3 out; the arc of +α ends at P′.
    const PointsRecord* axesArc = pointsOf(*findStep(steps, "turn_axes"), "angle_arc");
    EXPECT_NEAR(manhattan(*axesArc->points.back(), {1.5 * std::sqrt(3.0), -1.5, 0}), 0, 1e-12);
    const PointsRecord* pointArc = pointsOf(*findStep(steps, "turn_points"), "angle_arc");
    const PointsRecord* Pt = pointsOf(*findStep(steps, "turn_points"), "P_turned");
    EXPECT_EQ(*pointArc->points.front(), (Vec3{5, 4, 2}));
    EXPECT_NEAR(manhattan(*pointArc->points.back(), *Pt->points[0]), 0, 1e-12);
}

TEST(L06, EyeAndScreenRecordsKeepEveryVertexInOrder)
{
    // D = 3 puts the eye inside the house's reach: some vertices are behind it.
    const auto steps = runLesson("L06", {{"D", 3}, {"theta", 35}, {"phi", 65}});
    const PointsRecord* eye = pointsOf(*findStep(steps, "eye_coords"), "eye");
    const PointsRecord* screen = pointsOf(*findStep(steps, "screen_point"), "screen");
    ASSERT_TRUE(eye && screen);
    ASSERT_EQ(eye->points.size(), screen->points.size());
    int behind = 0;
    for (std::size_t i = 0; i < eye->points.size(); ++i) {
        const Vec3 e = *eye->points[i];
        if (e.z <= 0) {
            ++behind;
            EXPECT_FALSE(screen->points[i]) << "vertex " << i << " is behind the eye and has no screen point";
        } else {
            ASSERT_TRUE(screen->points[i]);
            EXPECT_NEAR(screen->points[i]->x, 6 * e.x / e.z, 1e-12);
            EXPECT_NEAR(screen->points[i]->y, 6 * e.y / e.z, 1e-12);
        }
    }
    EXPECT_GT(behind, 0);
    // Each such vertex is a decision the student sees.
    int reported = 0;
    for (const Record& r : findStep(steps, "eye_coords")->records)
        if (const auto* d = std::get_if<DecisionRecord>(&r); d && d->test == "in_front") ++reported;
    EXPECT_EQ(reported, behind);
}

TEST(L06, ChecksOfTHold)
{
    const auto steps = runLesson("L06", {{"theta", 200}, {"phi", 170}});
    const Step* t4 = findStep(steps, "t4");
    ASSERT_NE(t4, nullptr);
    EXPECT_EQ(outcomeOf(*t4, "eye_to_origin"), "holds");
    EXPECT_EQ(outcomeOf(*t4, "origin_to_D"), "holds");
    EXPECT_EQ(outcomeOf(*t4, "printed_bottom_row"), "misses_D");
}

// Fig 2.14's preset: d = 6 over S = 3.2 is the thesis's d = 600 dots; each vertex's pixel is
// (320 + PCF·600·Xe/Ze, 240 − 600·Ye/Ze) from its eye coordinates, the origin the centre.
TEST(L06, PixelsOfTheFigure214Preset)
{
    const LessonProgram* l = findLessonProgram("L06");
    ASSERT_NE(l, nullptr);
    const auto preset = l->preset("fig2_14");
    ASSERT_TRUE(preset);
    Params p = preset->values;
    p["PCF"] = 2;
    const auto steps = runLesson("L06", p);
    const Step* px = findStep(steps, "pixels");
    ASSERT_NE(px, nullptr);
    const ScalarRecord* dots = findRecord<ScalarRecord>(*px, "d_dots");
    ASSERT_NE(dots, nullptr);
    EXPECT_NEAR(dots->value, 600, 1e-12);
    EXPECT_EQ(outcomeOf(*px, "printed_pixels"), "off_screen");
    const PointsRecord* eye = pointsOf(*findStep(steps, "eye_coords"), "eye");
    const PointsRecord* pixels = pointsOf(*px, "vertex_pixels");
    ASSERT_TRUE(eye && pixels);
    ASSERT_EQ(pixels->points.size(), 18u);
    EXPECT_NEAR(pixels->points[0]->x, 320, 1e-9);
    EXPECT_NEAR(pixels->points[0]->y, 240, 1e-9);
    for (std::size_t i = 0; i < 18; ++i) {
        const Vec3 e = *eye->points[i];
        ASSERT_TRUE(pixels->points[i]) << i;
        EXPECT_NEAR(pixels->points[i]->x, 320 + 2 * 600 * e.x / e.z, 1e-9) << i;
        EXPECT_NEAR(pixels->points[i]->y, 240 - 600 * e.y / e.z, 1e-9) << i;
    }
}

// Every matrix on T1…T4 has its symbolic form, the products included.
TEST(L06, EveryMatrixHasItsSymbolicForm)
{
    const auto steps = runLesson("L06", {});
    int matrices = 0;
    for (const char* kind : {"t1", "t2", "t3", "t4", "pixels"})
        for (const Record& r : findStep(steps, kind)->records)
            if (const auto* m = std::get_if<MatrixRecord>(&r)) {
                ++matrices;
                EXPECT_EQ(m->symbolic.size(), m->values.size()) << kind << " " << m->name;
            }
    EXPECT_EQ(matrices, 9); // T1; T1, T2, T1·T2; T3, T1·T2·T3; T4, T; Ts
}

TEST(L07, DepthEndsAndCrowding)
{
    const auto steps = runLesson("L07", {{"K1", 1}, {"K2", 10}});
    EXPECT_EQ(outcomeOf(*findStep(steps, "normalise"), "ends"), "zero_and_one");
    EXPECT_EQ(outcomeOf(*findStep(steps, "precision"), "crowding"), "near_K1");
    const auto bad = runLesson("L07", {{"K1", 5}, {"K2", 2}});
    ASSERT_NE(findStep(bad, "degenerate"), nullptr);
    EXPECT_EQ(outcomeOf(*findStep(bad, "degenerate"), "depth_range"), "reversed");
    const auto flat = runLesson("L07", {{"K1", 4}, {"K2", 4}});
    ASSERT_NE(findStep(flat, "degenerate"), nullptr);
    EXPECT_EQ(outcomeOf(*findStep(flat, "degenerate"), "depth_range"), "no_thickness");
}

// K1 = 10, K2 = 5: the formulas give α = −1, β = −10 and still Z′ = 0 at K1, 1 at K2; the
// degenerate step draws the nearer end, K2, at 1.
TEST(L07, BackwardsRangeIsDrawnWithTheNearerEndAtOne)
{
    const auto steps = runLesson("L07", {{"K1", 10}, {"K2", 5}});
    ASSERT_EQ(steps.size(), 2u); // the size chart and the degenerate step
    const Step& d = steps.back();
    EXPECT_EQ(d.id, "degenerate");
    const PointsRecord* ends = pointsOf(d, "reversed_ends");
    ASSERT_NE(ends, nullptr);
    EXPECT_DOUBLE_EQ(ends->points[0]->x, 5);
    EXPECT_DOUBLE_EQ(ends->points[0]->y, 1);
    EXPECT_DOUBLE_EQ(ends->points[1]->x, 10);
    EXPECT_DOUBLE_EQ(ends->points[1]->y, 0);
    EXPECT_EQ(inputOf(*decisionOf(d, "depth_range"), "range_width"), -5);
}

// Worked by hand for K1 = 1, K2 = 10, n = 16: the last level runs from Ze = 6.4 to 10 (centre
// 8.2); the gap is the smaller of half of it (1.8) and the depth of Z′'s first half, 20/11 − 1 =
// 9/11. Surfaces 1 and 2 at 8.2 ∓ 9/22 = 7.7909 and 8.6091: Z′ = 0.9685 and 0.9821, 16·Z′ = 15.5
// and 15.7, both level 15. Surfaces 3 and 4 at 1 + 0.9/11 = 1.0818 and 1.9: Z′ = 0.0840 and
// 0.5263, 16·Z′ = 1.34 and 8.42, levels 1 and 8.
TEST(L07, TwoFarSurfacesShareTheLastLevel)
{
    const auto steps = runLesson("L07");
    const Step* s = findStep(steps, "same_level");
    ASSERT_NE(s, nullptr);
    const DecisionRecord* far = decisionOf(*s, "same_level");
    ASSERT_NE(far, nullptr);
    EXPECT_EQ(far->outcome, "one_level");
    EXPECT_NEAR(*inputOf(*far, "ze_1"), 8.2 - 9.0 / 22, 1e-12);
    EXPECT_NEAR(*inputOf(*far, "ze_2"), 8.2 + 9.0 / 22, 1e-12);
    EXPECT_NEAR(*inputOf(*far, "zprime_1"), 0.96849, 1e-5);
    EXPECT_EQ(inputOf<std::int64_t>(*far, "level_1"), 15);
    EXPECT_EQ(inputOf<std::int64_t>(*far, "level_2"), 15);
    const DecisionRecord* near = decisionOf(*s, "near_pair");
    ASSERT_NE(near, nullptr);
    EXPECT_EQ(near->outcome, "two_levels");
    EXPECT_NEAR(*inputOf(*near, "ze_3"), 1 + 0.9 / 11, 1e-12);
    EXPECT_NEAR(*inputOf(*near, "ze_4"), 1.9, 1e-12);
    EXPECT_EQ(inputOf<std::int64_t>(*near, "level_3"), 1);
    EXPECT_EQ(inputOf<std::int64_t>(*near, "level_4"), 8);
    // A wide range, K1 = 0.5, K2 = 200, n = 8: the far pair still shares a level, and the near
    // pair, 0.4975 apart from 0.5498, is still told apart (levels 0 and 4).
    const auto wide = runLesson("L07", {{"K1", 0.5}, {"K2", 200}, {"levels", 8}});
    const Step* w = findStep(wide, "same_level");
    EXPECT_EQ(outcomeOf(*w, "same_level"), "one_level");
    EXPECT_EQ(outcomeOf(*w, "near_pair"), "two_levels");
    EXPECT_EQ(inputOf<std::int64_t>(*decisionOf(*w, "near_pair"), "level_3"), 0);
    EXPECT_EQ(inputOf<std::int64_t>(*decisionOf(*w, "near_pair"), "level_4"), 4);
}

// Halfway along the image of an edge from depth 1 to 10 the edge is at 2·1·10/11 = 20/11 =
// 1.8182, which is what Z′ = ½ turns back into; Ze interpolated linearly says 5.5.
TEST(L07, AlongAnEdgeZPrimeInterpolatesAndZeDoesNot)
{
    const auto steps = runLesson("L07");
    const Step* e = findStep(steps, "edge");
    ASSERT_NE(e, nullptr);
    const DecisionRecord* d = decisionOf(*e, "interpolation");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->outcome, "zprime_matches");
    EXPECT_NEAR(*inputOf(*d, "along_edge"), 20.0 / 11, 1e-12);
    EXPECT_NEAR(*inputOf(*d, "from_zprime"), 20.0 / 11, 1e-12);
    EXPECT_DOUBLE_EQ(*inputOf(*d, "linear_ze"), 5.5);
}

// The Ze axis is logarithmic from K2/K1 = 20 on: not at 1 and 10, at 0.5 and 200.
TEST(L07, WideRangesAreChartedOnALogAxis)
{
    EXPECT_FALSE(findStep(runLesson("L07"), "normalise")->options.xLog);
    EXPECT_FALSE(findStep(runLesson("L07", {{"K1", 1}, {"K2", 19}}), "precision")->options.xLog);
    const auto wide = runLesson("L07", {{"K1", 0.5}, {"K2", 200}});
    EXPECT_TRUE(findStep(wide, "normalise")->options.xLog);
    EXPECT_EQ(findStep(wide, "normalise")->options.xAxis, "axis.ze_log");
    EXPECT_TRUE(findStep(wide, "precision")->options.xLog);
    EXPECT_TRUE(findStep(wide, "edge")->options.yLog);
    EXPECT_FALSE(findStep(wide, "reciprocal")->options.xLog);
}

// K1 and K2 have log sliders whose defaults are inside, not at an end; and no order between
// them: K1 ≥ K2 is reported by the degenerate step, not refused.
TEST(L07, DepthSlidersAreLogAndUnordered)
{
    const LessonProgram* p = findLessonProgram("L07");
    for (const char* name : {"K1", "K2"}) {
        const ParamSpec* s = p->param(name);
        ASSERT_NE(s, nullptr);
        EXPECT_TRUE(s->log) << name;
        const double at = std::log(s->defaultValue / s->min) / std::log(s->max / s->min);
        EXPECT_GT(at, 0.2) << name;
        EXPECT_LT(at, 0.8) << name;
    }
    EXPECT_FALSE(p->breachedOrder(p->withDefaults({{"K1", 10}, {"K2", 5}})));
}

} // namespace cg
