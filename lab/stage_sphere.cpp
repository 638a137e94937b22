// Sphere: L12's level of each of the 600 facets by the thesis's Find_Angle as printed, by the
// corrected chain and by the direct R̂ · V̂, over the four configurations of fig 3.13. Each
// method's time is its own chain from the light and the view to the 600 levels (routines 2–7,
// or the direct formula); its error is against the direct level: the mean |Δ level| in the row,
// the worst and the count of facets whose level differs in its params, over the facets drawn.
#include "algorithms/find_angle.hpp"
#include "algorithms/sphere_experiment.hpp"
#include "lab/stages.hpp"

#include <array>
#include <cmath>
#include <cstdlib>

namespace lab {

namespace {

struct Figure {
    double viewTheta, viewPhi, lightTheta, lightPhi;
};
// L12's presets fig3_13a … fig3_13d, hidden facets removed as the figures remove them.
constexpr std::array<Figure, 4> kFig313 = {
    {{0, 90, -45, 135}, {56, 56, 60, 50}, {0, 90, -45, 45}, {-45, 120, -45, 135}}};

// Each facet's level by the chain of `m`, as findAngleSteps and facetLevels take it.
std::vector<int> levelsBy(cg::LevelMethod m, const std::vector<cg::SphereFacet>& facets, cg::Vec3 light, cg::Vec3 view)
{
    std::vector<int> out;
    out.reserve(facets.size());
    for (const cg::SphereFacet& f : facets) {
        if (m == cg::LevelMethod::Direct) {
            out.push_back(cg::directLevel(f, light, view).level);
            continue;
        }
        const cg::Vec3 R = cg::vectorReflect(cg::reflectZAxis(f, light));
        const cg::FindAngle a = m == cg::LevelMethod::Thesis ? cg::findAngleThesis(R) : cg::findAngleCorrected(R);
        out.push_back(cg::projectionAndAdjust(cg::viewpointRotateXAndZNew(cg::viewpointInFacet(f, view), a)).level);
    }
    return out;
}

Row rowFor(cg::LevelMethod m, const Figure& fig, const cg::SphereExperiment& e, const StageOptions& o)
{
    const std::vector<int> got = levelsBy(m, e.facets, e.light, e.view.eye),
                           want = cg::facetLevels(e, cg::LevelMethod::Direct);
    // Over the facets the card shows: a hidden facet's level is never seen.
    double sum = 0;
    int worst = 0, wrong = 0, shown = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        if (!e.drawn[i]) continue;
        const int d = std::abs(got[i] - want[i]);
        sum += d, worst = std::max(worst, d), wrong += d != 0, ++shown;
    }
    Row r{"sphere",
          cg::levelMethodId(m),
          {{"view_theta", fig.viewTheta},
           {"view_phi", fig.viewPhi},
           {"light_theta", fig.lightTheta},
           {"light_phi", fig.lightPhi},
           {"facets", shown},
           {"worst_levels", worst},
           {"wrong_facets", wrong}},
          0,
          0,
          0,
          shown ? sum / shown : 0,
          "grey_levels"};
    setTimes(r, timeRuns([&] { levelsBy(m, e.facets, e.light, e.view.eye); }, o.timing, o.control));
    return r;
}

} // namespace

Rows sphereStage(const StageOptions& o)
{
    Rows rows;
    const std::size_t figures = o.tinySize > 0 ? 1 : kFig313.size();
    for (std::size_t k = 0; k < figures && !o.control.cancelled(); ++k) {
        const Figure& f = kFig313[k];
        const cg::SphereExperiment e =
            cg::runSphereExperiment({f.viewTheta, f.viewPhi, 10, f.lightTheta, f.lightPhi, 10, true});
        for (cg::LevelMethod m : {cg::LevelMethod::Thesis, cg::LevelMethod::Corrected, cg::LevelMethod::Direct})
            rows.push_back(rowFor(m, f, e, o));
        reportCase(o, k + 1, figures);
    }
    return rows;
}

} // namespace lab
