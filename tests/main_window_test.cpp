// The window, offscreen: L01 walked step by step in both languages, the matrix panel showing
// the engine's numbers, the keys, the live language switch and what is remembered.
#include "window_fixture.hpp"

#include "panels/matrix_panel.hpp"
#include "panels/param_panel.hpp"
#include "panels/param_player.hpp"
#include "panels/step_bar.hpp"
#include "panels/text_panel.hpp"
#include "session/language.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_session.hpp"
#include "views/chart_view.hpp"
#include "views/plane_view.hpp"
#include "views/space_view.hpp"
#include "window/main_window.hpp"

#include <QDoubleSpinBox>
#include <QListWidget>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace cgstep {

namespace {

const LessonCatalog& catalog() { return builtInCatalog(); }

// The number a student reads on screen, back to a double (with the real minus sign).
double parseShown(QString s)
{
    s.replace(QChar(0x2212), u'-');
    bool ok = false;
    const double v = s.toDouble(&ok);
    EXPECT_TRUE(ok) << s.toStdString();
    return v;
}

using WindowFixture = WindowTest;

} // namespace

TEST_F(WindowFixture, OpensOnTheFirstLessonAtItsFirstStep)
{
    ASSERT_NE(window->session()->lesson(), nullptr);
    EXPECT_EQ(window->session()->lesson()->id, QStringLiteral("L01"));
    EXPECT_EQ(window->session()->stepIndex(), 0);
    EXPECT_EQ(window->stepBar()->positionText(), QStringLiteral("Step 1 of 16"));
    EXPECT_EQ(window->lessonList()->count(), static_cast<int>(catalog().lessons.size()));
}

TEST_F(WindowFixture, EveryStepInBothLanguagesShowsTheEnginesMatrices)
{
    LessonSession* s = window->session();
    for (const Lesson& lesson : catalog().lessons)
        for (const QString& lang : Language::codes()) {
            ASSERT_TRUE(window->openLesson(lesson.id));
            Language::instance().set(lang);
            QCoreApplication::processEvents();
            for (int i = 0; i < s->stepCount(); ++i) {
                s->setStepIndex(i);
                QCoreApplication::processEvents();
                const cg::Step& step = s->steps()[static_cast<std::size_t>(i)];
                std::vector<const cg::MatrixRecord*> engine;
                for (const cg::Record& r : step.records)
                    if (const auto* m = std::get_if<cg::MatrixRecord>(&r)) engine.push_back(m);
                const QList<MatrixView*> shown = window->matrixPanel()->matrixViews();
                ASSERT_EQ(shown.size(), static_cast<qsizetype>(engine.size())) << step.id;
                for (std::size_t k = 0; k < engine.size(); ++k) {
                    const QStringList numbers = shown[static_cast<qsizetype>(k)]->shownNumbers();
                    ASSERT_EQ(numbers.size(), static_cast<qsizetype>(engine[k]->values.size()));
                    for (qsizetype j = 0; j < numbers.size(); ++j)
                        EXPECT_NEAR(parseShown(numbers[j]), engine[k]->values[static_cast<std::size_t>(j)], 5e-5)
                            << step.id << " " << engine[k]->name;
                }
                // The step's text is there, in the language asked for.
                const QString md = window->textPanel()->markdownShown();
                EXPECT_GT(md.size(), 100) << step.id;
                const bool thai = md.contains(QRegularExpression(QStringLiteral("[\\x{0E01}-\\x{0E5B}]")));
                EXPECT_EQ(thai, lang == QStringLiteral("th")) << step.id;
                EXPECT_FALSE(md.contains(QRegularExpression(QStringLiteral("\\{[a-z_]+\\}"))))
                    << "placeholders are filled: " << step.id;
                EXPECT_FALSE(window->stepBar()->positionText().isEmpty());
            }
        }
}

TEST_F(WindowFixture, LanguageSwitchKeepsTheStepAndChangesEveryString)
{
    window->session()->setStepIndex(4);
    QCoreApplication::processEvents();
    const QString enTitle = window->windowTitle();
    const QString enMenu = window->menuBar()->actions().first()->text();
    Language::instance().set(QStringLiteral("th"));
    QCoreApplication::processEvents();
    EXPECT_EQ(window->session()->stepIndex(), 4);
    EXPECT_EQ(window->stepBar()->positionText(), QStringLiteral("ขั้นที่ 5 จาก 16"));
    EXPECT_NE(window->windowTitle(), enTitle);
    EXPECT_NE(window->menuBar()->actions().first()->text(), enMenu);
    // Ctrl+L switches back, as the Language menu does.
    QTest::keyClick(window.get(), Qt::Key_L, Qt::ControlModifier);
    QCoreApplication::processEvents();
    EXPECT_EQ(Language::instance().current(), QStringLiteral("en"));
    EXPECT_EQ(window->stepBar()->positionText(), QStringLiteral("Step 5 of 16"));
    EXPECT_EQ(window->menuBar()->actions().first()->text(), enMenu);
}

TEST_F(WindowFixture, KeysOfAPresentationClicker)
{
    LessonSession* s = window->session();
    window->activateWindow();
    QTest::keyClick(window.get(), Qt::Key_Right);
    EXPECT_EQ(s->stepIndex(), 1);
    QTest::keyClick(window.get(), Qt::Key_PageDown);
    EXPECT_EQ(s->stepIndex(), 2);
    QTest::keyClick(window.get(), Qt::Key_Space);
    EXPECT_EQ(s->stepIndex(), 3);
    QTest::keyClick(window.get(), Qt::Key_PageUp);
    EXPECT_EQ(s->stepIndex(), 2);
    QTest::keyClick(window.get(), Qt::Key_Left);
    EXPECT_EQ(s->stepIndex(), 1);
    QTest::keyClick(window.get(), Qt::Key_End);
    EXPECT_EQ(s->stepIndex(), s->stepCount() - 1);
    QTest::keyClick(window.get(), Qt::Key_Right); // past the end stays at the end
    EXPECT_EQ(s->stepIndex(), s->stepCount() - 1);
    QTest::keyClick(window.get(), Qt::Key_Home);
    EXPECT_EQ(s->stepIndex(), 0);
}

TEST_F(WindowFixture, ParameterChangeRedrawsOnTheSameStep)
{
    LessonSession* s = window->session();
    s->setStepIndex(s->indexOfStep(QStringLiteral("rotate")));
    QCoreApplication::processEvents();
    QDoubleSpinBox* theta = window->paramPanel()->spinBox(QStringLiteral("theta"));
    ASSERT_NE(theta, nullptr);
    theta->setValue(90);
    EXPECT_EQ(s->param(QStringLiteral("theta")), 90);
    // The box writes the value as the text does: "90°", not "90.0°"; "0.5", not "0.50".
    EXPECT_EQ(theta->text(), QStringLiteral("90\u00b0"));
    EXPECT_EQ(QString::fromStdString(s->step()->id), QStringLiteral("rotate"));
    // The matrix panel follows at once: R = [[0, 1], [−1, 0]].
    const QStringList shown = window->matrixPanel()->matrixViews().first()->shownNumbers();
    EXPECT_EQ(shown, (QStringList{"0", "1", QStringLiteral("\u22121"), "0"}));
    // A step that does not use θ shows no θ control.
    s->setStepIndex(s->indexOfStep(QStringLiteral("reflect_y")));
    EXPECT_EQ(window->paramPanel()->spinBox(QStringLiteral("theta")), nullptr);
}

// Found by the soak test: on L07's precision step, K1 typed past K2 and Enter make the run
// degenerate, a step of another kind with other parameters; the panel rebuilt its rows at once
// and deleted the spin box inside its own key event (a crash), or the slider inside its signal.
TEST_F(WindowFixture, AParameterThatChangesTheStepsKindKeepsItsWidgetAlive)
{
    go(QStringLiteral("L07"), QStringLiteral("precision"));
    LessonSession* s = window->session();
    QDoubleSpinBox* k1 = window->paramPanel()->spinBox(QStringLiteral("K1"));
    ASSERT_NE(k1, nullptr);
    k1->setFocus();
    k1->selectAll();
    QTest::keyClicks(k1, QStringLiteral("28.3"));
    QTest::keyClick(k1, Qt::Key_Return);
    QCoreApplication::processEvents();
    EXPECT_EQ(s->param(QStringLiteral("K1")), 28.3);
    EXPECT_EQ(s->step()->kind, "degenerate");
    // Back to a range, by the K1 slider of the degenerate step: the precision step again.
    s->setStepIndex(s->indexOfStep(QStringLiteral("degenerate")));
    QDoubleSpinBox* again = window->paramPanel()->spinBox(QStringLiteral("K1"));
    ASSERT_NE(again, nullptr);
    auto* slider = again->parentWidget()->findChild<QSlider*>();
    ASSERT_NE(slider, nullptr);
    slider->setValue(slider->minimum());
    QCoreApplication::processEvents();
    EXPECT_EQ(s->param(QStringLiteral("K1")), 0.1);
    EXPECT_NE(s->step()->kind, "degenerate");
    EXPECT_NE(window->paramPanel()->spinBox(QStringLiteral("K1")), nullptr);
}

TEST(WindowSettings, LessonStepAndLanguageAreRemembered)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("settings.ini"));
    {
        QSettings settings(path, QSettings::IniFormat);
        MainWindow w(&catalog(), &settings);
        w.session()->setStepIndex(w.session()->indexOfStep(QStringLiteral("fixed_point")));
        Language::instance().set(QStringLiteral("th"));
        QCoreApplication::processEvents();
    }
    Language::instance().set(QStringLiteral("en"));
    QSettings settings(path, QSettings::IniFormat);
    EXPECT_EQ(settings.value(QStringLiteral("language")).toString(), QStringLiteral("th"));
    MainWindow again(&catalog(), &settings);
    EXPECT_EQ(QString::fromStdString(again.session()->step()->id), QStringLiteral("fixed_point"));
}

TEST_F(WindowFixture, TheViewsAreNotBlankOnAnyStep)
{
    LessonSession* s = window->session();
    QWidget* views[] = {window->planeView(), window->spaceView(), window->chartView()};
    for (const Lesson& lesson : catalog().lessons)
        for (int i = (window->openLesson(lesson.id), 0); i < s->stepCount(); ++i) {
            s->setStepIndex(i);
            QCoreApplication::processEvents();
            // Count pixels that are neither white nor grey in the views the step shows: the drawing itself.
            int coloured = 0, shown = 0;
            for (QWidget* v : views) {
                if (!v->isVisible()) continue;
                ++shown;
                const QImage img = v->grab().toImage();
                for (int y = 0; y < img.height(); y += 2)
                    for (int x = 0; x < img.width(); x += 2) {
                        const QColor c = img.pixelColor(x, y);
                        if (std::abs(c.red() - c.blue()) > 40 || std::abs(c.green() - c.blue()) > 40) ++coloured;
                    }
            }
            EXPECT_GE(shown, 1);
            EXPECT_GT(coloured, 30) << lesson.id.toStdString() << " " << s->steps()[static_cast<std::size_t>(i)].id;
        }
}

} // namespace cgstep

namespace cgstep {

TEST_F(WindowFixture, TheLessonListShowsEveryLessonInBothLanguages)
{
    for (const QString& lang : Language::codes()) {
        Language::instance().set(lang);
        for (int k = 0; k < 3; ++k) QCoreApplication::processEvents();
        QListWidget* list = window->lessonList();
        ASSERT_EQ(list->count(), static_cast<int>(catalog().lessons.size()));
        // A long list scrolls: each row, once scrolled to, shows whole.
        for (int r = 0; r < list->count(); ++r) {
            list->scrollToItem(list->item(r));
            EXPECT_TRUE(list->viewport()->rect().contains(list->visualItemRect(list->item(r))))
                << lang.toStdString() << ": " << list->item(r)->text().toStdString() << " is cut off";
        }
    }
}

TEST_F(WindowFixture, ThePresentationLayoutGivesTheCanvasMostOfTheScreen)
{
    go(QStringLiteral("L01"), QStringLiteral("rotate"));
    const int canvasBefore = window->planeView()->width();
    const double textBefore = window->textPanel()->font().pointSizeF();
    QTest::keyClick(window.get(), Qt::Key_F5);
    for (int k = 0; k < 3; ++k) QCoreApplication::processEvents();
    EXPECT_TRUE(window->presentation());
    EXPECT_FALSE(window->lessonList()->isVisible()); // folded away
    EXPECT_GT(window->planeView()->width(), canvasBefore + 100);
    EXPECT_GT(window->planeView()->width(), window->width() / 2);
    // The text and the values share one column at the right, the text above.
    const QPoint text = window->textPanel()->mapTo(window.get(), QPoint(0, 0));
    const QPoint values = window->matrixPanel()->mapTo(window.get(), QPoint(0, 0));
    EXPECT_GT(text.x(), window->planeView()->mapTo(window.get(), QPoint(0, 0)).x());
    EXPECT_NEAR(text.x(), values.x(), 30);
    EXPECT_LT(text.y(), values.y());
    EXPECT_GT(window->textPanel()->font().pointSizeF(), textBefore * 0.99);
    // The clicker keys still step, and F5 again goes back.
    QTest::keyClick(window.get(), Qt::Key_PageDown);
    EXPECT_EQ(QString::fromStdString(window->session()->step()->id), QStringLiteral("translate_add"));
    QTest::keyClick(window.get(), Qt::Key_F5);
    for (int k = 0; k < 3; ++k) QCoreApplication::processEvents();
    EXPECT_FALSE(window->presentation());
    EXPECT_TRUE(window->lessonList()->isVisible());
}

TEST(WindowSettings, ThePresentationLayoutIsRemembered)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("settings.ini"));
    {
        QSettings settings(path, QSettings::IniFormat);
        MainWindow w(&catalog(), &settings);
        w.setPresentation(true);
    }
    QSettings settings(path, QSettings::IniFormat);
    MainWindow again(&catalog(), &settings);
    EXPECT_TRUE(again.presentation());
}

// The play button's sweep: a stride of whole slider steps, about a hundred frames over the range,
// from the top round to the bottom.
TEST(ParamPlayer, NextStepsByWholeSliderStepsAndWraps)
{
    const cg::ParamSpec theta{"theta", cg::ParamKind::Angle, -360, 360, 35, 5}; // 144 steps: a stride of 1
    EXPECT_DOUBLE_EQ(ParamPlayer::next(theta, 35), 40);
    EXPECT_DOUBLE_EQ(ParamPlayer::next(theta, 355), 360);
    EXPECT_DOUBLE_EQ(ParamPlayer::next(theta, 360), -360);
    const cg::ParamSpec columns{"columns", cg::ParamKind::Integer, 4, 640, 64, 1}; // 636 steps: 6 at a time
    EXPECT_DOUBLE_EQ(ParamPlayer::next(columns, 64), 70);
    EXPECT_DOUBLE_EQ(ParamPlayer::next(columns, 638), 640); // the top itself is shown
    EXPECT_DOUBLE_EQ(ParamPlayer::next(columns, 640), 4);
    const cg::ParamSpec d{"d", cg::ParamKind::Real, 0.1, 50, 6, 0.1}; // 499 steps: 5 at a time
    EXPECT_DOUBLE_EQ(ParamPlayer::next(d, 0.1), 0.6);
    EXPECT_DOUBLE_EQ(ParamPlayer::next(d, 6), 6.5);
    EXPECT_DOUBLE_EQ(ParamPlayer::next(d, 6.03), 6.5); // a typed value goes back onto the slider's steps
    EXPECT_DOUBLE_EQ(ParamPlayer::next(d, 49.8), 50);
    EXPECT_DOUBLE_EQ(ParamPlayer::next(d, 50), 0.1);
    const cg::ParamSpec count{"count", cg::ParamKind::Integer, 1, 60, 15, 1}; // fewer than 100 steps: one at a time
    EXPECT_DOUBLE_EQ(ParamPlayer::next(count, 15), 16);
    EXPECT_DOUBLE_EQ(ParamPlayer::next(count, 60), 1);
}

TEST(ParamPlayer, ASweepOfThetaVisitsEverySliderStepOnceARound)
{
    const cg::ParamSpec theta{"theta", cg::ParamKind::Angle, -360, 360, 35, 5};
    double v = -360;
    int frames = 0;
    std::set<long> seen;
    do {
        const double k = v / theta.step;
        EXPECT_DOUBLE_EQ(k, std::round(k)) << v; // a value the slider can hold
        EXPECT_GE(v, theta.min);
        EXPECT_LE(v, theta.max);
        seen.insert(std::lround(k));
        v = ParamPlayer::next(theta, v);
        ASSERT_LT(++frames, 1000);
    } while (v != -360);
    EXPECT_EQ(frames, 720 / 5 + 1); // −360, −355, …, 360
    EXPECT_EQ(seen.size(), 145u);
}

// ▶ beside θ sweeps it on the step that is shown; the key that stops it does nothing else.
TEST_F(WindowFixture, PlayButtonSweepsAndAKeyStopsItWithoutMovingTheStep)
{
    go(QStringLiteral("L06"), QStringLiteral("t2"));
    LessonSession* s = window->session();
    const int step = s->stepIndex();
    const double before = s->param(QStringLiteral("theta"));
    QToolButton* play = window->paramPanel()->playButton(QStringLiteral("theta"));
    ASSERT_NE(play, nullptr);
    EXPECT_FALSE(play->isChecked());
    window->activateWindow();
    QTest::mouseClick(play, Qt::LeftButton);
    EXPECT_TRUE(window->paramPanel()->player()->playing());
    EXPECT_TRUE(play->isChecked());
    // 25 frames a second: a third of a second is several frames.
    QTest::qWait(330);
    const double during = s->param(QStringLiteral("theta"));
    EXPECT_GE(during, before + 2 * 5) << during;
    EXPECT_DOUBLE_EQ(std::fmod(during - before, 5), 0) << during;
    EXPECT_EQ(s->stepIndex(), step);
    EXPECT_EQ(QString::fromStdString(s->step()->id), QStringLiteral("t2"));

    QTest::keyClick(window.get(), Qt::Key_Right);
    EXPECT_FALSE(window->paramPanel()->player()->playing());
    EXPECT_FALSE(play->isChecked());
    EXPECT_EQ(s->stepIndex(), step); // Right did not go to the next step
    const double stopped = s->param(QStringLiteral("theta"));
    QTest::qWait(200);
    EXPECT_EQ(s->param(QStringLiteral("theta")), stopped);
    // The next key is a key again.
    QTest::keyClick(window.get(), Qt::Key_Right);
    EXPECT_EQ(s->stepIndex(), step + 1);
}

TEST_F(WindowFixture, AClickStopsTheSweepAndDoesNothingElse)
{
    go(QStringLiteral("L06"), QStringLiteral("t2"));
    LessonSession* s = window->session();
    const int step = s->stepIndex();
    QToolButton* play = window->paramPanel()->playButton(QStringLiteral("phi"));
    ASSERT_NE(play, nullptr);
    QTest::mouseClick(play, Qt::LeftButton);
    ASSERT_TRUE(window->paramPanel()->player()->playing());
    QTest::qWait(200);
    auto* next = window->stepBar()->findChild<QToolButton*>(QStringLiteral("nextStep"));
    ASSERT_NE(next, nullptr);
    QTest::mouseClick(next, Qt::LeftButton);
    EXPECT_FALSE(window->paramPanel()->player()->playing());
    EXPECT_EQ(s->stepIndex(), step); // the click stopped the sweep, it did not go on a step
    EXPECT_FALSE(play->isChecked());
    // A click on ■ itself stops it too.
    QTest::mouseClick(play, Qt::LeftButton);
    ASSERT_TRUE(window->paramPanel()->player()->playing());
    QTest::mouseClick(play, Qt::LeftButton);
    EXPECT_FALSE(window->paramPanel()->player()->playing());
    EXPECT_FALSE(play->isChecked());
}

TEST_F(WindowFixture, EveryNumberHasAPlayButtonAndAChoiceHasNone)
{
    go(QStringLiteral("L03"), QStringLiteral("1"));
    ParamPanel* panel = window->paramPanel();
    EXPECT_EQ(panel->playButton(QStringLiteral("display")), nullptr);
    go(QStringLiteral("L06"), QStringLiteral("t2"));
    for (const QString& name : {QStringLiteral("theta"), QStringLiteral("phi"), QStringLiteral("D")}) {
        QToolButton* b = panel->playButton(name);
        ASSERT_NE(b, nullptr) << name.toStdString();
        EXPECT_TRUE(b->isVisible()) << name.toStdString();
        EXPECT_FALSE(b->toolTip().isEmpty());
    }
}

} // namespace cgstep
