// L11 on numbers worked by hand: the eye and the light both on the Z axis at distance 5, the
// centre pixel of an odd frame looks straight at the sphere's nearest point.
#include "core/program.hpp"
#include "records.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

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

// Head on, with a surface of three channels: cyan with no diffuse part (kd_c = 0), magenta half,
// yellow whole. At the nearest point Ic = Ia·ka_c + Ip·ks/(r + k) = 0.1 + 12·0.4/5 = 1.06, Im =
// 0.15 + 12·(0.5 + 0.4)/5 = 2.31 and Iy = 0 + 12·(1 + 0.4)/5 = 3.36.
Params headOnInColour()
{
    Params p = kHeadOn;
    for (const auto& [name, v] : {std::pair{"ka_c", 0.1}, {"kd_c", 0.0}, {"ka_m", 0.15}, {"kd_m", 0.5}, {"ka_y", 0.0},
                                  {"kd_y", 1.0}})
        p[name] = v;
    return p;
}

TEST(LightLesson, ThePixelInEachChannelHeadOn)
{
    const LessonProgram* l11 = findLessonProgram("L11");
    Recorder rec = Recorder::silent();
    l11->run(l11->withDefaults(headOnInColour()), l11->defaultScene(), rec);
    EXPECT_NEAR(answer(rec.answers(), "Ic").at(0), 1.06, 1e-12);
    EXPECT_NEAR(answer(rec.answers(), "Im").at(0), 2.31, 1e-12);
    EXPECT_NEAR(answer(rec.answers(), "Iy").at(0), 3.36, 1e-12);
}

// Every channel is brightest at the nearest point, so W = Iy = 3.36 there, and the centre pixel
// is R = 1.06/3.36 · 255 = 80.4 → 0x50, G = 2.31/3.36 · 255 = 175.3 → 0xaf, B = 255: in the
// colour image and in the frame; each channel's picture has its own ink alone.
TEST(LightLesson, TheCentrePixelInColourHeadOn)
{
    const std::vector<Step> steps = test::runLesson("L11", headOnInColour());
    const Step* colour = test::findStep(steps, "colour");
    ASSERT_TRUE(colour);
    EXPECT_NEAR(test::findRecord<ScalarRecord>(*colour, "colour_white")->value, 3.36, 1e-12);
    const std::size_t centre = 32 * 65 + 32;
    EXPECT_EQ(test::findRecord<ImageRecord>(*colour, "colour_image")->rgb.at(centre), 0x50afffu);
    const Step* channels = test::findStep(steps, "channels");
    ASSERT_TRUE(channels);
    for (const auto& [name, rgb] : {std::pair{"channel_image.c", 0x50ffffu}, {"channel_image.m", 0xffafffu},
                                    {"channel_image.y", 0xffffffu}}) {
        const auto* im = test::findRecord<ImageRecord>(*channels, name);
        ASSERT_TRUE(im) << name;
        EXPECT_EQ(im->rgb.at(centre), rgb) << name;
        EXPECT_EQ(im->rgb.at(0), 0u) << name; // a corner misses the sphere: black
    }
    const LessonProgram* l11 = findLessonProgram("L11");
    const FrameImage frame = l11->frame(l11->withDefaults(headOnInColour()), l11->defaultScene(), "exact", 65, 65);
    EXPECT_EQ(frame.pixels.at(centre), 0x50afffu);
}

// With no diffuse part and no highlight (kd_c = ks = 0) the cyan channel is its ambient part alone,
// Ia·ka_c, the same everywhere: one colour over the whole sphere.
TEST(LightLesson, AChannelWithoutDiffuseIsFlat)
{
    Params p = headOnInColour();
    p["ks"] = 0;
    p["light_theta"] = 30; // lit from the side, so that the other channels are not flat
    const std::vector<Step> steps = test::runLesson("L11", p);
    const Step* channels = test::findStep(steps, "channels");
    ASSERT_TRUE(channels);
    std::set<std::uint32_t> cyan, magenta;
    for (const std::uint32_t rgb : test::findRecord<ImageRecord>(*channels, "channel_image.c")->rgb)
        if (rgb) cyan.insert(rgb);
    for (const std::uint32_t rgb : test::findRecord<ImageRecord>(*channels, "channel_image.m")->rgb)
        if (rgb) magenta.insert(rgb);
    EXPECT_EQ(cyan.size(), 1u);
    EXPECT_GT(magenta.size(), 10u);
}

// The frame is the lesson's own picture: at the lesson's image size the exact frame has the
// colour step's pixels, and every method fills the size asked for, black in the corners.
TEST(LightLesson, TheFrameIsTheColourStepsImage)
{
    const LessonProgram* l11 = findLessonProgram("L11");
    const std::vector<std::string> methods = {"exact", "flat", "gouraud", "per_pixel"};
    EXPECT_EQ(l11->frameMethods().ids, methods);
    EXPECT_EQ(l11->frameMethods().fixedWidth, 0);
    const std::vector<Step> steps = test::runLesson("L11", {{"size", 72}});
    const auto* shown = test::findRecord<ImageRecord>(*test::findStep(steps, "colour"), "colour_image");
    ASSERT_TRUE(shown);
    const FrameImage exact = l11->frame(l11->withDefaults({{"size", 72}}), l11->defaultScene(), "exact", 72, 72);
    EXPECT_FALSE(exact.grey);
    EXPECT_EQ(exact.pixels, shown->rgb);
    for (const std::string& m : methods) {
        const FrameImage f = l11->frame(l11->defaults(), l11->defaultScene(), m, 40, 24);
        EXPECT_EQ(f.width, 40) << m;
        EXPECT_EQ(f.height, 24) << m;
        ASSERT_EQ(f.pixels.size(), 40u * 24u) << m;
        EXPECT_EQ(f.pixels.front(), 0u) << m;
        EXPECT_EQ(f.pixels.back(), 0u) << m;
    }
}

// Flat shading gives each facet one colour: no more colours than facets, and black.
TEST(LightLesson, TheFlatFrameHasAColourPerFacet)
{
    const LessonProgram* l11 = findLessonProgram("L11");
    const Params p = l11->withDefaults({{"rings", 4}, {"segments", 6}});
    const FrameImage flat = l11->frame(p, l11->defaultScene(), "flat", 128, 128);
    const std::set<std::uint32_t> colours(flat.pixels.begin(), flat.pixels.end());
    EXPECT_LE(colours.size(), 4u * 6u + 1);
    EXPECT_GE(colours.size(), 6u);
    const FrameImage smooth = l11->frame(p, l11->defaultScene(), "per_pixel", 128, 128);
    EXPECT_GT(std::set<std::uint32_t>(smooth.pixels.begin(), smooth.pixels.end()).size(), 100u);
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
