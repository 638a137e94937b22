// Back faces (§2.3.1, fig 2.15): a one-sided face whose normal points away from the eye cannot
// be seen. n = u × v from two edges, l from the eye to the face; n · l > 0 means away.
#pragma once

#include "core/face.hpp"
#include "core/record.hpp"

namespace cg {

// Three-valued, as the truth is: a face seen exactly edge-on is neither front nor back.
enum class FaceSide { Front, Back, EdgeOn };

struct BackfaceTest {
    Vec3 u, v, n, l;  // u = v1 − v0, v = v2 − v0, n = u × v, l = v0 − eye
    double nDotL = 0; // its sign decides
    FaceSide side = FaceSide::Front;
};

// The test for `face` seen from `eye` (both in the same coordinates). Edge-on when |n · l| is
// within 1e-9 of |n|·|l| (the cosine of the angle between them). With a recorder, a decision
// `backface` with inputs polygon, n·l and cos, outcome front, back or edge_on.
// The outcome's id: front, back or edge_on.
const char* backfaceOutcome(FaceSide side);

BackfaceTest backfaceTest(const Face& face, Vec3 eye, Recorder* rec = nullptr, int polygon = 0);

} // namespace cg
