// The translation context of the lesson loader's messages, shared by its files.
#pragma once

#include <QCoreApplication>

namespace cgstep {

struct LoaderText {
    Q_DECLARE_TR_FUNCTIONS(LessonLoader)
};

} // namespace cgstep
