// One suite over every lesson program, at its defaults and at each parameter's two extremes:
// no NaN or infinity in any record, formulas in symbols and function names only (words belong
// to the lesson files), every step of a declared kind, and the traced and silent runs arriving
// at the same answers, each of which a record of the traced run shows.
#include "finite.hpp"
#include "lessons/lessons.hpp"
#include "records.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace cg {

namespace {

struct Setting {
    const LessonProgram* program;
    std::string name; // "defaults" or "theta=min"
    Params params;
};

std::vector<Setting> settings()
{
    std::vector<Setting> out;
    for (const LessonProgram* p : lessonPrograms()) {
        out.push_back({p, "defaults", p->defaults()});
        for (const ParamSpec& s : p->params())
            for (auto [end, v] : {std::pair{"min", s.min}, std::pair{"max", s.max}}) {
                Params q = p->defaults();
                q[s.name] = v;
                out.push_back({p, s.name + "_" + end, q});
            }
        // The smallest number above 0, where a range allows it: a window 4.9e-324 wide once gave
        // S1 = ∞ (a regression).
        for (const ParamSpec& s : p->params()) {
            const double tiny = std::numeric_limits<double>::denorm_min();
            if (s.kind != ParamKind::Real || s.min > tiny || s.max < tiny) continue;
            Params q = p->defaults();
            q[s.name] = tiny;
            out.push_back({p, s.name + "_tiny", q});
        }
    }
    return out;
}

void PrintTo(const Setting& s, std::ostream* os) { *os << s.program->id() << " " << s.name; }

class EveryProgram : public ::testing::TestWithParam<Setting> {
protected:
    std::vector<Step> traced() const
    {
        Recorder rec;
        GetParam().program->run(GetParam().params, GetParam().program->defaultScene(), rec);
        return rec.takeSteps();
    }
};

// The Latin words of a formula that are neither symbols nor function names: a run of three or
// more lower-case letters ("depth", "level") is a word of some language; "Xwmin", "ys", "SCF",
// "sin" and "atan2" are not.
std::vector<std::string> wordsIn(const std::string& formula)
{
    static const std::set<std::string> functions = {"sin", "cos", "tan", "atan", "atan2", "min", "max", "det", "sqrt"};
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < formula.size()) {
        if (!std::isalpha(static_cast<unsigned char>(formula[i]))) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < formula.size() && std::isalnum(static_cast<unsigned char>(formula[j]))) ++j;
        const std::string w = formula.substr(i, j - i);
        const bool lower =
            std::all_of(w.begin(), w.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); });
        if (lower && w.size() >= 3 && !functions.count(w)) words.push_back(w);
        i = j;
    }
    return words;
}

// The values a traced run shows under `name` (a record's name, a decision's test), for an
// answer to be found in.
std::vector<std::vector<double>> shown(const std::vector<Step>& steps, const std::string& name)
{
    std::vector<std::vector<double>> out;
    for (const Step& s : steps)
        for (const Record& r : s.records) {
            if (const auto* m = std::get_if<MatrixRecord>(&r); m && m->name == name) out.push_back(m->values);
            if (const auto* p = std::get_if<PointsRecord>(&r); p && p->name == name) {
                std::vector<double> v;
                for (const auto& q : p->points)
                    if (q) {
                        v.insert(v.end(), {q->x, q->y});
                        if (p->dim == 3) v.push_back(q->z);
                    }
                out.push_back(v);
            }
            if (const auto* g = std::get_if<SegmentRecord>(&r); g && g->name == name)
                out.push_back(g->visible ? std::vector<double>{1, g->a.x, g->a.y, g->b.x, g->b.y}
                                         : std::vector<double>{0, g->a.x, g->a.y, g->b.x, g->b.y});
            if (const auto* c = std::get_if<ScalarRecord>(&r); c && c->name == name) out.push_back({c->value});
            if (const auto* d = std::get_if<DecisionRecord>(&r); d && d->test == name) {
                std::vector<double> v;
                for (const auto& [k, x] : d->inputs)
                    if (const auto* n = std::get_if<double>(&x)) v.push_back(*n);
                out.push_back(v);
            }
        }
    return out;
}

} // namespace

TEST_P(EveryProgram, NoRecordHoldsNaNOrInfinity)
{
    for (const Step& s : traced())
        for (const Record& r : s.records) EXPECT_EQ(test::notFinite(r), "") << "step " << s.id;
}

TEST_P(EveryProgram, FormulasAreSymbolsNotWords)
{
    for (const Step& s : traced())
        for (const Record& r : s.records) {
            std::vector<std::string> texts;
            if (const auto* c = std::get_if<ScalarRecord>(&r)) texts.push_back(c->formula);
            if (const auto* m = std::get_if<MatrixRecord>(&r)) texts = m->symbolic;
            for (const std::string& t : texts)
                EXPECT_TRUE(wordsIn(t).empty()) << "step " << s.id << ": \"" << t << "\"";
        }
}

TEST_P(EveryProgram, EveryStepIsOfADeclaredKindWithAUniqueId)
{
    const auto kinds = GetParam().program->stepKinds();
    std::set<std::string> ids;
    for (const Step& s : traced()) {
        EXPECT_NE(std::find(kinds.begin(), kinds.end(), s.kind), kinds.end()) << s.kind;
        EXPECT_TRUE(ids.insert(s.id).second) << "two steps are called " << s.id;
    }
}

TEST_P(EveryProgram, TracedAndSilentRunsReachTheSameAnswers)
{
    const Setting& g = GetParam();
    Recorder traced, silent = Recorder::silent();
    g.program->run(g.params, g.program->defaultScene(), traced);
    g.program->run(g.params, g.program->defaultScene(), silent);
    EXPECT_TRUE(silent.steps().empty()) << "a silent run keeps no steps";
    ASSERT_FALSE(traced.answers().empty()) << "every lesson arrives at something";
    EXPECT_EQ(traced.answers(), silent.answers());
    // And each answer is on screen: some record of that name holds exactly those numbers.
    for (const Answer& a : traced.answers()) {
        const auto candidates = shown(traced.steps(), a.name);
        EXPECT_NE(std::find(candidates.begin(), candidates.end(), a.values), candidates.end())
            << "answer " << a.name << " is shown by no record";
    }
}

// Scenes at the limits a scene file may reach (SceneLimits) give finite records too.
TEST(ExtremeScenes, ClippingAtTheCoordinateLimitStaysFinite)
{
    const double m = SceneLimits::maxCoordinate;
    ClipScene sc{{-m, -m / 3, m / 2, m},
                 {{{-m, m}, {m, -m}}, {{-m, -m}, {m, m}}, {{m, m}, {m, -m}}, {{0, 0}, {m, 0.5}}}};
    const LessonProgram* p = findLessonProgram("L02");
    Recorder rec;
    p->run({}, sc, rec);
    for (const Step& s : rec.steps())
        for (const Record& r : s.records) EXPECT_EQ(test::notFinite(r), "") << "step " << s.id;
}

TEST(ExtremeScenes, TheSmallestZoomWindowStaysFinite)
{
    // A zoom window just as large as hasExtent allows, in the house's middle.
    const double e = SceneLimits::minRelativeExtent * 5;
    ASSERT_TRUE(hasExtent(Rect{5, 4, 5 + e, 4 + e}));
    ASSERT_FALSE(hasExtent(Rect{5, 4, 5 + e / 2, 4 + e}));
    const LessonProgram* p = findLessonProgram("L03");
    Recorder rec;
    p->run(p->defaults(), ZoomScene{{{5, 4, 5 + e, 4 + e}}}, rec);
    ASSERT_NE(test::findStep(rec.steps(), "zoom1"), nullptr);
    for (const Step& s : rec.steps())
        for (const Record& r : s.records) EXPECT_EQ(test::notFinite(r), "") << "step " << s.id;
}

INSTANTIATE_TEST_SUITE_P(Lessons, EveryProgram, ::testing::ValuesIn(settings()), [](const auto& info) {
    return std::string(info.param.program->id()) + "_" + info.param.name;
});

} // namespace cg
