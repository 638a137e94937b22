// Practice on the built-in lessons: an exercise step hides its answer until answered, a wrong
// first answer brings the hint, the second try reveals; "another one" draws the same numbers
// for the same set; the counts of the lesson are kept.
#include "session/language.hpp"
#include "session/lesson_session.hpp"
#include "session/practice.hpp"

#include "catalog.hpp"

#include <gtest/gtest.h>

#include <set>

namespace cgstep {
namespace {

class PracticeOn : public ::testing::Test {
protected:
    void open(const char* id, const char* step)
    {
        lesson = builtInCatalog().find(QString::fromLatin1(id));
        ASSERT_TRUE(lesson);
        session.setLesson(lesson);
        practice.setEnabled(true);
        const int i = session.indexOfStep(QString::fromLatin1(step));
        ASSERT_GE(i, 0) << step;
        session.setStepIndex(i);
    }
    bool shows(const char* test) const
    {
        for (const cg::Record& r : const_cast<Practice&>(practice).shownStep()->records)
            if (const auto* d = std::get_if<cg::DecisionRecord>(&r); d && d->test == test) return true;
        return false;
    }
    LessonSession session;
    Practice practice{&session, nullptr};
    const Lesson* lesson = nullptr;
};

TEST_F(PracticeOn, IsOffUntilTurnedOn)
{
    session.setLesson(builtInCatalog().find(QStringLiteral("L09")));
    session.setStepIndex(session.indexOfStep(QStringLiteral("pair_0_1_minimax")));
    EXPECT_FALSE(practice.enabled());
    EXPECT_EQ(practice.state(), Practice::State::None);
    EXPECT_FALSE(practice.concealed());
}

// L09 at its defaults: faces 0 and 1's boxes overlap (minXB −0.68 < maxXA 0.18, and in Y), so
// the minimax test cannot decide.
TEST_F(PracticeOn, AWrongAnswerHintsAndTheSecondRevealsTheStep)
{
    open("L09", "pair_0_1_minimax");
    EXPECT_EQ(practice.state(), Practice::State::Asking);
    EXPECT_FALSE(shows("minimax"));
    Language::instance().set(QStringLiteral("en"));
    EXPECT_FALSE(practice.questionMarkdown().contains(QStringLiteral("Hint")));
    EXPECT_EQ(practice.answer(QStringLiteral("disjoint")), AnswerCheck::Wrong);
    EXPECT_EQ(practice.state(), Practice::State::Hinted);
    EXPECT_TRUE(practice.questionMarkdown().contains(QStringLiteral("**Hint:**")));
    EXPECT_TRUE(practice.concealed());
    EXPECT_EQ(practice.answer(QStringLiteral("disjoint")), AnswerCheck::Wrong);
    EXPECT_EQ(practice.state(), Practice::State::Revealed);
    EXPECT_TRUE(shows("minimax"));
    EXPECT_FALSE(practice.rightFirstTime());
    EXPECT_EQ(practice.progress(QStringLiteral("L09")).tried, 1);
    EXPECT_EQ(practice.progress(QStringLiteral("L09")).rightFirst, 0);
}

TEST_F(PracticeOn, ARightFirstAnswerIsCounted)
{
    open("L09", "pair_0_1_minimax");
    EXPECT_EQ(practice.answer(QStringLiteral("inconclusive")), AnswerCheck::Right);
    EXPECT_EQ(practice.state(), Practice::State::Revealed);
    EXPECT_TRUE(practice.rightFirstTime());
    EXPECT_EQ(practice.progress(QStringLiteral("L09")).rightFirst, 1);
    // An answer once revealed is not asked again, nor counted twice.
    EXPECT_EQ(practice.answer(QStringLiteral("inconclusive")), AnswerCheck::Unreadable);
    EXPECT_EQ(practice.progress(QStringLiteral("L09")).tried, 1);
}

TEST_F(PracticeOn, AnUnreadableAnswerIsNoTry)
{
    open("L12", "projection_and_adjust");
    EXPECT_EQ(practice.answer(QStringLiteral("grey")), AnswerCheck::Unreadable);
    EXPECT_EQ(practice.state(), Practice::State::Asking);
    EXPECT_EQ(practice.tries(), 0);
}

// L12 fig 3.13a, facet 284: the direct level is 176 (the issue's own measurement); the lesson
// accepts one level either way.
TEST_F(PracticeOn, AGreyLevelWithinOneLevel)
{
    open("L12", "projection_and_adjust");
    ASSERT_EQ(session.param(QStringLiteral("facet")), 284);
    EXPECT_EQ(practice.answer(QStringLiteral("177")), AnswerCheck::Right);
    open("L12", "projection_and_adjust");
    session.setParam(QStringLiteral("facet"), 284); // a rerun asks again
    EXPECT_EQ(practice.answer(QStringLiteral("178")), AnswerCheck::Wrong);
}

TEST_F(PracticeOn, ANewRunAsksAgain)
{
    open("L09", "pair_0_1_minimax");
    practice.answer(QStringLiteral("inconclusive"));
    session.setParam(QStringLiteral("theta"), -55);
    EXPECT_EQ(practice.state(), Practice::State::Asking);
}

TEST(PracticeDraws, TheSameSetDrawsTheSameNumbersInTheirRangesOnTheirSteps)
{
    const Lesson& l = *builtInCatalog().find(QStringLiteral("L12"));
    const cg::Params base = l.program->defaults();
    std::set<double> facets;
    for (int k = 1; k <= 50; ++k) {
        const cg::Params a = Practice::drawParams(l, base, 7, k), b = Practice::drawParams(l, base, 7, k);
        EXPECT_EQ(a, b);
        const double f = a.at("facet"), t = a.at("light_theta"), p = a.at("light_phi");
        EXPECT_TRUE(f >= 1 && f <= 600 && f == std::round(f)) << f;
        EXPECT_TRUE(t >= -180 && t <= 180 && t == std::round(t)) << t;
        EXPECT_TRUE(p >= 10 && p <= 170) << p;
        EXPECT_EQ(a.at("view_D"), base.at("view_D")); // not named in "practice": kept
        facets.insert(f);
    }
    EXPECT_GT(facets.size(), 40u); // 50 draws of 600 facets: hardly a repeat
    EXPECT_NE(Practice::drawParams(l, base, 7, 1), Practice::drawParams(l, base, 8, 1));
}

TEST(PracticeDraws, FreshSegmentsAroundTheWindow)
{
    cg::ClipScene like;
    like.window = {2, 2, 10, 8};
    const cg::ClipScene s = Practice::drawSegments(like, 6, 3, 1);
    ASSERT_EQ(s.segments.size(), 6u);
    EXPECT_EQ(s.window, like.window);
    for (const auto& seg : s.segments)
        for (const cg::Vec2 p : {seg.a, seg.b}) {
            EXPECT_EQ(p.x, std::round(p.x));
            EXPECT_TRUE(p.x >= -2 && p.x <= 14 && p.y >= -1 && p.y <= 11) << p.x << ", " << p.y;
        }
    for (const auto& seg : s.segments) EXPECT_FALSE(seg.a == seg.b);
    EXPECT_EQ(s, Practice::drawSegments(like, 6, 3, 1));
}

// Every exercise of every lesson asks something at the lesson's defaults or within a few draws
// of set 1, and its words are there in both languages.
TEST(EveryExercise, AsksAtTheDefaultsOrWithinAFewDraws)
{
    for (const Lesson& l : builtInCatalog().lessons) {
        for (const Exercise& e : l.exercises) {
            for (const QString& lang : {QStringLiteral("en"), QStringLiteral("th")}) {
                EXPECT_FALSE(e.question.value(lang).isEmpty()) << l.id.toStdString() << " " << e.kind.toStdString();
                EXPECT_FALSE(e.hint.value(lang).isEmpty()) << l.id.toStdString() << " " << e.kind.toStdString();
            }
            for (const QString& c : e.choices)
                EXPECT_TRUE(l.hasLabel(e.kind, QStringLiteral("outcome.") + c)) << l.id.toStdString() << " " << c.toStdString();
            bool asked = false;
            for (int k = 0; k <= 5 && !asked; ++k) {
                LessonSession s;
                s.setLesson(&l);
                if (k > 0 && !l.practiceRanges.isEmpty()) s.setParams(Practice::drawParams(l, s.params(), 1, k));
                if (k > 0 && l.practiceSegments > 0)
                    if (const auto* clip = std::get_if<cg::ClipScene>(&s.scene()))
                        s.setScene(Practice::drawSegments(*clip, l.practiceSegments, 1, k));
                for (const cg::Step& st : s.steps())
                    asked = asked || (QString::fromStdString(st.kind) == e.kind && expectedAnswer(e, st));
            }
            EXPECT_TRUE(asked) << l.id.toStdString() << " " << e.kind.toStdString() << " never asks";
        }
    }
}

TEST(EveryExercise, AtLeastTheLessonsTheIssueNames)
{
    for (const char* id : {"L01", "L02", "L06", "L09"})
        EXPECT_FALSE(builtInCatalog().find(QString::fromLatin1(id))->exercises.isEmpty()) << id;
}

} // namespace
} // namespace cgstep
