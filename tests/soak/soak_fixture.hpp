// The soak's fixture: a main window driven by a seeded random walk of user actions, each one
// logged for a replay, watched for a hang and followed by a check of the state on screen.
#pragma once

#include "window_fixture.hpp"

#include "core/program.hpp"

#include <QStringList>
#include <QTemporaryDir>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

class QDoubleSpinBox;

namespace cgstep {

constexpr int kHangSeconds = 15; // an action that never returns: the watchdog prints the replay and exits

// The actions done so far, and a watchdog: an action that has not returned after kHangSeconds
// is a hang, which no check after it would ever see, so the watchdog prints the replay and
// ends the process (CTest's TIMEOUT is the last resort).
class ActionLog {
public:
    // The seed of a random walk, or none for given actions.
    explicit ActionLog(std::optional<unsigned> seed);
    ~ActionLog();
    void begin(std::string what);
    void end();
    std::string replay() const;

private:
    std::string replayLocked() const;
    void watch();
    static void onCrash(int sig);
    static inline ActionLog* current_ = nullptr;

    std::optional<unsigned> seed_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::vector<std::string> actions_;
    std::chrono::steady_clock::time_point started_;
    bool busy_ = false, stop_ = false;
    std::thread thread_; // last: started once the rest is ready
};

std::string str(const QString& s);
std::string num(double v); // every digit, so that a replay types the same number

// The events an action posted, its paints, and the widgets it left for deletion.
void settle();

enum class Area { Steps, Params, Drags, Scenes, Language, Layout };

// One action: what it is, in words a person can replay, and doing it.
struct Action {
    std::string what;
    std::function<void()> run;
};

struct Soak : WindowTest {
    void SetUp() override;

    // `actions` random actions from `areas` (a step now and then besides); `lessons` are visited
    // in order, an equal share of the actions each; with none, a lesson is opened at random now
    // and then.
    void soak(unsigned seed, int actions, std::vector<Area> areas, const QStringList& lessons);

    // One given action, timed and watched, then the state checked on every step of the run.
    void soakOne(const std::string& what, const std::function<void()>& run);

    // The walk's next action: a lesson's turn, a step now and then, else one of `areas`.
    Action nextAction(int n, int share, const std::vector<Area>& areas, const QStringList& lessons);
    Action areaAction(Area area);
    // Does an action in `log`'s watch and settles the events it posted; how long that took, in ms.
    qint64 timed(ActionLog& log, const std::string& what, const std::function<void()>& run);

    // The actions, each chosen from the state on screen (soak_actions.cpp, soak_scene_actions.cpp).
    Action stepAction();
    Action lessonAction(const QString& id = {});
    Action paramAction();
    Action spinAction(QDoubleSpinBox* spin);
    Action dragAction();
    Action planeDrag();
    Action planeWheel();
    struct DragStart {
        QPoint from;
        std::string what;
        bool nearHandle; // a press at `from` may take a handle: no right-button pan then
    };
    DragStart planeDragStart(const QRect& r);
    Action orbitDrag();
    Action sceneAction();
    Action goodSceneAction();
    struct SceneFile {
        QString path;
        QByteArray text;
        std::string what;
    };
    SceneFile refusedSceneFile(bool takes, const QByteArray& good);
    Action languageAction();
    Action layoutAction();
    Action textSizeAction();
    Action presentationAction();
    cg::Scene randomScene();

    // What is wrong with the state on screen after an action; empty when it is consistent
    // (soak_checks.cpp, one check of a part of the window each).
    std::vector<std::string> problems();
    void checkWindow(const Lesson& lesson, std::vector<std::string>& out);
    bool checkStepBar(std::vector<std::string>& out);
    void checkParams(const Lesson& lesson, std::vector<std::string>& out);
    void checkViews(const cg::Step& step, std::vector<std::string>& out);
    void checkText(std::vector<std::string>& out);

    // Steps shared by the regression cases.
    void panCanvas(QPoint from, QPoint to);
    void showStep(const QString& id);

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
    std::string stepName() const;

    std::mt19937 rng;
    QString opened;          // the lesson the walk opened last
    QString language = "en"; // and the language, the layout it asked for
    bool presentation = false;
    bool largerText = true;           // the way text sizes go
    std::vector<std::string> pending; // problems an action found itself (a scene that was not kept)
    QTemporaryDir dir;
    int files = 0;
};

} // namespace cgstep
