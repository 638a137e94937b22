#include "algorithms/image_space.hpp"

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

// 1/Ze on the face's plane as an affine function of the screen point: for P = t·(x, y, d) on
// n·P = c, Ze = t·d, so 1/Ze = (nx·x + ny·y + nz·d) / (c·d).
struct InverseDepth {
    double a = 0, b = 0, k = 0;
    double at(Vec2 s) const { return a * s.x + b * s.y + k; }
};

InverseDepth inverseDepthOf(const Face& f, double d)
{
    const Vec3 n = newellNormal(f.vertices);
    const double c = dot(n, f.vertices[0]);
    return {n.x / (c * d), n.y / (c * d), n.z / c};
}

// The face's outline on the screen, counter-clockwise whichever side it shows.
std::vector<Vec2> projected(const Face& f, double d)
{
    std::vector<Vec2> p;
    for (const Vec3& v : f.vertices) p.push_back({d * v.x / v.z, d * v.y / v.z});
    double area = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        area += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    if (area < 0) std::reverse(p.begin(), p.end());
    return p;
}

// A face whose plane passes through the eye: it projects onto a line.
bool seenEdgeOn(const Face& f)
{
    const Vec3 n = newellNormal(f.vertices);
    return std::abs(dot(n, f.vertices[0])) <= 1e-12 * length(n) * length(f.vertices[0]);
}

bool insideOutline(const std::vector<Vec2>& p, Vec2 s)
{
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % p.size()];
        if ((b.x - a.x) * (s.y - a.y) - (b.y - a.y) * (s.x - a.x) < 0) return false;
    }
    return true;
}

// The pixels first … last (of `count`) whose centres can lie between a and b, both in pixel
// units; first > last when none. Clamped before the cast: a face that projects far past the
// frame spans more pixels than an int holds.
std::array<int, 2> pixelRange(double a, double b, int count)
{
    const double first = std::max(0.0, std::floor(a)), last = std::min(count - 1.0, std::ceil(b));
    if (!(first <= last)) return {1, 0};
    return {static_cast<int>(first), static_cast<int>(last)};
}

} // namespace

std::optional<double> inverseDepthAt(const Face& face, Vec2 screen, double d)
{
    if (seenEdgeOn(face) || !insideOutline(projected(face, d), screen)) return std::nullopt;
    return inverseDepthOf(face, d).at(screen);
}

FaceFrame zbufferFrame(std::span<const Face> faces, const FrameSpec& f, std::vector<double>* inverseDepth)
{
    FaceFrame frame(static_cast<std::size_t>(f.width) * f.height, -1);
    std::vector<double> nearest(frame.size(), 0); // 1/Ze; 0 is infinitely far
    const double step = 2 * f.S / f.width;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const std::vector<Vec2> outline = projected(faces[i], f.d);
        if (seenEdgeOn(faces[i])) continue; // a line on the screen: it covers no pixel's centre
        const InverseDepth w = inverseDepthOf(faces[i], f.d);
        // Only the pixels of the outline's box.
        double x0 = outline[0].x, x1 = x0, y0 = outline[0].y, y1 = y0;
        for (const Vec2& p : outline)
            x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
        const auto [c0, c1] = pixelRange((x0 + f.S) / step, (x1 + f.S) / step, f.width);
        const auto [r0, r1] = pixelRange(f.height / 2.0 - y1 / step, f.height / 2.0 - y0 / step, f.height);
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) {
                const Vec2 s = f.pixelCentre(c, r);
                if (!insideOutline(outline, s)) continue;
                const std::size_t k = static_cast<std::size_t>(r) * f.width + c;
                const double inv = w.at(s);
                if (inv > nearest[k]) nearest[k] = inv, frame[k] = static_cast<int>(i);
            }
    }
    if (inverseDepth) *inverseDepth = std::move(nearest);
    return frame;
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
