// Practice in the values column: the answer's field (typed, or chosen among a decision's
// outcomes), Check, what came of it, and "another one" from a numbered set with the lesson's
// progress. Shown only while practice is on for the lesson.
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace cgstep {

class LessonSession;
class Practice;

class ExerciseBox : public QWidget {
    Q_OBJECT
public:
    ExerciseBox(LessonSession* session, Practice* practice, QWidget* parent = nullptr);

    // Shows the exercise of the step on screen (or, on a step without one, only the set).
    void refresh();
    QLineEdit* answerField() const { return typed_; }
    QComboBox* choiceField() const { return chosen_; }
    QPushButton* checkButton() const { return check_; }
    QPushButton* anotherButton() const { return another_; }
    QString feedback() const;
    // Every word the box shows, for the language tests.
    QStringList shownTexts() const;

protected:
    void changeEvent(QEvent*) override;

private:
    void submit();
    QString outcomeLabel(const QString& outcome) const;

    LessonSession* session_;
    Practice* practice_;
    QLabel* heading_;
    QLabel* prompt_;
    QLineEdit* typed_;
    QComboBox* chosen_;
    QPushButton* check_;
    QLabel* feedback_;
    QPushButton* another_;
    QLabel* setLabel_;
    QSpinBox* set_;
    QLabel* progress_;
    QString lastMessage_;
};

} // namespace cgstep
