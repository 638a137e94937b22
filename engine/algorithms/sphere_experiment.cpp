#include "algorithms/sphere_experiment.hpp"

#include "transforms/spherical.hpp"

namespace cg {

const char* levelMethodId(LevelMethod m)
{
    switch (m) {
    case LevelMethod::Thesis: return "thesis";
    case LevelMethod::Corrected: return "corrected";
    case LevelMethod::Direct: return "direct";
    }
    return "direct";
}

std::optional<LevelMethod> levelMethodOf(std::string_view id)
{
    for (LevelMethod m : {LevelMethod::Thesis, LevelMethod::Corrected, LevelMethod::Direct})
        if (id == levelMethodId(m)) return m;
    return std::nullopt;
}

SphereExperiment runSphereExperiment(const SphereExperimentInput& in, bool withCells)
{
    SphereExperiment e;
    e.view = herculesView(in.viewTheta, in.viewPhi, in.viewD);
    e.light = toRectangular({in.lightD, in.lightTheta, in.lightPhi});
    e.facets = sphereFacets();
    e.steps.reserve(e.facets.size());
    for (const SphereFacet& f : e.facets) e.steps.push_back(findAngleSteps(f, e.light, e.view.eye));
    e.drawn = drawnFacets(e.facets, e.view.eye, in.removeHidden);
    if (withCells) e.cells = mappingToImage1(e.facets, facetLevels(e, LevelMethod::Thesis), e.drawn, e.view);
    return e;
}

std::vector<int> facetLevels(const SphereExperiment& e, LevelMethod m)
{
    std::vector<int> out;
    out.reserve(e.steps.size());
    for (const FindAngleResult& s : e.steps)
        out.push_back(m == LevelMethod::Thesis      ? s.thesis.projection.level
                      : m == LevelMethod::Corrected ? s.corrected.projection.level
                                                    : s.direct.level);
    return out;
}

ToneMap toneMap(const SphereExperiment& e, LevelMethod m)
{
    return m == LevelMethod::Thesis ? e.cells : retoned(e.cells, facetLevels(e, m));
}

void mappingToImage2(DigiImageCard& card, const std::vector<std::uint8_t>& tone, const std::function<void(int)>& after)
{
    const auto done = [&](int stage) {
        if (after) after(stage);
    };
    card.out(DigiImageCard::controlPort, DigiImageCard::selectCommand); // 9.1
    done(1);
    card.fill(0x00); // 9.2
    done(2);
    for (std::uint32_t k = 0; k < tone.size(); ++k) card.poke(k, tone[k]); // 9.3, row by row
    done(3);
    card.out(DigiImageCard::controlPort, DigiImageCard::showCommand); // 9.4
    done(4);
}

std::vector<std::uint8_t> digiImageFrame(const SphereExperiment& e, LevelMethod m)
{
    DigiImageCard card;
    mappingToImage2(card, toneMap(e, m).tone);
    return card.memory();
}

} // namespace cg
