// The built-in lessons, loaded once per test binary.
#pragma once

#include "session/lesson_catalog.hpp"

namespace cgstep {

inline const LessonCatalog& builtInCatalog()
{
    static const LessonCatalog c = loadLessonCatalog();
    return c;
}

} // namespace cgstep
