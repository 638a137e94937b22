// Finding things in a lesson run: a step by id, a record by name, a decision's outcome and its
// inputs by name. Shared by the engine's tests and the app's.
#pragma once

#include "core/program.hpp"

#include <string>
#include <vector>

namespace cg::test {

// The steps of lesson `id` run with `given` over its defaults, and its default scene.
inline std::vector<Step> runLesson(const char* id, const Params& given = {})
{
    const LessonProgram* p = findLessonProgram(id);
    Recorder rec;
    p->run(p->withDefaults(given), p->defaultScene(), rec);
    return rec.takeSteps();
}

inline const Step* findStep(const std::vector<Step>& steps, const std::string& id)
{
    for (const Step& s : steps)
        if (s.id == id) return &s;
    return nullptr;
}

template <class R>
const R* findRecord(const Step& s, const std::string& name)
{
    for (const Record& r : s.records)
        if (const auto* x = std::get_if<R>(&r)) {
            if constexpr (std::is_same_v<R, DecisionRecord>) {
                if (x->test == name) return x;
            } else if (x->name == name) {
                return x;
            }
        }
    return nullptr;
}

inline const MatrixRecord* findMatrix(const Step& s, const std::string& name)
{
    return findRecord<MatrixRecord>(s, name);
}
inline const PointsRecord* pointsOf(const Step& s, const std::string& name)
{
    return findRecord<PointsRecord>(s, name);
}
inline const DecisionRecord* decisionOf(const Step& s, const std::string& test)
{
    return findRecord<DecisionRecord>(s, test);
}

inline std::string outcomeOf(const Step& s, const std::string& test)
{
    const DecisionRecord* d = decisionOf(s, test);
    return d ? d->outcome : std::string();
}

// A decision's input by name: nothing when it has none of that name and type.
template <class T = double>
std::optional<T> inputOf(const DecisionRecord& d, const std::string& name)
{
    for (const auto& [k, v] : d.inputs)
        if (k == name)
            if (const auto* x = std::get_if<T>(&v)) return *x;
    return std::nullopt;
}

} // namespace cg::test
