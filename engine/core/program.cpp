#include "core/program.hpp"

#include <cmath>

namespace cg {

const ParamSpec* LessonProgram::param(std::string_view name) const
{
    for (const ParamSpec& p : params())
        if (p.name == name) return &p;
    return nullptr;
}

Params LessonProgram::defaults() const
{
    Params out;
    for (const ParamSpec& p : params()) out[p.name] = p.defaultValue;
    return out;
}

Params LessonProgram::withDefaults(const Params& given) const
{
    Params out = defaults();
    for (auto& [name, value] : given)
        if (auto it = out.find(name); it != out.end()) it->second = value;
    return out;
}

ParamProblem LessonProgram::check(std::string_view name, double value) const
{
    const ParamSpec* p = param(name);
    if (!p) return ParamProblem::Unknown;
    if (!std::isfinite(value)) return ParamProblem::NotFinite;
    if ((p->kind == ParamKind::Integer || p->kind == ParamKind::Choice) && value != std::round(value))
        return ParamProblem::NotAnInteger;
    if (value < p->min || value > p->max) return ParamProblem::OutOfRange;
    return ParamProblem::None;
}

std::optional<ParamOrder> LessonProgram::breachedOrder(const Params& params) const
{
    for (const ParamOrder& o : orders()) {
        const auto lo = params.find(o.lower), hi = params.find(o.upper);
        if (lo != params.end() && hi != params.end() && !(lo->second < hi->second)) return o;
    }
    return std::nullopt;
}

std::optional<Preset> LessonProgram::preset(std::string_view id) const
{
    for (Preset& p : presets())
        if (p.id == id) return std::move(p);
    return std::nullopt;
}

int LessonProgram::choiceIndex(std::string_view name, std::string_view choice) const
{
    const ParamSpec* p = param(name);
    if (!p) return -1;
    for (std::size_t i = 0; i < p->choices.size(); ++i)
        if (p->choices[i] == choice) return static_cast<int>(i);
    return -1;
}

} // namespace cg
