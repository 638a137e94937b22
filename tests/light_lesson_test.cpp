// L11 on numbers worked by hand: the eye and the light both on the Z axis at distance 5, the
// centre pixel of an odd frame looks straight at the sphere's nearest point.
#include "core/program.hpp"
#include "records.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace cg {

namespace {

std::vector<double> answer(const std::vector<Answer>& answers, const std::string& name)
{
    for (const Answer& a : answers)
        if (a.name == name) return a.values;
    return {};
}

// The eye and the light on the Z axis at 5 (θ = −90°, φ = 0), an odd frame whose centre pixel
// looks at the sphere's nearest point (0, 0, 1).
const Params kHeadOn = {{"theta", -90},       {"phi", 0},           {"D", 5},
                        {"light_theta", -90}, {"light_phi", 0},     {"light_D", 5},
                        {"size", 65},         {"probe_column", 32}, {"probe_row", 32}};

// The grey level of an image's brightest pixel, 0 … 255.
std::uint32_t brightestLevel(const ImageRecord& im)
{
    std::uint32_t most = 0;
    for (const std::uint32_t rgb : im.rgb) most = std::max(most, rgb & 0xff);
    return most;
}

} // namespace

// Each term alone is white at its own largest value: at the nearest point head on, ambient
// Ia·ka = 0.2, diffuse Ip·kd/(r + k) = 12·0.6/5 = 1.44 and specular Ip·ks/(r + k) = 12·0.4/5 =
// 0.96, each the term's largest; the sum keeps the brightest possible, 0.2 + 12·1.0/5 = 2.6.
TEST(LightLesson, EachTermIsWhiteAtItsOwnLargest)
{
    const std::vector<Step> steps = test::runLesson("L11", kHeadOn);
    for (const auto& [kind, white] : {std::pair{"ambient", 0.2}, {"diffuse", 1.44}, {"specular", 0.96}}) {
        const Step* s = test::findStep(steps, kind);
        ASSERT_TRUE(s) << kind;
        const auto* scalar = test::findRecord<ScalarRecord>(*s, "white");
        ASSERT_TRUE(scalar) << kind;
        EXPECT_NEAR(scalar->value, white, 1e-12) << kind;
        const auto* im = test::findRecord<ImageRecord>(*s, std::string(kind) + "_image");
        ASSERT_TRUE(im) << kind;
        EXPECT_EQ(brightestLevel(*im), 255u) << kind;
    }
    const Step* total = test::findStep(steps, "total");
    ASSERT_TRUE(total);
    EXPECT_NEAR(test::findRecord<ScalarRecord>(*total, "brightest")->value, 2.6, 1e-12);
    // The centre pixel is as bright as any point can be: white.
    EXPECT_EQ(test::findRecord<ImageRecord>(*total, "total_image")->rgb[32 * 65 + 32], 0xffffffu);
}

// θ = −90°, φ = 0 put the eye at (0, 0, 5); the light there too. At P = (0, 0, 1) every cosine is 1
// and r = 4: I = Ia·ka + Ip·(kd + ks)/(r + k) = 1·0.2 + 12·(0.6 + 0.4)/(4 + 1) = 2.6.
TEST(LightLesson, TheCentrePixelHeadOn)
{
    const LessonProgram* l11 = findLessonProgram("L11");
    ASSERT_TRUE(l11);
    const Params p = l11->withDefaults(kHeadOn);
    Recorder rec = Recorder::silent();
    l11->run(p, l11->defaultScene(), rec);
    const std::vector<double> total = answer(rec.answers(), "pixel_total");
    ASSERT_EQ(total.size(), 1u);
    EXPECT_NEAR(total[0], 2.6, 1e-12);
}

// Per pixel errs less than Gouraud, and Gouraud less than flat, at the lesson's defaults.
TEST(LightLesson, TheSmootherShadingsErrLess)
{
    const LessonProgram* l11 = findLessonProgram("L11");
    Recorder rec = Recorder::silent();
    l11->run(l11->defaults(), l11->defaultScene(), rec);
    const double flat = answer(rec.answers(), "flat_error").at(0),
                 gouraud = answer(rec.answers(), "gouraud_error").at(0),
                 perPixel = answer(rec.answers(), "per_pixel_error").at(0);
    EXPECT_LT(perPixel, gouraud);
    EXPECT_LT(gouraud, flat);
}

} // namespace cg
