// What an algorithm reports while it runs: its matrices, points, scalars and decisions,
// grouped into the steps a student walks through. Names, tests and outcomes are stable ids;
// the app turns them into words from the lesson files.
#pragma once

#include "core/matrix.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace cg {

// A matrix with its name, its numbers and its symbolic form. A product names its factors.
struct MatrixRecord {
    std::string name;
    int rows = 0, cols = 0;
    std::vector<double> values;        // row by row
    std::vector<std::string> symbolic; // row by row; empty when there is no closed form
    std::vector<std::string> factors;  // for a product: the names multiplied, in order
    bool isProduct() const { return !factors.empty(); }
    double at(int r, int c) const { return values[static_cast<std::size_t>(r * cols + c)]; }
};

// How a set of points is meant to be seen.
enum class Shape {
    Polygon,  // closed outline, first vertex marked
    Polygons, // several closed outlines of `group` vertices each
    Polyline, // open path
    Markers,  // separate points, labelled with their coordinates or with `texts`
    Arrows,   // pairs of points: from, to
    Segments, // pairs of points: separate lines
    Labels,   // `texts` written at the points
};

// The part a drawing plays on its step; the views give each role one look in every lesson.
enum class Role {
    Subject,   // what the step is about: the fixed point, the cut, the window tested (boldest)
    Result,    // what the step produces: the moved figure, the visible part
    Reference, // what it starts from or measures by: the original, the axes, the window (grey)
    Ghost,     // a previous stage, or an alternative to compare with (light, dashed)
    Discarded, // what is thrown away: the parts cut off, a rejected segment (faint)
};

// 2D or 3D points; a point with no value (nullopt) keeps its place in the list.
struct PointsRecord {
    std::string name;
    int dim = 2;
    std::vector<std::optional<Vec3>> points;
    Shape shape = Shape::Polygon;
    Role role = Role::Result;
    int group = 0;                       // vertices per outline for Shape::Polygons
    std::vector<std::string> texts = {}; // one per point, for Markers and Labels
    bool table = false;                  // also listed as a table of coordinates beside the matrices
};

// One named number with the formula it came from ("α = atan(μ / (1 − μ))").
struct ScalarRecord {
    std::string name;
    double value = 0;
    std::string formula;
    std::string unit = {}; // "°" for an angle in degrees; shown after the number
};

using Value = std::variant<double, std::int64_t, bool, std::string>;
using Inputs = std::vector<std::pair<std::string, Value>>;

// A test applied to inputs, and what it concluded.
struct DecisionRecord {
    std::string test;
    Inputs inputs;
    std::string outcome;
    std::string link = {}; // in a summary (L09's decision table): the id of the step it was made on
};

// A segment with the part of it that is visible (none when it is rejected). A clipped segment
// has one visible part, a..b; an edge partly hidden by faces (L09) may have several, `pieces`.
struct SegmentRecord {
    std::string name;
    Inputs inputs;
    bool visible = false;
    Vec2 a, b;                                // the visible part, when visible and pieces is empty
    std::vector<std::array<Vec2, 2>> pieces = {}; // every visible part, when there may be more than one
    // The visible parts, whichever way they were given.
    std::vector<std::array<Vec2, 2>> parts() const
    {
        if (!pieces.empty() || !visible) return pieces;
        return {{a, b}};
    }
};

// A picture of pixels (the image space of L10, a depth buffer as grey), drawn over `at`, the
// rectangle of the plane it covers; row 0 is the top row.
struct ImageRecord {
    std::string name;
    int width = 0, height = 0;
    std::vector<std::uint32_t> rgb; // 0xRRGGBB, row by row from the top
    Rect at;
    Role role = Role::Result;
};

using Record = std::variant<MatrixRecord, PointsRecord, ScalarRecord, DecisionRecord, SegmentRecord, ImageRecord>;

// Which views a step is drawn in.
enum class ViewKind {
    Plane, // the 2D canvas
    Space, // the 3D world view with the screen view (the canvas, in screen units) beside or below it
    Chart, // a chart of curves
};

// How the canvas shows a step and what the user may do on it.
struct StepOptions {
    ViewKind view = ViewKind::Plane;
    // Steps of one named frame share the canvas's region, so that a comparison across them holds
    // still (the world, the device); a step with none is fitted alone.
    std::string frame;
    std::string xAxis, yAxis;     // a chart's axis titles, as label ids
    bool xLog = false, yLog = false; // a chart's axis in equal ratios (1, 10, 100 equally spaced); its values > 0
    std::vector<std::string> fit; // the records the canvas fits (the screen's edge); none: all
    bool yDown = false;       // screen coordinates: origin top left, y downwards (§2.1.4.3)
    bool dragHandles = false; // the scene's points can be dragged
    bool rubberBand = false;  // a rectangle dragged on the canvas is handed to the program
    bool clickable = false;   // a click on the canvas is handed to the program (L10's probe pixel)
};

// One step of a walk-through: `kind` selects the lesson text, `id` is unique in the run and
// `vars` fill the text's {placeholders} (a segment number, an edge name). Steps of one `group`
// belong together (the steps of one segment): after a rerun that drops a step, the walk stays
// in its group.
struct Step {
    std::string id;
    std::string kind;
    std::string group;
    std::vector<std::pair<std::string, std::string>> vars;
    std::vector<Record> records;
    StepOptions options;
};

// A lesson's answer: the numbers its run arrives at (a composite matrix, the clipped
// segments), kept by a silent run too, so that a test can check both runs agree.
struct Answer {
    std::string name; // the record that shows it in a traced run
    std::vector<double> values;
    friend bool operator==(const Answer&, const Answer&) = default;
};

// Collects what an algorithm reports. Algorithms take a `Recorder*` that may be null: with no
// recorder they do no reporting work at all, so the stepped walk and the benchmark are the same
// code. A lesson program always gets a Recorder; a silent one keeps only the answers and hands
// its algorithms null (tracer()).
class Recorder {
public:
    Recorder() = default;
    static Recorder silent()
    {
        Recorder r;
        r.tracing_ = false;
        return r;
    }
    bool tracing() const { return tracing_; }
    // What to hand an algorithm: this recorder, or null in a silent run.
    Recorder* tracer() { return tracing_ ? this : nullptr; }

    // Starts a new step; later records belong to it. kind defaults to id.
    void beginStep(std::string id, std::string kind = {}, std::vector<std::pair<std::string, std::string>> vars = {});
    // Steps begun until endGroup belong to `group`.
    void beginGroup(std::string group) { group_ = std::move(group); }
    void endGroup() { group_.clear(); }

    template <int N>
    void matrix(std::string name, const Mat<N>& m, Symbolic symbolic = {})
    {
        if (tracing_) add(MatrixRecord{std::move(name), N, N, {m.m.begin(), m.m.end()}, std::move(symbolic), {}});
    }
    // A product of named factors, with its closed form where the lesson gives one.
    template <int N>
    void product(std::string name, const Mat<N>& m, std::vector<std::string> factors, Symbolic symbolic = {})
    {
        if (tracing_) add(MatrixRecord{std::move(name), N, N, {m.m.begin(), m.m.end()}, std::move(symbolic), std::move(factors)});
    }
    // A matrix of any shape (a table of coefficients, one row per plane).
    void matrix(MatrixRecord m)
    {
        if (tracing_) add(std::move(m));
    }
    void points(std::string name, std::span<const Vec2> pts, Shape shape, Role role, int group = 0);
    void points(PointsRecord rec) { add(std::move(rec)); }
    void scalar(std::string name, double value, std::string formula = {}, std::string unit = {});
    void decision(std::string test, Inputs inputs, std::string outcome);
    void decision(DecisionRecord d) { add(std::move(d)); }
    // Records drawn under every step from `first` on: what a lesson shows around the steps an
    // algorithm began (the rest of the scene under a pair of faces).
    void underlay(std::size_t first, const std::vector<Record>& records);
    void segment(SegmentRecord rec) { add(std::move(rec)); }
    void image(ImageRecord rec) { add(std::move(rec)); }
    // Kept by traced and silent runs alike.
    void answer(std::string name, std::vector<double> values)
    {
        answers_.push_back({std::move(name), std::move(values)});
    }
    // Room for n more answers: a run that gives one per item of a large scene.
    void expectAnswers(std::size_t n) { answers_.reserve(answers_.size() + n); }
    template <int N>
    void answer(std::string name, const Mat<N>& m)
    {
        answer(std::move(name), std::vector<double>(m.m.begin(), m.m.end()));
    }
    // The options of the step begun last, and those every later step starts with.
    StepOptions& options();
    void setStepDefaults(StepOptions o) { defaults_ = o; }

    const std::vector<Step>& steps() const { return steps_; }
    std::vector<Step> takeSteps() { return std::move(steps_); }
    const std::vector<Answer>& answers() const { return answers_; }

private:
    void add(Record r);
    std::vector<Step> steps_;
    std::vector<Answer> answers_;
    StepOptions defaults_;
    std::string group_;
    bool tracing_ = true;
    StepOptions scratch_; // options() of a silent run
};

} // namespace cg
