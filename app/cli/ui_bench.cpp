#include "cli/ui_bench.hpp"

#include "cli/cli.hpp"
#include "cli/cli_checks.hpp"
#include "cli/lab_rows.hpp"
#include "lab/timing.hpp"
#include "session/language.hpp"
#include "session/lesson_session.hpp"
#include "window/main_window.hpp"

#include <QApplication>
#include <QImage>
#include <QJsonDocument>

#include <algorithm>
#include <limits>

namespace cgstep {

namespace {

constexpr int kRepeats = 7, kQuickRepeats = 3;

// Posted events (a LanguageChange, layout requests) run as export lets them: a layout may ask
// for another.
void settle()
{
    for (int pass = 0; pass < 3; ++pass) QCoreApplication::processEvents();
}

// The engine alone, as LessonSession::rerun calls it: for the engine's share of a run.
double engineMs(const LessonSession& s)
{
    const double from = lab::steadyMs();
    cg::Recorder rec;
    s.lesson()->program->run(s.params(), s.scene(), rec);
    return lab::steadyMs() - from;
}

// One run of the step on screen: the engine reruns as a parameter change reruns it (the same
// step stays), the views refill from its records, and the window is painted into an image as
// export grabs it. Kept in *into unless this is the warm-up.
void runStep(MainWindow& window, StepTimes* into)
{
    LessonSession& s = *window.session();
    const double from = lab::steadyMs();
    s.setParams(s.params());
    settle();
    const QImage image = window.grabImage(1);
    const double total = lab::steadyMs() - from;
    if (!into || image.isNull()) return;
    into->totalMs.push_back(total);
    into->engineMs.push_back(engineMs(s));
}

double median(const std::vector<double>& ms) { return lab::percentile(ms, 0.5); }

// Every run of the steps, pooled.
std::vector<double> pooled(const std::vector<const StepTimes*>& steps, std::vector<double> StepTimes::*which)
{
    std::vector<double> all;
    for (const StepTimes* s : steps) all.insert(all.end(), (s->*which).begin(), (s->*which).end());
    return all;
}

lab::Row pooledRow(const QString& method, const std::vector<const StepTimes*>& steps)
{
    const std::vector<double> total = pooled(steps, &StepTimes::totalMs);
    const lab::Timing t = lab::summarise(total);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    lab::Row r{"ui", method.toStdString(), {}, t.median_ms, t.p10_ms, t.p90_ms, nan, "none"};
    r.params = {{"steps", static_cast<double>(steps.size())},
                {"runs", steps.empty() ? 0.0 : static_cast<double>(steps.front()->totalMs.size())},
                {"p95_ms", lab::percentile(total, 0.95)},
                {"engine_ms", median(pooled(steps, &StepTimes::engineMs))}};
    return r;
}

std::vector<const StepTimes*> stepsOf(const LessonTimes& l)
{
    std::vector<const StepTimes*> out;
    for (const StepTimes& s : l.steps) out.push_back(&s);
    return out;
}

// The step with the highest median: the median, not the slowest run, so that one run slowed by
// another process on the machine does not name it.
std::size_t worstStep(const LessonTimes& l)
{
    std::size_t worst = 0;
    for (std::size_t i = 1; i < l.steps.size(); ++i)
        if (median(l.steps[i].totalMs) > median(l.steps[worst].totalMs)) worst = i;
    return worst;
}

QStringList tableLine(const lab::Row& r, const QString& worst)
{
    const double p95 = r.params.at("p95_ms");
    return {QString::fromStdString(r.method),
            shownNumber(r.params.at("steps")),
            shownNumber(r.median_ms),
            shownNumber(p95),
            shownNumber(r.params.at("engine_ms")),
            p95 <= limits::kUiTargetMs ? QStringLiteral("yes") : QStringLiteral("no"),
            worst};
}

} // namespace

LessonTimes timeLessonSteps(MainWindow& window, const Lesson& lesson, int repeats)
{
    LessonTimes out{lesson.id, {}};
    window.openLesson(lesson.id);
    LessonSession& s = *window.session();
    for (int i = 0; i < s.stepCount(); ++i) {
        s.setStepIndex(i);
        settle();
        StepTimes t{QString::fromStdString(s.step()->id), {}, {}};
        runStep(window, nullptr);
        for (int k = 0; k < repeats; ++k) runStep(window, &t);
        out.steps.push_back(std::move(t));
    }
    return out;
}

lab::Row uiRow(const LessonTimes& lesson)
{
    lab::Row r = pooledRow(lesson.lesson, stepsOf(lesson));
    if (lesson.steps.empty()) return r;
    const std::size_t worst = worstStep(lesson);
    r.params["worst_step"] = static_cast<double>(worst + 1);
    r.params["worst_step_ms"] = median(lesson.steps[worst].totalMs);
    return r;
}

lab::Row uiAllRow(const std::vector<LessonTimes>& lessons)
{
    std::vector<const StepTimes*> all;
    for (const LessonTimes& l : lessons)
        for (const StepTimes* s : stepsOf(l)) all.push_back(s);
    return pooledRow(QStringLiteral("all"), all);
}

QString uiTable(const std::vector<LessonTimes>& lessons)
{
    std::vector<QStringList> cells = {{QStringLiteral("lesson"), QStringLiteral("steps"), QStringLiteral("median_ms"),
                                       QStringLiteral("p95_ms"), QStringLiteral("engine_ms"),
                                       QStringLiteral("p95<=%1ms").arg(limits::kUiTargetMs),
                                       QStringLiteral("worst step (its median ms)")}};
    for (const LessonTimes& l : lessons) {
        const lab::Row r = uiRow(l);
        const QString worst = l.steps.empty()
                                  ? QStringLiteral("-")
                                  : QStringLiteral("%1 %2 (%3)")
                                        .arg(r.params.at("worst_step"))
                                        .arg(l.steps[worstStep(l)].id, shownNumber(r.params.at("worst_step_ms")));
        cells.push_back(tableLine(r, worst));
    }
    if (lessons.size() > 1) cells.push_back(tableLine(uiAllRow(lessons), QStringLiteral("-")));
    return alignedColumns(cells);
}

int runUiBench(const Options& o, void (*print)(const QString&), QString* error)
{
    setUpApplicationLook(*qApp);
    const LessonCatalog catalog = loadLessonCatalog(o.lessonsRoot());
    const QString which = o.parser.isSet(o.lesson) ? o.parser.value(o.lesson) : QStringLiteral("all");
    const auto lessons = chosenLessons(catalog, o, which, QStringLiteral("bench --ui"), error);
    if (!lessons) return 2;

    // As export: the language before any widget, the window offscreen at its full size.
    Language::instance().set(o.parser.isSet(o.lang) ? o.parser.value(o.lang) : QStringLiteral("en"));
    MainWindow window(&catalog, nullptr);
    window.setAttribute(Qt::WA_DontShowOnScreen);
    window.resize(limits::kUiBenchSize);
    window.show();
    const int repeats = o.parser.isSet(o.quick) ? kQuickRepeats : kRepeats;
    std::vector<LessonTimes> times;
    for (const Lesson* l : *lessons) times.push_back(timeLessonSteps(window, *l, repeats));

    if (!o.parser.isSet(o.json)) {
        print(uiTable(times));
        return 0;
    }
    lab::Rows rows;
    for (const LessonTimes& t : times) rows.push_back(uiRow(t));
    if (times.size() > 1) rows.push_back(uiAllRow(times));
    print(QString::fromUtf8(QJsonDocument(rowsToJson(rows)).toJson(QJsonDocument::Indented)));
    return 0;
}

} // namespace cgstep
