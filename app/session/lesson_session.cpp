#include "session/lesson_session.hpp"

#include "session/language.hpp"
#include "session/number_format.hpp"

#include <algorithm>

namespace cgstep {

void LessonSession::setLesson(const Lesson* lesson)
{
    if (lesson_) {
        remembered_.insert(lesson_->id, params_);
        rememberedScenes_.insert(lesson_->id, scene_);
    }
    lesson_ = lesson;
    index_ = 0;
    params_ = lesson ? lesson->program->withDefaults(remembered_.value(lesson->id)) : cg::Params{};
    scene_ = !lesson                                  ? cg::Scene{}
             : rememberedScenes_.contains(lesson->id) ? rememberedScenes_.value(lesson->id)
                                                      : lesson->program->defaultScene();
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
    it->second = value;
    rerunKeepingStep();
}

void LessonSession::setScene(const cg::Scene& scene)
{
    if (!lesson_) return;
    scene_ = scene;
    rerunKeepingStep();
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

bool LessonSession::rubberBand(const cg::Rect& r)
{
    if (!lesson_ || !step()) return false;
    const auto next = lesson_->program->rubberBand(scene_, params_, *step(), r);
    if (!next) return false;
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
    params_ = lesson_->program->withDefaults(params);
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

QString LessonSession::stepTitle(int index) const
{
    if (!lesson_ || index < 0 || index >= stepCount()) return {};
    const QString kind = QString::fromStdString(steps_[static_cast<std::size_t>(index)].kind);
    return fillPlaceholders(lesson_->stepText(kind, Language::instance().current()).title, placeholderValues(index));
}

QString LessonSession::stepBody(int index) const
{
    if (!lesson_ || index < 0 || index >= stepCount()) return {};
    const QString kind = QString::fromStdString(steps_[static_cast<std::size_t>(index)].kind);
    return fillPlaceholders(lesson_->stepText(kind, Language::instance().current()).body, placeholderValues(index));
}

QString LessonSession::label(const QString& name) const
{
    if (!lesson_ || !step()) return name;
    return lesson_->label(QString::fromStdString(step()->kind), name, Language::instance().current());
}

QString LessonSession::label(const cg::Step& step, const QString& name) const
{
    if (!lesson_) return name;
    return lesson_->label(QString::fromStdString(step.kind), name, Language::instance().current());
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
