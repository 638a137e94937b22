// The lesson programs: parameters, steps and L01's records for the default values.
#include "lessons/lessons.hpp"
#include "records.hpp"

#include <algorithm>
#include <cmath>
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
    EXPECT_EQ(outcomeOf(*findStep(bad, "degenerate"), "depth_range"), "degenerate");
}

} // namespace cg
