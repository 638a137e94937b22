#include "lesson_session.hpp"

#include "language.hpp"
#include "number_format.hpp"

#include <algorithm>

namespace cgstep {

void LessonSession::setLesson(const Lesson* lesson)
{
    if (lesson_) remembered_.insert(lesson_->id, params_);
    lesson_ = lesson;
    index_ = 0;
    params_ = lesson ? lesson->program->withDefaults(remembered_.value(lesson->id)) : cg::Params{};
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
    const QString current = step() ? QString::fromStdString(step()->id) : QString();
    rerun();
    if (const int i = indexOfStep(current); i >= 0) index_ = i;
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
    for (const auto& [name, value] : params_)
        values.insert(QString::fromStdString(name), formatNumber(value));
    if (index >= 0 && index < stepCount())
        for (const auto& [name, value] : steps_[static_cast<std::size_t>(index)].vars)
            values.insert(QString::fromStdString(name), QString::fromStdString(value));
    return values;
}

QString LessonSession::stepTitle(int index) const
{
    if (!lesson_ || index < 0 || index >= stepCount()) return {};
    const QString kind = QString::fromStdString(steps_[static_cast<std::size_t>(index)].kind);
    return fillPlaceholders(lesson_->stepText(kind, Language::instance().current()).title,
                            placeholderValues(index));
}

QString LessonSession::stepBody(int index) const
{
    if (!lesson_ || index < 0 || index >= stepCount()) return {};
    const QString kind = QString::fromStdString(steps_[static_cast<std::size_t>(index)].kind);
    return fillPlaceholders(lesson_->stepText(kind, Language::instance().current()).body,
                            placeholderValues(index));
}

QString LessonSession::label(const QString& name) const
{
    if (!lesson_ || !step()) return name;
    return lesson_->label(QString::fromStdString(step()->kind), name, Language::instance().current());
}

void LessonSession::rerun()
{
    steps_.clear();
    if (!lesson_) return;
    cg::Recorder rec;
    lesson_->program->run(params_, rec);
    steps_ = rec.takeSteps();
    index_ = std::clamp(index_, 0, std::max(0, stepCount() - 1));
}

} // namespace cgstep
