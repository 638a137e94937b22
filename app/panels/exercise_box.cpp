#include "panels/exercise_box.hpp"

#include "session/language.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_session.hpp"
#include "session/practice.hpp"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace cgstep {

ExerciseBox::ExerciseBox(LessonSession* session, Practice* practice, QWidget* parent)
    : QWidget(parent), session_(session), practice_(practice)
{
    setObjectName(QStringLiteral("exercise"));
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 8);
    heading_ = new QLabel(this);
    heading_->setStyleSheet(QStringLiteral("font-weight: bold; color: #D55E00"));
    v->addWidget(heading_);
    prompt_ = new QLabel(this);
    prompt_->setWordWrap(true);
    v->addWidget(prompt_);
    auto* row = new QHBoxLayout;
    typed_ = new QLineEdit(this);
    typed_->setObjectName(QStringLiteral("exercise_answer"));
    chosen_ = new QComboBox(this);
    chosen_->setObjectName(QStringLiteral("exercise_choice"));
    check_ = new QPushButton(this);
    check_->setObjectName(QStringLiteral("exercise_check"));
    row->addWidget(typed_, 1);
    row->addWidget(chosen_, 1);
    row->addWidget(check_);
    v->addLayout(row);
    feedback_ = new QLabel(this);
    feedback_->setWordWrap(true);
    v->addWidget(feedback_);
    auto* draw = new QHBoxLayout;
    another_ = new QPushButton(this);
    another_->setObjectName(QStringLiteral("exercise_another"));
    setLabel_ = new QLabel(this);
    set_ = new QSpinBox(this);
    set_->setObjectName(QStringLiteral("exercise_set"));
    set_->setRange(1, 9999);
    progress_ = new QLabel(this);
    draw->addWidget(another_);
    draw->addWidget(setLabel_);
    draw->addWidget(set_);
    draw->addStretch(1);
    v->addLayout(draw);
    progress_->setStyleSheet(QStringLiteral("color: #555"));
    v->addWidget(progress_);

    connect(check_, &QPushButton::clicked, this, &ExerciseBox::submit);
    connect(typed_, &QLineEdit::returnPressed, this, &ExerciseBox::submit);
    connect(another_, &QPushButton::clicked, this, [this] { practice_->anotherOne(); });
    connect(set_, &QSpinBox::valueChanged, this, [this](int s) { practice_->setSet(static_cast<quint32>(s)); });
    refresh();
}

QString ExerciseBox::outcomeLabel(const QString& outcome) const
{
    const Lesson* l = session_->lesson();
    const cg::Step* s = session_->step();
    if (!l || !s) return outcome;
    return l->label(QString::fromStdString(s->kind), QStringLiteral("outcome.") + outcome, Language::instance().current());
}

void ExerciseBox::submit()
{
    const Exercise* e = practice_->exercise();
    if (!e || practice_->state() == Practice::State::Revealed) return;
    const QString given = e->answer == AnswerKind::Choice ? chosen_->currentData().toString() : typed_->text();
    const AnswerCheck c = practice_->answer(given);
    if (c == AnswerCheck::Unreadable) {
        //: Practice: the typed answer could not be read as the kind of answer asked for.
        lastMessage_ = tr("That cannot be read as an answer: %1").arg(typed_->placeholderText());
        feedback_->setText(lastMessage_);
    }
}

void ExerciseBox::refresh()
{
    const Exercise* e = practice_->exercise();
    const Practice::State st = practice_->state();
    heading_->setText(tr("Practice: predict, then reveal"));
    check_->setText(tr("Check"));
    another_->setText(tr("Another one"));
    //: Practice: the numbered set the draws come from; the same set gives everyone the same draws.
    setLabel_->setText(tr("Set"));
    {
        const QSignalBlocker b(set_);
        set_->setValue(static_cast<int>(practice_->set()));
    }
    const Lesson* l = session_->lesson();
    const Practice::Progress p = l ? practice_->progress(l->id) : Practice::Progress{};
    //: Practice: how many exercises of the lesson were answered, and how many right the first time.
    progress_->setText(tr("%1 of %2 right first time").arg(p.rightFirst).arg(p.tried));
    another_->setEnabled(l && (!l->practiceRanges.isEmpty() || l->practiceSegments > 0));

    const bool asks = e != nullptr;
    const bool choice = asks && e->answer == AnswerKind::Choice;
    typed_->setVisible(asks && !choice);
    chosen_->setVisible(choice);
    check_->setVisible(asks);
    if (!asks) {
        //: Practice: on a step that asks nothing.
        prompt_->setText(tr("This step asks nothing: go on to the next one, or draw another one."));
        feedback_->clear();
        return;
    }
    switch (e->answer) {
    case AnswerKind::Number: typed_->setPlaceholderText(tr("a number, as 0.5 or −3")); break;
    case AnswerKind::Point: typed_->setPlaceholderText(tr("a point: x, y")); break;
    //: Practice: an outcode is typed as its four bits, top, bottom, right, left.
    case AnswerKind::Bits: typed_->setPlaceholderText(tr("four bits T B R L, as 0110")); break;
    case AnswerKind::Choice: break;
    }
    if (choice) {
        const QSignalBlocker b(chosen_);
        const QString before = chosen_->currentData().toString();
        chosen_->clear();
        for (const QString& c : e->choices) chosen_->addItem(outcomeLabel(c), c);
        chosen_->setCurrentIndex(std::max(0, chosen_->findData(before)));
    }
    const bool open = st != Practice::State::Revealed;
    typed_->setEnabled(open);
    chosen_->setEnabled(open);
    check_->setEnabled(open);
    if (st == Practice::State::Asking) {
        prompt_->setText(tr("The question is in the text. Your answer:"));
        typed_->clear();
        feedback_->clear();
        return;
    }
    if (st == Practice::State::Hinted) {
        prompt_->setText(tr("Not yet: read the hint in the text and try once more."));
        feedback_->clear();
        return;
    }
    const auto want = practice_->expected();
    const QString shown = !want ? QString() : e->answer == AnswerKind::Choice ? outcomeLabel(want->text) : answerText(*want);
    prompt_->setText(QString());
    if (practice_->rightFirstTime())
        feedback_->setText(tr("Right, the first time: %1.").arg(shown));
    else if (practice_->tries() >= 2 && checkAnswer(*e, *want, practice_->lastAnswer()) == AnswerCheck::Right)
        feedback_->setText(tr("Right, at the second try: %1.").arg(shown));
    else
        feedback_->setText(tr("The answer is %1; the step now shows how it comes.").arg(shown));
}

QString ExerciseBox::feedback() const { return feedback_->text(); }

QStringList ExerciseBox::shownTexts() const
{
    QStringList out{heading_->text(), prompt_->text(), feedback_->text(), another_->text(), setLabel_->text(),
                    progress_->text()};
    if (!typed_->isHidden()) out << typed_->placeholderText();
    if (!check_->isHidden()) out << check_->text();
    if (!chosen_->isHidden())
        for (int i = 0; i < chosen_->count(); ++i) out << chosen_->itemText(i);
    out.removeAll(QString());
    return out;
}

void ExerciseBox::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange) refresh();
    QWidget::changeEvent(e);
}

} // namespace cgstep
