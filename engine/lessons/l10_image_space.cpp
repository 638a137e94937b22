// L10 · Masking and image space (§2.3.3, figs 2.21, 2.22): lines drawn front to back against
// Ymin and Ymax per screen column; fig 2.22's pair whose depths overlap, where no order of whole
// lines is right; then per pixel the nearest face, filled one face at a time with its depth
// buffer, one pixel's candidates, and the z-buffer against the ray-cast reference.
#include "lessons/lessons.hpp"

#include "algorithms/image_space.hpp"
#include "algorithms/masking.hpp"
#include "lessons/face_view.hpp"
#include "models/masking_scenes.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace cg {

namespace {

// Lines as the eye sees them: cut at the near plane, on the screen with Z′ at their ends.
struct SeenLines {
    std::vector<std::size_t> index; // each kept line's place in the scene
    std::vector<Segment3> world;
    std::vector<MaskLine> screen;
    std::vector<std::array<double, 2>> ze; // Ze at each end
};

SeenLines seeLines(const std::vector<Segment3>& lines, const Viewer& eye)
{
    SeenLines s;
    const ViewingTransform v = eye.v();
    std::vector<std::pair<Vec3, Vec3>> kept;
    double farthest = 2 * eye.near();
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (const auto c = clipNear(apply(lines[i][0], v.T), apply(lines[i][1], v.T), eye.near())) {
            s.index.push_back(i);
            s.world.push_back(lines[i]);
            kept.push_back(*c);
            farthest = std::max({farthest, c->first.z, c->second.z});
        }
    const DepthMap m{eye.near(), farthest}; // as seeScene: Z′ from the near plane to the farthest end
    for (const auto& [a, b] : kept) {
        s.screen.push_back({*project(a, eye.d), *project(b, eye.d), m.normalised(a.z), m.normalised(b.z)});
        s.ze.push_back({a.z, b.z});
    }
    return s;
}

std::vector<Vec3> flatten(const std::vector<Segment3>& lines)
{
    std::vector<Vec3> out;
    for (const Segment3& l : lines) out.insert(out.end(), {l[0], l[1]});
    return out;
}

void piecesRecord(Recorder& rec, const std::string& name, const std::vector<Piece>& pieces, Role role)
{
    std::vector<Vec2> pts;
    for (const Piece& p : pieces) pts.insert(pts.end(), {p[0], p[1]});
    if (!pts.empty()) rec.points(name, pts, Shape::Segments, role); // nothing yet: no legend entry
}

// The arrays are drawn under the screen in a box of their own, column under column, at the
// picture's scale: on the picture they would lie under the lines drawn so far, which they are
// made of. The box spans the lines' heights only, from `low` to `high`.
struct ArraysBox {
    double low = 0, high = 0, shift = 0; // a y of the screen is drawn at y − shift
};

ArraysBox arraysBox(const SeenLines& s, double S)
{
    ArraysBox b{1e300, -1e300, 0};
    for (const MaskLine& l : s.screen) b.low = std::min({b.low, l.a.y, l.b.y}), b.high = std::max({b.high, l.a.y, l.b.y});
    if (b.low > b.high) b.low = -S, b.high = S;
    b.low = std::max(b.low, -S) - 0.1 * S;
    b.high = std::min(b.high, S) + 0.1 * S;
    b.shift = b.high + 1.15 * S; // its top 0.15·S under the screen's edge
    return b;
}

// One array as steps: a flat piece over each column drawn in, risers between neighbours.
void arrayRecord(Recorder& rec, const std::string& name, const std::vector<double>& y, const Horizon& h,
                 const Columns& cols, double dy)
{
    std::vector<Vec2> pts;
    for (int c = 0; c < cols.count; ++c) {
        if (!h.drawn(c)) continue;
        const double x0 = cols.xmin + c * cols.width(), x1 = x0 + cols.width(), yc = y[static_cast<std::size_t>(c)] - dy;
        pts.insert(pts.end(), {{x0, yc}, {x1, yc}});
        if (c + 1 < cols.count && h.drawn(c + 1)) pts.insert(pts.end(), {{x1, yc}, {x1, y[static_cast<std::size_t>(c + 1)] - dy}});
    }
    if (!pts.empty()) rec.points(name, pts, Shape::Segments, Role::Result);
}

// What the arrays mask: in each column the span from Ymin to Ymax, as a bar at its centre.
void bandRecord(Recorder& rec, const Horizon& h, const Columns& cols, double dy)
{
    std::vector<Vec2> pts;
    for (int c = 0; c < cols.count; ++c)
        if (h.drawn(c) && h.ymin[static_cast<std::size_t>(c)] < h.ymax[static_cast<std::size_t>(c)])
            pts.insert(pts.end(), {{cols.centre(c), h.ymin[static_cast<std::size_t>(c)] - dy},
                                   {cols.centre(c), h.ymax[static_cast<std::size_t>(c)] - dy}});
    if (!pts.empty()) rec.points("masked_band", pts, Shape::Segments, Role::Reference);
}

// The two arrays and the span between them, in their box under the screen.
void horizonRecords(Recorder& rec, const Horizon& h, const Columns& cols, double S, const ArraysBox& box)
{
    const double dy = box.shift;
    rec.points("arrays_edge", corners({-S, box.low - dy, S, box.high - dy}), Shape::Polygon, Role::Reference);
    bandRecord(rec, h, cols, dy);
    arrayRecord(rec, "ymin", h.ymin, h, cols, dy);
    arrayRecord(rec, "ymax", h.ymax, h, cols, dy);
}

// The masking steps fit the screen and the arrays' square under it, a frame of their own.
void fitArrays(Recorder& rec)
{
    rec.options().frame = "masking";
    rec.options().fit = {"screen_edge", "arrays_edge"};
}

struct Run {
    Recorder& rec;
    Viewer eye;
    Columns cols;
    const LessonProgram& lesson;
    const Params& p;
};

// The screen's edge and, in the world view, the axes.
void frameRecords(Run& r)
{
    recordWorldAxes(r.rec, 3);
    recordScreenEdge(r.rec, r.eye.S);
}

// Fig 2.21: one step per line, in order of nearest depth; the arrays as they were when it came.
void maskLineSteps(Run& r, const SeenLines& s, const std::vector<std::size_t>& order)
{
    Masking m(r.cols);
    const ArraysBox box = arraysBox(s, r.eye.S);
    std::vector<Piece> drawn, hidden;
    r.rec.beginGroup("masking");
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        r.rec.beginStep("mask_line_" + std::to_string(k + 1), "mask_line",
                        {{"line", std::to_string(k + 1)}, {"lines", std::to_string(order.size())}});
        frameRecords(r);
        fitArrays(r.rec);
        horizonRecords(r.rec, m.horizon(), r.cols, r.eye.S, box);
        piecesRecord(r.rec, "drawn", drawn, Role::Result);
        const MaskedLine out = m.draw(s.screen[i], r.rec.tracer());
        // Both parts bold: the hidden one, what the step is about, dashed (the second subject).
        piecesRecord(r.rec, "this_visible", out.visible, Role::Subject);
        piecesRecord(r.rec, "this_hidden", out.hidden, Role::Subject);
        std::vector<Segment3> done, later;
        for (std::size_t j = 0; j < order.size(); ++j)
            if (j != k) (j < k ? done : later).push_back(s.world[order[j]]);
        record3(r.rec, "lines_done", flatten(done), Shape::Segments, Role::Result);
        record3(r.rec, "to_draw", flatten(later), Shape::Segments, Role::Ghost);
        record3(r.rec, "this_line", flatten({s.world[i]}), Shape::Segments, Role::Subject);
        r.rec.scalar("z_near", std::min(s.ze[i][0], s.ze[i][1]), "min(Ze)");
        r.rec.scalar("z_far", std::max(s.ze[i][0], s.ze[i][1]), "max(Ze)");
        drawn.insert(drawn.end(), out.visible.begin(), out.visible.end());
        hidden.insert(hidden.end(), out.hidden.begin(), out.hidden.end());
    }
    r.rec.endGroup();
    r.rec.beginStep("mask_result");
    frameRecords(r);
    fitArrays(r.rec);
    horizonRecords(r.rec, m.horizon(), r.cols, r.eye.S, box);
    piecesRecord(r.rec, "drawn", drawn, Role::Result);
    piecesRecord(r.rec, "hidden_parts", hidden, Role::Discarded);
    record3(r.rec, "lines_3d", flatten(s.world), Shape::Segments, Role::Result);
    r.rec.scalar("columns", r.cols.count, "W");
    r.rec.scalar("entries", 2.0 * r.cols.count, "2 \u00b7 W");
    r.rec.scalar("pc_columns", 640);
    r.rec.scalar("pc_entries", 2 * 640, "2 \u00b7 640");
    r.rec.answer("entries", {2.0 * r.cols.count});
}

// The names A, B on AB's top line, D, E on DE's, in both views.
void endNames(Run& r, const SeenLines& s)
{
    std::vector<Vec3> at3;
    std::vector<Vec2> at2;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < s.index.size(); ++k) {
        if (s.index[k] != 2 && s.index[k] != 5) continue;
        const bool ab = s.index[k] == 2;
        at3.insert(at3.end(), {s.world[k][0], s.world[k][1]});
        at2.insert(at2.end(), {s.screen[k].a, s.screen[k].b});
        names.insert(names.end(), {ab ? "A" : "D", ab ? "B" : "E"});
    }
    record3(r.rec, "end_names", at3, Shape::Labels, Role::Reference, names);
    PointsRecord flat{"end_names", 2, {}, Shape::Labels, Role::Reference};
    for (Vec2 q : at2) flat.points.emplace_back(Vec3{q.x, q.y, 0});
    flat.texts = names;
    r.rec.points(flat);
}

// The lines of one wall (AB: scene lines 0–2, DE: 3–5), on the screen and in the world.
void wallRecords(Run& r, const SeenLines& s, bool ab, const std::string& name, Role role, bool onScreen = true)
{
    std::vector<Segment3> world;
    std::vector<Vec2> screen;
    for (std::size_t k = 0; k < s.index.size(); ++k)
        if ((s.index[k] < 3) == ab) {
            world.push_back(s.world[k]);
            screen.insert(screen.end(), {s.screen[k].a, s.screen[k].b});
        }
    record3(r.rec, name, flatten(world), Shape::Segments, role);
    if (onScreen) r.rec.points(name, screen, Shape::Segments, role);
}

// Fig 2.22: the two walls' depth ranges overlap.
void overlapStep(Run& r, const SeenLines& s)
{
    r.rec.beginStep("overlap_scene");
    frameRecords(r);
    wallRecords(r, s, true, "wall_ab", Role::Result);
    wallRecords(r, s, false, "wall_de", Role::Result);
    endNames(r, s);
    double range[2][2] = {{1e300, -1e300}, {1e300, -1e300}};
    for (std::size_t k = 0; k < s.index.size(); ++k) {
        auto& w = range[s.index[k] < 3 ? 0 : 1];
        w[0] = std::min({w[0], s.ze[k][0], s.ze[k][1]});
        w[1] = std::max({w[1], s.ze[k][0], s.ze[k][1]});
    }
    if (range[0][0] > range[0][1] || range[1][0] > range[1][1]) return; // a wall wholly behind the eye
    r.rec.scalar("ab_near", range[0][0], "min(Ze)");
    r.rec.scalar("ab_far", range[0][1], "max(Ze)");
    r.rec.scalar("de_near", range[1][0], "min(Ze)");
    r.rec.scalar("de_far", range[1][1], "max(Ze)");
    const bool overlap = range[0][0] <= range[1][1] && range[1][0] <= range[0][1];
    r.rec.decision("ranges_overlap",
                   {{"ab_near", range[0][0]}, {"ab_far", range[0][1]}, {"de_near", range[1][0]}, {"de_far", range[1][1]}},
                   overlap ? "overlap" : "apart");
}

// One whole-line order against the per-column answer: what it draws wrong.
void sortedStep(Run& r, const SeenLines& s, SortKey key, const char* id)
{
    const std::vector<std::size_t> order = frontToBackOrder(s.screen, key);
    std::vector<MaskLine> sortedLines;
    for (std::size_t i : order) sortedLines.push_back(s.screen[i]);
    const std::vector<MaskedLine> sorted = maskLines(sortedLines, r.cols), right = maskByColumnDepth(s.screen, r.cols);
    std::vector<Piece> shown, truth, wrong;
    int wrongColumns = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        shown.insert(shown.end(), sorted[k].visible.begin(), sorted[k].visible.end());
        truth.insert(truth.end(), right[i].visible.begin(), right[i].visible.end());
        for (const Piece& w : disagreement(s.screen[i], sorted[k], right[i], r.cols)) wrong.push_back(w);
        for (std::size_t c = 0; c < sorted[k].hiddenSamples.size() && c < right[i].hiddenSamples.size(); ++c)
            wrongColumns += sorted[k].hiddenSamples[c] != right[i].hiddenSamples[c];
    }
    // One kind per key, so that each has its own title and text. On the screen: the right picture
    // thin and grey under the sorted order's, and bold where they differ; the walls in the world.
    r.rec.beginStep(id, id);
    frameRecords(r);
    wallRecords(r, s, true, "wall_ab", Role::Ghost, false);
    wallRecords(r, s, false, "wall_de", Role::Ghost, false);
    endNames(r, s);
    piecesRecord(r.rec, "right_picture", truth, Role::Reference);
    piecesRecord(r.rec, "sorted_picture", shown, Role::Result);
    piecesRecord(r.rec, "wrong_parts", wrong, Role::Subject);
    r.rec.scalar("wrong_columns", wrongColumns);
    r.rec.answer("wrong_columns", {static_cast<double>(wrongColumns)});
    r.rec.decision("order_gives", {{"wrong_columns", static_cast<double>(wrongColumns)}},
                   wrongColumns == 0 ? "right" : "wrong");
}

void maskingSteps(Run& r)
{
    const SeenLines profiles = seeLines(maskingProfiles(), r.eye);
    maskLineSteps(r, profiles, frontToBackOrder(profiles.screen, SortKey::Nearest));
    const SeenLines walls = seeLines(crossingWalls(), r.eye);
    overlapStep(r, walls);
    sortedStep(r, walls, SortKey::Nearest, "sorted_nearest");
    sortedStep(r, walls, SortKey::Farthest, "sorted_farthest");
    sortedStep(r, walls, SortKey::Middle, "sorted_middle");
}

// What the image steps share: the kept faces, the frame, and the grey scale of the buffer.
struct Pixels {
    Recorder& rec;
    SeenScene seen;
    std::vector<Face> faces;          // the kept faces in eye coordinates
    std::vector<std::size_t> polygon; // each one's index in the scene
    FrameSpec spec;
    Rect colourAt, depthAt;           // the colour frame on the screen square, the buffer beside it
    double zlo = 0, zhi = 1;          // the grey scale's ends: the nearest and farthest Z′ of the frame
};

constexpr std::uint32_t kBackground = 0xffffff;

double zPrimeOf(const Pixels& px, double inverse) { return px.seen.depth.normalised(1 / inverse); }

std::vector<std::uint32_t> colours(const Pixels& px, const FaceFrame& f)
{
    std::vector<std::uint32_t> rgb;
    for (int v : f) rgb.push_back(v < 0 ? kBackground : px.faces[static_cast<std::size_t>(v)].rgb);
    return rgb;
}

// Near dark, far light, over the frame's own range of Z′ (L07: all of it crowds near 1); no face white.
std::vector<std::uint32_t> greys(const Pixels& px, const std::vector<double>& inverse)
{
    std::vector<std::uint32_t> rgb;
    const double span = px.zhi - px.zlo > 1e-12 ? px.zhi - px.zlo : 1;
    for (double v : inverse) {
        if (v <= 0) {
            rgb.push_back(kBackground);
            continue;
        }
        const double g = std::clamp((zPrimeOf(px, v) - px.zlo) / span, 0.0, 1.0);
        const auto level = static_cast<std::uint32_t>(std::lround(24 + 200 * g));
        rgb.push_back(level << 16 | level << 8 | level);
    }
    return rgb;
}

void imageRecord(Pixels& px, const std::string& name, std::vector<std::uint32_t> rgb, const Rect& at)
{
    if (px.rec.tracing()) px.rec.image({name, px.spec.width, px.spec.height, std::move(rgb), at, Role::Result});
}

// The options and frames every image step has: the plane, both squares fitted, so steps hold still.
void imageStep(Pixels& px, std::string id, std::string kind = {}, std::vector<std::pair<std::string, std::string>> vars = {},
               bool greyScale = true)
{
    px.rec.beginStep(std::move(id), std::move(kind), std::move(vars));
    StepOptions& o = px.rec.options();
    o.view = ViewKind::Plane;
    o.frame = "image";
    o.fit = {"screen_edge", "depth_edge"};
    recordScreenEdge(px.rec, px.spec.S);
    px.rec.points("depth_edge", corners(px.depthAt), Shape::Polygon, Role::Reference);
    if (!greyScale) return; // the compare step's right square is a second frame, not the buffer
    px.rec.scalar("zprime_near", px.zlo, "min(Z\u2032)");
    px.rec.scalar("zprime_far", px.zhi, "max(Z\u2032)");
}

std::vector<Vec2> outlineEdges(const Pixels& px, std::size_t from, std::size_t to)
{
    std::vector<Vec2> pts;
    for (std::size_t k = from; k < to; ++k) {
        const std::vector<Vec2>& q = px.seen.faces[px.polygon[k]].screen;
        for (std::size_t i = 0; i < q.size(); ++i) pts.insert(pts.end(), {q[i], q[(i + 1) % q.size()]});
    }
    return pts;
}

int pixelsCovered(const Pixels& px, const Face& f)
{
    int n = 0;
    for (int r = 0; r < px.spec.height; ++r)
        for (int c = 0; c < px.spec.width; ++c) n += inverseDepthAt(f, px.spec.pixelCentre(c, r), px.spec.d).has_value();
    return n;
}

// The faces filled one at a time: the frame and the buffer after each, as the z-buffer leaves them.
void fillSteps(Pixels& px)
{
    px.rec.beginGroup("faces");
    for (std::size_t k = 0; k < px.faces.size(); ++k) {
        std::vector<double> inverse;
        const FaceFrame f = zbufferFrame(std::span<const Face>(px.faces).first(k + 1), px.spec, &inverse);
        imageStep(px, "fill_face_" + std::to_string(k + 1), "fill_face",
                  {{"face", std::to_string(px.polygon[k])}, {"order", std::to_string(k + 1)},
                   {"faces", std::to_string(px.faces.size())}});
        imageRecord(px, "colour_frame", colours(px, f), px.colourAt);
        imageRecord(px, "depth_frame", greys(px, inverse), px.depthAt);
        if (k > 0) px.rec.points("faces_before", outlineEdges(px, 0, k), Shape::Segments, Role::Ghost); // none: no entry
        px.rec.points("face_outline", px.seen.faces[px.polygon[k]].screen, Shape::Polygon, Role::Subject);
        px.rec.scalar("pixels_covered", pixelsCovered(px, px.faces[k]));
        px.rec.scalar("pixels_taken", static_cast<double>(std::count(f.begin(), f.end(), static_cast<int>(k))));
    }
    px.rec.endGroup();
}

// The pixel's square on the colour frame and on the buffer beside it.
std::vector<Vec2> pixelSquares(const Pixels& px, Vec2 centre)
{
    const double h = px.spec.S / px.spec.width, dx = px.depthAt.xmin - px.colourAt.xmin;
    std::vector<Vec2> pts;
    for (double shift : {0.0, dx})
        for (Vec2 q : corners({centre.x - h, centre.y - h, centre.x + h, centre.y + h}))
            pts.push_back({q.x + shift, q.y});
    return pts;
}

// One pixel: every face that covers its centre with its Z′, and the nearest, which it shows.
void probeStep(Pixels& px, const FaceFrame& frame, const std::vector<double>& inverse, const Params& p)
{
    const int column = std::min(static_cast<int>(p.at("probe_column")), px.spec.width - 1);
    const int row = std::min(static_cast<int>(p.at("probe_row")), px.spec.height - 1);
    const Vec2 centre = px.spec.pixelCentre(column, row);
    const int shown = frame[static_cast<std::size_t>(row * px.spec.width + column)];
    imageStep(px, "probe");
    px.rec.options().clickable = true;
    imageRecord(px, "colour_frame", colours(px, frame), px.colourAt);
    imageRecord(px, "depth_frame", greys(px, inverse), px.depthAt);
    std::vector<std::size_t> covering;
    for (std::size_t k = 0; k < px.faces.size(); ++k)
        if (const auto inv = inverseDepthAt(px.faces[k], centre, px.spec.d)) {
            covering.push_back(k);
            px.rec.decision("candidate",
                            {{"face", static_cast<std::int64_t>(px.polygon[k])}, {"zprime", zPrimeOf(px, *inv)}},
                            static_cast<int>(k) == shown ? "in_front" : "behind");
        }
    std::vector<Vec2> edges;
    for (std::size_t k : covering) {
        const auto e = outlineEdges(px, k, k + 1);
        edges.insert(edges.end(), e.begin(), e.end());
    }
    px.rec.points("candidate_faces", edges, Shape::Segments, Role::Ghost);
    // A pixel of a 64-pixel frame is a few screen pixels wide: its row and column, from the
    // frames' edges up to it, find it; its name stands above each frame, off the pictures.
    const double dx = px.depthAt.xmin - px.colourAt.xmin, half = px.spec.S / px.spec.width;
    std::vector<Vec2> guides;
    for (double shift : {0.0, dx})
        guides.insert(guides.end(), {{centre.x + shift, px.spec.S}, {centre.x + shift, centre.y + 3 * half},
                                     {-px.spec.S + shift, centre.y}, {centre.x + shift - 3 * half, centre.y}});
    px.rec.points("probe_guides", guides, Shape::Segments, Role::Reference);
    px.rec.points("probe_pixel", pixelSquares(px, centre), Shape::Polygons, Role::Subject, 4);
    PointsRecord mark{"probe_mark", 2, {Vec3{centre.x, 1.1 * px.spec.S, 0}, Vec3{centre.x + dx, 1.1 * px.spec.S, 0}},
                      Shape::Labels, Role::Subject};
    const std::string at = "(" + std::to_string(column) + ", " + std::to_string(row) + ")";
    mark.texts = {at, at};
    if (px.rec.tracing()) px.rec.points(std::move(mark));
    // Faces are numbered from 0, as the scene lists them; no face: −1 in the answer.
    const double face = shown < 0 ? -1.0 : static_cast<double>(px.polygon[static_cast<std::size_t>(shown)]);
    if (shown < 0)
        px.rec.decision("pixel_empty", {{"column", std::int64_t{column}}, {"row", std::int64_t{row}}}, "background");
    else
        px.rec.decision("pixel_shows",
                        {{"column", std::int64_t{column}}, {"row", std::int64_t{row}}, {"face", static_cast<std::int64_t>(face)}},
                        "face_shown");
    px.rec.scalar("probe_x", centre.x, "\u2212S + (c + \u00bd) \u00b7 2S / W");
    px.rec.scalar("probe_y", centre.y, "S \u2212 (r + \u00bd) \u00b7 2S / W");
    px.rec.scalar("candidates", static_cast<double>(covering.size()));
    px.rec.scalar("winner_face", face);
    px.rec.answer("winner_face", {face});
}

// The z-buffer's frame against the ray-cast reference, pixel by pixel.
void compareStep(Pixels& px, const FaceFrame& zbuffer)
{
    const FaceFrame reference = raycastFrame(px.faces, px.spec);
    std::vector<Vec2> marks;
    const double dx = px.depthAt.xmin - px.colourAt.xmin;
    int differing = 0;
    for (int r = 0; r < px.spec.height; ++r)
        for (int c = 0; c < px.spec.width; ++c) {
            const auto k = static_cast<std::size_t>(r * px.spec.width + c);
            if (zbuffer[k] == reference[k]) continue;
            ++differing;
            const Vec2 q = px.spec.pixelCentre(c, r);
            marks.insert(marks.end(), {q, {q.x + dx, q.y}});
        }
    imageStep(px, "compare", {}, {}, false);
    imageRecord(px, "zbuffer_frame", colours(px, zbuffer), px.colourAt);
    imageRecord(px, "raycast_frame", colours(px, reference), px.depthAt);
    if (!marks.empty()) px.rec.points("differing_pixels", marks, Shape::Markers, Role::Subject); // none: no entry
    px.rec.scalar("pixel_count", static_cast<double>(zbuffer.size()), "W \u00b7 W");
    px.rec.scalar("differing", differing);
    px.rec.answer("differing", {static_cast<double>(differing)});
    px.rec.decision("frames_agree", {{"differing", static_cast<double>(differing)}}, differing == 0 ? "same" : "differ");
}

Pixels pixelsOf(Recorder& rec, const Viewer& eye, const PolygonScene& scene, const Params& p)
{
    const int size = static_cast<int>(p.at("size"));
    Pixels px{rec, seeScene(scene, eye), {}, {}, {size, size, eye.S, eye.d}, {-eye.S, -eye.S, eye.S, eye.S},
              {1.25 * eye.S, -eye.S, 3.25 * eye.S, eye.S}};
    px.faces = eyeFaces(px.seen, &px.polygon);
    return px;
}

void imageSpaceSteps(Recorder& rec, const Viewer& eye, const PolygonScene& scene, const Params& p)
{
    Pixels px = pixelsOf(rec, eye, scene, p);
    std::vector<double> inverse;
    const FaceFrame frame = zbufferFrame(px.faces, px.spec, &inverse);
    bool any = false;
    for (double v : inverse)
        if (v > 0) {
            const double z = zPrimeOf(px, v);
            px.zlo = any ? std::min(px.zlo, z) : z;
            px.zhi = any ? std::max(px.zhi, z) : z;
            any = true;
        }
    fillSteps(px);
    probeStep(px, frame, inverse, p);
    compareStep(px, frame);
}

} // namespace

namespace {

class ImageSpaceLesson final : public FaceLessonProgram {
public:
    std::string_view id() const override { return "L10"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = viewParams(12, 1.5,
                                                               {
                                                                   {"model", ParamKind::Choice, 0, 3, 0, 1, {"squares", "two_boxes", "piercing", "box"}},
                                                                   {"columns", ParamKind::Integer, 4, 640, 64, 1},
                                                                   {"size", ParamKind::Integer, 8, 128, 64, 8},
                                                                   {"probe_column", ParamKind::Integer, 0, 127, 32, 1},
                                                                   {"probe_row", ParamKind::Integer, 0, 127, 32, 1},
                                                               });
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"mask_line",      "mask_result", "overlap_scene", "sorted_nearest", "sorted_farthest",
                "sorted_middle", "fill_face",   "probe",         "compare"};
    }


    // A click on either frame of the probe step picks the pixel under it.
    std::optional<Params> click(const Params& p, const Step& step, Vec2 at) const override
    {
        if (step.kind != "probe") return std::nullopt;
        const double S = p.at("S");
        const int size = static_cast<int>(p.at("size"));
        const double x = at.x > 1.125 * S ? at.x - 2.25 * S : at.x; // the buffer sits 2.25·S to the right
        const auto pixel = FrameSpec{size, size, S, 1}.pixelAt({x, at.y});
        if (!pixel) return std::nullopt;
        Params next = p;
        next["probe_column"] = (*pixel)[0];
        next["probe_row"] = (*pixel)[1];
        return next;
    }

    void run(const Params& p, const Scene& scene, Recorder& rec) const override
    {
        rec.setStepDefaults(spaceStep());
        const Viewer eye = viewerOf(p);
        Run r{rec, eye, {-eye.S, eye.S, static_cast<int>(p.at("columns"))}, *this, p};
        maskingSteps(r);
        imageSpaceSteps(rec, eye, sceneToShow(scene, *this, p), p);
    }
};

} // namespace

const LessonProgram& imageSpaceLesson()
{
    static const ImageSpaceLesson lesson;
    return lesson;
}

} // namespace cg
