// The main window: the lesson list, the lesson text, the canvas, the matrices, the
// parameters and the step bar, with menus and the keys a presentation clicker sends.
#pragma once

#include "session/lesson_catalog.hpp"

#include <QMainWindow>
#include <QMessageBox>

class QActionGroup;
class QLabel;
class QListWidget;
class QSettings;
class QSplitter;

namespace cgstep {

class ExerciseBox;
class LabWindow;
class Practice;
class ChartView;
class LessonSession;
class StepView;
class MatrixPanel;
class ParamPanel;
class PlaneView;
class SpaceView;
class StepBar;
class TextPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // settings may be null: nothing is then read or remembered (exports, tests).
    MainWindow(const LessonCatalog* catalog, QSettings* settings, QWidget* parent = nullptr);

    bool openLesson(const QString& id);
    // Reads a scene file into the current lesson; the message when it was refused (and nothing changed).
    QString loadScene(const QString& path);
    // Shows the problems found in the lesson files above the canvas, until dismissed.
    void showProblems(const QList<LessonProblem>& problems);
    // The whole window drawn into an image at `scale` device pixels per pixel.
    QImage grabImage(qreal scale = 1) const;
    // What a viewer of the step on screen would miss, as drawn at the last paint: a text or
    // values pane that needs a scroll, two texts of a view over each other. Empty when none.
    // In English, as the command line speaks: it is for whoever checks a lesson's screenshots.
    QStringList layoutProblems() const;

    LessonSession* session() const { return session_; }
    // The presentation layout (F5): canvas first, text and values in one column, larger text.
    void setPresentation(bool on);
    // The Lab window on the part of it the current lesson's methods belong to (View → Lab, Ctrl+B).
    void openLab();
    LabWindow* lab() const;
    bool presentation() const { return presentation_; }
    PlaneView* planeView() const { return plane_; }
    SpaceView* spaceView() const { return space_; }
    ChartView* chartView() const { return chart_; }
    MatrixPanel* matrixPanel() const { return matrices_; }
    TextPanel* textPanel() const { return text_; }
    ParamPanel* paramPanel() const { return params_; }
    Practice* practice() const { return practice_; }
    ExerciseBox* exerciseBox() const { return exerciseBox_; }
    StepBar* stepBar() const { return stepBar_; }
    QListWidget* lessonList() const { return lessonList_; }
    // Every view of a step (world, plane or screen, chart), in the order they are laid out.
    const std::vector<StepView*>& stepViews() const { return stepViews_; }

signals:
    void firstFramePainted();

protected:
    void changeEvent(QEvent*) override;
    void closeEvent(QCloseEvent*) override;

private:
    void buildMenus();
    void buildLayout();
    QWidget* buildLessonColumn();
    QWidget* buildCentre();
    QWidget* buildValuesColumn();
    void connectViews();
    void arrangeColumns();
    void fitLessonList();
    void shareSideColumn();
    void retranslate();
    void fillLessonList();
    void onLessonChanged();
    void onStepsChanged();
    void onStepChanged();
    void onLanguageChanged();
    void goToStep(int index);
    void exportCurrentLesson();
    void exportHandout();
    void openScene();
    void saveScene();
    void inform(QMessageBox::Icon icon, const QString& title, const QString& text);
    void changeTextSize(int delta);
    void remember();
    QLabel* heading(QWidget* parent);
    void arrangeViews();

protected:
    void resizeEvent(QResizeEvent*) override;
    bool eventFilter(QObject* o, QEvent* e) override;

private:

    const LessonCatalog* catalog_;
    QSettings* settings_;
    LessonSession* session_;
    Practice* practice_;
    ExerciseBox* exerciseBox_ = nullptr;

    QListWidget* lessonList_ = nullptr;
    TextPanel* text_ = nullptr;
    PlaneView* plane_ = nullptr;
    SpaceView* space_ = nullptr;
    ChartView* chart_ = nullptr;
    QSplitter* views_ = nullptr; // the world view, the plane (or screen) and the chart, as a step needs
    std::vector<StepView*> stepViews_; // every view of a step, in the splitter's order
    MatrixPanel* matrices_ = nullptr;
    ParamPanel* params_ = nullptr;
    StepBar* stepBar_ = nullptr;
    QLabel* problems_ = nullptr;
    QLabel *lessonsHeading_ = nullptr, *matricesHeading_ = nullptr, *paramsHeading_ = nullptr;
    QSplitter* columns_ = nullptr;
    QWidget *leftColumn_ = nullptr, *lessonsBox_ = nullptr, *paramsBox_ = nullptr, *valuesBox_ = nullptr;
    QSplitter* rightColumn_ = nullptr; // the values; in the presentation layout the text above them
    bool presentation_ = false;

    QMenu *fileMenu_ = nullptr, *viewMenu_ = nullptr, *stepMenu_ = nullptr, *languageMenu_ = nullptr,
          *helpMenu_ = nullptr;
    QAction *openSceneAction_ = nullptr, *saveSceneAction_ = nullptr, *resetSceneAction_ = nullptr;
    QAction *exportAction_ = nullptr, *handoutAction_ = nullptr, *quitAction_ = nullptr;
    QAction *practiceAction_ = nullptr, *anotherAction_ = nullptr;
    QAction *fitAction_ = nullptr, *zoomInAction_ = nullptr, *zoomOutAction_ = nullptr, *largerTextAction_ = nullptr,
            *smallerTextAction_ = nullptr, *fullScreenAction_ = nullptr;
    QAction *firstAction_ = nullptr, *previousAction_ = nullptr, *nextAction_ = nullptr, *lastAction_ = nullptr;
    QAction *switchLanguageAction_ = nullptr, *aboutAction_ = nullptr, *presentationAction_ = nullptr;
    QActionGroup* languageGroup_ = nullptr;
    QAction* labAction_ = nullptr;
    LabWindow* lab_ = nullptr; // made when first opened
    QList<LessonProblem> problemList_;
};

} // namespace cgstep
