// The engine's records as JSON, the form `cgstep trace LESSON --json` prints:
// {"lesson": "L01", "params": {...}, "steps": [...], "records": [{"type": ..., "step": ...}, ...]}
#pragma once

#include "core/program.hpp"

#include <QJsonObject>
#include <QString>

namespace cgstep {

QJsonObject recordToJson(const cg::Record& record, const QString& stepId);
// All steps, or only the step at `onlyStep` when it is 0 or more.
QJsonObject traceToJson(const QString& lessonId, const cg::Params& params, const std::vector<cg::Step>& steps,
                        int onlyStep = -1);

} // namespace cgstep
