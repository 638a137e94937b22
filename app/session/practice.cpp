#include "session/practice.hpp"

#include "session/language.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_session.hpp"
#include "session/lesson_text.hpp"

#include <QSettings>

#include <cmath>

namespace cgstep {

namespace {

// splitmix64: the same numbers on every machine for the same set and draw.
class Draws {
public:
    Draws(quint32 set, int k) : state_((static_cast<quint64>(set) << 32) ^ static_cast<quint64>(k) ^ 0x9E3779B97F4A7C15ull) {}
    quint64 next()
    {
        quint64 z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; } // [0, 1)
    int whole(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<quint64>(hi - lo + 1)); }

private:
    quint64 state_;
};

QString progressKey(const QString& lesson, const char* what)
{
    return QStringLiteral("practice/%1/%2").arg(lesson, QLatin1String(what));
}

} // namespace

Practice::Practice(LessonSession* session, QSettings* settings, QObject* parent)
    : QObject(parent), session_(session), settings_(settings)
{
    if (settings_) set_ = settings_->value(QStringLiteral("practice/set"), 1).toUInt();
    // New numbers are a new exercise: a rerun (a slider, a drag, another draw) asks again.
    connect(session_, &LessonSession::stepsChanged, this, [this] { attempts_.clear(); });
    connect(session_, &LessonSession::lessonChanged, this, [this] {
        attempts_.clear();
        draw_ = 0;
    });
}

bool Practice::enabled() const
{
    const Lesson* l = session_->lesson();
    if (!l || l->exercises.isEmpty()) return false;
    if (settings_) return settings_->value(progressKey(l->id, "on"), false).toBool();
    return enabled_.value(l->id, false);
}

void Practice::setEnabled(bool on)
{
    const Lesson* l = session_->lesson();
    if (!l) return;
    if (settings_)
        settings_->setValue(progressKey(l->id, "on"), on);
    else
        enabled_.insert(l->id, on);
    emit changed();
}

const Exercise* Practice::exercise() const
{
    const Lesson* l = session_->lesson();
    const cg::Step* s = session_->step();
    if (!enabled() || !s) return nullptr;
    const auto it = l->exercises.constFind(QString::fromStdString(s->kind));
    if (it == l->exercises.constEnd() || !expectedAnswer(*it, *s)) return nullptr;
    return &*it;
}

std::optional<ExpectedAnswer> Practice::expected() const
{
    const Exercise* e = exercise();
    return e ? expectedAnswer(*e, *session_->step()) : std::nullopt;
}

QString Practice::key() const
{
    const cg::Step* s = session_->step();
    return session_->lesson()->id + u'/' + (s ? QString::fromStdString(s->id) : QString());
}

Practice::State Practice::state() const
{
    if (!exercise()) return State::None;
    const Attempt a = attempts_.value(key());
    if (a.revealed) return State::Revealed;
    return a.tries > 0 ? State::Hinted : State::Asking;
}

const cg::Step* Practice::shownStep()
{
    const cg::Step* s = session_->step();
    if (!concealed()) return s;
    shown_ = concealedStep(*s, *exercise());
    return &*shown_;
}

QString Practice::questionMarkdown() const
{
    const Exercise* e = exercise();
    if (!e) return {};
    const QString lang = Language::instance().current();
    const int i = session_->stepIndex();
    auto fill = [&](const QString& text) {
        return fillPlaceholders(text, session_->placeholderValues(i),
                                [this, i](const QString& n) { return session_->recordValue(i, n); });
    };
    QString md = fill(e->question.value(lang));
    if (state() == State::Hinted)
        //: Practice: shown under the question after a wrong first answer.
        md += QStringLiteral("\n\n**%1** %2").arg(tr("Hint:"), fill(e->hint.value(lang)));
    return md;
}

QString Practice::title() const
{
    const int i = session_->stepIndex();
    const Exercise* e = exercise();
    const QString lang = Language::instance().current();
    if (!e || !concealed() || e->title.value(lang).isEmpty()) return session_->stepTitle(i);
    return fillPlaceholders(e->title.value(lang), session_->placeholderValues(i),
                            [this, i](const QString& n) { return session_->recordValue(i, n); });
}

AnswerCheck Practice::answer(const QString& given)
{
    const auto want = expected();
    if (!want || state() == State::Revealed) return AnswerCheck::Unreadable;
    const AnswerCheck c = checkAnswer(*exercise(), *want, given);
    if (c == AnswerCheck::Unreadable) return c;
    Attempt& a = attempts_[key()];
    ++a.tries;
    a.last = given;
    if (c == AnswerCheck::Right || a.tries >= 2) {
        a.revealed = true;
        a.rightFirst = c == AnswerCheck::Right && a.tries == 1;
        count(a.rightFirst);
    }
    emit changed();
    return c;
}

int Practice::tries() const { return attempts_.value(key()).tries; }
bool Practice::rightFirstTime() const { return attempts_.value(key()).rightFirst; }
QString Practice::lastAnswer() const { return attempts_.value(key()).last; }

void Practice::count(bool rightFirst)
{
    const QString id = session_->lesson()->id;
    Progress p = progress(id);
    ++p.tried;
    if (rightFirst) ++p.rightFirst;
    if (settings_) {
        settings_->setValue(progressKey(id, "tried"), p.tried);
        settings_->setValue(progressKey(id, "right_first"), p.rightFirst);
    } else {
        progress_.insert(id, p);
    }
    emit progressChanged(id);
}

Practice::Progress Practice::progress(const QString& lessonId) const
{
    if (!settings_) return progress_.value(lessonId);
    return {settings_->value(progressKey(lessonId, "tried"), 0).toInt(),
            settings_->value(progressKey(lessonId, "right_first"), 0).toInt()};
}

void Practice::setSet(quint32 set)
{
    set_ = std::max<quint32>(1, set);
    draw_ = 0;
    if (settings_) settings_->setValue(QStringLiteral("practice/set"), set_);
    emit changed();
}

cg::Params Practice::drawParams(const Lesson& lesson, const cg::Params& base, quint32 set, int k)
{
    cg::Params out = base;
    Draws d(set, k);
    // In the file's order of names, so that a draw does not depend on a hash's order.
    QStringList names = lesson.practiceRanges.keys();
    names.sort();
    for (const QString& name : names) {
        const cg::ParamSpec* spec = lesson.program->param(name.toStdString());
        const QList<double> r = lesson.practiceRanges.value(name);
        const double stepSize = spec->kind == cg::ParamKind::Integer ? std::max(1.0, spec->step) : spec->step;
        const int lo = static_cast<int>(std::ceil(r[0] / stepSize - 1e-9)), hi = static_cast<int>(std::floor(r[1] / stepSize + 1e-9));
        out[name.toStdString()] = std::round(d.whole(lo, std::max(lo, hi)) * stepSize * 1e9) / 1e9;
    }
    return out;
}

cg::ClipScene Practice::drawSegments(const cg::ClipScene& like, int count, quint32 set, int k)
{
    cg::ClipScene out = like;
    out.segments.clear();
    Draws d(set, k);
    const cg::Rect& w = like.window;
    // Ends within a margin of half the window's size around it, so that every case can come up.
    const int x0 = static_cast<int>(std::floor(w.xmin - (w.xmax - w.xmin) / 2)),
              x1 = static_cast<int>(std::ceil(w.xmax + (w.xmax - w.xmin) / 2));
    const int y0 = static_cast<int>(std::floor(w.ymin - (w.ymax - w.ymin) / 2)),
              y1 = static_cast<int>(std::ceil(w.ymax + (w.ymax - w.ymin) / 2));
    while (static_cast<int>(out.segments.size()) < count) {
        const cg::Vec2 a{double(d.whole(x0, x1)), double(d.whole(y0, y1))}, b{double(d.whole(x0, x1)), double(d.whole(y0, y1))};
        if (a.x == b.x && a.y == b.y) continue; // a segment has two ends
        out.segments.push_back({a, b});
    }
    return out;
}

void Practice::anotherOne()
{
    const Lesson* l = session_->lesson();
    if (!l) return;
    ++draw_;
    if (!l->practiceRanges.isEmpty()) session_->setParams(drawParams(*l, session_->params(), set_, draw_));
    if (l->practiceSegments > 0)
        if (const auto* clip = std::get_if<cg::ClipScene>(&session_->scene()))
            session_->setScene(drawSegments(*clip, l->practiceSegments, set_, draw_));
    // The first step that asks something.
    for (int i = 0; i < session_->stepCount(); ++i)
        if (l->exercises.contains(QString::fromStdString(session_->steps()[static_cast<std::size_t>(i)].kind))) {
            session_->setStepIndex(i);
            break;
        }
    emit changed();
}

} // namespace cgstep
