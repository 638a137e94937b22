// The sphere experiment of §3.2 end to end: for a viewpoint and a light in spherical
// coordinates, routines 1–7 for all 600 facets, each facet's level by the three ways (the
// thesis's Find_Angle read literally, the corrected chain, the direct R̂ · V̂), and routines 8
// and 9: TonePtr and the DigiImage card's frame memory.
#pragma once

#include "algorithms/find_angle.hpp"
#include "algorithms/sphere_mapping.hpp"
#include "models/digiimage_card.hpp"

#include <functional>
#include <string_view>

namespace cg {

enum class LevelMethod { Thesis, Corrected, Direct };
// thesis, corrected, direct; and back (nothing for another id).
const char* levelMethodId(LevelMethod m);
std::optional<LevelMethod> levelMethodOf(std::string_view id);

struct SphereExperimentInput {
    double viewTheta = 0, viewPhi = 90, viewD = 10;
    double lightTheta = -45, lightPhi = 135, lightD = 10;
    bool removeHidden = true;
};

struct SphereExperiment {
    HerculesView view;
    Vec3 light;                         // world, rectangular
    std::vector<SphereFacet> facets;    // facet i at [i − 1]
    std::vector<FindAngleResult> steps; // routines 2–7 and the direct level, per facet
    std::vector<bool> drawn;            // not removed as hidden
    ToneMap cells;                      // routine 8 with the printed levels: which facet each cell shows
};
// Routines 1–7 for every facet, and (unless `withCells` is false) routine 8's cells.
SphereExperiment runSphereExperiment(const SphereExperimentInput& in, bool withCells = true);

// Each facet's level by `m`, facet i at [i − 1].
std::vector<int> facetLevels(const SphereExperiment& e, LevelMethod m);
// TonePtr with the levels of `m` (routine 8; the cells are found once, in runSphereExperiment).
ToneMap toneMap(const SphereExperiment& e, LevelMethod m);

// Routine 9 on `card`: 01H to port 300H, D000:0000… cleared with 00H, TonePtr copied into
// Image_Screen[row, column], 08H to port 300H. `after` (when given) is called after each of
// the four, with its number 1…4, so that a walk can show the card between them.
void mappingToImage2(DigiImageCard& card, const std::vector<std::uint8_t>& tone,
                     const std::function<void(int)>& after = {});

// Routines 8 and 9 by method `m`: the frame memory as the card holds it when it shows it.
std::vector<std::uint8_t> digiImageFrame(const SphereExperiment& e, LevelMethod m);

} // namespace cg
