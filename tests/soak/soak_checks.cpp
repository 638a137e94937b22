// The checks after every action: the window shows the lesson, language and layout the walk
// asked for, the step bar and parameter panel agree with the session, every number is finite,
// the step's views are the ones shown and its text is filled in.
#include "finite.hpp"
#include "soak_fixture.hpp"

#include "panels/matrix_panel.hpp"
#include "panels/param_panel.hpp"
#include "panels/step_bar.hpp"
#include "panels/text_panel.hpp"
#include "views/chart_view.hpp"
#include "views/plane_view.hpp"
#include "views/space_view.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QRegularExpression>
#include <QSlider>

#include <cmath>

namespace cgstep {

namespace {

using Problems = std::vector<std::string>;

// A point with no value: documented only for L06's screen picture (a vertex at or behind the eye).
void checkMissingPoints(const std::string& step, const cg::PointsRecord& p, bool screenMayLackPoints, Problems& out)
{
    for (std::size_t i = 0; i < p.points.size(); ++i)
        if (!p.points[i] && !(screenMayLackPoints && p.name == "screen"))
            out.push_back(step + ": points " + p.name + " [" + std::to_string(i) + "] has no value");
}

// Every number of a step that is not finite, by record; a vertex of L06's screen picture at or
// behind the eye has no value (documented), any other missing point is reported too.
Problems nonFinite(const cg::Step& step, bool screenMayLackPoints)
{
    Problems out;
    for (const cg::Record& r : step.records) {
        if (const std::string where = cg::test::notFinite(r); !where.empty())
            out.push_back(step.id + ": " + where + " is not finite");
        if (const auto* p = std::get_if<cg::PointsRecord>(&r))
            checkMissingPoints(step.id, *p, screenMayLackPoints, out);
    }
    return out;
}

bool finiteAndNotEmpty(const QRectF& r)
{
    return std::isfinite(r.left()) && std::isfinite(r.top()) && std::isfinite(r.width()) && std::isfinite(r.height()) &&
           r.width() > 0 && r.height() > 0;
}

} // namespace

std::vector<std::string> Soak::problems()
{
    std::vector<std::string> out;
    std::swap(out, pending);
    const Lesson* lesson = window->session()->lesson();
    if (!lesson || lesson->id != opened) {
        out.push_back("the lesson shown is " + (lesson ? str(lesson->id) : std::string("none")) + ", not " +
                      str(opened));
        return out;
    }
    checkWindow(*lesson, out);
    if (!checkStepBar(out)) return out;
    const cg::Step& step = *window->session()->step();
    for (std::string& p : nonFinite(step, lesson->id == QLatin1String("L06"))) out.push_back(std::move(p));
    checkParams(*lesson, out);
    checkViews(step, out);
    checkText(out);
    return out;
}

// The lesson list, the title, the language and the layout.
void Soak::checkWindow(const Lesson& lesson, std::vector<std::string>& out)
{
    const auto& lessons = builtInCatalog().lessons;
    if (window->lessonList()->currentRow() != static_cast<int>(&lesson - lessons.data()))
        out.push_back("the lesson list marks row " + std::to_string(window->lessonList()->currentRow()));
    if (!window->windowTitle().contains(lesson.id)) out.push_back("the window title is " + str(window->windowTitle()));
    if (Language::instance().current() != language)
        out.push_back("the language is " + str(Language::instance().current()));
    if (window->presentation() != presentation) out.push_back("the presentation layout is not as asked");
}

// The session's step and the step bar's; false when there is no step to check further.
bool Soak::checkStepBar(std::vector<std::string>& out)
{
    LessonSession* s = window->session();
    const int i = s->stepIndex(), n = s->stepCount();
    if (n <= 0 || i < 0 || i >= n || !s->step()) {
        out.push_back("step " + std::to_string(i) + " of " + std::to_string(n));
        return false;
    }
    const QString position = QCoreApplication::translate("cgstep::StepBar", "Step %1 of %2").arg(i + 1).arg(n);
    if (window->stepBar()->positionText() != position)
        out.push_back("the step bar shows \"" + str(window->stepBar()->positionText()) + "\", not \"" + str(position) +
                      "\"");
    const auto* slider = window->stepBar()->findChild<QSlider*>();
    if (slider->value() != i + 1 || slider->maximum() != n)
        out.push_back("the step slider is at " + std::to_string(slider->value()) + " of " +
                      std::to_string(slider->maximum()));
    return true;
}

// The session's parameters in their ranges, and the parameter panel showing them.
void Soak::checkParams(const Lesson& lesson, std::vector<std::string>& out)
{
    LessonSession* s = window->session();
    for (const cg::ParamSpec& spec : lesson.program->params()) {
        const double v = s->param(QString::fromStdString(spec.name));
        if (!(v >= spec.min && v <= spec.max))
            out.push_back("parameter " + spec.name + " = " + num(v) + " is out of range");
    }
    for (QDoubleSpinBox* spin : window->paramPanel()->findChildren<QDoubleSpinBox*>()) {
        const double v = s->param(spin->objectName().mid(6));
        if (std::abs(spin->value() - v) > 0.51 * std::pow(10.0, -spin->decimals()))
            out.push_back(str(spin->objectName()) + " shows " + num(spin->value()) + ", the session has " + num(v));
    }
    for (QComboBox* combo : window->paramPanel()->findChildren<QComboBox*>())
        if (combo->objectName().startsWith(QLatin1String("param_")) &&
            combo->currentIndex() != static_cast<int>(s->param(combo->objectName().mid(6))))
            out.push_back(str(combo->objectName()) + " shows choice " + std::to_string(combo->currentIndex()));
}

// The canvas and the world view look at somewhere, from somewhere, and are the views the step
// asks for, and no other.
void Soak::checkViews(const cg::Step& step, std::vector<std::string>& out)
{
    const QRectF seen = window->planeView()->visibleWorld();
    if (window->planeView()->isVisible() && !finiteAndNotEmpty(seen))
        out.push_back("the canvas shows the world's rectangle " + num(seen.left()) + ", " + num(seen.top()) + ", " +
                      num(seen.width()) + " × " + num(seen.height()));
    const double theta = window->spaceView()->cameraTheta(), phi = window->spaceView()->cameraPhi();
    if (!std::isfinite(theta) || !(phi >= 0 && phi <= 180))
        out.push_back("the world view's camera is at θ " + num(theta) + ", φ " + num(phi));
    for (const cg::Handle& h : window->session()->handles())
        if (!std::isfinite(h.at.x) || !std::isfinite(h.at.y)) out.push_back("handle " + h.id + " is not finite");

    const cg::ViewKind view = step.options.view;
    if (window->chartView()->isVisible() != (view == cg::ViewKind::Chart))
        out.push_back("the chart's visibility is wrong");
    if (window->spaceView()->isVisible() != (view == cg::ViewKind::Space))
        out.push_back("the world view's visibility is wrong");
    if (window->planeView()->isVisible() != (view != cg::ViewKind::Chart))
        out.push_back("the canvas's visibility is wrong");
}

// What is shown: the step's text with its placeholders filled, and numbers that are numbers.
void Soak::checkText(std::vector<std::string>& out)
{
    static const QRegularExpression placeholder(QStringLiteral("\\{[a-z_]+\\}"));
    static const QRegularExpression notANumber(QStringLiteral("\\b(nan|inf)\\b|\u221e"),
                                               QRegularExpression::CaseInsensitiveOption);
    const QString md = window->textPanel()->markdownShown();
    if (md.trimmed().isEmpty()) out.push_back("the step has no text");
    if (md.contains(placeholder)) out.push_back("the text has an unfilled placeholder");
    if (md.contains(notANumber)) out.push_back("the text shows a number that is not finite");
    for (const MatrixView* m : window->matrixPanel()->matrixViews())
        if (m->shownNumbers().join(u' ').contains(notANumber))
            out.push_back("matrix " + m->matrix().name + " shows a number that is not finite");
}

} // namespace cgstep
