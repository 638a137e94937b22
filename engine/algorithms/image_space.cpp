#include "algorithms/image_space.hpp"

#include "algorithms/outline_spans.hpp"
#include "algorithms/raycast.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

Vec2 FrameSpec::pixelCentre(int column, int row) const
{
    const double step = 2 * S / width;
    return {-S + (column + 0.5) * step, (height / 2.0 - (row + 0.5)) * step};
}

std::optional<std::array<int, 2>> FrameSpec::pixelAt(Vec2 s) const
{
    const double step = 2 * S / width;
    const double column = std::floor((s.x + S) / step), row = std::floor((height / 2.0 * step - s.y) / step);
    if (column < 0 || column >= width || row < 0 || row >= height) return std::nullopt;
    return std::array<int, 2>{static_cast<int>(column), static_cast<int>(row)};
}

namespace {

// 1/Ze on the face's plane n·P = c as an affine function of the screen point: for P = t·(x, y, d),
// Ze = t·d, so 1/Ze = (nx·x + ny·y + nz·d) / (c·d).
struct InverseDepth {
    double a = 0, b = 0, k = 0;
    double at(Vec2 s) const { return a * s.x + b * s.y + k; }
};

InverseDepth inverseDepthOf(Vec3 n, double c, double d) { return {n.x / (c * d), n.y / (c * d), n.z / c}; }

// A face whose plane passes through the eye: it projects onto a line, covering no centre. Most
// faces are far from it: the sums of magnitudes, never less than the lengths, settle them without
// the lengths' square roots, with a factor 2 to spare for rounding; within 1e±100, where no step
// of either test leaves the normal numbers. The others take the test itself.
bool seenEdgeOn(Vec3 n, double c, const Face& f)
{
    const Vec3 v = f.vertices[0];
    const double sn = std::abs(n.x) + std::abs(n.y) + std::abs(n.z), sv = std::abs(v.x) + std::abs(v.y) + std::abs(v.z);
    const auto moderate = [](double s) { return s > 1e-100 && s < 1e100; };
    if (moderate(sn) && moderate(sv) && std::abs(c) > 2e-12 * sn * sv) return false;
    return std::abs(c) <= 1e-12 * length(n) * length(v);
}

// The face's outline on the screen, counter-clockwise whichever side it shows, into `p` (reused
// from face to face, so that filling a frame allocates nothing per face).
void project(const Face& f, double d, std::vector<Vec2>& p)
{
    p.clear();
    for (const Vec3& v : f.vertices) p.push_back({d * v.x / v.z, d * v.y / v.z});
    double area = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 q = i + 1 < p.size() ? p[i + 1] : p[0];
        area += p[i].x * q.y - q.x * p[i].y;
    }
    if (area < 0) std::reverse(p.begin(), p.end());
}

// The pixels first … last (of `count`) whose centres can lie between a and b, both in pixel
// units; first > last when none. Clamped before the cast: a face that projects far past the
// frame spans more pixels than an int holds.
ColumnRun pixelRange(double a, double b, int count)
{
    const double first = std::max(0.0, std::floor(a)), last = std::min(count - 1.0, std::ceil(b));
    if (!(first <= last)) return {};
    return {static_cast<int>(first), static_cast<int>(last)};
}

// The frame being filled: the faces shown, the buffer of 1/Ze (0 is infinitely far) and the
// centres' coordinates, as pixelCentre gives them, worked out once.
struct Buffers {
    const FrameSpec& f;
    FaceFrame frame;
    std::vector<double> nearest, x, y;
    std::vector<Vec2> outline;
    OutlineRuns runs;
    explicit Buffers(const FrameSpec& spec)
        : f(spec), frame(static_cast<std::size_t>(spec.width) * spec.height, -1), nearest(frame.size(), 0),
          x(centresX(spec)), y(spec.height), runs(x, 2 * spec.S / spec.width)
    {
        for (int r = 0; r < f.height; ++r) y[r] = f.pixelCentre(0, r).y;
    }
    static std::vector<double> centresX(const FrameSpec& f)
    {
        std::vector<double> x(f.width);
        for (int c = 0; c < f.width; ++c) x[c] = f.pixelCentre(c, 0).x;
        return x;
    }
};

// One row's run of a face: each centre takes it where its 1/Ze is larger than the buffer's.
void fillRun(Buffers& z, int face, const InverseDepth& w, int row, ColumnRun run)
{
    const std::size_t at = static_cast<std::size_t>(row) * z.f.width;
    int* shown = z.frame.data() + at;
    double* nearest = z.nearest.data() + at;
    const double by = w.b * z.y[row];
    for (int c = run.first; c <= run.last; ++c) {
        const double inv = w.a * z.x[c] + by + w.k; // as w.at(pixel centre), to the bit
        if (inv > nearest[c]) nearest[c] = inv, shown[c] = face;
    }
}

// One face: the rows of its outline's box, each cut to the centres inside the outline.
void fillFace(Buffers& z, const Face& face, int index)
{
    const Vec3 n = newellNormal(face.vertices);
    const double c = dot(n, face.vertices[0]);
    if (seenEdgeOn(n, c, face)) return;
    project(face, z.f.d, z.outline);
    const InverseDepth w = inverseDepthOf(n, c, z.f.d);
    double x0 = z.outline[0].x, x1 = x0, y0 = z.outline[0].y, y1 = y0;
    for (const Vec2& p : z.outline)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    const double step = 2 * z.f.S / z.f.width;
    const ColumnRun columns = pixelRange((x0 + z.f.S) / step, (x1 + z.f.S) / step, z.f.width);
    const ColumnRun rows = pixelRange(z.f.height / 2.0 - y1 / step, z.f.height / 2.0 - y0 / step, z.f.height);
    if (columns.first > columns.last) return; // the box misses the frame
    const auto runs = z.runs.rows(z.outline, std::span(z.y).subspan(rows.first, rows.last - rows.first + 1), columns);
    for (int r = rows.first; r <= rows.last; ++r) fillRun(z, index, w, r, runs[r - rows.first]);
}

} // namespace

std::optional<double> inverseDepthAt(const Face& face, Vec2 screen, double d)
{
    const Vec3 n = newellNormal(face.vertices);
    const double c = dot(n, face.vertices[0]);
    std::vector<Vec2> outline;
    project(face, d, outline);
    if (seenEdgeOn(n, c, face) || !insideOutline(outline, screen)) return std::nullopt;
    return inverseDepthOf(n, c, d).at(screen);
}

FaceFrame zbufferFrame(std::span<const Face> faces, const FrameSpec& f, std::vector<double>* inverseDepth)
{
    Buffers z(f);
    for (std::size_t i = 0; i < faces.size(); ++i) fillFace(z, faces[i], static_cast<int>(i));
    if (inverseDepth) *inverseDepth = std::move(z.nearest);
    return std::move(z.frame);
}

FaceFrame raycastFrame(std::span<const Face> faces, const FrameSpec& f)
{
    FaceFrame frame(static_cast<std::size_t>(f.width) * f.height, -1);
    for (int r = 0; r < f.height; ++r)
        for (int c = 0; c < f.width; ++c)
            if (const auto h = nearestAlongRay(faces, f.pixelCentre(c, r), f.d))
                frame[static_cast<std::size_t>(r) * f.width + c] = static_cast<int>(h->face);
    return frame;
}

} // namespace cg
