// The series of sphere meshes the Lab measures and searches, rings × segments of uvSphere.
#pragma once

#include <vector>

namespace lab {

struct Tessellation {
    int rings = 0, segments = 0;
    int facets() const { return rings * segments; }
};

// The issue's series: 6×4, 18×12, 30×20 (the thesis's 600), 45×30, 90×60, 180×120.
std::vector<Tessellation> issueTessellations();
// The same without the two finest, for a quick run.
std::vector<Tessellation> quickTessellations();
// What `cgstep mesh` searches, coarsest first: rings 6, 9, 12, … 180 (every third), segments
// two thirds of the rings, so each step adds about a tenth to a fifth more facets at the fine end.
std::vector<Tessellation> searchTessellations();

} // namespace lab
