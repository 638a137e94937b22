// The lesson programs: parameters, steps and L01's records for the default values.
#include "lessons/lessons.hpp"
#include "records.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
    for (const Record& r : s->records)
        if (const auto* pts = std::get_if<PointsRecord>(&r)) {
            EXPECT_EQ(pts->group, 4);
            EXPECT_EQ(pts->points.size(), 8u * 4u);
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
