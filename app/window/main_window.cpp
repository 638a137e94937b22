#include "window/main_window.hpp"

#include "panels/exercise_box.hpp"
#include "panels/matrix_panel.hpp"
#include "panels/param_panel.hpp"
#include "panels/param_player.hpp"
#include "panels/step_bar.hpp"
#include "panels/text_panel.hpp"
#include "session/language.hpp"
#include "session/lesson_session.hpp"
#include "session/number_format.hpp"
#include "session/practice.hpp"
#include "session/scene_file.hpp"
#include "views/chart_view.hpp"
#include "views/plane_view.hpp"
#include "views/space_view.hpp"
#include "views/step_view.hpp"
#include "window/export.hpp"
#include "window/handout.hpp"
#include "window/lab_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSplitter>
#include <QVBoxLayout>

namespace cgstep {

MainWindow::MainWindow(const LessonCatalog* catalog, QSettings* settings, QWidget* parent)
    : QMainWindow(parent), catalog_(catalog), settings_(settings), session_(new LessonSession(this)),
      practice_(new Practice(session_, settings, this))
{
    buildLayout();
    buildMenus();
    connect(session_, &LessonSession::lessonChanged, this, &MainWindow::onLessonChanged);
    connect(session_, &LessonSession::stepsChanged, this, &MainWindow::onStepsChanged);
    connect(session_, &LessonSession::stepChanged, this, &MainWindow::onStepChanged);
    connect(&Language::instance(), &Language::changed, this, &MainWindow::onLanguageChanged);
    connect(practice_, &Practice::changed, this, &MainWindow::onStepChanged);
    connect(params_->player(), &ParamPlayer::playingChanged, this, [this](bool on) {
        for (StepView* v : stepViews_) v->holdFit(on);
    });
    connect(practice_, &Practice::progressChanged, this, &MainWindow::fillLessonList);
    connect(plane_, &PlaneView::firstFramePainted, this, &MainWindow::firstFramePainted);
    fillLessonList();
    retranslate();

    if (settings_) {
        restoreGeometry(settings_->value(QStringLiteral("window/geometry")).toByteArray());
        if (settings_->value(QStringLiteral("window/presentation")).toBool()) setPresentation(true);
    }
    if (!settings_ || settings_->value(QStringLiteral("window/geometry")).isNull()) resize(1440, 900);

    // The last lesson and step, or the first lesson. Both are read before opening, which saves.
    const QString last = settings_ ? settings_->value(QStringLiteral("lesson")).toString() : QString();
    const QString lastStep = settings_ ? settings_->value(QStringLiteral("step")).toString() : QString();
    if (!openLesson(last) && !catalog_->lessons.empty()) openLesson(catalog_->lessons.front().id);
    if (const int i = session_->indexOfStep(lastStep); i >= 0 && session_->lesson() && session_->lesson()->id == last)
        session_->setStepIndex(i);
}

namespace {
constexpr double kPresentationText = 1.2; // the text and values' size in the presentation layout

// A vertical layout with no margins or gaps: panels sit edge to edge.
QVBoxLayout* column(QWidget* w)
{
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(0);
    return v;
}
} // namespace

QLabel* MainWindow::heading(QWidget* parent)
{
    auto* l = new QLabel(parent);
    QFont f = l->font();
    f.setBold(true);
    l->setFont(f);
    l->setContentsMargins(8, 6, 8, 2);
    l->setStyleSheet(QStringLiteral("color: #444"));
    return l;
}

// Left: the lessons over the step's text. Centre: the views of the step over its parameters.
// Right: the matrices and values. In the presentation layout the lessons fold away and the text
// and the values share one narrower column at the right, in a larger font.
void MainWindow::buildLayout()
{
    columns_ = new QSplitter(Qt::Horizontal);
    columns_->addWidget(buildLessonColumn());
    columns_->addWidget(buildCentre());
    columns_->addWidget(buildValuesColumn());
    columns_->setStretchFactor(0, 0);
    columns_->setStretchFactor(1, 1);
    columns_->setStretchFactor(2, 0);
    columns_->setChildrenCollapsible(false);

    auto* body = new QWidget;
    auto* bv = column(body);
    bv->addWidget(columns_, 1);
    auto* line = new QFrame;
    line->setFrameShape(QFrame::HLine);
    line->setStyleSheet(QStringLiteral("color: #ccc"));
    bv->addWidget(line);
    stepBar_ = new StepBar;
    bv->addWidget(stepBar_);
    setCentralWidget(body);
    connectViews();
}

QWidget* MainWindow::buildLessonColumn()
{
    leftColumn_ = new QWidget;
    auto* v = column(leftColumn_);
    lessonsBox_ = new QWidget;
    auto* lv = column(lessonsBox_);
    lessonsHeading_ = heading(lessonsBox_);
    lv->addWidget(lessonsHeading_);
    lessonList_ = new QListWidget;
    lessonList_->setFocusPolicy(Qt::NoFocus);
    lessonList_->setFrameShape(QFrame::NoFrame);
    lessonList_->setWordWrap(true);
    lessonList_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    lessonList_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    lv->addWidget(lessonList_);
    lessonList_->viewport()->installEventFilter(this); // its rows wrap anew at each width
    v->addWidget(lessonsBox_);
    auto* rule = new QFrame;
    rule->setFrameShape(QFrame::HLine);
    rule->setStyleSheet(QStringLiteral("color: #d8d8d8"));
    v->addWidget(rule);
    text_ = new TextPanel;
    text_->setFocusPolicy(Qt::NoFocus);
    v->addWidget(text_, 1);
    return leftColumn_;
}

QWidget* MainWindow::buildCentre()
{
    auto* centre = new QWidget;
    auto* cv = column(centre);
    problems_ = new QLabel;
    problems_->setWordWrap(true);
    problems_->setTextFormat(Qt::PlainText);
    problems_->setStyleSheet(
        QStringLiteral("background: #fff4d6; color: #5a4000; padding: 6px; border-bottom: 1px solid #e0c870"));
    problems_->hide();
    cv->addWidget(problems_);
    views_ = new QSplitter(Qt::Horizontal);
    space_ = new SpaceView;
    plane_ = new PlaneView;
    chart_ = new ChartView;
    stepViews_ = {space_, plane_, chart_};
    for (StepView* v : stepViews_) views_->addWidget(v->widget());
    views_->setChildrenCollapsible(false);
    space_->hide();
    chart_->hide();
    cv->addWidget(views_, 1);
    // The parameters under the drawing they change, as many rows as they need.
    paramsBox_ = new QWidget;
    auto* pv = column(paramsBox_);
    auto* rule = new QFrame;
    rule->setFrameShape(QFrame::HLine);
    rule->setStyleSheet(QStringLiteral("color: #d8d8d8"));
    pv->addWidget(rule);
    paramsHeading_ = heading(paramsBox_);
    pv->addWidget(paramsHeading_);
    params_ = new ParamPanel(session_);
    pv->addWidget(params_);
    cv->addWidget(paramsBox_, 0);
    return centre;
}

QWidget* MainWindow::buildValuesColumn()
{
    rightColumn_ = new QSplitter(Qt::Vertical);
    rightColumn_->setChildrenCollapsible(false);
    valuesBox_ = new QWidget;
    auto* rv = column(valuesBox_);
    matricesHeading_ = heading(valuesBox_);
    rv->addWidget(matricesHeading_);
    exerciseBox_ = new ExerciseBox(session_, practice_);
    exerciseBox_->hide();
    rv->addWidget(exerciseBox_);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    matrices_ = new MatrixPanel;
    scroll->setWidget(matrices_);
    scroll->viewport()->installEventFilter(matrices_);
    rv->addWidget(scroll, 1);
    rightColumn_->addWidget(valuesBox_);
    return rightColumn_;
}

void MainWindow::connectViews()
{
    connect(stepBar_, &StepBar::stepRequested, this, &MainWindow::goToStep);
    connect(matrices_, &MatrixPanel::stepLinkActivated, this, [this](const QString& id) {
        if (const int i = session_->indexOfStep(id); i >= 0) goToStep(i);
    });
    connect(plane_, &PlaneView::handleDragged, this, [this](const QString& id, QPointF at) {
        session_->moveHandle(id, {at.x(), at.y()});
    });
    connect(plane_, &PlaneView::rectangleDragged, this, [this](QRectF r) {
        session_->rubberBand({r.left(), r.top(), r.right(), r.bottom()});
    });
    connect(plane_, &PlaneView::clicked, this, [this](QPointF at) { session_->click({at.x(), at.y()}); });
    connect(lessonList_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row >= 0 && row < static_cast<int>(catalog_->lessons.size()))
            openLesson(catalog_->lessons[static_cast<std::size_t>(row)].id);
    });
}

void MainWindow::buildMenus()
{
    auto action = [this](QMenu* menu, QList<QKeySequence> keys, auto slot) {
        auto* a = new QAction(this);
        a->setShortcuts(keys);
        a->setShortcutContext(Qt::WindowShortcut);
        connect(a, &QAction::triggered, this, slot);
        menu->addAction(a);
        addAction(a); // shortcuts work with the menu bar hidden (full screen)
        return a;
    };
    fileMenu_ = menuBar()->addMenu(QString());
    openSceneAction_ = action(fileMenu_, {QKeySequence::Open}, [this] { openScene(); });
    saveSceneAction_ = action(fileMenu_, {QKeySequence::Save}, [this] { saveScene(); });
    resetSceneAction_ = action(fileMenu_, {}, [this] {
        if (session_->lesson()) session_->setScene(session_->lesson()->program->defaultScene());
    });
    fileMenu_->addSeparator();
    exportAction_ = action(fileMenu_, {QKeySequence(Qt::CTRL | Qt::Key_E)}, [this] { exportCurrentLesson(); });
    handoutAction_ = action(fileMenu_, {QKeySequence(Qt::CTRL | Qt::Key_P)}, [this] { exportHandout(); });
    fileMenu_->addSeparator();
    quitAction_ = action(fileMenu_, {QKeySequence::Quit}, [this] { close(); });

    viewMenu_ = menuBar()->addMenu(QString());
    fitAction_ = action(viewMenu_, {QKeySequence(Qt::CTRL | Qt::Key_0)}, [this] { plane_->fit(); });
    zoomInAction_ = action(viewMenu_, {QKeySequence::ZoomIn, QKeySequence(Qt::CTRL | Qt::Key_Equal)},
                           [this] { plane_->zoomBy(1.25); });
    zoomOutAction_ = action(viewMenu_, {QKeySequence::ZoomOut}, [this] { plane_->zoomBy(0.8); });
    viewMenu_->addSeparator();
    largerTextAction_ =
        action(viewMenu_,
               {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Plus), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Equal)},
               [this] { changeTextSize(+1); });
    smallerTextAction_ = action(
        viewMenu_,
        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Minus), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Underscore)},
        [this] { changeTextSize(-1); });
    presentationAction_ = action(viewMenu_, {QKeySequence(Qt::Key_F5)}, [this] { setPresentation(!presentation_); });
    presentationAction_->setCheckable(true);
    fullScreenAction_ = action(viewMenu_, {QKeySequence(Qt::Key_F11)}, [this] {
        if (isFullScreen())
            showNormal();
        else
            showFullScreen();
    });
    viewMenu_->addSeparator();
    labAction_ = action(viewMenu_, {QKeySequence(Qt::CTRL | Qt::Key_B)}, [this] { openLab(); });

    stepMenu_ = menuBar()->addMenu(QString());
    firstAction_ = action(stepMenu_, {QKeySequence(Qt::Key_Home)}, [this] { goToStep(0); });
    previousAction_ = action(stepMenu_, {QKeySequence(Qt::Key_Left), QKeySequence(Qt::Key_PageUp)},
                             [this] { goToStep(session_->stepIndex() - 1); });
    nextAction_ =
        action(stepMenu_, {QKeySequence(Qt::Key_Right), QKeySequence(Qt::Key_PageDown), QKeySequence(Qt::Key_Space)},
               [this] { goToStep(session_->stepIndex() + 1); });
    lastAction_ = action(stepMenu_, {QKeySequence(Qt::Key_End)}, [this] { goToStep(session_->stepCount() - 1); });
    stepMenu_->addSeparator();
    practiceAction_ = action(stepMenu_, {QKeySequence(Qt::CTRL | Qt::Key_K)}, [this] {
        practice_->setEnabled(practiceAction_->isChecked());
    });
    practiceAction_->setCheckable(true);
    anotherAction_ = action(stepMenu_, {QKeySequence(Qt::CTRL | Qt::Key_J)}, [this] { practice_->anotherOne(); });

    languageMenu_ = menuBar()->addMenu(QString());
    languageGroup_ = new QActionGroup(this);
    for (const QString& code : Language::codes()) {
        auto* a = new QAction(Language::nativeName(code), this);
        a->setCheckable(true);
        a->setData(code);
        a->setChecked(code == Language::instance().current());
        languageGroup_->addAction(a);
        languageMenu_->addAction(a);
        connect(a, &QAction::triggered, this, [code] { Language::instance().set(code); });
    }
    languageMenu_->addSeparator();
    switchLanguageAction_ = action(languageMenu_, {QKeySequence(Qt::CTRL | Qt::Key_L)},
                                   [] { Language::instance().set(Language::instance().next()); });

    helpMenu_ = menuBar()->addMenu(QString());
    aboutAction_ = action(helpMenu_, {}, [this] {
        QMessageBox box(this);
        box.setWindowTitle(tr("About cgstep"));
        box.setTextFormat(Qt::RichText);
        box.setText(tr("<h3>cgstep %1</h3><p>The computer-graphics pipeline, step by step: how a point "
                       "becomes a pixel.</p><p>Built on the 1988 thesis <i>คอมพิวเตอร์กราฟิก (Computer "
                       "Graphics)</i> by Thanawin Thanyanurak and Winij Panamaeta, advised by Dr. Boonwat "
                       "Attachoo, King Mongkut's Institute of Technology Ladkrabang. The thesis is cited "
                       "by section and figure; the lesson text is written anew.</p>")
                        .arg(QCoreApplication::applicationVersion()));
        box.addButton(tr("Close"), QMessageBox::AcceptRole);
        box.exec();
    });
}

namespace {

// The part of the Lab a lesson's methods belong to: the stage whose chart opens first.
std::string labStageOf(const QString& lessonId)
{
    static const QHash<QString, std::string> stages = {
        {QStringLiteral("L07"), "depth"},   {QStringLiteral("L08"), "hidden"},  {QStringLiteral("L09"), "hidden"},
        {QStringLiteral("L10"), "hidden"},  {QStringLiteral("L11"), "shading"}, {QStringLiteral("L12"), "sphere"}};
    return stages.value(lessonId, "sphere");
}

} // namespace

void MainWindow::openLab()
{
    if (!lab_) lab_ = new LabWindow(this);
    lab_->showStage(labStageOf(session_->lesson() ? session_->lesson()->id : QString()));
}

LabWindow* MainWindow::lab() const { return lab_; }

void MainWindow::retranslate()
{
    fileMenu_->setTitle(tr("&File"));
    openSceneAction_->setText(tr("&Open scene…"));
    saveSceneAction_->setText(tr("&Save scene…"));
    resetSceneAction_->setText(tr("&Reset scene"));
    exportAction_->setText(tr("&Export lesson screenshots…"));
    //: File menu: the lesson as a PDF to print, a page per step.
    handoutAction_->setText(tr("Export &handout (PDF)…"));
    quitAction_->setText(tr("&Quit"));
    viewMenu_->setTitle(tr("&View"));
    fitAction_->setText(tr("&Fit drawing"));
    zoomInAction_->setText(tr("Zoom &in"));
    zoomOutAction_->setText(tr("Zoom &out"));
    largerTextAction_->setText(tr("&Larger text"));
    smallerTextAction_->setText(tr("&Smaller text"));
    fullScreenAction_->setText(tr("F&ull screen"));
    labAction_->setText(tr("&Lab: speed against accuracy…"));
    //: View menu: the layout for a projector (F5): the drawing large, text and values beside it.
    presentationAction_->setText(tr("&Presentation layout"));
    stepMenu_->setTitle(tr("&Step"));
    //: Step menu: exercises on (each exercise step asks for its result before it shows it).
    practiceAction_->setText(tr("&Practice: predict, then reveal"));
    //: Step menu: fresh numbers for the exercises, from the practice set.
    anotherAction_->setText(tr("&Another one"));
    firstAction_->setText(tr("&First step"));
    previousAction_->setText(tr("&Previous step"));
    nextAction_->setText(tr("&Next step"));
    lastAction_->setText(tr("&Last step"));
    languageMenu_->setTitle(tr("&Language"));
    //: Menu item that toggles between Thai and English (Ctrl+L).
    switchLanguageAction_->setText(tr("&Switch language"));
    helpMenu_->setTitle(tr("&Help"));
    aboutAction_->setText(tr("&About cgstep"));
    lessonsHeading_->setText(tr("Lessons"));
    matricesHeading_->setText(tr("Matrices and values"));
    paramsHeading_->setText(tr("Parameters"));
    if (!problemList_.isEmpty()) showProblems(problemList_);
    const Lesson* l = session_->lesson();
    //: Window title: the lesson id and its title.
    setWindowTitle(l ? tr("cgstep — %1 · %2").arg(l->id, l->title(Language::instance().current()))
                     : QStringLiteral("cgstep"));
}

void MainWindow::fillLessonList()
{
    const QSignalBlocker block(lessonList_);
    const int row = lessonList_->currentRow();
    lessonList_->clear();
    const QString lang = Language::instance().current();
    for (const Lesson& l : catalog_->lessons) {
        QString row = l.id + QStringLiteral(" · ") + l.title(lang);
        // Practice: right first time out of tried, once something was tried.
        if (const Practice::Progress p = practice_->progress(l.id); p.tried > 0)
            row += QStringLiteral("  ✓ %1/%2").arg(p.rightFirst).arg(p.tried);
        lessonList_->addItem(row);
    }
    lessonList_->setCurrentRow(row);
    fitLessonList();
}

bool MainWindow::openLesson(const QString& id)
{
    const Lesson* l = id.isEmpty() ? nullptr : catalog_->find(id);
    if (!l) return false;
    session_->setLesson(l);
    return true;
}

void MainWindow::onLessonChanged()
{
    const Lesson* l = session_->lesson();
    for (std::size_t i = 0; i < catalog_->lessons.size(); ++i)
        if (&catalog_->lessons[i] == l) {
            const QSignalBlocker block(lessonList_);
            lessonList_->setCurrentRow(static_cast<int>(i));
            lessonList_->scrollToItem(lessonList_->item(static_cast<int>(i)));
        }
    for (StepView* v : stepViews_) v->resetView();
    arrangeViews();
    const bool scene = l && l->program->takesScene();
    for (QAction* a : {openSceneAction_, saveSceneAction_, resetSceneAction_}) a->setEnabled(scene);
    const bool exercises = l && !l->exercises.isEmpty();
    practiceAction_->setEnabled(exercises);
    anotherAction_->setEnabled(exercises && (!l->practiceRanges.isEmpty() || l->practiceSegments > 0));
    retranslate();
}

void MainWindow::onStepsChanged()
{
    auto label = [this](const cg::Step& s, const QString& name) { return session_->label(s, name); };
    for (StepView* v : stepViews_) v->setLessonSteps(session_->steps(), label);
}

// The world view and the screen view side by side when the centre is wide, one above the other
// when it is tall: each then gets a shape close to its drawing's.
void MainWindow::arrangeViews()
{
    const QSize room = views_->size();
    views_->setOrientation(room.width() > 1.25 * room.height() ? Qt::Horizontal : Qt::Vertical);
    const int along = views_->orientation() == Qt::Horizontal ? room.width() : room.height();
    const int n = std::max(along, 400);
    views_->setSizes({n * 11 / 20, n * 9 / 20, n});
}

void MainWindow::resizeEvent(QResizeEvent* e)
{
    QMainWindow::resizeEvent(e);
    arrangeColumns();
    arrangeViews();
}

// The columns' widths for the window's: the text and the values take what they need to be read
// without a scroll (about a fifth and three tenths of the width), the drawing the rest.
void MainWindow::arrangeColumns()
{
    const int w = std::max(width(), 800);
    if (presentation_) {
        columns_->setSizes({0, w * 64 / 100, w * 36 / 100});
    } else {
        const int left = std::clamp(w * 23 / 100, 300, 420), right = std::clamp(w * 35 / 100, 440, 600);
        columns_->setSizes({left, w - left - right, right});
    }
    fitLessonList();
}

bool MainWindow::eventFilter(QObject* o, QEvent* e)
{
    if (o == lessonList_->viewport() && e->type() == QEvent::Resize) fitLessonList();
    return QMainWindow::eventFilter(o, e);
}

// The list as tall as its rows, so that every lesson shows in either language, up to a sixth of
// the window: past that (twelve lessons on a 900-pixel screen) the step's text needs the room
// more, and the list scrolls, keeping the lesson open in view.
void MainWindow::fitLessonList()
{
    if (lessonList_->count() == 0) return;
    lessonList_->doItemsLayout(); // rows wrapped at the list's width as it is now
    const int scrolled = lessonList_->verticalScrollBar()->value();
    const QRect first = lessonList_->visualItemRect(lessonList_->item(0));
    const QRect last = lessonList_->visualItemRect(lessonList_->item(lessonList_->count() - 1));
    const int all = last.bottom() + scrolled + 2 * lessonList_->frameWidth() + 3;
    const int rowHeight = std::max(1, first.height()), room = height() / 6;
    // Whole rows only, so that none shows cut in half.
    const int h = all <= room ? all : std::max(4, room / rowHeight) * rowHeight + 2 * lessonList_->frameWidth();
    lessonList_->setVerticalScrollBarPolicy(all <= room ? Qt::ScrollBarAlwaysOff : Qt::ScrollBarAsNeeded);
    if (h != lessonList_->height()) lessonList_->setFixedHeight(std::max(h, 40));
    if (QListWidgetItem* current = lessonList_->currentItem()) lessonList_->scrollToItem(current);
}

// The presentation layout: the canvas takes most of the screen; the text and the values sit in
// one column at the right, in a larger font, each with the share of its height that it fills.
void MainWindow::setPresentation(bool on)
{
    if (presentation_ == on) return;
    presentation_ = on;
    presentationAction_->setChecked(on);
    lessonsBox_->setVisible(!on);
    if (on) {
        rightColumn_->insertWidget(0, text_);
    } else {
        static_cast<QVBoxLayout*>(leftColumn_->layout())->addWidget(text_, 1);
    }
    leftColumn_->setVisible(!on);
    QFont f = font();
    f.setPointSizeF(font().pointSizeF() * (on ? kPresentationText : 1.0));
    text_->setBaseFont(on ? f : font());
    valuesBox_->setFont(on ? f : font());
    if (settings_) settings_->setValue(QStringLiteral("window/presentation"), on);
    arrangeColumns();
    shareSideColumn();
    matrices_->refit();
}

// In the presentation column, text and values share its height by how much each holds.
void MainWindow::shareSideColumn()
{
    if (!presentation_) return;
    const int h = std::max(rightColumn_->height(), 300);
    const int textNeeds = text_->naturalHeight(rightColumn_->width());
    const int valuesNeed = matrices_->naturalHeight(rightColumn_->width()) + 30;
    const int textShare = std::clamp(h * textNeeds / std::max(1, textNeeds + valuesNeed), h / 4, h * 3 / 4);
    rightColumn_->setSizes({textShare, h - textShare});
}

void MainWindow::onStepChanged()
{
    const int i = session_->stepIndex();
    auto label = [this](const QString& name) { return session_->label(name); };
    // A 3D step shows the world beside the screen; a chart step, the chart alone.
    const cg::Step* step = session_->step();
    // With practice on, an exercise step draws nothing that gives its answer away until answered.
    const cg::Step* shown = practice_->shownStep();
    for (StepView* v : stepViews_) {
        const bool visible = step && v->shows(*step);
        v->widget()->setVisible(visible);
        if (visible || v == plane_) v->setStep(shown, label);
    }
    plane_->setHandles(session_->handles());
    matrices_->setStep(shown, label);
    const QString title = practice_->title();
    text_->setStepText(title, practice_->concealed() ? practice_->questionMarkdown() : session_->stepBody(i));
    exerciseBox_->setVisible(practice_->enabled());
    exerciseBox_->refresh();
    practiceAction_->setChecked(practice_->enabled());
    params_->refresh();
    paramsBox_->setVisible(params_->rowCount() > 0);
    shareSideColumn();
    stepBar_->setPosition(i, session_->stepCount(), title);
    remember();
}

void MainWindow::onLanguageChanged()
{
    for (QAction* a : languageGroup_->actions()) a->setChecked(a->data().toString() == Language::instance().current());
    fillLessonList();
    onStepChanged();
    if (settings_) settings_->setValue(QStringLiteral("language"), Language::instance().current());
}

void MainWindow::goToStep(int index) { session_->setStepIndex(index); }

void MainWindow::remember()
{
    if (!settings_ || !session_->lesson() || !session_->step()) return;
    settings_->setValue(QStringLiteral("lesson"), session_->lesson()->id);
    settings_->setValue(QStringLiteral("step"), QString::fromStdString(session_->step()->id));
}

void MainWindow::showProblems(const QList<LessonProblem>& problems)
{
    problemList_ = problems;
    if (problems.isEmpty()) {
        problems_->hide();
        return;
    }
    QStringList lines;
    for (const LessonProblem& p : problems) lines << p.text();
    problems_->setText(
        tr("Problems in the lesson files (%1); the lessons concerned are left out:").arg(problems.size()) + u'\n' +
        lines.join(u'\n'));
    problems_->show();
}

QImage MainWindow::grabImage(qreal scale) const
{
    for (StepView* v : stepViews_)
        if (v->widget()->isVisible()) v->prepareGrab(scale);
    QImage img((QSizeF(size()) * scale).toSize(), QImage::Format_ARGB32_Premultiplied);
    img.setDevicePixelRatio(scale);
    img.fill(palette().window().color());
    const_cast<MainWindow*>(this)->render(&img);
    return img;
}

QStringList MainWindow::layoutProblems() const
{
    QStringList out;
    if (text_->contentHeight(text_->viewport()->width()) > text_->viewport()->height())
        out << QStringLiteral("the text needs a scroll");
    if (!matrices_->fitsRoom()) out << QStringLiteral("the values need a scroll");
    if (!text_->formulasFit()) out << QStringLiteral("a formula is wider than the text");
    for (StepView* v : stepViews_) {
        if (!v->widget()->isVisible()) continue;
        const QList<TextBox> boxes = v->textBoxes();
        for (qsizetype i = 0; i < boxes.size(); ++i)
            for (qsizetype j = i + 1; j < boxes.size(); ++j) {
                const QRectF x = boxes[i].rect.intersected(boxes[j].rect);
                if (x.width() > 0.5 && x.height() > 0.5)
                    out << QStringLiteral("\"%1\" is drawn over \"%2\"").arg(boxes[i].text, boxes[j].text);
            }
    }
    return out;
}

void MainWindow::exportCurrentLesson()
{
    const Lesson* l = session_->lesson();
    if (!l) return;
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the screenshots of %1 to").arg(l->id));
    if (dir.isEmpty()) return;
    ExportOptions opt;
    opt.lang = Language::instance().current();
    opt.outDir = dir;
    opt.size = size();
    QString error;
    const QStringList files = exportLessonSteps(*this, *l, opt, &error);
    inform(error.isEmpty() ? QMessageBox::Information : QMessageBox::Warning, tr("Export"),
           error.isEmpty() ? tr("Screenshots written: %1, in %2.").arg(files.size()).arg(QDir::toNativeSeparators(dir))
                           : error);
}

void MainWindow::exportHandout()
{
    const Lesson* l = session_->lesson();
    if (!l) return;
    const QString lang = Language::instance().current();
    QString file = QFileDialog::getSaveFileName(this, tr("Export the handout of %1").arg(l->id),
                                                QStringLiteral("%1-%2.pdf").arg(l->id, lang), tr("PDF files (*.pdf)"));
    if (file.isEmpty()) return;
    if (!file.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive)) file += QStringLiteral(".pdf");
    HandoutOptions h;
    h.file = file;
    h.lang = lang;
    h.window = size();
    QString error;
    const int pages = writeHandout(*this, {l}, h, &error);
    inform(pages >= 0 ? QMessageBox::Information : QMessageBox::Warning, tr("Export"),
           pages >= 0 ? tr("Handout written: %1 pages, in %2.").arg(pages).arg(QDir::toNativeSeparators(file)) : error);
}

void MainWindow::openScene()
{
    const Lesson* l = session_->lesson();
    if (!l || !l->program->takesScene()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a scene for %1").arg(l->id), QString(),
                                                      tr("Scenes (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    if (const QString error = loadScene(path); !error.isEmpty())
        inform(QMessageBox::Warning, tr("Open scene"), tr("The scene was not opened:\n%1").arg(error));
}

QString MainWindow::loadScene(const QString& path)
{
    const Lesson* l = session_->lesson();
    if (!l || !l->program->takesScene()) return tr("This lesson takes no scene.");
    QString error;
    // A refused file changes nothing: the scene on screen stays as it was.
    const auto scene = readSceneFile(path, l->program->defaultScene(), &error);
    if (!scene) return error;
    // The scene's own view must be one the lesson's controls can show.
    for (const auto& [name, v] : l->program->sceneParams(*scene))
        if (l->program->check(name, v) != cg::ParamProblem::None)
            return tr("%1: view.%2 = %3 is out of the lesson's range")
                .arg(QFileInfo(path).fileName(), QString::fromStdString(name), formatNumber(v));
    session_->openScene(*scene);
    return {};
}

void MainWindow::saveScene()
{
    const Lesson* l = session_->lesson();
    if (!l || !l->program->takesScene()) return;
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save the scene of %1").arg(l->id), QString(), tr("Scenes (*.json)"));
    if (path.isEmpty()) return;
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(sceneToJson(session_->scene())) < 0)
        inform(QMessageBox::Warning, tr("Save scene"), tr("The scene was not saved: %1").arg(f.errorString()));
}

void MainWindow::inform(QMessageBox::Icon icon, const QString& title, const QString& text)
{
    // Qt has no Thai catalogue for its own buttons, so the box gets a button of ours.
    QMessageBox box(icon, title, text, QMessageBox::NoButton, this);
    box.addButton(tr("OK"), QMessageBox::AcceptRole);
    box.exec();
}

void MainWindow::changeTextSize(int delta)
{
    QFont f = font();
    f.setPointSizeF(std::clamp(f.pointSizeF() + delta, 7.0, 28.0));
    setFont(f);
    QFont big = f;
    big.setPointSizeF(f.pointSizeF() * kPresentationText);
    text_->setBaseFont(presentation_ ? big : f);
    if (presentation_) valuesBox_->setFont(big);
    matrices_->refit();
}

void MainWindow::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange) retranslate();
    QMainWindow::changeEvent(e);
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (settings_) {
        settings_->setValue(QStringLiteral("window/geometry"), saveGeometry());

    }
    QMainWindow::closeEvent(e);
}

} // namespace cgstep
