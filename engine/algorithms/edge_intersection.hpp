// Where two edges of projected polygons cross (§2.3.2, fig 2.20), in the thesis's two forms: by
// the lines' coefficients (A x + B y + C = 0, a determinant) and by their slopes. The slope form
// fails on a vertical edge and loses accuracy near one; that is a result, not a crash.
#pragma once

#include "core/geometry.hpp"
#include "core/record.hpp"

namespace cg {

enum class EdgeCrossing {
    Cross,         // the point lies on both edges (their ends included)
    None,          // the lines meet outside one edge or both
    Parallel,      // A1B2 − A2B1 = 0 (or m = m′): no point
    SameLine,      // parallel and A1/A2 = B1/B2 = C1/C2: the edges lie on one line
    FailsVertical, // the slope form only: an edge with X2 = X1 has no slope
};

struct EdgeIntersection {
    EdgeCrossing outcome = EdgeCrossing::None;
    Vec2 at;        // where the lines meet, when they do
    double det = 0; // A1B2 − A2B1 (the determinant form), or m′ − m (the slope form)
};

// P1–P2 against Q1–Q2 by A = Y2 − Y1, B = X1 − X2, C = X2·Y1 − X1·Y2:
// X = (B1C2 − B2C1)/(A1B2 − A2B1), Y = (C1A2 − C2A1)/(A1B2 − A2B1). Parallel when the determinant
// is within 1e-12 of |A1B2| + |A2B1|. With a recorder, a decision `intersection`; `context`
// (which polygons and edges, say) goes first in its inputs.
EdgeIntersection intersectByDeterminant(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, Recorder* rec = nullptr,
                                        Inputs context = {});

// The same by m = (Y2 − Y1)/(X2 − X1): X = ((Y1 − Y1′) − (mX1 − m′X1′))/(m′ − m),
// Y = ((Y1 − mX1)m′ − (Y1′ − m′X1′)m)/(m′ − m). With a recorder, a decision `intersection_slope`
// (after `context`).
EdgeIntersection intersectBySlope(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, Recorder* rec = nullptr, Inputs context = {});

} // namespace cg
