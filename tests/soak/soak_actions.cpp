// The walk's random actions, but for scene files (soak_scene_actions.cpp): steps and keys,
// lessons, parameters, drags and the wheel, the language and the layout, each chosen from the
// state on screen. The order of the random draws is the walk: a change here changes every seed.
#include "soak_fixture.hpp"

#include "panels/param_panel.hpp"
#include "panels/step_bar.hpp"
#include "views/plane_view.hpp"
#include "views/space_view.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QSlider>
#include <QTest>
#include <QToolButton>

namespace cgstep {

namespace {

std::string xy(QPoint p) { return std::to_string(p.x()) + "," + std::to_string(p.y()); }

std::string pathText(const std::vector<QPoint>& path)
{
    std::string out;
    for (const QPoint& p : path) out += " " + xy(p);
    return out;
}

// Events sent straight to the widget, as QTest has no wheel and moves no held button.
void sendWheel(QWidget* w, QPoint at, int notches)
{
    QWheelEvent e(at, w->mapToGlobal(at), {}, {0, 120 * notches}, Qt::NoButton, {}, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(w, &e);
}

void sendDrag(QWidget* w, Qt::MouseButton button, QPoint from, const std::vector<QPoint>& path)
{
    QTest::mousePress(w, button, {}, from);
    for (const QPoint& p : path) {
        QMouseEvent e(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, button, {});
        QCoreApplication::sendEvent(w, &e);
    }
    QTest::mouseRelease(w, button, {}, path.back());
}

} // namespace

Action Soak::stepAction()
{
    StepBar* bar = window->stepBar();
    switch (pick(3)) {
    case 0: {
        const char* names[] = {"firstStep", "previousStep", "nextStep", "lastStep"};
        const char* name = names[pick(4)];
        return {std::string("click ") + name,
                [bar, name] { bar->findChild<QToolButton*>(QLatin1String(name))->click(); }};
    }
    case 1: {
        auto* slider = bar->findChild<QSlider*>();
        const int v = slider->minimum() + pick(slider->maximum() - slider->minimum() + 1);
        return {"step slider to " + std::to_string(v), [slider, v] { slider->setValue(v); }};
    }
    default: {
        const std::pair<Qt::Key, const char*> keys[] = {{Qt::Key_Left, "Left"},     {Qt::Key_Right, "Right"},
                                                        {Qt::Key_PageUp, "PageUp"}, {Qt::Key_PageDown, "PageDown"},
                                                        {Qt::Key_Space, "Space"},   {Qt::Key_Home, "Home"},
                                                        {Qt::Key_End, "End"}};
        const auto [key, name] = keys[pick(7)];
        return {std::string("key ") + name, [this, key] { QTest::keyClick(window.get(), key); }};
    }
    }
}

Action Soak::lessonAction(const QString& id)
{
    const auto& lessons = builtInCatalog().lessons;
    const int row = id.isEmpty() ? pick(static_cast<int>(lessons.size()))
                                 : static_cast<int>(builtInCatalog().find(id) - lessons.data());
    const QString to = lessons[static_cast<std::size_t>(row)].id;
    QListWidget* list = window->lessonList();
    if (list->isVisible() && chance(0.5))
        return {"click lesson " + str(to) + " in the list", [this, list, row, to] {
                    opened = to;
                    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                                      list->visualItemRect(list->item(row)).center());
                }};
    return {"open lesson " + str(to), [this, to] {
                opened = to;
                window->openLesson(to);
            }};
}

Action Soak::paramAction()
{
    ParamPanel* panel = window->paramPanel();
    const auto spins = panel->findChildren<QDoubleSpinBox*>();
    const auto combos = panel->findChildren<QComboBox*>();
    const int n = static_cast<int>(spins.size() + combos.size());
    if (n == 0) {
        Action a = stepAction();
        a.what = "(no parameters on this step) " + a.what;
        return a;
    }
    const int k = pick(n);
    if (k < spins.size()) return spinAction(spins[k]);
    QComboBox* combo = combos[k - spins.size()];
    const int i = chance(0.5) ? (chance(0.5) ? 0 : combo->count() - 1) : pick(combo->count());
    return {"choose " + str(combo->objectName()) + " " + std::to_string(i) + " (" + str(combo->itemText(i)) + ")",
            [combo, i] {
                combo->setCurrentIndex(i);
                if (!combo->objectName().startsWith(QLatin1String("param_"))) emit combo->activated(i); // a preset
            }};
}

// A number parameter at an end of its range, past it, by its slider, or typed (now and then badly).
Action Soak::spinAction(QDoubleSpinBox* spin)
{
    const std::string name = str(spin->objectName());
    switch (pick(5)) {
    case 0: return {name + " to its minimum", [spin] { spin->setValue(spin->minimum()); }};
    case 1: return {name + " to its maximum", [spin] { spin->setValue(spin->maximum()); }};
    case 2: {
        const double v = chance(0.5) ? spin->minimum() - 1000 : spin->maximum() + 1000;
        return {name + " to " + num(v) + " (past its range)", [spin, v] { spin->setValue(v); }};
    }
    case 3: {
        auto* slider = spin->parentWidget()->findChild<QSlider*>();
        const int v = chance(0.3) ? (chance(0.5) ? slider->minimum() : slider->maximum())
                                  : slider->minimum() + pick(slider->maximum() - slider->minimum() + 1);
        return {name + "'s slider to " + std::to_string(v), [slider, v] { slider->setValue(v); }};
    }
    default: {
        const QString typed =
            chance(0.15)
                ? QString::fromLatin1(oneOf(std::vector<const char*>{"", "-", "abc", "1e9", "--5", "0x10", "."}))
                : QString::number(uniform(spin->minimum(), spin->maximum()), 'f', spin->decimals());
        return {name + ": type " + str(typed) + " and Enter", [spin, typed] {
                    spin->setFocus();
                    spin->selectAll();
                    QTest::keyClicks(spin, typed);
                    QTest::keyClick(spin, Qt::Key_Return);
                }};
    }
    }
}

Action Soak::dragAction()
{
    const bool space = window->spaceView()->isVisible(), plane = window->planeView()->isVisible();
    if (space && (!plane || chance(0.5))) return orbitDrag();
    if (plane) return planeDrag();
    Action a = stepAction();
    a.what = "(no canvas on this step) " + a.what;
    return a;
}

// A drag of a handle (L02), a rectangle (L03's zoom steps) or a pan; now and then the wheel or
// a double click.
Action Soak::planeDrag()
{
    PlaneView* plane = window->planeView();
    const QRect r = plane->rect();
    if (chance(0.1)) return planeWheel();
    if (chance(0.05))
        return {"double click on the canvas",
                [plane, r] { QTest::mouseDClick(plane, Qt::LeftButton, {}, r.center()); }};
    const DragStart start = planeDragStart(r);
    const Qt::MouseButton button = !start.nearHandle && chance(0.15) ? Qt::RightButton : Qt::LeftButton;
    std::vector<QPoint> path;
    for (int k = 1 + pick(4); k > 0; --k) {
        const QPoint to = chance(0.15) ? start.from + QPoint(pick(9) - 4, pick(9) - 4)
                                       : pointIn(r, 40); // small, or anywhere, even outside
        path.push_back(to);
    }
    if (path.empty()) path.push_back(start.from);
    const std::string what = start.what + (button == Qt::RightButton ? " (right button)" : "") + " from " +
                             xy(start.from) + " to" + pathText(path);
    return {what, [plane, from = start.from, path, button] { sendDrag(plane, button, from, path); }};
}

Action Soak::planeWheel()
{
    PlaneView* plane = window->planeView();
    const QPoint at = pointIn(plane->rect());
    const int notches = (chance(0.5) ? 1 : -1) * (1 + pick(chance(0.1) ? 60 : 4));
    return {"wheel " + std::to_string(notches) + " on the canvas at " + xy(at),
            [plane, at, notches] { sendWheel(plane, at, notches); }};
}

// Where a drag on the canvas starts: mostly on a handle in sight, when the step has handles.
Soak::DragStart Soak::planeDragStart(const QRect& r)
{
    PlaneView* plane = window->planeView();
    LessonSession* s = window->session();
    const cg::Step* step = s->step();
    DragStart start{pointIn(r), "drag on the canvas", false};
    if (step && step->options.dragHandles && chance(0.8)) {
        const auto handles = s->handles();
        std::vector<cg::Handle> shown;
        for (const cg::Handle& h : handles)
            if (r.contains(plane->toScreen({h.at.x, h.at.y}).toPoint())) shown.push_back(h);
        if (!shown.empty()) {
            const cg::Handle& h = oneOf(shown);
            start.from = plane->toScreen({h.at.x, h.at.y}).toPoint();
            start.what = "drag handle " + h.id;
            for (const cg::Handle& o : handles)
                if ((plane->toScreen({o.at.x, o.at.y}) - QPointF(start.from)).manhattanLength() < 24)
                    start.nearHandle = true;
        }
    } else if (step && step->options.rubberBand) {
        start.what = "rectangle on the canvas";
    }
    return start;
}

Action Soak::orbitDrag()
{
    SpaceView* space = window->spaceView();
    const QRect r = space->rect();
    if (chance(0.1)) {
        const int notches = (chance(0.5) ? 1 : -1) * (1 + pick(30));
        return {"wheel " + std::to_string(notches) + " on the world view",
                [space, r, notches] { sendWheel(space, r.center(), notches); }};
    }
    if (chance(0.05))
        return {"double click on the world view",
                [space, r] { QTest::mouseDClick(space, Qt::LeftButton, {}, r.center()); }};
    const QPoint from = pointIn(r);
    std::vector<QPoint> path;
    for (int k = 1 + pick(5); k > 0; --k) path.push_back(from + QPoint(pick(801) - 400, pick(801) - 400));
    return {"orbit the world view from " + xy(from) + " to" + pathText(path),
            [space, from, path] { sendDrag(space, Qt::LeftButton, from, path); }};
}

Action Soak::languageAction()
{
    const QString to = Language::instance().next();
    if (chance(0.5))
        return {"Ctrl+L", [this, to] {
                    language = to;
                    QTest::keyClick(window.get(), Qt::Key_L, Qt::ControlModifier);
                }};
    return {"language " + str(to), [this, to] {
                language = to;
                Language::instance().set(to);
            }};
}

Action Soak::layoutAction()
{
    if (chance(0.3)) return textSizeAction();
    if (chance(0.35)) return presentationAction();
    const std::vector<QSize> sizes = {{1440, 900}, {1920, 1080}, {800, 600},  {1024, 768},
                                      {1280, 720}, {640, 480},   {2560, 1440}};
    const QSize size = oneOf(sizes);
    return {"resize to " + std::to_string(size.width()) + "x" + std::to_string(size.height()),
            [this, size] { window->resize(size); }};
}

Action Soak::textSizeAction()
{
    // Mostly on in the same direction, so that the walk reaches the ends of the range.
    if (chance(0.2)) largerText = !largerText;
    const bool larger = largerText;
    const int times = 1 + pick(4);
    return {std::string(larger ? "Ctrl+Shift+= (larger text)" : "Ctrl+Shift+- (smaller text)") + " " +
                std::to_string(times) + " times",
            [this, larger, times] {
                for (int k = 0; k < times; ++k)
                    QTest::keyClick(window.get(), larger ? Qt::Key_Equal : Qt::Key_Minus,
                                    Qt::ControlModifier | Qt::ShiftModifier);
            }};
}

Action Soak::presentationAction()
{
    if (chance(0.5))
        return {"F5", [this] {
                    presentation = !presentation;
                    QTest::keyClick(window.get(), Qt::Key_F5);
                }};
    return {"presentation layout " + std::string(presentation ? "off" : "on"), [this] {
                presentation = !presentation;
                window->setPresentation(presentation);
            }};
}

} // namespace cgstep
