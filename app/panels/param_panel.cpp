#include "panels/param_panel.hpp"

#include "panels/param_player.hpp"
#include "session/language.hpp"
#include "session/lesson_session.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace cgstep {

namespace {

// A value as the text and the matrices write it: "3" and "0.1", not "3.0" and "0.10".
class ParamSpinBox final : public QDoubleSpinBox {
public:
    using QDoubleSpinBox::QDoubleSpinBox;
    QString textFromValue(double v) const override
    {
        QString t = QDoubleSpinBox::textFromValue(v);
        const QString point = locale().decimalPoint();
        if (t.contains(point)) {
            while (t.endsWith(u'0')) t.chop(1);
            if (t.endsWith(point)) t.chop(point.size());
        }
        return t;
    }
};

// A log slider's positions: 100 to each factor of ten, from the parameter's minimum.
constexpr double kLogSteps = 100;

int sliderPosition(const cg::ParamSpec& spec, double v)
{
    if (spec.log) return static_cast<int>(std::lround(kLogSteps * std::log10(std::max(v, spec.min) / spec.min)));
    return static_cast<int>(std::lround(v / spec.step));
}

// The value at a slider's position: in equal ratios to three significant digits (1, 1.02, 1.05 …)
// for a log slider, else a multiple of the step (3 × 0.1 is 0.3, not 0.30000000000000004).
double sliderValue(const cg::ParamSpec& spec, int position)
{
    if (spec.log) {
        const double v = spec.min * std::pow(10.0, position / kLogSteps);
        // Divided by a whole power of ten, so that 0.1 comes out as 0.1 (100 / 1000).
        const double digits = 2 - std::floor(std::log10(v));
        const double rounded = digits >= 0 ? std::round(v * std::pow(10.0, digits)) / std::pow(10.0, digits)
                                           : std::round(v / std::pow(10.0, -digits)) * std::pow(10.0, -digits);
        return std::clamp(rounded, spec.min, spec.max);
    }
    return std::round(position * spec.step * 1e9) / 1e9;
}

} // namespace

ParamPanel::ParamPanel(LessonSession* session, QWidget* parent)
    : QWidget(parent), session_(session), player_(new ParamPlayer(session, this))
{
    connect(player_, &ParamPlayer::playingChanged, this, &ParamPanel::showPlaying);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(8, 4, 8, 8);
    // A figure's configuration in one choice: it sets the parameters it names, nothing else.
    auto* presets = new QHBoxLayout;
    presetLabel_ = new QLabel(this);
    preset_ = new QComboBox(this);
    preset_->setObjectName(QStringLiteral("preset"));
    presets->addWidget(presetLabel_);
    presets->addWidget(preset_, 1);
    outer->addLayout(presets);
    connect(preset_, &QComboBox::activated, this, &ParamPanel::applyPreset);
    form_ = new QFormLayout;
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // A label keeps to one line (a Thai label wrapped leaves orphans such as "x)"); when label
    // and field do not fit side by side, the field goes under its label.
    form_->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form_->setVerticalSpacing(4);
    form_->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    outer->addLayout(form_);
    none_ = new QLabel(this);
    none_->setWordWrap(true);
    none_->setStyleSheet(QStringLiteral("color: #777"));
    outer->addWidget(none_);
    retranslate();
}

QString ParamPanel::labelFor(const QString& name) const
{
    const Lesson* l = session_->lesson();
    if (!l) return name;
    // KIND/param.NAME words the parameter for one kind of step ("points turn by +α").
    const QString key = QStringLiteral("param.") + name;
    const QString kind = session_->step() ? QString::fromStdString(session_->step()->kind) : QString();
    return l->hasLabel(kind, key) ? l->label(kind, key, Language::instance().current()) : name;
}

void ParamPanel::refresh()
{
    const Lesson* lesson = session_->lesson();
    const cg::Step* step = session_->step();
    QStringList names;
    if (lesson && step) names = lesson->stepParams.value(QString::fromStdString(step->kind));
    const QString lessonId = lesson ? lesson->id : QString();
    if (names != shown_ || lessonId != shownLesson_) rebuild(names);
    shownLesson_ = lessonId;
    refreshPresets();
    for (Row& r : rows_) r.label->setText(labelFor(r.name));
    for (Row& r : rows_) {
        const double v = session_->param(r.name);
        if (r.combo) {
            const QSignalBlocker b(r.combo);
            r.combo->setCurrentIndex(static_cast<int>(v));
            continue;
        }
        const QSignalBlocker b1(r.spin), b2(r.slider);
        r.spin->setValue(v);
        r.slider->setValue(sliderPosition(*r.spec, v));
    }
}

void ParamPanel::rebuild(const QStringList& names)
{
    // The old rows go later, not now: the change that rebuilds the panel may come from one of
    // their own widgets (Enter in a spin box that turns the step into another kind), and Qt
    // still uses that widget after its signal returns.
    while (form_->rowCount() > 0) {
        const QFormLayout::TakeRowResult row = form_->takeRow(0);
        for (QLayoutItem* item : {row.labelItem, row.fieldItem}) {
            if (!item) continue;
            if (QWidget* w = item->widget()) {
                w->hide();
                w->deleteLater();
            }
            delete item;
        }
    }
    rows_.clear();
    shown_ = names;
    const Lesson* lesson = session_->lesson();
    for (const QString& name : names) {
        const cg::ParamSpec* spec = lesson->program->param(name.toStdString());
        auto* label = new QLabel(labelFor(name), this);
        if (spec->kind == cg::ParamKind::Choice) {
            auto* combo = new QComboBox(this);
            combo->setObjectName(QStringLiteral("param_") + name);
            for (std::size_t i = 0; i < spec->choices.size(); ++i) combo->addItem(choiceLabel(*spec, i));
            form_->addRow(label, combo);
            connect(combo, &QComboBox::currentIndexChanged, this, [this, name](int i) { session_->setParam(name, i); });
            Row row{name, label};
            row.combo = combo;
            row.spec = spec;
            rows_.append(row);
            continue;
        }
        auto* slider = new QSlider(Qt::Horizontal, this);
        slider->setRange(sliderPosition(*spec, spec->min), sliderPosition(*spec, spec->max));
        slider->setMinimumWidth(90);
        auto* spin = new ParamSpinBox(this);
        spin->setRange(spec->min, spec->max);
        spin->setSingleStep(spec->step);
        // A log slider's values keep three significant digits down to its minimum (0.1 → 0.102).
        spin->setDecimals(spec->kind == cg::ParamKind::Integer ? 0
                          : spec->log ? std::max(0, 2 - static_cast<int>(std::floor(std::log10(spec->min))))
                          : spec->step < 0.1 ? 2
                          : spec->step < 1   ? 1
                                             : 0);
        if (spec->kind == cg::ParamKind::Angle) spin->setSuffix(QStringLiteral("\u00b0"));
        spin->setKeyboardTracking(false);
        spin->setObjectName(QStringLiteral("param_") + name);
        spin->setMinimumWidth(80);
        auto* field = new QWidget(this);
        auto* h = new QHBoxLayout(field);
        h->setContentsMargins(0, 0, 0, 0);
        // ▶ sweeps this parameter live; ■ (or any click or key) stops it.
        auto* play = new QToolButton(field);
        play->setObjectName(QStringLiteral("play_") + name);
        play->setAutoRaise(true);
        play->setCheckable(true);
        play->setToolTip(playTip());
        play->setChecked(player_->playing() && player_->param() == name);
        play->setIcon(style()->standardIcon(play->isChecked() ? QStyle::SP_MediaStop : QStyle::SP_MediaPlay));
        connect(play, &QToolButton::clicked, this, [this, name, spec](bool on) {
            if (on)
                player_->play(name, *spec);
            else
                player_->stop();
        });
        h->addWidget(play);
        h->addWidget(slider, 1);
        h->addWidget(spin);
        form_->addRow(label, field);
        connect(slider, &QSlider::valueChanged, this,
                [this, name, spec](int v) { session_->setParam(name, sliderValue(*spec, v)); });
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, name](double v) { session_->setParam(name, v); });
        Row row{name, label};
        row.slider = slider;
        row.spin = spin;
        row.play = play;
        row.spec = spec;
        rows_.append(row);
    }
    none_->setVisible(names.isEmpty());
}

void ParamPanel::refreshPresets()
{
    const Lesson* lesson = session_->lesson();
    const std::vector<cg::Preset> presets = lesson ? lesson->program->presets() : std::vector<cg::Preset>{};
    const QString lang = Language::instance().current();
    const QSignalBlocker b(preset_);
    preset_->clear();
    preset_->addItem(tr("— choose a figure —"));
    int current = 0;
    for (std::size_t i = 0; i < presets.size(); ++i) {
        const QString key = QStringLiteral("preset.") + QString::fromStdString(presets[i].id);
        preset_->addItem(lesson->hasLabel(QString(), key) ? lesson->label(QString(), key, lang)
                                                           : QString::fromStdString(presets[i].id));
        // The list names the figure the parameters are set to, if any.
        bool all = true;
        for (const auto& [name, value] : presets[i].values) all = all && session_->param(QString::fromStdString(name)) == value;
        if (all && !current) current = static_cast<int>(i) + 1;
    }
    preset_->setCurrentIndex(current);
    presetLabel_->setText(tr("Figure:"));
    presetLabel_->setVisible(!presets.empty());
    preset_->setVisible(!presets.empty());
}

void ParamPanel::applyPreset(int index)
{
    const Lesson* lesson = session_->lesson();
    if (!lesson || index < 1) return;
    const std::vector<cg::Preset> presets = lesson->program->presets();
    if (static_cast<std::size_t>(index) > presets.size()) return;
    cg::Params next = session_->params();
    for (const auto& [name, value] : presets[static_cast<std::size_t>(index - 1)].values) next[name] = value;
    session_->setParams(next);
}

QString ParamPanel::choiceLabel(const cg::ParamSpec& spec, std::size_t i) const
{
    const QString id = QString::fromStdString(spec.choices[i]);
    const Lesson* l = session_->lesson();
    const QString key = QStringLiteral("choice.%1.%2").arg(QString::fromStdString(spec.name), id);
    return l && l->hasLabel(QString(), key) ? l->label(QString(), key, Language::instance().current()) : id;
}

QStringList ParamPanel::shownTexts() const
{
    QStringList out;
    if (!none_->isHidden()) out << none_->text();
    if (!preset_->isHidden()) {
        out << presetLabel_->text();
        for (int i = 0; i < preset_->count(); ++i) out << preset_->itemText(i);
    }
    for (const Row& r : rows_) {
        out << r.label->text();
        if (r.combo)
            for (int i = 0; i < r.combo->count(); ++i) out << r.combo->itemText(i);
        if (r.spin) out << r.spin->suffix();
    }
    return out;
}

QString ParamPanel::playTip() const
{
    //: The play button beside a parameter's slider.
    return tr("Play: sweep this value (a click or a key stops it)");
}

void ParamPanel::showPlaying()
{
    for (Row& r : rows_) {
        if (!r.play) continue;
        const bool on = player_->playing() && player_->param() == r.name;
        const QSignalBlocker b(r.play);
        r.play->setChecked(on);
        r.play->setIcon(style()->standardIcon(on ? QStyle::SP_MediaStop : QStyle::SP_MediaPlay));
    }
}

QToolButton* ParamPanel::playButton(const QString& name) const
{
    for (const Row& r : rows_)
        if (r.name == name) return r.play;
    return nullptr;
}

QComboBox* ParamPanel::comboBox(const QString& name) const
{
    for (const Row& r : rows_)
        if (r.name == name) return r.combo;
    return nullptr;
}

QDoubleSpinBox* ParamPanel::spinBox(const QString& name) const
{
    for (const Row& r : rows_)
        if (r.name == name) return r.spin;
    return nullptr;
}

void ParamPanel::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

void ParamPanel::retranslate()
{
    none_->setText(tr("Nothing to change on this step."));
    for (Row& r : rows_)
        if (r.play) r.play->setToolTip(playTip());
    refreshPresets();
    for (Row& r : rows_) {
        r.label->setText(labelFor(r.name));
        if (r.combo)
            for (int i = 0; i < r.combo->count(); ++i)
                r.combo->setItemText(i, choiceLabel(*r.spec, static_cast<std::size_t>(i)));
    }
}

} // namespace cgstep
