// Mapping_to_Image1 of the sphere experiment (§3.2 routine 8, fig 3.15): the facets as the eye
// sees them on the 720 × 348 monochrome (Hercules) screen, x multiplied by SCF and moved by
// Tx, Ty to the screen's centre; then, scaled by 256/720 and 256/348, onto the 256 × 256 image
// `TonePtr`, whose cells start at 255 and take, inside the sphere's bounding box, the level of
// the facet each lies in. How the thesis projects is not printed; this reconstruction uses
// L06's eye (T1…T4, xs = d·Xe/Ze) with d = D and a screen of half height S that the sphere
// fills to 5/6.
#pragma once

#include "core/matrix.hpp"
#include "models/sphere_facets.hpp"
#include "transforms/viewing.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace cg {

constexpr int herculesWidth = 720, herculesHeight = 348, toneSide = 256;

// The eye and the Hercules screen it draws on.
struct HerculesView {
    ViewingTransform v;
    Vec3 eye;       // the viewpoint, world
    double d = 1;   // the screen's distance, = D
    double S = 1;   // the screen's half height in screen units
    double scf = 1; // Hercules on a 4:3 tube: (3/348) / (4/720) ≈ 1.55
    double Tx = herculesWidth / 2.0, Ty = herculesHeight / 2.0;
    double dotsPerUnit = 1; // Ty / S: rows per screen unit
};
HerculesView herculesView(double thetaDeg, double phiDeg, double D);

// A world point on the Hercules screen: X = Tx + SCF·u·xs, Y = Ty − u·ys (rows down), with
// u = dotsPerUnit; nothing for a point at or behind the eye.
std::optional<Vec2> toHercules(const HerculesView& h, Vec3 world);
// A Hercules dot on the 256 × 256 image: (X·256/720, Y·256/348).
Vec2 herculesToImage(Vec2 hercules);

// Which facets are drawn: all of them, or with hidden facets removed those whose own plane
// faces the eye (L08's n · l < 0; edge-on ones are left out).
std::vector<bool> drawnFacets(const std::vector<SphereFacet>& facets, Vec3 eye, bool removeHidden);

// TonePtr and how it was filled. Cells are row by row from the top, 256 × 256.
struct ToneMap {
    std::vector<std::uint8_t> tone;   // the level of each cell, 255 where no facet lies
    std::vector<int> facet;           // the facet (1…600) whose level each cell took, 0 for none
    int xmin = 0, ymin = 0, xmax = -1, ymax = -1; // the sphere's bounding box in cells (empty: max < min)
    std::vector<std::vector<Vec2>> outlines; // each facet's outline on the image (empty when not drawn)
};

// `levels[i − 1]` is facet i's level. Cells are tested at their centres, facets in index order;
// with hidden facets kept, a later facet's level overwrites an earlier one's, as the loop of
// routine 8.4 would.
ToneMap mappingToImage1(const std::vector<SphereFacet>& facets, const std::vector<int>& levels,
                        const std::vector<bool>& drawn, const HerculesView& h);

// The same cells in other levels: each cell that took a facet takes that facet's level in
// `levels` (what mappingToImage1 would give with them, without finding the cells again).
ToneMap retoned(ToneMap m, const std::vector<int>& levels);

} // namespace cg
