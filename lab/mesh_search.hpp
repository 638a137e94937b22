// The least model that serves: the coarsest tessellation of searchTessellations() whose picture of
// the sphere at size × size meets both bounds against the analytic sphere, found by measuring
// each in turn from the coarsest; so the one before it in the series fails a bound.
#pragma once

#include "algorithms/sphere_shading.hpp"
#include "lab/lab_sphere.hpp"
#include "lab/tessellations.hpp"
#include "lab/timing.hpp"

#include <optional>

namespace lab {

struct MeshBounds {
    double coverage = 0.005; // the fraction of pixels allowed to differ in coverage
    double level = 1;        // the mean grey-level error allowed
    bool metBy(const MeshError& e) const { return e.coverage <= coverage && e.level <= level; }
};

struct MeshChoice {
    Tessellation mesh;
    MeshError error;
    std::size_t index = 0; // in searchTessellations()
};

// The errors of one tessellation shaded `how` at size × size.
MeshError measureMesh(int size, cg::SphereShading how, Tessellation t);

// The first of searchTessellations() meeting `bounds`, or nothing when none does (or cancelled).
std::optional<MeshChoice> coarsestMesh(int size, cg::SphereShading how, const MeshBounds& bounds,
                                       const RunControl& control = {});

} // namespace lab
