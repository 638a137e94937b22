// The replay log with its watchdog, and the walk: actions chosen, done, timed and checked.
#include "soak_fixture.hpp"

#include "views/plane_view.hpp"

#include <QElapsedTimer>
#include <QFile>
#include <QTest>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace cgstep {

namespace {

constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

} // namespace

ActionLog::ActionLog(std::optional<unsigned> seed) : seed_(seed), thread_([this] { watch(); })
{
    current_ = this;
    for (int sig : kCrashSignals) std::signal(sig, onCrash);
}

ActionLog::~ActionLog()
{
    for (int sig : kCrashSignals) std::signal(sig, SIG_DFL);
    current_ = nullptr;
    {
        const std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void ActionLog::begin(std::string what)
{
    const std::lock_guard lock(mutex_);
    actions_.push_back(std::move(what));
    started_ = std::chrono::steady_clock::now();
    busy_ = true;
}

void ActionLog::end()
{
    const std::lock_guard lock(mutex_);
    busy_ = false;
}

std::string ActionLog::replay() const
{
    const std::lock_guard lock(mutex_);
    return replayLocked();
}

std::string ActionLog::replayLocked() const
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

void ActionLog::watch()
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
void ActionLog::onCrash(int sig)
{
    if (current_) {
        std::fprintf(stderr, "soak: signal %d during the last action, %s", sig, current_->replayLocked().c_str());
        std::fflush(stderr);
    }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

std::string str(const QString& s) { return s.toStdString(); }

std::string num(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

void settle()
{
    for (int k = 0; k < 3; ++k) QCoreApplication::processEvents();
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
}

void Soak::SetUp()
{
    WindowTest::SetUp();
    opened = window->session()->lesson()->id;
}

namespace {

// The replay's environment: another seed, or fewer actions.
void readReplayEnvironment(unsigned& seed, int& actions)
{
    if (!qEnvironmentVariableIsEmpty("CGSTEP_SOAK_SEED")) seed = qEnvironmentVariable("CGSTEP_SOAK_SEED").toUInt();
    if (!qEnvironmentVariableIsEmpty("CGSTEP_SOAK_ACTIONS"))
        actions = qEnvironmentVariableIntValue("CGSTEP_SOAK_ACTIONS");
}

std::string lines(const std::vector<std::string>& items)
{
    std::string text;
    for (const std::string& w : items) text += "  " + w + "\n";
    return text;
}

} // namespace

void Soak::soak(unsigned seed, int actions, std::vector<Area> areas, const QStringList& lessons)
{
    // The lessons' shares come from the case's own count, so that a shorter replay is the same walk.
    const int share = std::max(1, actions / std::max(1, static_cast<int>(lessons.size())));
    readReplayEnvironment(seed, actions);
    const bool verbose = !qEnvironmentVariableIsEmpty("CGSTEP_SOAK_VERBOSE");
    rng.seed(seed);
    ActionLog log(seed);
    QElapsedTimer all;
    all.start();
    qint64 slowest = 0;
    std::string slowestWhat;
    for (int n = 0; n < actions; ++n) {
        const Action a = nextAction(n, share, areas, lessons);
        if (verbose) std::printf("soak %d. %s: %s\n", n + 1, stepName().c_str(), a.what.c_str());
        const qint64 ms = timed(log, a.what, a.run);
        if (ms > slowest) {
            slowest = ms;
            slowestWhat = std::to_string(n + 1) + ". " + stepName() + ": " + a.what.substr(0, 200);
        }
        std::vector<std::string> wrong = problems();
        if (!wrong.empty()) FAIL() << "after action " << n + 1 << ":\n" << lines(wrong) << log.replay();
    }
    std::printf("soak: seed %u, %d actions in %lld ms, the slowest %lld ms: %s\n", seed, actions,
                static_cast<long long>(all.elapsed()), static_cast<long long>(slowest), slowestWhat.c_str());
}

qint64 Soak::timed(ActionLog& log, const std::string& what, const std::function<void()>& run)
{
    log.begin(stepName() + ": " + what);
    QElapsedTimer t;
    t.start();
    run();
    settle();
    const qint64 ms = t.elapsed();
    log.end();
    return ms;
}

Action Soak::nextAction(int n, int share, const std::vector<Area>& areas, const QStringList& lessons)
{
    if (!lessons.isEmpty() && n % share == 0 && n / share < lessons.size()) return lessonAction(lessons[n / share]);
    if (lessons.isEmpty() && chance(0.06)) return lessonAction();
    if (chance(0.25)) return stepAction();
    return areaAction(oneOf(areas));
}

Action Soak::areaAction(Area area)
{
    switch (area) {
    case Area::Steps: return stepAction();
    case Area::Params: return paramAction();
    case Area::Drags: return dragAction();
    case Area::Scenes: return sceneAction();
    case Area::Language: return languageAction();
    case Area::Layout: return layoutAction();
    }
    return {};
}

void Soak::soakOne(const std::string& what, const std::function<void()>& run)
{
    ActionLog log(std::nullopt);
    opened = window->session()->lesson()->id;
    timed(log, what, run); // a hang is the watchdog's: the time is only reported
    for (int i = 0; i < window->session()->stepCount(); ++i) {
        window->session()->setStepIndex(i);
        settle();
        for (const std::string& p : problems()) ADD_FAILURE() << p << "\n" << log.replay();
    }
}

QString Soak::writeFile(const QByteArray& bytes)
{
    const QString path = dir.filePath(QStringLiteral("scene%1.json").arg(++files));
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) f.write(bytes);
    return path;
}

std::string Soak::stepName() const
{
    const cg::Step* s = window->session()->step();
    return str(opened) + " " + (s ? s->id : std::string("(none)"));
}

// A right-button drag: a pan, after which the canvas keeps its scale for a new scene.
void Soak::panCanvas(QPoint from, QPoint to)
{
    PlaneView* plane = window->planeView();
    QTest::mousePress(plane, Qt::RightButton, {}, from);
    QTest::mouseMove(plane, to);
    QTest::mouseRelease(plane, Qt::RightButton, {}, to);
}

void Soak::showStep(const QString& id)
{
    window->session()->setStepIndex(window->session()->indexOfStep(id));
    settle();
}

} // namespace cgstep
