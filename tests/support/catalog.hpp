// The built-in lessons, loaded once per test binary; CGSTEP_LESSONS_DIR=DIR reads the lesson
// folders of DIR instead (a lesson author checks a change without rebuilding).
#pragma once

#include "session/lesson_catalog.hpp"

namespace cgstep {

inline const LessonCatalog& builtInCatalog()
{
    static const LessonCatalog c = loadLessonCatalog(
        qEnvironmentVariableIsEmpty("CGSTEP_LESSONS_DIR") ? QStringLiteral(":/lessons") : qEnvironmentVariable("CGSTEP_LESSONS_DIR"));
    return c;
}

} // namespace cgstep
