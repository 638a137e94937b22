// The world view: a step's 3D records (the object, the world's axes, the eye, its axes, the
// screen plane) seen by a camera of the user's own that orbits the scene with the mouse. The
// camera is the engine's own viewing transform, so this view is one more use of lesson L06.
#pragma once

#include "core/matrix.hpp"
#include "core/record.hpp"

#include <QHash>
#include <QWidget>

#include <functional>

namespace cgstep {

class SpaceView : public QWidget {
    Q_OBJECT
public:
    using LabelFor = std::function<QString(const QString& name)>;
    explicit SpaceView(QWidget* parent = nullptr);

    void setLessonSteps(const std::vector<cg::Step>& steps);
    void setStep(const cg::Step* step, const LabelFor& label);
    void resetCamera();
    // The camera's direction, as a lesson's eye: θ about Z from X, φ from Z.
    double cameraTheta() const { return theta_; }
    double cameraPhi() const { return phi_; }
    void setCamera(double thetaDeg, double phiDeg);

    QSize sizeHint() const override { return {560, 600}; }
    QSize minimumSizeHint() const override { return {200, 200}; }

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void mouseDoubleClickEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;

private:
    struct Drawing {
        cg::PointsRecord rec;
        QString label;
        QColor colour;
    };
    // World point → eye coordinates of the camera; and eye → widget pixels.
    cg::Vec3 toEye(const cg::Vec3& world) const;
    QPointF toPixels(const cg::Vec3& eye) const;
    void drawGround(QPainter& p) const;
    void drawRecord(QPainter& p, const Drawing& d) const;
    void drawLine(QPainter& p, cg::Vec3 a, cg::Vec3 b) const; // world points, cut at the near plane

    void updateCamera();

    std::vector<Drawing> drawings_;
    QHash<QString, QColor> colours_;
    cg::Mat4 camera_ = cg::Mat4::identity(); // eyeFromWorld of the camera, about the centre
    cg::Vec3 centre_{0, 0, 0};
    double radius_ = 5;
    // From the side of the scene away from a lesson's default eye (θ 35°), so that the eye, its
    // line of sight and the object are seen apart.
    static constexpr double kTheta = -40, kPhi = 65;
    double theta_ = kTheta, phi_ = kPhi; // degrees
    double zoom_ = 1;
    bool dragging_ = false;
    QPointF last_;
};

} // namespace cgstep
