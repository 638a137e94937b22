// What the user does with the mouse on L02 and L03: drag an endpoint or a window corner and the
// outcodes follow; draw a rectangle to zoom and step back to undo it; open a scene file.
#include "records.hpp"
#include "window_fixture.hpp"

#include "panels/matrix_panel.hpp"
#include "session/language.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_session.hpp"
#include "views/chart_view.hpp"
#include "views/plane_view.hpp"
#include "views/space_view.hpp"
#include "window/main_window.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

namespace cgstep {

namespace {

std::string outcodeDecision(const cg::Step& s) { return cg::test::outcomeOf(s, "outcode"); }

struct Window : WindowTest {
    QPoint screenOf(double x, double y) const { return window->planeView()->toScreen({x, y}).toPoint(); }
};

} // namespace

TEST_F(Window, DraggingAnEndpointInsideMakesTheSegmentInside)
{
    // Segment 4, (6, 5)–(12, 8), is partly visible (case 4); drag its outside end to (9, 7) inside.
    go(QStringLiteral("L02"), QStringLiteral("seg4.and"));
    LessonSession* s = window->session();
    EXPECT_EQ(outcodeDecision(*s->step()), "case4");
    PlaneView* plane = window->planeView();
    QTest::mousePress(plane, Qt::LeftButton, {}, screenOf(12, 8));
    QTest::mouseMove(plane, screenOf(10.5, 7.5));
    QTest::mouseMove(plane, screenOf(9, 7));
    QTest::mouseRelease(plane, Qt::LeftButton, {}, screenOf(9, 7));
    const auto& scene = std::get<cg::ClipScene>(s->scene());
    EXPECT_NEAR(scene.segments[3].b.x, 9, 0.1);
    EXPECT_NEAR(scene.segments[3].b.y, 7, 0.1);
    // The AND step no longer exists for an inside segment: the walk stays on segment 4.
    EXPECT_EQ(QString::fromStdString(s->step()->id).left(5), QStringLiteral("seg4."));
    const int or4 = s->indexOfStep(QStringLiteral("seg4.or"));
    ASSERT_GE(or4, 0);
    EXPECT_EQ(outcodeDecision(s->steps()[static_cast<std::size_t>(or4)]), "case1");
    EXPECT_LT(s->indexOfStep(QStringLiteral("seg4.and")), 0);
}

TEST_F(Window, DraggingAWindowCornerChangesTheCodes)
{
    // Move the top-right corner (10, 8) to (13, 12): segment 2 (3, 9)–(9, 11) is then inside.
    go(QStringLiteral("L02"), QStringLiteral("seg2.outcodes"));
    LessonSession* s = window->session();
    ASSERT_TRUE(s->moveHandle(QStringLiteral("window.x1y1"), {13, 12}));
    EXPECT_EQ(std::get<cg::ClipScene>(s->scene()).window, (cg::Rect{2, 2, 13, 12}));
    const int or2 = s->indexOfStep(QStringLiteral("seg2.or"));
    EXPECT_EQ(outcodeDecision(s->steps()[static_cast<std::size_t>(or2)]), "case1");
    // A corner cannot turn the window inside out: it stops just short of the other side.
    ASSERT_TRUE(s->moveHandle(QStringLiteral("window.x0y0"), {20, 20}));
    const cg::Rect w = std::get<cg::ClipScene>(s->scene()).window;
    EXPECT_LT(w.xmin, w.xmax);
    EXPECT_LT(w.ymin, w.ymax);
}

TEST_F(Window, RectangleZoomsAndAStepBackRestores)
{
    go(QStringLiteral("L03"), QStringLiteral("zoom_select"));
    LessonSession* s = window->session();
    const int select = s->stepIndex();
    // Drag a rectangle around the house's door, (1, 0.5)–(4, 3.5) in world units.
    PlaneView* plane = window->planeView();
    QTest::mousePress(plane, Qt::LeftButton, {}, screenOf(1, 3.5));
    QTest::mouseMove(plane, screenOf(2.5, 2));
    QTest::mouseMove(plane, screenOf(4, 0.5));
    QTest::mouseRelease(plane, Qt::LeftButton, {}, screenOf(4, 0.5));
    QCoreApplication::processEvents();
    ASSERT_EQ(QString::fromStdString(s->step()->id), QStringLiteral("zoom1"));
    const cg::Rect z = std::get<cg::ZoomScene>(s->scene()).zooms.at(0);
    EXPECT_NEAR(z.xmin, 1, 0.1);
    EXPECT_NEAR(z.xmax, 4, 0.1);
    EXPECT_NEAR(z.ymin, 0.5, 0.1);
    // The mapping's matrices changed: S1 = 600 / 3 for a zoom window 3 wide.
    bool seen = false;
    for (const cg::Record& r : s->step()->records)
        if (const auto* sc = std::get_if<cg::ScalarRecord>(&r); sc && sc->name == "S1") {
            EXPECT_NEAR(sc->value, 600 / (z.xmax - z.xmin), 1e-9);
            seen = true;
        }
    EXPECT_TRUE(seen);
    // A step back shows the unzoomed window again.
    QTest::keyClick(window.get(), Qt::Key_Left);
    EXPECT_EQ(s->stepIndex(), select);
}

TEST_F(Window, ZoomingFurtherFromAZoomStepNestsTheWindows)
{
    // On zoom 1 (window [4, 3.5]–[10, 7.5] to viewport [20, 40]–[620, 440], S1 = S2 = 100) a
    // rectangle in viewport units (120, 90)–(320, 190) is the world window [5, 4]–[7, 5].
    go(QStringLiteral("L03"), QStringLiteral("zoom1"));
    LessonSession* s = window->session();
    ASSERT_TRUE(s->rubberBand({120, 90, 320, 190}));
    EXPECT_EQ(QString::fromStdString(s->step()->id), QStringLiteral("zoom2"));
    const auto& zooms = std::get<cg::ZoomScene>(s->scene()).zooms;
    ASSERT_EQ(zooms.size(), 2u);
    EXPECT_NEAR(zooms[1].xmin, 5, 1e-9);
    EXPECT_NEAR(zooms[1].ymin, 4, 1e-9);
    EXPECT_NEAR(zooms[1].xmax, 7, 1e-9);
    EXPECT_NEAR(zooms[1].ymax, 5, 1e-9);
}

TEST_F(Window, AZoomWindowTypedInIsTheFirstAndOnlyZoom)
{
    go(QStringLiteral("L03"), QStringLiteral("zoom1"));
    LessonSession* s = window->session();
    ASSERT_TRUE(s->rubberBand({120, 90, 320, 190})); // a second level, as above
    ASSERT_EQ(std::get<cg::ZoomScene>(s->scene()).zooms.size(), 2u);
    // Typed: (1, 0.5)–(4, 3.5) around the door. The deeper zoom was chosen on another window.
    s->setParam(QStringLiteral("xzmin"), 1);
    s->setParam(QStringLiteral("yzmin"), 0.5);
    s->setParam(QStringLiteral("xzmax"), 4);
    s->setParam(QStringLiteral("yzmax"), 3.5);
    const auto& zooms = std::get<cg::ZoomScene>(s->scene()).zooms;
    ASSERT_EQ(zooms.size(), 1u);
    EXPECT_EQ(zooms[0], (cg::Rect{1, 0.5, 4, 3.5}));
    const int z1 = s->indexOfStep(QStringLiteral("zoom1"));
    ASSERT_GE(z1, 0);
    for (const cg::Record& r : s->steps()[static_cast<std::size_t>(z1)].records)
        if (const auto* sc = std::get_if<cg::ScalarRecord>(&r); sc && sc->name == "S1")
            EXPECT_DOUBLE_EQ(sc->value, 600.0 / 3); // (620 − 20)/(4 − 1)
}

TEST_F(Window, ARubberBandSetsTheZoomWindowsParameters)
{
    go(QStringLiteral("L03"), QStringLiteral("zoom_select"));
    LessonSession* s = window->session();
    ASSERT_TRUE(s->rubberBand({1, 0.5, 4, 3.5}));
    EXPECT_EQ(s->param(QStringLiteral("xzmin")), 1);
    EXPECT_EQ(s->param(QStringLiteral("yzmin")), 0.5);
    EXPECT_EQ(s->param(QStringLiteral("xzmax")), 4);
    EXPECT_EQ(s->param(QStringLiteral("yzmax")), 3.5);
}

TEST_F(Window, ARectangleOnTheBeforeViewChoosesThisZoomAgain)
{
    // Zoom 1's "before" box is the viewport moved left by its width and 12 % more:
    // (20 − 72 − 600, 40)–(20 − 72, 440) = (−652, 40)–(−52, 440), the window (−1, −1)–(11, 9) in
    // it at S1 = 50, S2 = 40. The world rectangle (1, 0.5)–(4, 3.5) is there
    // (−652 + 2·50, 40 + 1.5·40)–(−652 + 5·50, 40 + 4.5·40) = (−552, 100)–(−402, 220).
    go(QStringLiteral("L03"), QStringLiteral("zoom1"));
    LessonSession* s = window->session();
    ASSERT_TRUE(s->rubberBand({-552, 100, -402, 220}));
    EXPECT_EQ(QString::fromStdString(s->step()->id), QStringLiteral("zoom1"));
    const auto& zooms = std::get<cg::ZoomScene>(s->scene()).zooms;
    ASSERT_EQ(zooms.size(), 1u);
    EXPECT_NEAR(zooms[0].xmin, 1, 1e-12);
    EXPECT_NEAR(zooms[0].ymin, 0.5, 1e-12);
    EXPECT_NEAR(zooms[0].xmax, 4, 1e-12);
    EXPECT_NEAR(zooms[0].ymax, 3.5, 1e-12);
    EXPECT_NEAR(s->param(QStringLiteral("xzmin")), 1, 1e-12);
}

TEST_F(Window, OpeningABadSceneChangesNothing)
{
    go(QStringLiteral("L02"), QStringLiteral("window"));
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.json")), good = dir.filePath(QStringLiteral("good.json"));
    QFile f(bad);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"window\": [0, 0, 4, 4],\n \"segments\": [[1, 1, 2]]}");
    f.close();
    const cg::Scene before = window->session()->scene();
    const QString error = window->loadScene(bad);
    EXPECT_TRUE(error.contains(QStringLiteral("bad.json:2: segments[0]"))) << error.toStdString();
    EXPECT_TRUE(window->session()->scene() == before);
    QFile g(good);
    ASSERT_TRUE(g.open(QIODevice::WriteOnly));
    g.write("{\"window\": [0, 0, 4, 4], \"segments\": [[1, 1, 2, 2], [5, 5, 6, 6]]}");
    g.close();
    EXPECT_TRUE(window->loadScene(good).isEmpty());
    EXPECT_EQ(std::get<cg::ClipScene>(window->session()->scene()).segments.size(), 2u);
}

TEST_F(Window, ChoiceParameterIsAListOfDisplays)
{
    go(QStringLiteral("L03"), QStringLiteral("aspect"));
    LessonSession* s = window->session();
    s->setParam(QStringLiteral("display"), 1); // Hercules
    bool seen = false;
    for (const cg::Record& r : s->step()->records)
        if (const auto* sc = std::get_if<cg::ScalarRecord>(&r); sc && sc->name == "SCF") {
            EXPECT_NEAR(sc->value, (3.0 / 348) / (4.0 / 720), 1e-12);
            seen = true;
        }
    EXPECT_TRUE(seen);
}

} // namespace cgstep

namespace cgstep {

TEST_F(Window, TheWorldViewOrbitsWithTheMouseAndStepsKeepTheCamera)
{
    go(QStringLiteral("L06"), QStringLiteral("t1"));
    SpaceView* space = window->spaceView();
    ASSERT_TRUE(space->isVisible());
    EXPECT_TRUE(window->planeView()->isVisible()); // the screen view beside it
    const double theta = space->cameraTheta(), phi = space->cameraPhi();
    const QPoint c = space->rect().center();
    QTest::mousePress(space, Qt::LeftButton, {}, c);
    QTest::mouseMove(space, c + QPoint(50, 20));
    QTest::mouseRelease(space, Qt::LeftButton, {}, c + QPoint(50, 20));
    EXPECT_NE(space->cameraTheta(), theta);
    EXPECT_NE(space->cameraPhi(), phi);
    const double orbited = space->cameraTheta();
    QTest::keyClick(window.get(), Qt::Key_Right); // the next step keeps the user's camera
    EXPECT_EQ(space->cameraTheta(), orbited);
    // A 2D lesson hides the world view again.
    go(QStringLiteral("L01"), QStringLiteral("figure"));
    EXPECT_FALSE(space->isVisible());
}

TEST_F(Window, ChartStepsShowTheChartAlone)
{
    go(QStringLiteral("L07"), QStringLiteral("normalise"));
    EXPECT_TRUE(window->chartView()->isVisible());
    EXPECT_FALSE(window->planeView()->isVisible());
    // Z′, the straight map, the two probes and their two gaps (a curve each), the two ends.
    EXPECT_EQ(window->chartView()->curveCount(), 6);
    // A wide range: the Ze axis in equal ratios, and the names of the two surfaces written.
    LessonSession* s = window->session();
    s->setParam(QStringLiteral("K2"), 200);
    s->setStepIndex(s->indexOfStep(QStringLiteral("same_level")));
    QCoreApplication::processEvents();
    QStringList texts;
    for (const TextBox& t : window->chartView()->textBoxes()) texts << t.text;
    EXPECT_TRUE(texts.contains(QStringLiteral("surface 1"))) << texts.join(u'|').toStdString();
    EXPECT_TRUE(texts.contains(QStringLiteral("surface 2")));
    EXPECT_TRUE(texts.contains(QStringLiteral("100"))); // a tick of the log axis: 1, 10, 100
}

} // namespace cgstep

namespace cgstep {

TEST_F(Window, AClickOnTheFramePicksTheProbePixel)
{
    // L10 at S = 2, size 64: a pixel is 4/64 = 1/16 wide. The point (−1.97, 1.97) is in column 0,
    // row 0 of the colour frame; (0.53, −0.03) in column 40, row 32; the same point on the depth
    // buffer, 2.25·S = 4.5 to the right, picks the same pixel.
    go(QStringLiteral("L10"), QStringLiteral("probe"));
    LessonSession* s = window->session();
    s->setParam(QStringLiteral("S"), 2);
    PlaneView* plane = window->planeView();
    for (auto [x, y, column, row] : {std::tuple{-1.97, 1.97, 0, 0}, {0.53, -0.03, 40, 32}, {5.03, -0.03, 40, 32}}) {
        QTest::mouseClick(plane, Qt::LeftButton, {}, screenOf(x, y));
        EXPECT_EQ(s->param(QStringLiteral("probe_column")), column) << x << ", " << y;
        EXPECT_EQ(s->param(QStringLiteral("probe_row")), row) << x << ", " << y;
        EXPECT_EQ(QString::fromStdString(s->step()->kind), QStringLiteral("probe"));
    }
    // Between the frames (the colour frame ends at x = 2, the buffer starts at 2.5) a click
    // changes nothing.
    QTest::mouseClick(plane, Qt::LeftButton, {}, screenOf(2.3, 0));
    EXPECT_EQ(s->param(QStringLiteral("probe_column")), 40);
}

TEST_F(Window, ARowOfTheDecisionTableGoesToItsStep)
{
    // L09's overlapping squares: their chain ends at the depth test, where the nearer square
    // (face 1, at y = −2, nearer the eye at −y) is found to hide the other.
    go(QStringLiteral("L09"), QStringLiteral("table"));
    LessonSession* s = window->session();
    const cg::Step& table = *s->step();
    std::string link, outcome;
    for (const cg::Record& r : table.records)
        if (const auto* d = std::get_if<cg::DecisionRecord>(&r); d && d->test == "pair_result") {
            link = d->link;
            outcome = d->outcome;
        }
    EXPECT_EQ(link, "pair_0_1_depth");
    EXPECT_EQ(outcome, "b_hides_a");
    auto* panel = window->findChild<MatrixPanel*>();
    ASSERT_TRUE(panel);
    emit panel->stepLinkActivated(QString::fromStdString(link));
    EXPECT_EQ(s->step()->id, "pair_0_1_depth");
}

// L02's summary table: a row per segment in the values panel, and its number goes to the
// segment's last step.
TEST_F(Window, TheClippingSummaryIsATableWhoseRowsGoToTheirSegments)
{
    go(QStringLiteral("L02"), QStringLiteral("summary"));
    auto* panel = window->findChild<MatrixPanel*>();
    ASSERT_TRUE(panel);
    const QString shown = panel->shownTexts().join(u'\n');
    EXPECT_TRUE(shown.contains(QStringLiteral("cut at"))) << shown.toStdString();
    EXPECT_TRUE(shown.contains(QStringLiteral("(6, 5) \u2013 (10, 7)"))) << shown.toStdString();
    EXPECT_TRUE(shown.contains(QStringLiteral("4: partly visible"))) << shown.toStdString();
    EXPECT_TRUE(panel->valuesText().contains(QStringLiteral("<table"))) << panel->valuesText().toStdString();
    emit panel->stepLinkActivated(QStringLiteral("seg5.result"));
    EXPECT_EQ(window->session()->step()->id, "seg5.result");
}

} // namespace cgstep

namespace cgstep {

// A polygon scene's own view becomes the lesson's parameters when it is opened; a view the
// lesson's controls cannot show is refused by name, and nothing changes.
TEST_F(Window, OpeningAPolygonSceneTakesItsView)
{
    go(QStringLiteral("L09"), QStringLiteral("scene"));
    LessonSession* s = window->session();
    QTemporaryDir dir;
    auto write = [&](const QString& name, const QByteArray& view) {
        const QString path = dir.filePath(name);
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("{\"polygons\": [{\"vertices\": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}], \"view\": " + view + "}");
        return path;
    };
    EXPECT_TRUE(window->loadScene(write(QStringLiteral("good.json"), "{\"theta\": 30, \"D\": 8}")).isEmpty());
    EXPECT_EQ(s->param(QStringLiteral("theta")), 30);
    EXPECT_EQ(s->param(QStringLiteral("D")), 8);
    EXPECT_EQ(std::get<cg::PolygonScene>(s->scene()).polygons.size(), 1u);
    const cg::Scene before = s->scene();
    const QString error = window->loadScene(write(QStringLiteral("far.json"), "{\"theta\": 30, \"D\": 1000}"));
    EXPECT_EQ(error.toStdString(), "far.json: view.D = 1000 is out of the lesson's range");
    EXPECT_EQ(s->param(QStringLiteral("D")), 8);
    EXPECT_TRUE(s->scene() == before);
}

} // namespace cgstep
