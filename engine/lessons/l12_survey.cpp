#include "lessons/l12_parts.hpp"

#include "core/angles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace cg::l12 {

namespace {

// The pictures of steps 8 and 9 in cells, y down: TonePtr and the frame memory at (0, 0)–(256, 256),
// the card's monitor 4:3, side by side with a gap.
constexpr double kSide = toneSide, kMonitorWidth = toneSide * 4.0 / 3.0, kMonitorGap = 40;

// show_frame's four monitors, two by two (y down): printed, corrected; direct, the difference.
Rect monitorAt(std::size_t k)
{
    const double x0 = static_cast<double>(k % 2) * (kMonitorWidth + kMonitorGap);
    const double y0 = static_cast<double>(k / 2) * (kSide + 2 * kMonitorGap);
    return {x0, y0, x0 + kMonitorWidth, y0 + kSide};
}

StepOptions pictureStep(bool clickable)
{
    StepOptions o;
    o.view = ViewKind::Plane;
    o.yDown = true;
    o.clickable = clickable;
    return o;
}

std::vector<std::uint32_t> greys(const std::vector<std::uint8_t>& levels)
{
    std::vector<std::uint32_t> out;
    out.reserve(levels.size());
    for (const std::uint8_t g : levels) out.push_back(std::uint32_t{g} * 0x010101u);
    return out;
}

void picture(Recorder& rec, const std::string& name, std::vector<std::uint32_t> rgb, const Rect& at, Role role)
{
    rec.image({name, toneSide, toneSide, std::move(rgb), at, role});
}

// A closed outline drawn as a line, so that it tints nothing inside it.
std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1)
{
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
}

// The edge of each picture, which the step fits (an image alone is not fitted).
void pictureEdges(Recorder& rec, const std::vector<Rect>& at)
{
    std::vector<Vec2> pts;
    for (const Rect& r : at) {
        const auto e = rectangle(r.xmin, r.ymin, r.xmax, r.ymax);
        pts.insert(pts.end(), e.begin(), e.begin() + 4);
    }
    rec.points("picture_edge", pts, Shape::Polygons, Role::Reference, 4);
    rec.options().fit = {"picture_edge"};
}

// Facet `index`'s outline on TonePtr, moved and stretched onto a picture placed at `at`.
void facetOutline(Recorder& rec, const std::string& name, const ToneMap& m, int index, const Rect& at, Role role)
{
    const std::vector<Vec2>& o = m.outlines[static_cast<std::size_t>(index - 1)];
    if (o.size() < 3) return;
    std::vector<Vec2> pts;
    const double sx = (at.xmax - at.xmin) / kSide, sy = (at.ymax - at.ymin) / kSide;
    for (Vec2 p : o) pts.push_back({at.xmin + sx * p.x, at.ymin + sy * p.y});
    rec.points(name, pts, Shape::Polygon, role);
}

int levelDifference(const SphereExperiment& e, std::size_t i)
{
    return std::abs(e.steps[i].thesis.projection.level - e.steps[i].direct.level);
}

} // namespace

void drawSphere(Recorder& rec, const SphereExperiment& e, int index, const Viewer& eye, Role role, bool inWorld)
{
    if (!rec.tracing()) return;
    const SphereFacet& f = e.facets[static_cast<std::size_t>(index - 1)];
    auto edgesOf = [](const SphereFacet& g, std::vector<Vec3>& out) {
        const auto& v = g.face.vertices;
        for (std::size_t k = 0; k < v.size(); ++k) out.insert(out.end(), {v[k], v[(k + 1) % v.size()]});
    };
    std::vector<Vec3> edges, mine;
    for (std::size_t i = 0; i < e.facets.size(); ++i)
        if (e.drawn[i] && static_cast<int>(i) + 1 != index) edgesOf(e.facets[i], edges);
    edgesOf(f, mine); // a hidden facet is still the one under study
    recordEdges(rec, "sphere", edges, Role::Reference, &eye, inWorld);
    recordEdges(rec, "facet", mine, role, &eye, inWorld);
    if (inWorld) record3(rec, "facet_name", {1.12 * f.centre}, Shape::Labels, role, {std::to_string(index)});
    recordScreenEdge(rec, eye.S);
}

// Over all 600 facets: where the literal Find_Angle misses +Y, and which levels it gets wrong.
void allFacetsStep(Recorder& rec, const SphereExperiment& e)
{
    rec.beginStep("all_facets");
    rec.options() = pictureStep(true);
    int misses = 0, missesCorrected = 0, wrong = 0, drawnCount = 0, correctedWorst = 0;
    for (std::size_t i = 0; i < e.steps.size(); ++i) {
        misses += !e.steps[i].thesis.landsOnY();
        missesCorrected += !e.steps[i].corrected.landsOnY();
        correctedWorst = std::max(correctedWorst, std::abs(e.steps[i].corrected.projection.level - e.steps[i].direct.level));
        if (!e.drawn[i]) continue;
        ++drawnCount;
        wrong += levelDifference(e, i) > 1;
    }
    rec.scalar("misses", misses);
    rec.scalar("misses_corrected", missesCorrected);
    rec.scalar("drawn", drawnCount);
    rec.scalar("wrong_levels", wrong);
    rec.scalar("right_levels", drawnCount - wrong);
    rec.scalar("corrected_worst", correctedWorst);
    rec.answer("misses", {double(misses)});
    rec.answer("wrong_levels", {double(wrong)});
    if (!rec.tracing()) return;
    // Each cell in its facet's direct level, or red where the thesis's level is more than 1 off.
    const ToneMap m = toneMap(e, LevelMethod::Direct);
    std::vector<std::uint32_t> rgb;
    for (std::size_t k = 0; k < m.tone.size(); ++k) {
        const int f = m.facet[k];
        const bool bad = f > 0 && levelDifference(e, static_cast<std::size_t>(f - 1)) > 1;
        const std::uint32_t g = m.tone[k];
        // Red tint: the level still reads as lightness, the red says the printed chain is off.
        const std::uint32_t red = std::min<std::uint32_t>(255, 110 + g * 145 / 255), other = g * 3 / 5;
        rgb.push_back(bad ? red << 16 | other << 8 | other : g * 0x010101u);
    }
    picture(rec, "wrong_map", std::move(rgb), {0, 0, kMonitorWidth, kSide}, Role::Result);
    pictureEdges(rec, {{0, 0, kMonitorWidth, kSide}});
}

// The thesis's normal (the radius through endpoint 1) against the facet's own, at its centre.
void normalsStep(Recorder& rec, const SphereExperiment& e, int index, const Viewer& eye)
{
    rec.beginStep("normals");
    const SphereFacet& f = e.facets[static_cast<std::size_t>(index - 1)];
    const double angle = degrees(std::acos(std::clamp(dot(f.endpoint1, f.normal), -1.0, 1.0)));
    const DirectLevel atCentre = directLevelAt(f.centre, f.normal, e.light, e.view.eye);
    rec.scalar("normal_angle", angle, "cos\u207b\u00b9(N\u2081 \u00b7 N\u0302c)", "\u00b0");
    rec.scalar("level_endpoint1", e.steps[static_cast<std::size_t>(index - 1)].direct.level);
    rec.scalar("level_centre", atCentre.level);
    double sum = 0;
    int worst = 0, n = 0;
    for (std::size_t i = 0; i < e.facets.size(); ++i) {
        if (!e.drawn[i]) continue;
        const int d = std::abs(directLevelAt(e.facets[i].centre, e.facets[i].normal, e.light, e.view.eye).level -
                               e.steps[i].direct.level);
        sum += d, worst = std::max(worst, d), ++n;
    }
    rec.scalar("normal_mean", n ? sum / n : 0);
    rec.scalar("normal_worst", worst);
    drawSphere(rec, e, index, eye, Role::Result);
    // Long enough that the angle between them shows: 1.5 radii each.
    record3(rec, "normal_endpoint1", {f.endpoint1, 2.5 * f.endpoint1}, Shape::Arrows, Role::Result);
    record3(rec, "normal_endpoint1_name", {2.65 * f.endpoint1}, Shape::Labels, Role::Result, {"N\u2081"});
    record3(rec, "normal_centre", {f.centre, f.centre + 1.5 * f.normal}, Shape::Arrows, Role::Subject);
    record3(rec, "normal_centre_name", {f.centre + 1.65 * f.normal}, Shape::Labels, Role::Subject, {"Nc"});
}

namespace {

// The drawn facets lit from behind (L̂ · N̂ < 0) that still come out bright, and the brightest.
struct Behind {
    int count = 0, brightest = 0; // brightest: its facet number, 0 for none
};

Behind litFromBehind(const SphereExperiment& e)
{
    Behind b;
    for (std::size_t i = 0; i < e.facets.size(); ++i) {
        const DirectLevel& d = e.steps[i].direct;
        if (!e.drawn[i] || d.lightDotN >= 0 || d.level == 0) continue;
        ++b.count;
        if (!b.brightest || d.level > e.steps[static_cast<std::size_t>(b.brightest - 1)].direct.level)
            b.brightest = static_cast<int>(i) + 1;
    }
    return b;
}

} // namespace

// A facet the light reaches from behind that still comes out bright. When the light given has
// none, the step shows the case with the light straight behind the sphere, opposite the eye.
void litFromBehindStep(Recorder& rec, const SphereExperiment& e, const SphereExperimentInput& in, const Viewer& eye)
{
    const Behind here = litFromBehind(e);
    SphereExperimentInput opposite = in;
    opposite.lightTheta = in.viewTheta + 180;
    opposite.lightPhi = 180 - in.viewPhi;
    const SphereExperiment other = here.count ? SphereExperiment{} : runSphereExperiment(opposite, false);
    const SphereExperiment& shown = here.count ? e : other;
    const Behind b = here.count ? here : litFromBehind(other);
    rec.beginStep("lit_from_behind", {}, {{"example", b.brightest ? std::to_string(b.brightest) : "\u2014"}});
    rec.scalar("behind_bright", here.count);
    rec.answer("behind_bright", {double(here.count)});
    rec.decision("behind_but_bright", {{"count", std::int64_t{here.count}}}, here.count ? "found" : "found_opposite");
    if (!here.count) rec.scalar("behind_bright_opposite", b.count);
    if (!b.brightest) return;
    drawSphere(rec, shown, b.brightest, eye, Role::Subject);
    const SphereFacet& f = shown.facets[static_cast<std::size_t>(b.brightest - 1)];
    const DirectLevel& d = shown.steps[static_cast<std::size_t>(b.brightest - 1)].direct;
    rec.scalar("example_LdotN", d.lightDotN, "L\u0302 \u00b7 N\u0302");
    rec.scalar("example_level", d.level);
    const Vec3 P = f.endpoint1, L = unitOrZero(shown.light - P);
    record3(rec, "behind_light", {P, P + 1.3 * L}, Shape::Arrows, Role::Ghost);
    record3(rec, "behind_light_name", {P + 1.45 * L}, Shape::Labels, Role::Ghost, {"L"});
    record3(rec, "behind_vectors", {P, P + 0.9 * f.endpoint1, P, P + 1.3 * d.R, P, P + 1.3 * d.V}, Shape::Arrows,
            Role::Result);
    record3(rec, "behind_vectors_names", {P + 1.0 * f.endpoint1, P + 1.45 * d.R, P + 1.45 * d.V}, Shape::Labels,
            Role::Result, {"N", "R", "V"});
}

// Routine 8.1: the facets on the 720 × 348 Hercules screen, x stretched by SCF.
void herculesStep(Recorder& rec, const SphereExperiment& e, int index)
{
    rec.beginStep("hercules_screen");
    rec.options() = pictureStep(true);
    rec.scalar("SCF", e.view.scf, "(3/348) / (4/720)");
    rec.scalar("Tx", e.view.Tx, "720 / 2");
    rec.scalar("Ty", e.view.Ty, "348 / 2");
    rec.scalar("ratio_x", double(toneSide) / herculesWidth, "256 / 720");
    rec.scalar("ratio_y", double(toneSide) / herculesHeight, "256 / 348");
    if (!rec.tracing()) return;
    rec.points("hercules_edge", rectangle(0, 0, herculesWidth, herculesHeight), Shape::Polyline, Role::Reference);
    rec.options().fit = {"hercules_edge"};
    std::vector<Vec2> edges, mine;
    for (std::size_t i = 0; i < e.facets.size(); ++i) {
        const bool chosen = static_cast<int>(i) + 1 == index;
        if (!e.drawn[i] && !chosen) continue;
        const auto& v = e.facets[i].face.vertices;
        std::vector<Vec2> dots;
        for (Vec3 p : v)
            if (const auto h = toHercules(e.view, p)) dots.push_back(*h);
        if (dots.size() != v.size()) continue;
        if (chosen) mine = dots;
        for (std::size_t k = 0; k < dots.size(); ++k) edges.insert(edges.end(), {dots[k], dots[(k + 1) % dots.size()]});
    }
    rec.points("hercules_facets", edges, Shape::Segments, Role::Result);
    if (!mine.empty()) rec.points("hercules_facet", mine, Shape::Polygon, Role::Subject);
}

// Routines 8.2–8.4: the bounding box, TonePtr at 255, and each cell in its facet's level.
void toneStep(Recorder& rec, const SphereExperiment& e, int index)
{
    rec.beginStep("tone_ptr");
    rec.options() = pictureStep(true);
    const ToneMap& m = e.cells;
    rec.scalar("xmin_block", m.xmin);
    rec.scalar("ymin_block", m.ymin);
    rec.scalar("xmax_block", m.xmax);
    rec.scalar("ymax_block", m.ymax);
    const auto filled = std::count_if(m.facet.begin(), m.facet.end(), [](int f) { return f > 0; });
    rec.scalar("cells_filled", static_cast<double>(filled));
    if (!rec.tracing()) return;
    picture(rec, "tone", greys(m.tone), {0, 0, kSide, kSide}, Role::Result);
    pictureEdges(rec, {{0, 0, kSide, kSide}});
    if (m.xmax >= m.xmin)
        rec.points("bounding_box", rectangle(m.xmin, m.ymin, m.xmax + 1, m.ymax + 1), Shape::Polyline, Role::Subject);
    facetOutline(rec, "tone_facet", m, index, {0, 0, kSide, kSide}, Role::Subject);
}

// Routine 9: the card between each of its four stages, then the three ways' frames as shown.
void cardSteps(Recorder& rec, const SphereExperiment& e, int index)
{
    const ToneMap& m = e.cells;
    DigiImageCard card;
    const Rect memory{0, 0, kSide, kSide};
    // What the card holds before the program writes: the previous contents.
    const auto write = [&](const char* kind, const char* test, Inputs in, const char* outcome) {
        rec.beginStep(kind);
        rec.options() = pictureStep(std::string(kind) == "copy_tone");
        rec.decision(test, std::move(in), outcome);
        rec.scalar("port_300", card.lastCommand());
        if (!rec.tracing()) return;
        picture(rec, "card_memory", greys(card.memory()), memory, Role::Result);
        rec.points("card_edge", rectangle(0, 0, kSide, kSide), Shape::Polyline, Role::Subject);
        rec.options().fit = {"card_edge"};
    };
    mappingToImage2(card, m.tone, [&](int stage) {
        const std::string port = hexByte(DigiImageCard::controlPort);
        switch (stage) {
        case 1:
            write("port_select", "port_write", {{"port", port}, {"value", hexByte(DigiImageCard::selectCommand)}}, "selected");
            break;
        case 2:
            write("clear_memory", "memory_fill",
                  {{"from", segmentOffset(DigiImageCard::frameSegment, 0)},
                   {"to", segmentOffset(DigiImageCard::frameSegment, 0xffff)}, {"value", hexByte(0)}},
                  "cleared");
            break;
        case 3:
            write("copy_tone", "copy", {{"from", std::string("TonePtr")}, {"to", std::string("Image_Screen")}}, "copied");
            facetOutline(rec, "tone_facet", m, index, memory, Role::Subject);
            break;
        default: break;
        }
    });
    rec.beginStep("show_frame");
    rec.options() = pictureStep(true);
    rec.decision("port_write", {{"port", hexByte(DigiImageCard::controlPort)}, {"value", hexByte(DigiImageCard::showCommand)}},
                 card.showing() ? "showing" : "not_showing");
    const std::vector<std::uint8_t> direct = digiImageFrame(e, LevelMethod::Direct);
    const std::array<LevelMethod, 3> ways = {LevelMethod::Thesis, LevelMethod::Corrected, LevelMethod::Direct};
    std::vector<Rect> monitors;
    std::vector<std::uint8_t> thesis;
    for (std::size_t k = 0; k < ways.size(); ++k) {
        const std::vector<std::uint8_t> frame = k == 0 ? card.memory() : digiImageFrame(e, ways[k]);
        if (k == 0) thesis = frame;
        int differ = 0;
        for (std::size_t c = 0; c < frame.size(); ++c) differ += frame[c] != direct[c];
        const std::string id = levelMethodId(ways[k]);
        if (k < 2) {
            rec.scalar("differ_" + id, differ);
            rec.answer("differ_" + id, {double(differ)});
        }
        monitors.push_back(monitorAt(k));
        if (!rec.tracing()) continue;
        picture(rec, "monitor_" + id, greys(frame), monitors.back(), Role::Result);
        facetOutline(rec, "monitor_facet", m, index, monitors.back(), Role::Subject);
    }
    if (!rec.tracing()) return;
    // The fourth picture: where the printed frame differs from the direct one, red over grey.
    std::vector<std::uint32_t> diff;
    for (std::size_t c = 0; c < direct.size(); ++c)
        diff.push_back(thesis[c] != direct[c] ? 0xd00000u : std::uint32_t{direct[c]} * 0x010101u);
    monitors.push_back(monitorAt(3));
    picture(rec, "monitor_difference", std::move(diff), monitors.back(), Role::Result);
    pictureEdges(rec, monitors);
    PointsRecord p{"monitor_names", 2, {}, Shape::Labels, Role::Subject};
    for (std::size_t k = 0; k < 4; ++k) p.points.push_back(Vec3{(monitors[k].xmin + monitors[k].xmax) / 2, monitors[k].ymax + 16, 0});
    p.texts = {"{swatch.thesis}", "{swatch.corrected}", "{swatch.direct}", "{swatch.difference}"};
    rec.points(std::move(p));
}

std::optional<int> facetAtClick(const SphereExperiment& e, const Step& step, Vec2 at)
{
    double cx = at.x, cy = at.y;
    if (step.kind == "hercules_screen") {
        const Vec2 c = herculesToImage(at);
        cx = c.x, cy = c.y;
    } else if (step.kind == "show_frame") {
        bool inside = false;
        for (std::size_t k = 0; k < 4 && !inside; ++k) {
            const Rect r = monitorAt(k);
            if (at.x < r.xmin || at.x >= r.xmax || at.y < r.ymin || at.y >= r.ymax) continue;
            cx = (at.x - r.xmin) * kSide / kMonitorWidth, cy = at.y - r.ymin, inside = true;
        }
        if (!inside) return std::nullopt;
    } else if (step.kind == "all_facets") {
        cx = at.x * kSide / kMonitorWidth;
    } else if (step.kind != "tone_ptr" && step.kind != "copy_tone") {
        return std::nullopt;
    }
    if (cx < 0 || cy < 0 || cx >= kSide || cy >= kSide) return std::nullopt;
    const ToneMap& m = e.cells;
    const int f = m.facet[static_cast<std::size_t>(cy) * toneSide + static_cast<std::size_t>(cx)];
    return f > 0 ? std::optional<int>(f) : std::nullopt;
}

} // namespace cg::l12
