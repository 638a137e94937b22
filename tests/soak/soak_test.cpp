// A soak of the main window, offscreen: a seeded random walk of what a user does (steps, keys,
// parameters at their extremes, drags on the canvas and the world view, scene files good and
// bad, language switches, the presentation layout and window sizes) through every lesson, with
// the state checked after every action. A failure prints the seed, the action's number and every
// action so far; CGSTEP_SOAK_ACTIONS=N stops after N actions, CGSTEP_SOAK_SEED=S walks another
// seed, CGSTEP_SOAK_VERBOSE=1 prints each action as it goes. At the end, the regressions of bugs
// the walk found. The fixture is in soak_fixture.hpp, the actions and the checks beside it.
#include "soak_fixture.hpp"

#include "views/plane_view.hpp"

#include <QTest>

namespace cgstep {

namespace {

// Some orange (a segment's colour) within 3 pixels of `at`.
bool orangeNear(const QImage& shot, QPoint at)
{
    bool drawn = false;
    for (int dx = -3; dx <= 3; ++dx)
        for (int dy = -3; dy <= 3; ++dy) {
            const QColor c = shot.pixelColor(at + QPoint(dx, dy));
            drawn = drawn || c.red() > c.blue() + 60;
        }
    return drawn;
}

} // namespace

// Every lesson in turn: the step bar's buttons and slider, and the keys.
TEST_F(Soak, StepsAndKeysInEveryLesson) { soak(1, 280, {Area::Steps}, builtInCatalog().ids()); }

// Every lesson's parameters through the panel: extremes, past the range, the sliders, typed.
TEST_F(Soak, ParametersAtTheirExtremesInEveryLesson) { soak(2, 420, {Area::Params}, builtInCatalog().ids()); }

// Drags on the canvas (L02's handles, L03's rectangles, pans), the wheel, orbits of the world view.
TEST_F(Soak, DragsOnTheCanvasAndTheWorldViewInEveryLesson)
{
    soak(3, 420, {Area::Drags, Area::Params}, builtInCatalog().ids());
}

// The lessons with a scene of the user's own, longer: handles, zoom rectangles and scene files.
TEST_F(Soak, DragsAndScenesOnL02AndL03)
{
    soak(8, 400, {Area::Drags, Area::Drags, Area::Scenes}, {QStringLiteral("L02"), QStringLiteral("L03")});
}

// Scene files, good, extreme and broken, in every lesson (refused where it takes none).
TEST_F(Soak, SceneFilesInEveryLesson) { soak(4, 280, {Area::Scenes, Area::Drags}, builtInCatalog().ids()); }

// Thai and English, the presentation layout, text sizes and window sizes from 640×480 to 2560×1440.
TEST_F(Soak, LanguageLayoutAndSizeInEveryLesson)
{
    soak(5, 110, {Area::Language, Area::Layout}, builtInCatalog().ids());
}

// All of it mixed, lessons opened at random; two seeds.
TEST_F(Soak, EverythingMixedSeed6)
{
    soak(6, 240, {Area::Steps, Area::Params, Area::Drags, Area::Scenes, Area::Language, Area::Layout}, {});
}
TEST_F(Soak, EverythingMixedSeed7)
{
    soak(7, 200, {Area::Steps, Area::Params, Area::Drags, Area::Scenes, Area::Language, Area::Layout}, {});
}

// Regression: a line reaching more than 10⁶ pixels off the canvas was drawn with each end moved
// into ±10⁶ on its own, which turned it. Slope 2 from (1, 1): it must pass where y = 2x − 1.
TEST_F(Soak, ALineReachingFarOffTheCanvasKeepsItsSlope)
{
    go(QStringLiteral("L02"), QStringLiteral("window"));
    PlaneView* plane = window->planeView();
    panCanvas({100, 100}, {101, 100}); // no refit for the new scene
    ASSERT_EQ(window->loadScene(writeFile("{\"window\": [0, 0, 4, 4], \"segments\": [[1, 1, 1e9, 1999999999]]}")),
              QString());
    showStep(QStringLiteral("seg1.outcodes"));
    const QImage shot = plane->grab().toImage();
    // The world point on the line at a third of the canvas's height, and some orange near it.
    const double yMid = plane->toWorld(QPoint(plane->width() / 2, plane->height() / 3)).y();
    const QPointF at = plane->toScreen({(yMid + 1) / 2, yMid});
    ASSERT_TRUE(shot.rect().adjusted(4, 4, -4, -4).contains(at.toPoint())) << at.x() << "," << at.y();
    EXPECT_TRUE(orangeNear(shot, at.toPoint())) << "no line at " << at.x() << "," << at.y();
}

// Regressions of issue 8, once known bugs.

// Issue 8, item 1: a segment exactly through a corner of a window with non-integer coordinates
// made the clipper loop for ever, opened from a file.
TEST_F(Soak, ASceneWithASegmentThroughAWindowCornerOpens)
{
    go(QStringLiteral("L02"), QStringLiteral("window"));
    soakOne("open the scene of issue 8, item 1", [this] {
        const QString path =
            writeFile("{\"window\": [0.3, 0.3, 0.9, 0.9], \"segments\": [[-0.06, 1.02, 1.344, -0.033]]}");
        EXPECT_EQ(window->loadScene(path), QString());
    });
}

// The same segment made by a drag of its end (the session's moveHandle, as the canvas calls it).
TEST_F(Soak, DraggingASegmentThroughAWindowCornerEnds)
{
    go(QStringLiteral("L02"), QStringLiteral("window"));
    const QString path = writeFile("{\"window\": [0.3, 0.3, 0.9, 0.9], \"segments\": [[-0.06, 1.02, 2, 2]]}");
    ASSERT_EQ(window->loadScene(path), QString());
    soakOne("drag segment.0.b to (1.344, -0.033)", [this] {
        EXPECT_TRUE(window->session()->moveHandle(QStringLiteral("segment.0.b"), {1.344, -0.033}));
    });
}

// Issue 8, item 2: scenes that gave numbers that are not finite are refused (SceneLimits), and
// the scene on screen is kept.
TEST_F(Soak, ExtremeScenesAreRefusedOrStayFinite)
{
    const std::pair<const char*, QByteArray> scenes[] = {
        {"L02", "{\"window\": [0, 0, 4, 4], \"segments\": [[1e308, 1, -1e308, 2]]}"},
        {"L02", "{\"window\": [-1e308, -1e308, 1e308, 1e308], \"segments\": [[0, 0, 1, 1]]}"},
        {"L03", "{\"zooms\": [[0, 0, 1e-310, 1e-310]]}"},
    };
    for (const auto& [lesson, text] : scenes) {
        go(QString::fromLatin1(lesson), QStringLiteral("1"));
        soakOne(std::string("open ") + lesson + " scene " + text.toStdString(), [this, text] {
            const cg::Scene before = window->session()->scene();
            EXPECT_FALSE(window->loadScene(writeFile(text)).isEmpty());
            EXPECT_TRUE(window->session()->scene() == before);
        });
    }
}

} // namespace cgstep
