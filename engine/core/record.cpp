#include "core/record.hpp"

namespace cg {

void Recorder::beginStep(std::string id, std::string kind, std::vector<std::pair<std::string, std::string>> vars)
{
    if (!tracing_) return;
    if (kind.empty()) kind = id;
    steps_.push_back(Step{std::move(id), std::move(kind), group_, std::move(vars), {}, defaults_});
}

void Recorder::points(std::string name, std::span<const Vec2> pts, Shape shape, Role role, int group)
{
    if (!tracing_) return;
    PointsRecord r{std::move(name), 2, {}, shape, role, group};
    r.points.reserve(pts.size());
    for (Vec2 p : pts) r.points.emplace_back(Vec3{p.x, p.y, 0});
    add(std::move(r));
}

void Recorder::scalar(std::string name, double value, std::string formula, std::string unit)
{
    if (tracing_) add(ScalarRecord{std::move(name), value, std::move(formula), std::move(unit)});
}

void Recorder::decision(std::string test, Inputs inputs, std::string outcome)
{
    if (tracing_) add(DecisionRecord{std::move(test), std::move(inputs), std::move(outcome)});
}

StepOptions& Recorder::options()
{
    if (!tracing_) return scratch_;
    if (steps_.empty()) beginStep("main");
    return steps_.back().options;
}

void Recorder::underlay(std::size_t first, const std::vector<Record>& records)
{
    for (std::size_t i = first; i < steps_.size(); ++i)
        steps_[i].records.insert(steps_[i].records.begin(), records.begin(), records.end());
}

void Recorder::add(Record r)
{
    if (!tracing_) return;
    // A record outside any step belongs to an unnamed first step rather than being lost.
    if (steps_.empty()) beginStep("main");
    steps_.back().records.push_back(std::move(r));
}

} // namespace cg
