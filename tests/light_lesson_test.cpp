// L11 on numbers worked by hand: the eye and the light both on the Z axis at distance 5, the
// centre pixel of an odd frame looks straight at the sphere's nearest point.
#include "core/program.hpp"

#include <gtest/gtest.h>

namespace cg {

namespace {

std::vector<double> answer(const std::vector<Answer>& answers, const std::string& name)
{
    for (const Answer& a : answers)
        if (a.name == name) return a.values;
    return {};
}

} // namespace

// θ = −90°, φ = 0 put the eye at (0, 0, 5); the light there too. At P = (0, 0, 1) every cosine is 1
// and r = 4: I = Ia·ka + Ip·(kd + ks)/(r + k) = 1·0.2 + 12·(0.6 + 0.4)/(4 + 1) = 2.6.
TEST(LightLesson, TheCentrePixelHeadOn)
{
    const LessonProgram* l11 = findLessonProgram("L11");
    ASSERT_TRUE(l11);
    Params p = l11->withDefaults({{"theta", -90}, {"phi", 0}, {"D", 5}, {"light_theta", -90}, {"light_phi", 0},
                                  {"light_D", 5}, {"size", 65}, {"probe_column", 32}, {"probe_row", 32}});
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
    const double flat = answer(rec.answers(), "flat_error").at(0), gouraud = answer(rec.answers(), "gouraud_error").at(0),
                 perPixel = answer(rec.answers(), "per_pixel_error").at(0);
    EXPECT_LT(perPixel, gouraud);
    EXPECT_LT(gouraud, flat);
}

} // namespace cg
