// `cgstep frame`'s pixels: image-space frames turned into images, checked by hand on a square
// facing the eye, the z-buffer against the ray cast on faces that overlap and cross, and a
// lesson's scene through the eye of its parameters.
#include "cli/frame.hpp"

#include "algorithms/image_space.hpp"
#include "lessons/face_view.hpp"

#include <gtest/gtest.h>

namespace cgstep {

namespace {

QRgb rgbAt(const QImage& img, int x, int y) { return img.pixel(x, y) & 0xffffff; }

// A frame of face indices as the image `frame` writes: each pixel its face's colour, or black.
QImage frameImage(const cg::FaceFrame& f, const std::vector<cg::Face>& faces, int w, int h)
{
    cg::FrameImage im{w, h, false, {}};
    for (const int k : f) im.pixels.push_back(k >= 0 ? faces[static_cast<std::size_t>(k)].rgb : 0u);
    return cgstep::frameImage(im);
}

// A square in eye coordinates at Ze = z, ±h about the line of sight.
cg::Face square(double h, double z, std::uint32_t rgb)
{
    return {{{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}}, rgb};
}

// A lesson of polygons with L06's eye and one model, as L08–L10 have.
class PolygonLesson : public cg::FaceLessonProgram {
public:
    std::string_view id() const override { return "P"; }
    const std::vector<cg::ParamSpec>& params() const override
    {
        static const std::vector<cg::ParamSpec> p = {
            {"theta", cg::ParamKind::Angle, -180, 180, 35}, {"phi", cg::ParamKind::Angle, 1, 179, 65},
            {"D", cg::ParamKind::Real, 1, 100, 25},         {"d", cg::ParamKind::Real, 0.5, 20, 6},
            {"S", cg::ParamKind::Real, 0.5, 20, 2},         {"model", cg::ParamKind::Choice, 0, 0, 0, 1, {"box"}}};
        return p;
    }
    std::vector<std::string> stepKinds() const override { return {}; }
    void run(const cg::Params&, const cg::Scene&, cg::Recorder&) const override {}
};

} // namespace

// 8 × 8 pixels over the screen's ±1 (d = 1): a pixel is 0.25 wide, centres at ±0.125, ±0.375,
// ±0.625, ±0.875. The square ±5 at Ze = 10 is ±0.5 on the screen: it covers the centres of
// columns and rows 2 to 5, and nothing else.
TEST(Frame, ASquareFacingTheEyeFillsTheMiddlePixels)
{
    const std::vector<cg::Face> faces = {square(5, 10, 0x336699)};
    const cg::FrameSpec spec{8, 8, 1, 1};
    for (const cg::FaceFrame& f : {cg::zbufferFrame(faces, spec), cg::raycastFrame(faces, spec)}) {
        const QImage img = frameImage(f, faces, 8, 8);
        ASSERT_EQ(img.size(), QSize(8, 8));
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                const bool inside = x >= 2 && x <= 5 && y >= 2 && y <= 5;
                EXPECT_EQ(rgbAt(img, x, y), inside ? 0x336699u : 0u) << x << ", " << y;
            }
    }
}

// Row 0 is the top: a square only above the line of sight (y from 0.1 to 0.9 on the screen)
// colours the top half's rows.
TEST(Frame, RowZeroIsTheTopOfTheScreen)
{
    const std::vector<cg::Face> faces = {{{{-9, 1, 10}, {9, 1, 10}, {9, 9, 10}, {-9, 9, 10}}, 0xff0000}};
    const QImage img = frameImage(cg::zbufferFrame(faces, {8, 8, 1, 1}), faces, 8, 8);
    EXPECT_EQ(rgbAt(img, 4, 1), 0xff0000u); // row 1's centre, y = 0.625
    EXPECT_EQ(rgbAt(img, 4, 6), 0u);        // row 6's centre, y = −0.625
}

// A square at Ze = 10 and one tilted through it (Ze from 8 at x = −2 to 12 at x = 5): the tilted
// one is in front left of x = 1.5, behind right of it. The z-buffer (1/Ze across the screen)
// and the ray cast (each ray against each plane) reach the same face at every pixel but those
// whose centre lies on an edge or on the line where the faces cross, within rounding: at most
// 2 of the 4096 pixels may differ (none does today).
TEST(Frame, TheZBufferAndTheRayCastAgreeOnCrossingFaces)
{
    const std::vector<cg::Face> faces = {square(4, 10, 0x0000ff),
                                         {{{-2, -3, 8}, {5, -3, 12}, {5, 3, 12}, {-2, 3, 8}}, 0x00ff00}};
    const cg::FrameSpec spec{64, 64, 1, 1};
    const QImage z = frameImage(cg::zbufferFrame(faces, spec), faces, 64, 64);
    const QImage r = frameImage(cg::raycastFrame(faces, spec), faces, 64, 64);
    int differ = 0, green = 0, blue = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            differ += z.pixel(x, y) != r.pixel(x, y);
            green += rgbAt(z, x, y) == 0x00ff00u, blue += rgbAt(z, x, y) == 0x0000ffu;
        }
    EXPECT_LE(differ, 2);
    EXPECT_GT(green, 100); // both faces are seen
    EXPECT_GT(blue, 100);
    // Left of the crossing the tilted face is nearer; right of it the square.
    const auto column = [](double screenX) { return static_cast<int>((screenX + 1) / 2 * 64); };
    EXPECT_EQ(rgbAt(z, column(-0.05), 32), 0x00ff00u); // the tilted face at Ze ≈ 8.9
    EXPECT_EQ(rgbAt(z, column(0.3), 32), 0x0000ffu);   // the tilted face at Ze ≈ 11.0
}

// A lesson's scene through its parameters' eye: L06's eye looks at the origin, where the box is
// centred, so the middle pixel shows one of its faces, the corners nothing; the two methods agree.
TEST(Frame, ALessonsModelSeenByItsEye)
{
    const PolygonLesson lesson;
    const cg::Params p = lesson.defaults();
    const QImage z = cgstep::frameImage(lesson.frame(p, lesson.defaultScene(), "zbuffer", 64, 48));
    const QImage r = cgstep::frameImage(lesson.frame(p, lesson.defaultScene(), "raycast", 64, 48));
    ASSERT_EQ(z.size(), QSize(64, 48));
    std::vector<QRgb> colours;
    const auto box = cg::builtInModel("box"); // kept: a range-for over a temporary's member dangles
    ASSERT_TRUE(box);
    for (const cg::Face& f : box->polygons) colours.push_back(f.rgb);
    EXPECT_NE(std::find(colours.begin(), colours.end(), rgbAt(z, 32, 24)), colours.end());
    EXPECT_EQ(rgbAt(z, 0, 0), 0u);
    EXPECT_EQ(rgbAt(z, 63, 47), 0u);
    int differ = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) differ += z.pixel(x, y) != r.pixel(x, y);
    EXPECT_LE(differ, 2);
}

// A grey frame is written as 8-bit grey, one level per pixel as given.
TEST(Frame, AGreyFrameKeepsItsLevels)
{
    const cg::FrameImage grey{2, 2, true, {0, 255, 128, 7}};
    const QImage img = frameImage(grey);
    EXPECT_EQ(img.format(), QImage::Format_Grayscale8);
    EXPECT_EQ(img.constScanLine(0)[0], 0);
    EXPECT_EQ(img.constScanLine(0)[1], 255);
    EXPECT_EQ(img.constScanLine(1)[0], 128);
    EXPECT_EQ(img.constScanLine(1)[1], 7);
}

} // namespace cgstep
