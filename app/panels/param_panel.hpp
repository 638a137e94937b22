// The controls for the parameters the current step uses: a slider and a spin box each, kept
// in step with the session. Changing one reruns the lesson at once.
#pragma once

#include "core/program.hpp"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSlider;
class QToolButton;

namespace cgstep {

class LessonSession;
class ParamPlayer;

class ParamPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParamPanel(LessonSession* session, QWidget* parent = nullptr);

    // Rebuilds the rows when the step shows other parameters, else only refreshes values.
    void refresh();
    QDoubleSpinBox* spinBox(const QString& name) const;
    QComboBox* comboBox(const QString& name) const;
    // The play button beside a number's slider, and what it drives.
    QToolButton* playButton(const QString& name) const;
    ParamPlayer* player() const { return player_; }
    // The list of the lesson's presets (the thesis's figures), hidden when it has none.
    QComboBox* presetBox() const { return preset_; }
    int rowCount() const { return static_cast<int>(rows_.size()); }
    // Every word the panel shows: its labels, its choices, its note.
    QStringList shownTexts() const;

protected:
    void changeEvent(QEvent*) override;

private:
    struct Row {
        QString name;
        QLabel* label;
        QSlider* slider = nullptr; // a number: slider and spin box
        QDoubleSpinBox* spin = nullptr;
        QComboBox* combo = nullptr; // a choice
        QToolButton* play = nullptr;
        const cg::ParamSpec* spec = nullptr;
    };
    void rebuild(const QStringList& names);
    void refreshPresets();
    void applyPreset(int index);
    void retranslate();
    QString labelFor(const QString& name) const;
    QString choiceLabel(const cg::ParamSpec& spec, std::size_t i) const;

    void showPlaying();
    QString playTip() const;

    LessonSession* session_;
    ParamPlayer* player_;
    QLabel* presetLabel_;
    QComboBox* preset_;
    QString presetsOf_; // the lesson whose presets the list holds
    QFormLayout* form_;
    QLabel* none_;
    QList<Row> rows_;
    QStringList shown_;
    QString shownLesson_;
};

} // namespace cgstep
