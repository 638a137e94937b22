// The engine's records as plain text for a terminal: `cgstep trace LESSON` without --json.
#pragma once

#include "core/program.hpp"

#include <QString>

namespace cgstep {

QString traceToText(const QString& lessonId, const cg::Params& params, const std::vector<cg::Step>& steps,
                    int onlyStep = -1);

} // namespace cgstep
