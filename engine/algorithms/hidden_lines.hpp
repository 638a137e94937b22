// Hidden lines (§2.3.2): the parts of every edge of every front face that no other front face
// hides. The faces are in screen space (xs, ys, Z′), smaller Z′ nearer, as for the pair chain.
// An edge is cut where its projection crosses another face's projected edge and where it passes
// through another face's plane (one face piercing another); between two cuts nothing changes,
// so each piece is judged at its midpoint: hidden when it is strictly inside another face's
// projection and that face's plane is nearer there.
#pragma once

#include "core/face.hpp"
#include "core/record.hpp"

#include <array>
#include <span>
#include <vector>

namespace cg {

using Piece = std::array<Vec2, 2>; // from, to, in screen coordinates, in the edge's direction

struct EdgePieces {
    int face = 0, edge = 0;    // edge e runs from vertex e to vertex e + 1
    std::vector<Piece> pieces; // the visible parts, in order along the edge; none when all hidden
};

// A piece's midpoint M is hidden by face g when containsByHalfPlanes puts M strictly inside g's
// projection (on g's edge does not hide: faces sharing an edge leave it shown) and g's Z′ at M is
// smaller than the edge's own by more than kHiddenDepthTolerance·max(1, |Z′|).
constexpr double kHiddenDepthTolerance = 1e-9;

// Every edge of the faces named in `front` (indices into `faces`; back faces are removed first,
// as in the thesis, and hide nothing), in the order of `front` and then of the edges. With a
// recorder, on its current step, one SegmentRecord `visible` per edge with inputs polygon and
// edge, visible when any piece shows, pieces the visible parts (a, b the edge's ends).
std::vector<EdgePieces> hiddenLines(std::span<const Face> faces, std::span<const int> front, Recorder* rec = nullptr);

} // namespace cg
