// Every step of every lesson, drawn in both languages at 1440×900 and 1920×1080, as a teacher
// would see it at a projector: no two texts of a view overlap (labels, ticks, legend entries),
// the step's text and its values each fit their pane without a scroll, and a Thai screen shows
// no English (Latin letters only in the symbols, units and names its lesson lists).
#include "catalog.hpp"
#include "panels/matrix_panel.hpp"
#include "panels/param_panel.hpp"
#include "panels/step_bar.hpp"
#include "panels/text_panel.hpp"
#include "session/language.hpp"
#include "session/lesson_session.hpp"
#include "views/chart_view.hpp"
#include "views/plane_view.hpp"
#include "views/space_view.hpp"
#include "panels/exercise_box.hpp"
#include "session/practice.hpp"
#include "window/main_window.hpp"

#include <QCoreApplication>
#include <QListWidget>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScrollBar>
#include <gtest/gtest.h>

#include <set>
#include <string>

namespace cgstep {

namespace {

struct Screen {
    std::string lesson; // owned by the parameter: a qstrdup() copy leaked
    QSize size;
    const char* lang;
};

std::vector<Screen> screens(std::initializer_list<const char*> langs = {"en", "th"})
{
    std::vector<Screen> out;
    for (const Lesson& l : builtInCatalog().lessons)
        for (QSize size : {QSize(1440, 900), QSize(1920, 1080)})
            for (const char* lang : langs) out.push_back({l.id.toStdString(), size, lang});
    return out;
}

void PrintTo(const Screen& s, std::ostream* os) { *os << s.lesson << " " << s.size.width() << "x" << s.size.height() << " " << s.lang; }

// The app's own words that are not Thai: its name, and the function names of formulas.
const std::set<QString> kAlwaysLatin = {"cgstep", "sin", "cos", "tan", "atan", "atan2", "min", "max", "det", "diag"};

// Latin words of `text` that are neither a one-letter symbol, a letter with digits (T1, K2),
// nor listed.
QStringList unlistedLatin(const QString& text, const QStringList& listed)
{
    static const QRegularExpression word(QStringLiteral(R"([A-Za-z][A-Za-z0-9]*)"));
    static const QRegularExpression letterDigits(QStringLiteral(R"(^[A-Za-z][0-9]+$)"));
    QStringList out;
    for (auto it = word.globalMatch(text); it.hasNext();) {
        const QString w = it.next().captured(0);
        if (w.size() == 1 || letterDigits.match(w).hasMatch() || kAlwaysLatin.count(w) || listed.contains(w)) continue;
        out << w;
    }
    return out;
}

QString overlapping(const QList<TextBox>& boxes)
{
    for (qsizetype i = 0; i < boxes.size(); ++i)
        for (qsizetype j = i + 1; j < boxes.size(); ++j) {
            const QRectF x = boxes[i].rect.intersected(boxes[j].rect);
            if (x.width() > 0.5 && x.height() > 0.5) return QStringLiteral("\"%1\" over \"%2\"").arg(boxes[i].text, boxes[j].text);
        }
    return {};
}

class EveryScreen : public ::testing::TestWithParam<Screen> {
protected:
    void SetUp() override
    {
        Language::instance().set(QString::fromLatin1(GetParam().lang));
        window = std::make_unique<MainWindow>(&builtInCatalog(), nullptr);
        window->resize(GetParam().size);
        window->show();
        ASSERT_TRUE(window->openLesson(QString::fromStdString(GetParam().lesson)));
        for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
    }
    void TearDown() override
    {
        window.reset();
        Language::instance().set(QStringLiteral("en"));
    }
    // Goes to step i and lets every posted layout and paint run.
    void show(int i)
    {
        window->session()->setStepIndex(i);
        for (int k = 0; k < 3; ++k) QCoreApplication::processEvents();
        for (QWidget* v : {static_cast<QWidget*>(window->planeView()), static_cast<QWidget*>(window->spaceView()),
                           static_cast<QWidget*>(window->chartView())})
            if (v->isVisible()) v->grab();
    }
    std::string stepName(int i) const { return window->session()->steps()[static_cast<std::size_t>(i)].id; }
    std::unique_ptr<MainWindow> window;
};

} // namespace

TEST_P(EveryScreen, NoTextOfAViewOverlapsAnother)
{
    LessonSession* s = window->session();
    for (int i = 0; i < s->stepCount(); ++i) {
        show(i);
        const std::pair<const char*, const StepView*> views[] = {
            {"canvas", window->planeView()}, {"world", window->spaceView()}, {"chart", window->chartView()}};
        for (const auto& [name, v] : views) {
            if (!const_cast<StepView*>(v)->widget()->isVisible()) continue;
            EXPECT_EQ(overlapping(v->textBoxes()).toStdString(), "") << stepName(i) << ", " << name;
        }
    }
}

TEST_P(EveryScreen, TheTextAndTheValuesFitTheirPanes)
{
    LessonSession* s = window->session();
    for (int i = 0; i < s->stepCount(); ++i) {
        show(i);
        TextPanel* t = window->textPanel();
        EXPECT_LE(t->contentHeight(t->viewport()->width()), t->viewport()->height()) << stepName(i) << ": the text needs a scroll";
        EXPECT_TRUE(window->matrixPanel()->fitsRoom()) << stepName(i) << ": the values need a scroll";
    }
}

class ThaiScreen : public EveryScreen {};

TEST_P(ThaiScreen, ShowsNoEnglish)
{
    const Lesson* lesson = window->session()->lesson();
    LessonSession* s = window->session();
    std::set<QString> seen;
    for (int i = 0; i < s->stepCount(); ++i) {
        show(i);
        QStringList texts = {window->textPanel()->toPlainText(), s->stepTitle(i), window->windowTitle()};
        texts += window->matrixPanel()->shownTexts();
        texts += window->paramPanel()->shownTexts();
        for (const StepView* v : {static_cast<const StepView*>(window->planeView()), static_cast<const StepView*>(window->spaceView()),
                                  static_cast<const StepView*>(window->chartView())})
            for (const TextBox& b : v->textBoxes()) texts << b.text;
        for (int r = 0; r < window->lessonList()->count(); ++r) texts << window->lessonList()->item(r)->text();
        for (QAction* a : window->menuBar()->actions()) texts << a->text();
        for (const QString& t : texts)
            for (const QString& w : unlistedLatin(t, lesson->latin))
                if (seen.insert(w).second) ADD_FAILURE() << stepName(i) << ": \"" << w.toStdString() << "\" in \"" << t.left(120).toStdString() << "\"";
    }
}

// An answer that is readable and wrong for the exercise on screen.
QString wrongAnswer(const Practice& p)
{
    const ExpectedAnswer a = *p.expected();
    switch (a.kind) {
    case AnswerKind::Number: return QString::number(a.number + 1000);
    case AnswerKind::Point: return QStringLiteral("%1, %2").arg(a.x + 1000).arg(a.y);
    case AnswerKind::Bits: return (a.text[0] == u'0' ? QStringLiteral("1") : QStringLiteral("0")) + a.text.mid(1);
    case AnswerKind::Choice:
        for (const QString& c : p.exercise()->choices)
            if (c != a.text) return c;
    }
    return {};
}

// With practice on, each exercise step as it asks: the question fits the text pane, the answer's
// box and the values fit theirs, and a Thai screen shows no English.
class PracticeScreen : public EveryScreen {};

TEST_P(PracticeScreen, AsksInItsLanguageAndFits)
{
    const Lesson* lesson = window->session()->lesson();
    LessonSession* s = window->session();
    window->practice()->setEnabled(true);
    const bool thai = QString::fromLatin1(GetParam().lang) == QLatin1String("th");
    int asked = 0;
    for (int i = 0; i < s->stepCount(); ++i) {
        show(i);
        if (!window->practice()->concealed()) continue;
        ++asked;
        TextPanel* t = window->textPanel();
        EXPECT_LE(t->contentHeight(t->viewport()->width()), t->viewport()->height()) << stepName(i) << ": the question needs a scroll";
        EXPECT_TRUE(window->matrixPanel()->fitsRoom()) << stepName(i) << ": the values need a scroll";
        EXPECT_TRUE(window->exerciseBox()->isVisible()) << stepName(i);
        // A wrong first answer: the hint joins the question, and it must fit and read as well.
        for (int attempt = 0; attempt < 2; ++attempt) {
            if (thai) {
                QStringList texts = {t->toPlainText()};
                texts += window->exerciseBox()->shownTexts();
                for (const QString& text : texts)
                    for (const QString& w : unlistedLatin(text, lesson->latin))
                        ADD_FAILURE() << stepName(i) << ": \"" << w.toStdString() << "\" in \"" << text.left(120).toStdString() << "\"";
            }
            if (attempt == 1) break;
            ASSERT_EQ(window->practice()->answer(wrongAnswer(*window->practice())), AnswerCheck::Wrong) << stepName(i);
            for (int k = 0; k < 3; ++k) QCoreApplication::processEvents();
            EXPECT_TRUE(t->toPlainText().contains(thai ? QStringLiteral("คำใบ้") : QStringLiteral("Hint"))) << stepName(i);
            EXPECT_LE(t->contentHeight(t->viewport()->width()), t->viewport()->height()) << stepName(i) << ": the hint needs a scroll";
        }
    }
    EXPECT_GT(asked, 0) << "no exercise step asks at the defaults";
}

std::vector<Screen> practiceScreens()
{
    std::vector<Screen> out;
    for (const Screen& s : screens())
        if (!builtInCatalog().find(QString::fromStdString(s.lesson))->exercises.isEmpty()) out.push_back(s);
    return out;
}

std::string screenName(const ::testing::TestParamInfo<Screen>& info)
{
    return info.param.lesson + "_" + std::to_string(info.param.size.width()) + "_" + info.param.lang;
}

INSTANTIATE_TEST_SUITE_P(Lessons, EveryScreen, ::testing::ValuesIn(screens()), screenName);
INSTANTIATE_TEST_SUITE_P(Lessons, ThaiScreen, ::testing::ValuesIn(screens({"th"})), screenName);
INSTANTIATE_TEST_SUITE_P(Lessons, PracticeScreen, ::testing::ValuesIn(practiceScreens()), screenName);

} // namespace cgstep
