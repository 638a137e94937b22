// What the fuzz targets share: a check that stops the run as a crash, and the default scenes.
#pragma once

#include "core/program.hpp"

#include <cstdio>
#include <cstdlib>

namespace fuzz {

// libFuzzer saves the input and reports a crash on abort().
inline void check(bool ok, const char* what)
{
    if (ok) return;
    std::fprintf(stderr, "fuzz check failed: %s\n", what);
    std::abort();
}

inline cg::Scene defaultScene(const char* lesson) { return cg::findLessonProgram(lesson)->defaultScene(); }

} // namespace fuzz
