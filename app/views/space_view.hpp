// The world view: a step's 3D records (the object, the world's axes, the eye, its axes, the
// screen plane) seen by a camera of the user's own that orbits the scene with the mouse. The
// camera is the engine's own viewing transform, so this view is one more use of lesson L06.
// The scene is fitted to the view, leaving a corner free for the legend.
#pragma once

#include "core/matrix.hpp"
#include "views/drawing_style.hpp"
#include "views/record_painter.hpp"
#include "views/step_view.hpp"

#include <QWidget>

namespace cgstep {

// The spacing of the ground grid's lines for a scene of this radius: 1, or 2, 5, 10, 20, … when
// it is large, so that a scene 1e7 across gets about as many lines as one 10 across.
double groundStep(double radius);

class SpaceView : public QWidget, public StepView {
    Q_OBJECT
public:
    explicit SpaceView(QWidget* parent = nullptr);

    QWidget* widget() override { return this; }
    bool shows(const cg::Step& step) const override { return step.options.view == cg::ViewKind::Space; }
    void setLessonSteps(const std::vector<cg::Step>& steps, const StepLabelFor& label) override;
    void holdFit(bool on) override { held_ = on; }
    void setStep(const cg::Step* step, const LabelFor& label) override;
    void resetView() override { resetCamera(); }
    QList<TextBox> textBoxes() const override { return texts_; }

    void resetCamera();
    // The camera's direction, as a lesson's eye: θ about Z from X, φ from Z.
    double cameraTheta() const { return theta_; }
    double cameraPhi() const { return phi_; }
    void setCamera(double thetaDeg, double phiDeg);

    QSize sizeHint() const override { return {560, 600}; }
    QSize minimumSizeHint() const override { return {200, 200}; }

    // World point → eye coordinates of the camera; and eye → widget pixels.
    cg::Vec3 toEye(const cg::Vec3& world) const;
    QPointF toPixels(const cg::Vec3& eye) const;
    double nearPlane() const { return 0.05 * radius_; }

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void mouseDoubleClickEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;

private:
    void drawGround(QPainter& p) const;
    void updateCamera();
    void fitToView(const QList<LegendEntry>& entries);
    QList<LegendEntry> legendEntries() const;

    std::vector<Drawing> drawings_;
    std::vector<cg::Vec3> lessonPoints_; // every 3D point of the lesson, for a fit that holds still
    bool held_ = false;                  // a sweep: keep the points of earlier runs too
    Palette palette_;
    LabelFor label_;
    cg::Mat4 camera_ = cg::Mat4::identity(); // eyeFromWorld of the camera, about the centre
    cg::Vec3 centre_{0, 0, 0};
    double radius_ = 5;
    // From the side of the scene away from a lesson's default eye (θ 35°), so that the eye, its
    // line of sight and the object are seen apart.
    // The camera starts off the house's diagonals: from −40° vertices 3 and 5 fell 0.3 apart
    // across the line of sight; from −55° no two of vertices 0–9 come closer than 1.2.
    static constexpr double kTheta = -55, kPhi = 65;
    double theta_ = kTheta, phi_ = kPhi; // degrees
    double zoom_ = 1;  // the user's wheel, over the fit
    double fit_ = 1;   // pixels per unit of d·X/Z that fit the scene beside the legend
    QPointF offset_;   // where the scene's middle goes, from the widget's centre
    double legendWidth_ = 0; // the width the legend may take in columns; 0 for one column
    bool dragging_ = false;
    QPointF last_;
    QList<TextBox> texts_;
};

} // namespace cgstep
