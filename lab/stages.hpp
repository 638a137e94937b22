// The Lab's stages, each in its own file: every method of a stage of the pipeline on a series of
// cases, timed with the recorder off, with its error against a reference written apart from it.
#pragma once

#include "lab/stage.hpp"

#include <string_view>
#include <vector>

namespace lab {

Rows sphereStage(const StageOptions& o);       // stage_sphere.cpp: L12's three level methods
Rows shadingStage(const StageOptions& o);      // stage_shading.cpp: four shadings × tessellations
Rows hiddenStage(const StageOptions& o);       // stage_hidden.cpp: pairs, masking, zbuffer, raycast
Rows intersectionStage(const StageOptions& o); // stage_intersection.cpp: determinant, slope
Rows containmentStage(const StageOptions& o);  // stage_containment.cpp: angle_sum, halfplane
Rows depthStage(const StageOptions& o);        // stage_depth.cpp: Z′ in single and double
Rows rasterStage(const StageOptions& o);       // stage_raster.cpp: the 600-facet sphere, z-buffer

struct Stage {
    std::string_view id;
    Rows (*run)(const StageOptions&);
};
// Every stage in the order a report shows them.
const std::vector<Stage>& stages();

// Every stage in turn; `o.control.progress` gets the fraction of the whole run, and a cancel
// stops after the stage that sees it, with the rows measured so far.
Rows runStages(const StageOptions& o);

} // namespace lab
