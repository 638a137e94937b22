// A soak of the main window, offscreen: a seeded random walk of what a user does (steps, keys,
// parameters at their extremes, drags on the canvas and the world view, scene files good and
// bad, language switches, the presentation layout and window sizes) through every lesson, with
// the state checked after every action. A failure prints the seed, the action's number and every
// action so far; CGSTEP_SOAK_ACTIONS=N stops after N actions, CGSTEP_SOAK_SEED=S walks another
// seed, CGSTEP_SOAK_VERBOSE=1 prints each action as it goes. At the end, disabled by name, the
// known bugs the walk keeps clear of.
#include "records.hpp"
#include "window_fixture.hpp"

#include "panels/matrix_panel.hpp"
#include "panels/param_panel.hpp"
#include "panels/step_bar.hpp"
#include "panels/text_panel.hpp"
#include "session/language.hpp"
#include "session/lesson_session.hpp"
#include "session/scene_file.hpp"
#include "views/chart_view.hpp"
#include "views/plane_view.hpp"
#include "views/space_view.hpp"
#include "window/main_window.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QRegularExpression>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

namespace cgstep {

namespace {

constexpr qint64 kActionLimitMs = 5000; // one action that takes longer fails the case
constexpr int kHangSeconds = 15;        // one that never returns: the watchdog prints the replay and exits

// The actions done so far, and a watchdog: an action that has not returned after kHangSeconds
// is a hang, which no check after it would ever see, so the watchdog prints the replay and
// ends the process (CTest's TIMEOUT is the last resort).
class ActionLog {
public:
    // The seed of a random walk, or none for given actions.
    explicit ActionLog(std::optional<unsigned> seed) : seed_(seed), thread_([this] { watch(); })
    {
        current_ = this;
        for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, onCrash);
    }
    ~ActionLog()
    {
        for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
        current_ = nullptr;
        {
            const std::lock_guard lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    void begin(std::string what)
    {
        const std::lock_guard lock(mutex_);
        actions_.push_back(std::move(what));
        started_ = std::chrono::steady_clock::now();
        busy_ = true;
    }
    void end()
    {
        const std::lock_guard lock(mutex_);
        busy_ = false;
    }
    std::string replay() const
    {
        const std::lock_guard lock(mutex_);
        return replayLocked();
    }

private:
    std::string replayLocked() const
    {
        std::ostringstream out;
        if (seed_)
            out << "seed " << *seed_ << ", action " << actions_.size()
                << " of the walk; replay with CGSTEP_SOAK_SEED=" << *seed_ << " CGSTEP_SOAK_ACTIONS=" << actions_.size()
                << ". The actions:\n";
        else
            out << "the actions:\n";
        for (std::size_t i = 0; i < actions_.size(); ++i) out << "  " << i + 1 << ". " << actions_[i] << '\n';
        return out.str();
    }
    void watch()
    {
        std::unique_lock lock(mutex_);
        while (!stop_) {
            wake_.wait_for(lock, std::chrono::milliseconds(200));
            if (busy_ && std::chrono::steady_clock::now() - started_ > std::chrono::seconds(kHangSeconds)) {
                std::fprintf(stderr, "soak: the last action has not returned after %d s (a hang), %s", kHangSeconds,
                             replayLocked().c_str());
                std::fflush(stderr);
                std::_Exit(3);
            }
        }
    }

    // A crash: the replay, as well as it can be written from a signal handler, then the crash.
    static void onCrash(int sig)
    {
        if (current_) {
            std::fprintf(stderr, "soak: signal %d during the last action, %s", sig, current_->replayLocked().c_str());
            std::fflush(stderr);
        }
        std::signal(sig, SIG_DFL);
        std::raise(sig);
    }
    static inline ActionLog* current_ = nullptr;

    std::optional<unsigned> seed_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::vector<std::string> actions_;
    std::chrono::steady_clock::time_point started_;
    bool busy_ = false, stop_ = false;
    std::thread thread_; // last: started once the rest is ready
};

std::string str(const QString& s) { return s.toStdString(); }

std::string num(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

// Every number of a step that is not finite, by record; a vertex of L06's screen picture at or
// behind the eye has no value (documented), any other missing point is reported too.
std::vector<std::string> nonFinite(const cg::Step& step, bool screenMayLackPoints)
{
    std::vector<std::string> out;
    auto bad = [&](const std::string& where) { out.push_back(step.id + ": " + where + " is not finite"); };
    auto inputs = [&](const std::string& what, const cg::Inputs& in) {
        for (const auto& [k, v] : in)
            if (const auto* d = std::get_if<double>(&v); d && !std::isfinite(*d)) bad(what + " input " + k);
    };
    for (const cg::Record& r : step.records) {
        if (const auto* m = std::get_if<cg::MatrixRecord>(&r)) {
            for (double v : m->values)
                if (!std::isfinite(v)) bad("matrix " + m->name);
        } else if (const auto* p = std::get_if<cg::PointsRecord>(&r)) {
            for (std::size_t i = 0; i < p->points.size(); ++i) {
                const auto& q = p->points[i];
                if (!q) {
                    if (!(screenMayLackPoints && p->name == "screen"))
                        out.push_back(step.id + ": points " + p->name + " [" + std::to_string(i) + "] has no value");
                } else if (!std::isfinite(q->x) || !std::isfinite(q->y) || !std::isfinite(q->z)) {
                    bad("points " + p->name + " [" + std::to_string(i) + "]");
                }
            }
        } else if (const auto* s = std::get_if<cg::ScalarRecord>(&r)) {
            if (!std::isfinite(s->value)) bad("scalar " + s->name);
        } else if (const auto* d = std::get_if<cg::DecisionRecord>(&r)) {
            inputs("decision " + d->test, d->inputs);
        } else if (const auto* g = std::get_if<cg::SegmentRecord>(&r)) {
            inputs("segment " + g->name, g->inputs);
            if (g->visible &&
                !(std::isfinite(g->a.x) && std::isfinite(g->a.y) && std::isfinite(g->b.x) && std::isfinite(g->b.y)))
                bad("segment " + g->name);
        }
    }
    return out;
}

QByteArray rectJson(const cg::Rect& r)
{
    return QByteArray::fromStdString("[" + num(r.xmin) + ", " + num(r.ymin) + ", " + num(r.xmax) + ", " + num(r.ymax) +
                                     "]");
}

QByteArray sceneJson(const cg::Scene& scene)
{
    QByteArray out;
    if (const auto* c = std::get_if<cg::ClipScene>(&scene)) {
        out = "{\"window\": " + rectJson(c->window) + ",\n \"segments\": [";
        for (std::size_t i = 0; i < c->segments.size(); ++i) {
            const auto& s = c->segments[i];
            out += (i ? ",\n  " : "") + rectJson({s.a.x, s.a.y, s.b.x, s.b.y});
        }
        out += "]}\n";
    } else if (const auto* z = std::get_if<cg::ZoomScene>(&scene)) {
        out = "{\"zooms\": [";
        for (std::size_t i = 0; i < z->zooms.size(); ++i) out += (i ? ",\n  " : "") + rectJson(z->zooms[i]);
        out += "]}\n";
    }
    return out;
}

enum class Area { Steps, Params, Drags, Scenes, Language, Layout };

// One action: what it is, in words a person can replay, and doing it.
struct Action {
    std::string what;
    std::function<void()> run;
};

struct Soak : WindowTest {
    void SetUp() override
    {
        WindowTest::SetUp();
        opened = window->session()->lesson()->id;
    }

    // `actions` random actions from `areas` (a step now and then besides); `lessons` are visited
    // in order, an equal share of the actions each; with none, a lesson is opened at random now
    // and then.
    void soak(unsigned seed, int actions, std::vector<Area> areas, const QStringList& lessons);

    // The actions, each chosen from the state on screen.
    Action stepAction();
    Action lessonAction(const QString& id = {});
    Action paramAction();
    Action dragAction();
    Action planeDrag();
    Action orbitDrag();
    Action sceneAction();
    Action languageAction();
    Action layoutAction();

    // One given action, timed and watched, then the state checked on every step of the run.
    void soakOne(const std::string& what, const std::function<void()>& run);

    // What is wrong with the state on screen after an action; empty when it is consistent.
    std::vector<std::string> problems();

    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
    bool chance(double p) { return std::bernoulli_distribution(p)(rng); }
    template <class T>
    const T& oneOf(const std::vector<T>& v)
    {
        return v[static_cast<std::size_t>(pick(static_cast<int>(v.size())))];
    }
    QPoint pointIn(const QRect& r, int margin = 0)
    {
        return {r.left() - margin + pick(r.width() + 2 * margin), r.top() - margin + pick(r.height() + 2 * margin)};
    }
    QString writeFile(const QByteArray& bytes);
    cg::Scene randomScene();
    std::string stepName() const
    {
        const cg::Step* s = window->session()->step();
        return str(opened) + " " + (s ? s->id : std::string("(none)"));
    }

    std::mt19937 rng;
    QString opened;          // the lesson the walk opened last
    QString language = "en"; // and the language, the layout it asked for
    bool presentation = false;
    bool largerText = true;           // the way text sizes go
    std::vector<std::string> pending; // problems an action found itself (a scene that was not kept)
    QTemporaryDir dir;
    int files = 0;
};

// The events an action posted, its paints, and the widgets it left for deletion.
void settle()
{
    for (int k = 0; k < 3; ++k) QCoreApplication::processEvents();
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
}

void Soak::soak(unsigned seed, int actions, std::vector<Area> areas, const QStringList& lessons)
{
    // The lessons' shares come from the case's own count, so that a shorter replay is the same walk.
    const int share = std::max(1, actions / std::max(1, static_cast<int>(lessons.size())));
    if (!qEnvironmentVariableIsEmpty("CGSTEP_SOAK_SEED")) seed = qEnvironmentVariable("CGSTEP_SOAK_SEED").toUInt();
    if (!qEnvironmentVariableIsEmpty("CGSTEP_SOAK_ACTIONS"))
        actions = qEnvironmentVariableIntValue("CGSTEP_SOAK_ACTIONS");
    const bool verbose = !qEnvironmentVariableIsEmpty("CGSTEP_SOAK_VERBOSE");
    rng.seed(seed);
    ActionLog log(seed);
    QElapsedTimer all;
    all.start();
    qint64 slowest = 0;
    std::string slowestWhat;
    for (int n = 0; n < actions; ++n) {
        Action a;
        if (!lessons.isEmpty() && n % share == 0 && n / share < lessons.size())
            a = lessonAction(lessons[n / share]);
        else if (lessons.isEmpty() && chance(0.06))
            a = lessonAction();
        else if (chance(0.25))
            a = stepAction();
        else
            switch (oneOf(areas)) {
            case Area::Steps: a = stepAction(); break;
            case Area::Params: a = paramAction(); break;
            case Area::Drags: a = dragAction(); break;
            case Area::Scenes: a = sceneAction(); break;
            case Area::Language: a = languageAction(); break;
            case Area::Layout: a = layoutAction(); break;
            }
        if (verbose) std::printf("soak %d. %s: %s\n", n + 1, stepName().c_str(), a.what.c_str());
        log.begin(stepName() + ": " + a.what);
        QElapsedTimer t;
        t.start();
        a.run();
        settle();
        const qint64 ms = t.elapsed();
        log.end();
        if (ms > slowest) {
            slowest = ms;
            slowestWhat = std::to_string(n + 1) + ". " + stepName() + ": " + a.what.substr(0, 200);
        }
        std::vector<std::string> wrong = problems();
        if (ms > kActionLimitMs) wrong.push_back("the action took " + std::to_string(ms) + " ms");
        if (!wrong.empty()) {
            std::string text;
            for (const std::string& w : wrong) text += "  " + w + "\n";
            FAIL() << "after action " << n + 1 << ":\n" << text << log.replay();
        }
    }
    std::printf("soak: seed %u, %d actions in %lld ms, the slowest %lld ms: %s\n", seed, actions,
                static_cast<long long>(all.elapsed()), static_cast<long long>(slowest), slowestWhat.c_str());
}

void Soak::soakOne(const std::string& what, const std::function<void()>& run)
{
    ActionLog log(std::nullopt);
    opened = window->session()->lesson()->id;
    log.begin(stepName() + ": " + what);
    QElapsedTimer t;
    t.start();
    run();
    settle();
    const qint64 ms = t.elapsed();
    log.end();
    EXPECT_LE(ms, kActionLimitMs) << log.replay();
    for (int i = 0; i < window->session()->stepCount(); ++i) {
        window->session()->setStepIndex(i);
        settle();
        for (const std::string& p : problems()) ADD_FAILURE() << p << "\n" << log.replay();
    }
}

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
    if (k >= spins.size()) {
        QComboBox* combo = combos[k - spins.size()];
        const int i = chance(0.5) ? (chance(0.5) ? 0 : combo->count() - 1) : pick(combo->count());
        return {"choose " + str(combo->objectName()) + " " + std::to_string(i) + " (" + str(combo->itemText(i)) + ")",
                [combo, i] { combo->setCurrentIndex(i); }};
    }
    QDoubleSpinBox* spin = spins[k];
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
// a double click. A drag that would put a segment through a window corner is left out.
Action Soak::planeDrag()
{
    PlaneView* plane = window->planeView();
    LessonSession* s = window->session();
    const cg::Step* step = s->step();
    const QRect r = plane->rect();
    if (chance(0.1)) {
        const QPoint at = pointIn(r);
        const int notches = (chance(0.5) ? 1 : -1) * (1 + pick(chance(0.1) ? 60 : 4));
        return {"wheel " + std::to_string(notches) + " on the canvas at " + std::to_string(at.x()) + "," +
                    std::to_string(at.y()),
                [plane, at, notches] {
                    QWheelEvent e(at, plane->mapToGlobal(at), {}, {0, 120 * notches}, Qt::NoButton, {},
                                  Qt::NoScrollPhase, false);
                    QCoreApplication::sendEvent(plane, &e);
                }};
    }
    if (chance(0.05))
        return {"double click on the canvas",
                [plane, r] { QTest::mouseDClick(plane, Qt::LeftButton, {}, r.center()); }};

    QPoint from = pointIn(r);
    std::string what = "drag on the canvas";
    std::vector<cg::Handle> near; // the handles a press at `from` may take
    if (step && step->options.dragHandles && chance(0.8)) {
        const auto handles = s->handles();
        std::vector<cg::Handle> shown;
        for (const cg::Handle& h : handles)
            if (r.contains(plane->toScreen({h.at.x, h.at.y}).toPoint())) shown.push_back(h);
        if (!shown.empty()) {
            const cg::Handle& h = oneOf(shown);
            from = plane->toScreen({h.at.x, h.at.y}).toPoint();
            what = "drag handle " + h.id;
            for (const cg::Handle& o : handles)
                if ((plane->toScreen({o.at.x, o.at.y}) - QPointF(from)).manhattanLength() < 24) near.push_back(o);
        }
    } else if (step && step->options.rubberBand) {
        what = "rectangle on the canvas";
    }
    const Qt::MouseButton button = near.empty() && chance(0.15) ? Qt::RightButton : Qt::LeftButton;
    std::vector<QPoint> path;
    for (int k = 1 + pick(4); k > 0; --k) {
        const QPoint to =
            chance(0.15) ? from + QPoint(pick(9) - 4, pick(9) - 4) : pointIn(r, 40); // small, or anywhere, even outside
        path.push_back(to);
    }
    if (path.empty()) path.push_back(from);
    what += std::string(button == Qt::RightButton ? " (right button)" : "") + " from " + std::to_string(from.x()) +
            "," + std::to_string(from.y()) + " to";
    for (const QPoint& p : path) what += " " + std::to_string(p.x()) + "," + std::to_string(p.y());
    return {what, [plane, from, path, button] {
                QTest::mousePress(plane, button, {}, from);
                for (const QPoint& p : path) {
                    QMouseEvent e(QEvent::MouseMove, p, plane->mapToGlobal(p), Qt::NoButton, button, {});
                    QCoreApplication::sendEvent(plane, &e);
                }
                QTest::mouseRelease(plane, button, {}, path.back());
            }};
}

Action Soak::orbitDrag()
{
    SpaceView* space = window->spaceView();
    const QRect r = space->rect();
    if (chance(0.1)) {
        const int notches = (chance(0.5) ? 1 : -1) * (1 + pick(30));
        return {"wheel " + std::to_string(notches) + " on the world view", [space, r, notches] {
                    QWheelEvent e(r.center(), space->mapToGlobal(r.center()), {}, {0, 120 * notches}, Qt::NoButton, {},
                                  Qt::NoScrollPhase, false);
                    QCoreApplication::sendEvent(space, &e);
                }};
    }
    if (chance(0.05))
        return {"double click on the world view",
                [space, r] { QTest::mouseDClick(space, Qt::LeftButton, {}, r.center()); }};
    const QPoint from = pointIn(r);
    std::vector<QPoint> path;
    for (int k = 1 + pick(5); k > 0; --k) path.push_back(from + QPoint(pick(801) - 400, pick(801) - 400));
    std::string what = "orbit the world view from " + std::to_string(from.x()) + "," + std::to_string(from.y()) + " to";
    for (const QPoint& p : path) what += " " + std::to_string(p.x()) + "," + std::to_string(p.y());
    return {what, [space, from, path] {
                QTest::mousePress(space, Qt::LeftButton, {}, from);
                for (const QPoint& p : path) {
                    QMouseEvent e(QEvent::MouseMove, p, space->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, {});
                    QCoreApplication::sendEvent(space, &e);
                }
                QTest::mouseRelease(space, Qt::LeftButton, {}, path.back());
            }};
}

QString Soak::writeFile(const QByteArray& bytes)
{
    const QString path = dir.filePath(QStringLiteral("scene%1.json").arg(++files));
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) f.write(bytes);
    return path;
}

// A scene of the lesson's kind: ordinary, or extreme but within what a user may give (far
// away, tiny, degenerate, many), and never a segment through a window corner.
cg::Scene Soak::randomScene()
{
    const cg::Scene like = window->session()->lesson()->program->defaultScene();
    const double scale = oneOf(std::vector<double>{1, 1, 1, 1e-3, 1e3, 1e6});
    const double offset = chance(0.2) ? uniform(-1e6, 1e6) : 0;
    auto coord = [&] { return offset + scale * uniform(-5, 15); };
    auto rect = [&] {
        const double x = coord(), y = coord();
        const double w = scale * (chance(0.1) ? 1e-3 : uniform(0.01, 12)),
                     h = scale * (chance(0.1) ? 1e-3 : uniform(0.01, 10));
        return cg::Rect{x, y, x + w, y + h};
    };
    if (std::holds_alternative<cg::ZoomScene>(like)) {
        cg::ZoomScene z;
        for (int k = pick(6); k > 0; --k) z.zooms.push_back(rect());
        return z;
    }
    cg::ClipScene c;
    c.window = rect();
    for (int k = pick(chance(0.1) ? 40 : 9); k > 0; --k) {
        cg::ClipScene::Segment seg{{coord(), coord()}, {coord(), coord()}};
        switch (pick(8)) {
        case 0: seg.b = seg.a; break;                     // a point
        case 1: seg.b.x = seg.a.x; break;                 // vertical
        case 2: seg.b.y = seg.a.y; break;                 // horizontal
        case 3: seg.a.y = seg.b.y = c.window.ymin; break; // along an edge
        default: break;
        }
        c.segments.push_back(seg);
    }
    return c;
}

// File → Open scene with a good file, or a broken one that must be refused with the scene kept.
Action Soak::sceneAction()
{
    const Lesson* lesson = window->session()->lesson();
    const bool takes = lesson->program->takesScene();
    if (takes && chance(0.4)) {
        const cg::Scene scene = randomScene();
        const QByteArray text = sceneJson(scene);
        const QString path = writeFile(text);
        return {"open scene " + str(path) + ":\n" + text.toStdString(), [this, path, scene] {
                    const QString error = window->loadScene(path);
                    if (!error.isEmpty())
                        pending.push_back("a good scene was refused: " + str(error));
                    else if (!(window->session()->scene() == scene))
                        pending.push_back("the scene opened is not the file's");
                }};
    }
    const QByteArray good =
        takes ? sceneJson(randomScene()) : QByteArray("{\"window\": [0, 0, 4, 4], \"segments\": []}");
    const std::vector<QByteArray> broken = {
        "",
        "[1, 2, 3]",
        "{\"window\": [0, 0, 4, 4],\n \"segments\": [[1, 1, 2]]}",
        "{\"window\": [4, 0, 0, 4], \"segments\": []}",
        "{\"window\": [0, 0, 0, 4], \"segments\": []}",
        "{\"window\": [0, 0, 4, 4], \"segments\": [[1, \"a\", 2, 2]]}",
        "{\"window\": [0, 0, 4, 4], \"segments\": [[1, 1e999, 2, 2]]}",
        "{\"window\": [0, 0, 4, 4]}",
        "{\"window\": null, \"segments\": []}",
        "{\"segments\": [[0, 0, 1, 1]]}",
        "{\"zooms\": [[0, 0, 1]]}",
        "{\"zooms\": [[1, 1, 0, 0]]}",
        "{\"zooms\": 5}",
        "{\"zooms\": [[0, 0, 1, \"x\"]]}",
        "{\"zooms\": [[0, 0, -1e999, 1]]}",
        "{\"zooms\": [[0, 0, 1, 1]],",
        "\xff\xfe\x00garbage",
        QByteArray(20000, '['),
    };
    QByteArray text;
    std::string what;
    QString path;
    switch (pick(takes ? 4 : 2)) {
    case 0:
        path = dir.filePath(QStringLiteral("missing%1.json").arg(++files));
        what = "open a missing scene file";
        break;
    case 1:
        path = dir.path();
        what = "open a folder as a scene";
        if (!takes) {
            text = good;
            path = writeFile(text);
            what = "open a scene in a lesson that takes none";
        }
        break;
    case 2: {
        const int k = pick(static_cast<int>(broken.size()));
        text = broken[static_cast<std::size_t>(k)];
        path = writeFile(text);
        what = "open broken scene #" + std::to_string(k);
        break;
    }
    default: {
        const QByteArray trimmed = good.trimmed();
        const int cut = pick(static_cast<int>(trimmed.size()));
        text = trimmed.left(cut);
        path = writeFile(text);
        what = "open a scene cut off after byte " + std::to_string(cut);
    }
    }
    if (text.size() < 400) what += ": " + text.toStdString();
    return {what, [this, path] {
                const cg::Scene before = window->session()->scene();
                const QString error = window->loadScene(path);
                if (error.isEmpty()) pending.push_back("a broken scene was opened");
                if (!(window->session()->scene() == before)) pending.push_back("a refused scene changed the scene");
            }};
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
    if (chance(0.3)) {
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
    if (chance(0.35)) {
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
    const std::vector<QSize> sizes = {{1440, 900}, {1920, 1080}, {800, 600},  {1024, 768},
                                      {1280, 720}, {640, 480},   {2560, 1440}};
    const QSize size = oneOf(sizes);
    return {"resize to " + std::to_string(size.width()) + "x" + std::to_string(size.height()),
            [this, size] { window->resize(size); }};
}

std::vector<std::string> Soak::problems()
{
    std::vector<std::string> out;
    std::swap(out, pending);
    LessonSession* s = window->session();
    const Lesson* lesson = s->lesson();
    if (!lesson || lesson->id != opened) {
        out.push_back("the lesson shown is " + (lesson ? str(lesson->id) : std::string("none")) + ", not " +
                      str(opened));
        return out;
    }
    const auto& lessons = builtInCatalog().lessons;
    if (window->lessonList()->currentRow() != static_cast<int>(lesson - lessons.data()))
        out.push_back("the lesson list marks row " + std::to_string(window->lessonList()->currentRow()));
    if (!window->windowTitle().contains(lesson->id)) out.push_back("the window title is " + str(window->windowTitle()));
    if (Language::instance().current() != language)
        out.push_back("the language is " + str(Language::instance().current()));
    if (window->presentation() != presentation) out.push_back("the presentation layout is not as asked");

    const int i = s->stepIndex(), n = s->stepCount();
    if (n <= 0 || i < 0 || i >= n || !s->step()) {
        out.push_back("step " + std::to_string(i) + " of " + std::to_string(n));
        return out;
    }
    const QString position = QCoreApplication::translate("cgstep::StepBar", "Step %1 of %2").arg(i + 1).arg(n);
    if (window->stepBar()->positionText() != position)
        out.push_back("the step bar shows \"" + str(window->stepBar()->positionText()) + "\", not \"" + str(position) +
                      "\"");
    const auto* slider = window->stepBar()->findChild<QSlider*>();
    if (slider->value() != i + 1 || slider->maximum() != n)
        out.push_back("the step slider is at " + std::to_string(slider->value()) + " of " +
                      std::to_string(slider->maximum()));

    const cg::Step& step = *s->step();
    for (std::string& p : nonFinite(step, lesson->id == QLatin1String("L06"))) out.push_back(std::move(p));
    for (const cg::ParamSpec& spec : lesson->program->params()) {
        const double v = s->param(QString::fromStdString(spec.name));
        if (!(v >= spec.min && v <= spec.max))
            out.push_back("parameter " + spec.name + " = " + num(v) + " is out of range");
    }
    // The parameter panel shows the session's values.
    for (QDoubleSpinBox* spin : window->paramPanel()->findChildren<QDoubleSpinBox*>()) {
        const double v = s->param(spin->objectName().mid(6));
        if (std::abs(spin->value() - v) > 0.51 * std::pow(10.0, -spin->decimals()))
            out.push_back(str(spin->objectName()) + " shows " + num(spin->value()) + ", the session has " + num(v));
    }
    for (QComboBox* combo : window->paramPanel()->findChildren<QComboBox*>())
        if (combo->currentIndex() != static_cast<int>(s->param(combo->objectName().mid(6))))
            out.push_back(str(combo->objectName()) + " shows choice " + std::to_string(combo->currentIndex()));

    // The canvas and the world view look at somewhere, from somewhere.
    const QRectF seen = window->planeView()->visibleWorld();
    if (window->planeView()->isVisible() &&
        !(std::isfinite(seen.left()) && std::isfinite(seen.top()) && std::isfinite(seen.width()) &&
          std::isfinite(seen.height()) && seen.width() > 0 && seen.height() > 0))
        out.push_back("the canvas shows the world's rectangle " + num(seen.left()) + ", " + num(seen.top()) + ", " +
                      num(seen.width()) + " × " + num(seen.height()));
    const double theta = window->spaceView()->cameraTheta(), phi = window->spaceView()->cameraPhi();
    if (!std::isfinite(theta) || !(phi >= 0 && phi <= 180))
        out.push_back("the world view's camera is at θ " + num(theta) + ", φ " + num(phi));
    for (const cg::Handle& h : s->handles())
        if (!std::isfinite(h.at.x) || !std::isfinite(h.at.y)) out.push_back("handle " + h.id + " is not finite");

    // The views the step asks for, and no other.
    const cg::ViewKind view = step.options.view;
    if (window->chartView()->isVisible() != (view == cg::ViewKind::Chart))
        out.push_back("the chart's visibility is wrong");
    if (window->spaceView()->isVisible() != (view == cg::ViewKind::Space))
        out.push_back("the world view's visibility is wrong");
    if (window->planeView()->isVisible() != (view != cg::ViewKind::Chart))
        out.push_back("the canvas's visibility is wrong");

    // What is shown: the step's text with its placeholders filled, and numbers that are numbers.
    static const QRegularExpression placeholder(QStringLiteral("\\{[a-z_]+\\}"));
    static const QRegularExpression notANumber(QStringLiteral("\\b(nan|inf)\\b|\u221e"),
                                               QRegularExpression::CaseInsensitiveOption);
    const QString md = window->textPanel()->markdownShown();
    if (md.trimmed().isEmpty()) out.push_back("the step has no text");
    if (md.contains(placeholder)) out.push_back("the text has an unfilled placeholder");
    if (md.contains(notANumber)) out.push_back("the text shows a number that is not finite");
    for (const MatrixView* m : window->matrixPanel()->matrixViews())
        if (m->shownNumbers().join(u' ').contains(notANumber))
            out.push_back("matrix " + m->matrix().name + " shows a number that is not finite");
    return out;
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

// Found by the soak test: after a pan, the canvas keeps its scale when a scene is opened, and
// with a scene millions of units wide each paint took seconds, its dashed and dotted lines
// stroked along their whole length off the canvas; now only the part on the canvas is.
TEST_F(Soak, ALongDashedLineOffTheCanvasPaintsQuickly)
{
    go(QStringLiteral("L02"), QStringLiteral("summary"));
    PlaneView* plane = window->planeView();
    QTest::mousePress(plane, Qt::RightButton, {}, QPoint(100, 100));
    QTest::mouseMove(plane, QPoint(120, 110));
    QTest::mouseRelease(plane, Qt::RightButton, {}, QPoint(120, 110));
    ASSERT_EQ(window->loadScene(
                  writeFile("{\"window\": [0, 0, 4, 4], \"segments\": [[-1e7, 1, 1e7, 3], [-1e7, -1e7, 1e7, 1e7]]}")),
              QString());
    for (const char* step : {"summary", "seg1.result", "seg2.result"}) {
        window->session()->setStepIndex(window->session()->indexOfStep(QString::fromLatin1(step)));
        settle();
        QElapsedTimer t;
        t.start();
        plane->grab();
        EXPECT_LT(t.elapsed(), 500) << step;
    }
}

// Regression: a line reaching more than 10⁶ pixels off the canvas was drawn with each end moved
// into ±10⁶ on its own, which turned it. Slope 2 from (1, 1): it must pass where y = 2x − 1.
TEST_F(Soak, ALineReachingFarOffTheCanvasKeepsItsSlope)
{
    go(QStringLiteral("L02"), QStringLiteral("window"));
    PlaneView* plane = window->planeView();
    QTest::mousePress(plane, Qt::RightButton, {}, QPoint(100, 100)); // a pan: no refit for the new scene
    QTest::mouseMove(plane, QPoint(101, 100));
    QTest::mouseRelease(plane, Qt::RightButton, {}, QPoint(101, 100));
    ASSERT_EQ(window->loadScene(writeFile("{\"window\": [0, 0, 4, 4], \"segments\": [[1, 1, 1e9, 1999999999]]}")),
              QString());
    window->session()->setStepIndex(window->session()->indexOfStep(QStringLiteral("seg1.outcodes")));
    settle();
    const QImage shot = plane->grab().toImage();
    // The world point on the line at the canvas's middle height, and some orange near it.
    const double yMid = plane->toWorld(QPoint(plane->width() / 2, plane->height() / 3)).y();
    const QPointF at = plane->toScreen({(yMid + 1) / 2, yMid});
    ASSERT_TRUE(shot.rect().adjusted(4, 4, -4, -4).contains(at.toPoint())) << at.x() << "," << at.y();
    bool drawn = false;
    for (int dx = -3; dx <= 3; ++dx)
        for (int dy = -3; dy <= 3; ++dy) {
            const QColor c = shot.pixelColor(at.toPoint() + QPoint(dx, dy));
            drawn = drawn || c.red() > c.blue() + 60;
        }
    EXPECT_TRUE(drawn) << "no line at " << at.x() << "," << at.y();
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
