// Routines 8 and 9 of §3.2 and L12 end to end: the Hercules screen by hand, TonePtr's cells
// against the ellipse the sphere makes on it, the DigiImage card's port writes and memory, every
// frame of fig 3.13 against levels computed here from the direct formula, and the records that
// `cgstep trace L12` promises.
#include "algorithms/sphere_experiment.hpp"
#include "core/program.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace cg {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Fig 3.13's four configurations, each seen and lit from 10 radii, hidden facets removed.
const SphereExperimentInput kFig313[] = {
    {0, 90, 10, -45, 135, 10, true}, {56, 56, 10, 60, 50, 10, true}, {0, 90, 10, -45, 45, 10, true},
    {-45, 120, 10, -45, 135, 10, true}};

Vec3 spherical(double D, double thetaDeg, double phiDeg)
{
    const double t = thetaDeg * kPi / 180, p = phiDeg * kPi / 180;
    return {D * std::sin(p) * std::cos(t), D * std::sin(p) * std::sin(t), D * std::cos(p)};
}

// The direct level of facet i written out again from the words: P endpoint 1 at polar
// 180 − 6·ring and azimuth −90 + 18·segment, N̂ = P, R = 2(l·N̂)N̂ − l, level = round(255·max(0, R̂·v̂)).
int directLevelByHand(int i, const SphereExperimentInput& in)
{
    const int ring = (i - 1) / 20, segment = (i - 1) % 20;
    const Vec3 P = spherical(1, -90 + 18.0 * segment, 180 - 6.0 * ring);
    const Vec3 light = spherical(in.lightD, in.lightTheta, in.lightPhi), view = spherical(in.viewD, in.viewTheta, in.viewPhi);
    const Vec3 l = light - P, v = view - P;
    const Vec3 R = 2 * dot(l, P) * P - l;
    const double c = dot(R, v) / (length(R) * length(v));
    return static_cast<int>(std::lround(255 * std::max(0.0, c)));
}

} // namespace

// From (10, 0, 0) the origin is the screen's centre (360, 174), and (0, 0, 1), 10 away and 1
// up, is at ys = d·1/10 = 1: row 174 − 174/S with S = 1.2·10/√99, that is 174 − 174·√99/12.
TEST(Hercules, TheCentreAndAPointAboveItByHand)
{
    const HerculesView h = herculesView(0, 90, 10);
    EXPECT_NEAR(h.scf, (3.0 / 348) / (4.0 / 720), 1e-15);
    const auto c = toHercules(h, {0, 0, 0});
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->x, 360, 1e-9);
    EXPECT_NEAR(c->y, 174, 1e-9);
    const auto top = toHercules(h, {0, 0, 1});
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->x, 360, 1e-9);
    EXPECT_NEAR(top->y, 174 - 174 * std::sqrt(99.0) / 12, 1e-9);
    EXPECT_FALSE(toHercules(h, {20, 0, 0})); // behind the eye
    const Vec2 corner = herculesToImage({720, 348});
    EXPECT_DOUBLE_EQ(corner.x, 256);
    EXPECT_DOUBLE_EQ(corner.y, 256);
}

// The sphere's outline is 145 dots high (174/1.2) and SCF·145 = 225 dots wide on the Hercules
// screen: on TonePtr 80 cells across (225·256/720) and 106.67 down (145·256/348). The facets,
// inscribed, cover a little less than that ellipse, π·80·106.67 ≈ 26,808 cells; no cell outside
// the box, every cell outside the sphere 255.
TEST(ToneMap, TheSphereFillsItsEllipseAndTheRestIsWhite)
{
    const SphereExperiment e = runSphereExperiment(kFig313[0]);
    const std::vector<int> flat(600, 100);
    const ToneMap m = mappingToImage1(e.facets, flat, e.drawn, e.view);
    const auto filled = std::count_if(m.facet.begin(), m.facet.end(), [](int f) { return f > 0; });
    const double ellipse = kPi * 80 * (145.0 * 256 / 348);
    EXPECT_LT(filled, ellipse);
    EXPECT_GT(filled, 0.98 * ellipse);
    EXPECT_EQ(m.xmin, 48);  // 128 − 80
    EXPECT_EQ(m.xmax, 208); // 128 + 80
    for (std::size_t k = 0; k < m.tone.size(); ++k) {
        EXPECT_EQ(m.tone[k], m.facet[k] > 0 ? 100 : 255);
        const int row = static_cast<int>(k / 256), col = static_cast<int>(k % 256);
        if (m.facet[k] > 0) EXPECT_TRUE(col >= m.xmin && col <= m.xmax && row >= m.ymin && row <= m.ymax);
    }
    EXPECT_GT(m.facet[128 * 256 + 128], 0);
}

// Routine 9 as port writes: 01H to 300H takes the card, 08H shows; any other port or value is
// refused; the clearing writes 00H at D000:0000 to D000:FFFF.
TEST(DigiImageCard, PortWritesAndTheFrameMemory)
{
    DigiImageCard card;
    EXPECT_FALSE(card.selected());
    EXPECT_FALSE(card.out(0x301, 0x01));
    EXPECT_FALSE(card.out(0x300, 0x02));
    EXPECT_FALSE(card.selected());
    const std::vector<std::uint8_t> tone(65536, 77);
    std::vector<int> stages;
    mappingToImage2(card, tone, [&](int stage) {
        stages.push_back(stage);
        if (stage == 1) EXPECT_TRUE(card.selected() && !card.showing());
        if (stage == 2) EXPECT_TRUE(std::all_of(card.memory().begin(), card.memory().end(), [](auto b) { return b == 0; }));
        if (stage == 3) EXPECT_FALSE(card.showing());
    });
    EXPECT_EQ(stages, (std::vector<int>{1, 2, 3, 4}));
    EXPECT_TRUE(card.showing());
    EXPECT_EQ(card.lastCommand(), 0x08);
    EXPECT_EQ(card.memory().size(), 65536u);
    EXPECT_TRUE(std::all_of(card.memory().begin(), card.memory().end(), [](auto b) { return b == 77; }));
    EXPECT_EQ(segmentOffset(0xD000, 0xFFFF), "D000:FFFF");
    EXPECT_EQ(hexByte(0x300), "300H");
    EXPECT_EQ(hexByte(0x01), "01H");
}

// Each fig 3.13 frame: the direct one holds, at every cell of a facet, that facet's level as
// written out here; the corrected one is within 1 of it everywhere; every level of every frame
// is some drawn facet's level or the background 255.
TEST(SphereFrames, Fig313AgainstLevelsByHand)
{
    for (const SphereExperimentInput& in : kFig313) {
        const SphereExperiment e = runSphereExperiment(in);
        const ToneMap where = mappingToImage1(e.facets, std::vector<int>(600, 0), e.drawn, e.view);
        const std::vector<std::uint8_t> direct = digiImageFrame(e, LevelMethod::Direct);
        const std::vector<std::uint8_t> corrected = digiImageFrame(e, LevelMethod::Corrected);
        for (std::size_t k = 0; k < direct.size(); ++k) {
            const int f = where.facet[k];
            ASSERT_EQ(direct[k], f ? directLevelByHand(f, in) : 255) << "cell " << k;
            EXPECT_LE(std::abs(int(corrected[k]) - int(direct[k])), 1);
        }
        for (LevelMethod m : {LevelMethod::Thesis, LevelMethod::Corrected, LevelMethod::Direct}) {
            std::set<int> allowed = {255};
            const std::vector<int> levels = facetLevels(e, m);
            for (std::size_t i = 0; i < levels.size(); ++i)
                if (e.drawn[i]) allowed.insert(levels[i]);
            for (const std::uint8_t g : digiImageFrame(e, m)) ASSERT_TRUE(allowed.count(g)) << int(g);
        }
    }
}

// The printed chain's frame differs from the direct one in the first configuration of fig 3.13
// (frozen: 13,969 cells at 10 radii, hidden facets removed); the corrected one in none.
TEST(SphereFrames, PrintedChainFrameDiffersRegression)
{
    const SphereExperiment e = runSphereExperiment(kFig313[0]);
    const auto thesis = digiImageFrame(e, LevelMethod::Thesis), direct = digiImageFrame(e, LevelMethod::Direct),
               corrected = digiImageFrame(e, LevelMethod::Corrected);
    int differ = 0, differCorrected = 0;
    for (std::size_t k = 0; k < direct.size(); ++k) differ += thesis[k] != direct[k], differCorrected += corrected[k] != direct[k];
    EXPECT_EQ(differ, 13969);
    EXPECT_EQ(differCorrected, 0);
}

namespace {

const MatrixRecord* matrixNamed(const std::vector<Step>& steps, const std::string& name)
{
    for (const Step& s : steps)
        for (const Record& r : s.records)
            if (const auto* m = std::get_if<MatrixRecord>(&r); m && m->name == name) return m;
    return nullptr;
}

const ScalarRecord* scalarNamed(const std::vector<Step>& steps, const std::string& name)
{
    for (const Step& s : steps)
        for (const Record& r : s.records)
            if (const auto* c = std::get_if<ScalarRecord>(&r); c && c->name == name) return c;
    return nullptr;
}

} // namespace

// `trace L12 --set facet=N` gives T1…T5, theta1, theta2 and the three levels. Facet 389 in fig
// 3.13's second configuration: endpoint 1 at polar 66°, azimuth 54°, so T1's bottom row is
// −(sin66 cos54, sin66 sin54, cos66); the levels are frozen from the find_angle regression
// (printed 18, corrected and direct 221); θ1 and θ2 as printed are the printed branches of R.
TEST(SphereLesson, TraceRecordsForOneFacet)
{
    const LessonProgram* l12 = findLessonProgram("L12");
    ASSERT_TRUE(l12);
    const Params p = l12->withDefaults({{"facet", 389}, {"view_theta", 56}, {"view_phi", 56}, {"light_theta", 60},
                                        {"light_phi", 50}, {"view_D", 10}, {"light_D", 10}});
    Recorder rec;
    l12->run(p, l12->defaultScene(), rec);
    const std::vector<Step> steps = rec.takeSteps();
    for (const char* name : {"T1", "T2", "T3", "T4", "T5"}) ASSERT_TRUE(matrixNamed(steps, name)) << name;
    const Vec3 e1 = spherical(1, 54, 66);
    const MatrixRecord* T1 = matrixNamed(steps, "T1");
    EXPECT_NEAR(T1->at(3, 0), -e1.x, 1e-12);
    EXPECT_NEAR(T1->at(3, 1), -e1.y, 1e-12);
    EXPECT_NEAR(T1->at(3, 2), -e1.z, 1e-12);
    const MatrixRecord* T4 = matrixNamed(steps, "T4");
    const ScalarRecord* theta1 = scalarNamed(steps, "theta1");
    const ScalarRecord* theta2 = scalarNamed(steps, "theta2");
    ASSERT_TRUE(theta1 && theta2);
    EXPECT_NEAR(T4->at(1, 1), std::cos(theta1->value * kPi / 180), 1e-12); // T4 = [[1,0,0,0],[0,c,−s,0],…]
    EXPECT_NEAR(T4->at(1, 2), -std::sin(theta1->value * kPi / 180), 1e-12);
    EXPECT_NEAR(matrixNamed(steps, "T5")->at(0, 1), std::sin(theta2->value * kPi / 180), 1e-12);
    EXPECT_EQ(scalarNamed(steps, "level_thesis")->value, 18);
    EXPECT_EQ(scalarNamed(steps, "level_corrected")->value, 221);
    EXPECT_EQ(scalarNamed(steps, "level_direct")->value, 221);
    EXPECT_EQ(scalarNamed(steps, "level_direct")->value, directLevelByHand(389, {56, 56, 10, 60, 50, 10, true}));
}

// A click on TonePtr picks the facet under it: the cell at the centre of facet 284's outline.
TEST(SphereLesson, AClickOnTonePtrPicksTheFacet)
{
    const LessonProgram* l12 = findLessonProgram("L12");
    const Params p = l12->withDefaults({{"facet", 1}});
    const SphereExperiment e = runSphereExperiment({0, 90, 10, -45, 135, 10, true});
    const ToneMap m = mappingToImage1(e.facets, std::vector<int>(600, 0), e.drawn, e.view);
    Vec2 c{};
    for (Vec2 v : m.outlines[283]) c = {c.x + v.x / 4, c.y + v.y / 4};
    Step tone;
    tone.kind = "tone_ptr";
    const auto next = l12->click(p, tone, c);
    ASSERT_TRUE(next);
    EXPECT_EQ(next->at("facet"), 284);
    EXPECT_FALSE(l12->click(p, tone, {1, 1})); // white: no facet
    Step model;
    model.kind = "model";
    EXPECT_FALSE(l12->click(p, model, c));
}

// Every preset of every lesson names parameters it has, with values in their ranges.
TEST(Presets, NameParametersInRange)
{
    for (const LessonProgram* l : lessonPrograms())
        for (const Preset& pr : l->presets()) {
            EXPECT_FALSE(pr.values.empty()) << l->id() << " " << pr.id;
            for (const auto& [name, value] : pr.values)
                EXPECT_EQ(l->check(name, value), ParamProblem::None) << l->id() << " " << pr.id << " " << name;
            ASSERT_TRUE(l->preset(pr.id));
        }
    EXPECT_FALSE(findLessonProgram("L12")->preset("fig9_9"));
    EXPECT_EQ(findLessonProgram("L12")->preset("fig3_13b")->values.at("view_theta"), 56);
}

// The cells are found once and retoned for each method: the same TonePtr as routine 8 run again
// with that method's levels, for every fig 3.13 configuration.
TEST(ToneMap, RetonedIsRoutineEightRunAgain)
{
    for (const SphereExperimentInput& in : kFig313) {
        const SphereExperiment e = runSphereExperiment(in);
        for (LevelMethod m : {LevelMethod::Corrected, LevelMethod::Direct}) {
            const ToneMap again = mappingToImage1(e.facets, facetLevels(e, m), e.drawn, e.view);
            EXPECT_EQ(toneMap(e, m).tone, again.tone);
            EXPECT_EQ(toneMap(e, m).facet, again.facet);
        }
    }
}

} // namespace cg
