// A lesson's program: the engine side of a lesson. It names its parameters and the kinds of
// step it can produce, and for given parameter values runs its algorithms with a recorder,
// one Step per thing the student should see. The words for every step live in lessons/.
#pragma once

#include "core/record.hpp"
#include "core/scene.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cg {

enum class ParamKind { Real, Integer, Angle, Choice };

struct ParamSpec {
    std::string name;
    ParamKind kind = ParamKind::Real;
    double min = 0, max = 1, defaultValue = 0;
    double step = 0.1;                     // a sensible increment for a slider or spin box
    std::vector<std::string> choices = {}; // for Choice: the value is an index into these ids
    bool log = false; // a slider in equal ratios (min > 0): a range 0.1…1000 keeps 1 and 10 off its left end
};

// Two parameters whose values must keep an order: `lower` < `upper` (a window's xmin and xmax).
struct ParamOrder {
    std::string lower, upper;
};

using Params = std::map<std::string, double, std::less<>>;

// A picture a lesson computes pixel by pixel (`cgstep frame`), row 0 at the top: each pixel
// 0xRRGGBB, or when `grey` one 8-bit level 0…255.
struct FrameImage {
    int width = 0, height = 0;
    bool grey = false;
    std::vector<std::uint32_t> pixels;
};

// A named set of parameter values: a configuration of one of the thesis's figures. Its words
// are the lesson's label `preset.ID`.
struct Preset {
    std::string id;
    Params values;
};

// How a lesson makes its frames: the methods' ids (the first is the default), and a size
// the frame must have (0 × 0: any size).
struct FrameMethods {
    std::vector<std::string> ids;
    int fixedWidth = 0, fixedHeight = 0;
};

// Why a parameter value was refused; the app words it.
enum class ParamProblem { None, Unknown, NotAnInteger, OutOfRange, NotFinite };

class LessonProgram {
public:
    virtual ~LessonProgram() = default;
    virtual std::string_view id() const = 0;
    virtual const std::vector<ParamSpec>& params() const = 0;
    // Every step kind `run` can produce; each needs text in every language.
    virtual std::vector<std::string> stepKinds() const = 0;
    // Pairs of parameters that must stay in order; the command line refuses a breach, the
    // window lets it happen and the program reports the degenerate case as a decision.
    virtual std::vector<ParamOrder> orders() const { return {}; }
    // Runs with every parameter present and in range (see withDefaults and check).
    virtual void run(const Params& params, const Scene& scene, Recorder& rec) const = 0;

    // The scene a lesson starts with; NoScene for a lesson that takes none.
    virtual Scene defaultScene() const { return NoScene{}; }
    // The points of `scene` the user may drag on `step` (null: on any step), and moving one;
    // false when nothing changed.
    virtual std::vector<Handle> handles(const Scene&, const Step* /*step*/ = nullptr) const { return {}; }
    virtual bool moveHandle(Scene&, std::string_view /*id*/, Vec2 /*to*/) const { return false; }
    // A rectangle dragged on the canvas while `step` is shown, in that step's coordinates.
    // Returns the id of the step to show next, or nothing when the scene did not change.
    virtual std::optional<std::string> rubberBand(Scene&, const Params&, const Step& /*step*/, const Rect& /*r*/) const
    {
        return std::nullopt;
    }

    // The parameters a scene starts its lesson with (sceneView: a polygon scene's view), and for a
    // lesson whose parameters mirror part of its scene, that part (L03's first zoom window): set
    // when a scene is opened or a rubber band changed it. Only values in range are given.
    virtual Params sceneParams(const Scene& scene) const { return sceneView(scene); }
    // The parameters went from `before` to `after`: a lesson whose parameters mirror part of its
    // scene writes them in (L03: a zoom window typed in becomes the first and only zoom).
    virtual void followParams(Scene&, const Params& /*before*/, const Params& /*after*/) const {}

    // A click at `at` on the canvas of `step` (one whose options are clickable): the parameters
    // to run with next, or nothing when the click means nothing there.
    virtual std::optional<Params> click(const Params&, const Step& /*step*/, Vec2 /*at*/) const { return std::nullopt; }

    // Configurations the user can pick by name; values not given keep theirs.
    virtual std::vector<Preset> presets() const { return {}; }
    std::optional<Preset> preset(std::string_view id) const;

    // The lesson's own frame: none unless it says which methods make one.
    virtual FrameMethods frameMethods() const { return {}; }
    // The frame by `method` (one of frameMethods().ids) at width × height; parameters as for run.
    virtual FrameImage frame(const Params&, const Scene&, std::string_view /*method*/, int /*width*/,
                             int /*height*/) const
    {
        return {};
    }

    bool takesScene() const { return !std::holds_alternative<NoScene>(defaultScene()); }

    const ParamSpec* param(std::string_view name) const;
    Params defaults() const;
    // `given` over the defaults; unknown names are kept out.
    Params withDefaults(const Params& given) const;
    ParamProblem check(std::string_view name, double value) const;
    // The first order breached by `params`, if any.
    std::optional<ParamOrder> breachedOrder(const Params& params) const;
    // The index of a Choice parameter's choice id, or −1.
    int choiceIndex(std::string_view name, std::string_view choice) const;
};

// Every lesson program the engine has, in lesson order.
const std::vector<const LessonProgram*>& lessonPrograms();
const LessonProgram* findLessonProgram(std::string_view id);

} // namespace cg
