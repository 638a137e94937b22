// The lesson programs: parameters, steps and L01's records for the default values.
#include "lessons/lessons.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace cg {

namespace {
const MatrixRecord* findMatrix(const Step& s, const std::string& name)
{
    for (const Record& r : s.records)
        if (const auto* m = std::get_if<MatrixRecord>(&r); m && m->name == name) return m;
    return nullptr;
}
const Step* findStep(const std::vector<Step>& steps, const std::string& id)
{
    for (const Step& s : steps)
        if (s.id == id) return &s;
    return nullptr;
}
} // namespace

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

} // namespace cg
