// A lesson's program: the engine side of a lesson. It names its parameters and the kinds of
// step it can produce, and for given parameter values runs its algorithms with a recorder,
// one Step per thing the student should see. The words for every step live in lessons/.
#pragma once

#include "record.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cg {

enum class ParamKind { Real, Integer, Angle };

struct ParamSpec {
    std::string name;
    ParamKind kind = ParamKind::Real;
    double min = 0, max = 1, defaultValue = 0;
    double step = 0.1; // a sensible increment for a slider or spin box
};

using Params = std::map<std::string, double, std::less<>>;

// Why a parameter value was refused; the app words it.
enum class ParamProblem { None, Unknown, NotAnInteger, OutOfRange, NotFinite };

class LessonProgram {
public:
    virtual ~LessonProgram() = default;
    virtual std::string_view id() const = 0;
    virtual const std::vector<ParamSpec>& params() const = 0;
    // Every step kind `run` can produce; each needs text in every language.
    virtual std::vector<std::string> stepKinds() const = 0;
    // Runs with every parameter present and valid (see withDefaults and check).
    virtual void run(const Params& params, Recorder& rec) const = 0;

    const ParamSpec* param(std::string_view name) const;
    Params defaults() const;
    // `given` over the defaults; unknown names are kept out.
    Params withDefaults(const Params& given) const;
    ParamProblem check(std::string_view name, double value) const;
};

// Every lesson program the engine has, in lesson order.
const std::vector<const LessonProgram*>& lessonPrograms();
const LessonProgram* findLessonProgram(std::string_view id);

} // namespace cg
