// The parts of L12 (l12_sphere.cpp) that look at all 600 facets at once and routines 8 and 9
// (l12_survey.cpp), and what both files draw: the sphere with the chosen facet.
#pragma once

#include "algorithms/sphere_experiment.hpp"
#include "core/record.hpp"
#include "lessons/space_records.hpp"

#include <optional>

namespace cg::l12 {

// The drawn facets faint on the screen and (with `inWorld`) in the world, facet `index` in
// `role` with its number.
void drawSphere(Recorder& rec, const SphereExperiment& e, int index, const Viewer& eye, Role role, bool inWorld = true);

void allFacetsStep(Recorder& rec, const SphereExperiment& e);
void normalsStep(Recorder& rec, const SphereExperiment& e, int index, const Viewer& eye);
void litFromBehindStep(Recorder& rec, const SphereExperiment& e, const SphereExperimentInput& in, const Viewer& eye);
void herculesStep(Recorder& rec, const SphereExperiment& e, int index);
void toneStep(Recorder& rec, const SphereExperiment& e, int index);
void cardSteps(Recorder& rec, const SphereExperiment& e, int index);

// The facet under a click on one of the pictures of steps 8 and 9 (or of all_facets), if any.
std::optional<int> facetAtClick(const SphereExperiment& e, const Step& step, Vec2 at);

} // namespace cg::l12
