#include "session/lesson_session.hpp"

#include "session/lesson_text.hpp"

#include "session/language.hpp"
#include "session/number_format.hpp"

#include <QRegularExpression>

#include <algorithm>

namespace cgstep {

void LessonSession::setLesson(const Lesson* lesson)
{
    remember();
    if (!lesson) return start(nullptr, {}, {});
    start(lesson, lesson->program->withDefaults(remembered_.value(lesson->id)),
          rememberedScenes_.contains(lesson->id) ? rememberedScenes_.value(lesson->id) : lesson->program->defaultScene());
}

void LessonSession::open(const Lesson* lesson, const cg::Params& params, const cg::Scene& scene)
{
    remember();
    if (!lesson) return start(nullptr, {}, {});
    // Parameters set over the scene's own (--set over --scene) are written into it.
    cg::Scene s = scene;
    const cg::Params given = lesson->program->withDefaults(params);
    lesson->program->followParams(s, lesson->program->withDefaults(lesson->program->sceneParams(scene)), given);
    start(lesson, given, std::move(s));
}

// The lesson being left keeps its parameters and scene for when it is opened again.
void LessonSession::remember()
{
    if (!lesson_) return;
    remembered_.insert(lesson_->id, params_);
    rememberedScenes_.insert(lesson_->id, scene_);
}

void LessonSession::start(const Lesson* lesson, cg::Params params, cg::Scene scene)
{
    lesson_ = lesson;
    index_ = 0;
    params_ = std::move(params);
    scene_ = std::move(scene);
    rerun();
    emit lessonChanged();
    emit stepsChanged();
    emit stepChanged();
}

double LessonSession::param(const QString& name) const
{
    const auto it = params_.find(name.toStdString());
    return it == params_.end() ? 0.0 : it->second;
}

void LessonSession::setParam(const QString& name, double value)
{
    if (!lesson_ || lesson_->program->check(name.toStdString(), value) != cg::ParamProblem::None) return;
    auto it = params_.find(name.toStdString());
    if (it->second == value) return;
    const cg::Params before = params_;
    it->second = value;
    lesson_->program->followParams(scene_, before, params_);
    rerunKeepingStep();
}

void LessonSession::setScene(const cg::Scene& scene)
{
    if (!lesson_) return;
    scene_ = scene;
    rerunKeepingStep();
}

void LessonSession::openScene(const cg::Scene& scene)
{
    if (!lesson_) return;
    scene_ = scene;
    takeSceneParams();
    rerunKeepingStep();
}

// The scene's own parameters (its view, or what the parameters mirror of it) over the user's.
void LessonSession::takeSceneParams()
{
    for (const auto& [name, v] : lesson_->program->sceneParams(scene_))
        if (auto it = params_.find(name); it != params_.end() && lesson_->program->check(name, v) == cg::ParamProblem::None)
            it->second = v;
}

std::vector<cg::Handle> LessonSession::handles() const
{
    return lesson_ ? lesson_->program->handles(scene_, step()) : std::vector<cg::Handle>{};
}

bool LessonSession::moveHandle(const QString& id, cg::Vec2 to)
{
    if (!lesson_ || !lesson_->program->moveHandle(scene_, id.toStdString(), to)) return false;
    rerunKeepingStep();
    return true;
}

bool LessonSession::click(cg::Vec2 at)
{
    if (!lesson_ || !step() || !step()->options.clickable) return false;
    const auto next = lesson_->program->click(params_, *step(), at);
    if (!next) return false;
    params_ = lesson_->program->withDefaults(*next);
    rerunKeepingStep();
    return true;
}

bool LessonSession::rubberBand(const cg::Rect& r)
{
    if (!lesson_ || !step()) return false;
    const auto next = lesson_->program->rubberBand(scene_, params_, *step(), r);
    if (!next) return false;
    takeSceneParams();
    rerun();
    if (const int i = indexOfStep(QString::fromStdString(*next)); i >= 0) index_ = i;
    emit stepsChanged();
    emit stepChanged();
    return true;
}

// Reruns and stays on the same step by id; when the run no longer has it (a segment now needs
// one intersection fewer), on the last step of the same group ("seg4.clip2" → "seg4.result").
void LessonSession::rerunKeepingStep()
{
    const QString current = step() ? QString::fromStdString(step()->id) : QString();
    const std::string group = step() ? step()->group : std::string();
    const int before = index_;
    rerun();
    if (const int i = indexOfStep(current); i >= 0) {
        index_ = i;
    } else if (!group.empty()) {
        for (int i = 0; i < stepCount(); ++i)
            if (steps_[static_cast<std::size_t>(i)].group == group) index_ = i;
    } else {
        index_ = std::clamp(before, 0, std::max(0, stepCount() - 1));
    }
    emit stepsChanged();
    emit stepChanged();
}

void LessonSession::setParams(const cg::Params& params)
{
    if (!lesson_) return;
    const cg::Params before = params_;
    params_ = lesson_->program->withDefaults(params);
    lesson_->program->followParams(scene_, before, params_);
    rerun();
    emit stepsChanged();
    emit stepChanged();
}

const cg::Step* LessonSession::step() const
{
    return steps_.empty() ? nullptr : &steps_[static_cast<std::size_t>(index_)];
}

void LessonSession::setStepIndex(int index)
{
    index = std::clamp(index, 0, std::max(0, stepCount() - 1));
    if (index == index_) return;
    index_ = index;
    emit stepChanged();
}

int LessonSession::indexOfStep(const QString& id) const
{
    if (id.isEmpty()) return -1;
    for (int i = 0; i < stepCount(); ++i)
        if (QString::fromStdString(steps_[static_cast<std::size_t>(i)].id) == id) return i;
    for (int i = 0; i < stepCount(); ++i)
        if (QString::fromStdString(steps_[static_cast<std::size_t>(i)].kind) == id) return i;
    bool ok = false;
    const int n = id.toInt(&ok);
    return ok && n >= 1 && n <= stepCount() ? n - 1 : -1;
}

QHash<QString, QString> LessonSession::placeholderValues(int index) const
{
    QHash<QString, QString> values;
    for (const auto& [name, value] : params_) {
        const cg::ParamSpec* spec = lesson_ ? lesson_->program->param(name) : nullptr;
        QString shown = formatNumber(value);
        if (spec && spec->kind == cg::ParamKind::Choice && value >= 0 &&
            value < static_cast<double>(spec->choices.size())) {
            // A choice reads as its label ("CGA 640×200"), in the current language.
            const QString key = QStringLiteral("choice.%1.%2")
                                    .arg(QString::fromStdString(name),
                                         QString::fromStdString(spec->choices[static_cast<std::size_t>(value)]));
            shown = lesson_->label(QString(), key, Language::instance().current());
        }
        values.insert(QString::fromStdString(name), shown);
    }
    if (index >= 0 && index < stepCount())
        for (const auto& [name, value] : steps_[static_cast<std::size_t>(index)].vars)
            values.insert(QString::fromStdString(name), QString::fromStdString(value));
    return values;
}

std::optional<QString> LessonSession::recordValue(int index, const QString& name) const
{
    if (index < 0 || index >= stepCount()) return std::nullopt;
    static const QRegularExpression ref(QStringLiteral(R"(^(.+?)(?:\[([0-9]+)(?:,([0-9]+))?\])?(?:\.([xyz]))?$)"));
    const auto m = ref.match(name);
    if (!m.hasMatch()) return std::nullopt;
    const std::string rec = m.captured(1).toStdString();
    const bool indexed = !m.captured(2).isEmpty(), entry = !m.captured(3).isEmpty();
    const int i = m.captured(2).toInt(), j = m.captured(3).toInt();
    const QString axis = m.captured(4);
    for (const cg::Record& r : steps_[static_cast<std::size_t>(index)].records) {
        if (const auto* s = std::get_if<cg::ScalarRecord>(&r); s && s->name == rec && !indexed) return formatNumber(s->value);
        if (const auto* mat = std::get_if<cg::MatrixRecord>(&r); mat && mat->name == rec && entry) {
            // Rows and columns counted from 1, as a teacher reads a matrix.
            if (i < 1 || i > mat->rows || j < 1 || j > mat->cols) return std::nullopt;
            return formatNumber(mat->at(i - 1, j - 1));
        }
        if (const auto* p = std::get_if<cg::PointsRecord>(&r); p && p->name == rec && indexed && !entry) {
            // Points counted from 0, as the vertex tables are.
            if (i < 0 || i >= static_cast<int>(p->points.size()) || !p->points[static_cast<std::size_t>(i)])
                return QStringLiteral("\u2014");
            const cg::Vec3 q = *p->points[static_cast<std::size_t>(i)];
            if (axis == QLatin1String("x")) return formatNumber(q.x);
            if (axis == QLatin1String("y")) return formatNumber(q.y);
            if (axis == QLatin1String("z")) return formatNumber(q.z);
            return p->dim == 3 ? QStringLiteral("(%1, %2, %3)").arg(formatNumber(q.x), formatNumber(q.y), formatNumber(q.z))
                               : QStringLiteral("(%1, %2)").arg(formatNumber(q.x), formatNumber(q.y));
        }
    }
    // A record the lesson knows that this run did not make (no ys for a vertex behind the eye, no
    // arrow for a point that stays put): there is no value to show. An unknown name stays as typed.
    const auto& step = steps_[static_cast<std::size_t>(index)];
    if (lesson_ && lesson_->hasLabel(QString::fromStdString(step.kind), QString::fromStdString(rec)))
        return QStringLiteral("\u2014");
    return std::nullopt;
}

QString LessonSession::stepTitle(int index) const { return filledText(index, &StepText::title); }

QString LessonSession::stepBody(int index) const { return filledText(index, &StepText::body); }

// A part of a step's text in the language on screen, its placeholders filled from the run.
QString LessonSession::filledText(int index, QString StepText::*part) const
{
    if (!lesson_ || index < 0 || index >= stepCount()) return {};
    const QString kind = QString::fromStdString(steps_[static_cast<std::size_t>(index)].kind);
    return fillPlaceholders(lesson_->stepText(kind, Language::instance().current()).*part, placeholderValues(index),
                            [this, index](const QString& n) { return recordValue(index, n); });
}

QString LessonSession::label(const QString& name) const { return step() ? label(*step(), name) : name; }

QString LessonSession::label(const cg::Step& step, const QString& name) const
{
    if (!lesson_) return name;
    const QString text = lesson_->label(QString::fromStdString(step.kind), name, Language::instance().current());
    if (step.vars.empty() || !text.contains(u'{')) return text;
    // A caption may name the step's variables: "polygon A (face {a})".
    QHash<QString, QString> vars;
    for (const auto& [k, v] : step.vars) vars.insert(QString::fromStdString(k), QString::fromStdString(v));
    return fillPlaceholders(text, vars);
}

void LessonSession::rerun()
{
    steps_.clear();
    if (!lesson_) return;
    cg::Recorder rec;
    lesson_->program->run(params_, scene_, rec);
    steps_ = rec.takeSteps();
    index_ = std::clamp(index_, 0, std::max(0, stepCount() - 1));
}

} // namespace cgstep
