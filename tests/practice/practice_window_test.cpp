// Practice as a student meets it in the window: Step → Practice on, the answer typed or chosen
// in the values column, Check, the hint in the text, the step revealed, the count in the list.
#include "panels/exercise_box.hpp"
#include "panels/matrix_panel.hpp"
#include "panels/text_panel.hpp"
#include "session/language.hpp"
#include "session/lesson_session.hpp"
#include "session/practice.hpp"
#include "window/main_window.hpp"

#include "catalog.hpp"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTest>

namespace cgstep {
namespace {

class PracticeWindow : public ::testing::Test {
protected:
    void SetUp() override
    {
        Language::instance().set(QStringLiteral("en"));
        window = std::make_unique<MainWindow>(&builtInCatalog(), nullptr);
        window->resize(1440, 900);
        window->show();
    }
    void go(const char* lesson, const char* step)
    {
        ASSERT_TRUE(window->openLesson(QString::fromLatin1(lesson)));
        window->practice()->setEnabled(true);
        window->session()->setStepIndex(window->session()->indexOfStep(QString::fromLatin1(step)));
        settle();
    }
    void settle()
    {
        for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
    }
    void type(const QString& answer)
    {
        QLineEdit* field = window->exerciseBox()->answerField();
        field->clear();
        QTest::keyClicks(field, answer);
        QTest::mouseClick(window->exerciseBox()->checkButton(), Qt::LeftButton);
        settle();
    }
    void choose(const QString& outcome)
    {
        QComboBox* c = window->exerciseBox()->choiceField();
        c->setCurrentIndex(c->findData(outcome));
        QTest::mouseClick(window->exerciseBox()->checkButton(), Qt::LeftButton);
        settle();
    }
    std::unique_ptr<MainWindow> window;
};

TEST_F(PracticeWindow, AGreyLevelTypedWrongThenRight)
{
    go("L12", "projection_and_adjust");
    EXPECT_TRUE(window->exerciseBox()->isVisible());
    EXPECT_TRUE(window->textPanel()->toPlainText().contains(QStringLiteral("what grey level")));
    EXPECT_FALSE(window->matrixPanel()->valuesText().contains(QStringLiteral("176")));
    type(QStringLiteral("67")); // the printed chain's level, not the direct one
    EXPECT_TRUE(window->textPanel()->toPlainText().contains(QStringLiteral("Hint:")));
    type(QStringLiteral("176"));
    EXPECT_EQ(window->exerciseBox()->feedback(), QStringLiteral("Right, at the second try: 176."));
    EXPECT_TRUE(window->matrixPanel()->valuesText().contains(QStringLiteral("176")));
    EXPECT_FALSE(window->exerciseBox()->checkButton()->isEnabled());
}

TEST_F(PracticeWindow, AVerdictChosenRightTheFirstTimeIsCountedInTheLessonList)
{
    go("L09", "pair_0_1_minimax");
    EXPECT_TRUE(window->exerciseBox()->choiceField()->isVisible());
    EXPECT_FALSE(window->exerciseBox()->answerField()->isVisible());
    choose(QStringLiteral("inconclusive"));
    EXPECT_TRUE(window->exerciseBox()->feedback().startsWith(QStringLiteral("Right, the first time:")));
    const int row = [&] {
        for (int r = 0; r < window->lessonList()->count(); ++r)
            if (window->lessonList()->item(r)->text().startsWith(QStringLiteral("L09"))) return r;
        return -1;
    }();
    ASSERT_GE(row, 0);
    EXPECT_TRUE(window->lessonList()->item(row)->text().endsWith(QStringLiteral("✓ 1/1")));
}

TEST_F(PracticeWindow, AnUnreadableAnswerSaysWhatIsAsked)
{
    go("L12", "projection_and_adjust");
    type(QStringLiteral("bright"));
    EXPECT_EQ(window->exerciseBox()->feedback(), QStringLiteral("That cannot be read as an answer: a number, as 0.5 or −3"));
    EXPECT_EQ(window->practice()->tries(), 0);
}

TEST_F(PracticeWindow, AnotherOneDrawsTheSameForTheSameSet)
{
    go("L12", "projection_and_adjust");
    window->practice()->setSet(12);
    QTest::mouseClick(window->exerciseBox()->anotherButton(), Qt::LeftButton);
    settle();
    const double first = window->session()->param(QStringLiteral("facet"));
    EXPECT_EQ(QString::fromStdString(window->session()->step()->kind), QStringLiteral("projection_and_adjust"));
    EXPECT_TRUE(window->practice()->concealed());
    window->practice()->setSet(12); // a teacher's set, handed out again: the same first draw
    QTest::mouseClick(window->exerciseBox()->anotherButton(), Qt::LeftButton);
    settle();
    EXPECT_EQ(window->session()->param(QStringLiteral("facet")), first);
}

TEST_F(PracticeWindow, OffItAsksNothing)
{
    ASSERT_TRUE(window->openLesson(QStringLiteral("L09")));
    window->session()->setStepIndex(window->session()->indexOfStep(QStringLiteral("pair_0_1_minimax")));
    settle();
    EXPECT_FALSE(window->exerciseBox()->isVisible());
    EXPECT_FALSE(window->practice()->concealed());
}

} // namespace
} // namespace cgstep
