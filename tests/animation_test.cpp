// Animated export: the GIF writer read back by Qt's own GIF reader (frames, delays, loop, exact
// colours; a frame of many colours within a stated error), a sweep's values and refusals, and
// `cgstep export … --out FILE.gif` run as a user runs it.
#include "catalog.hpp"
#include "run_cgstep.hpp"

#include "core/program.hpp"
#include "window/animation.hpp"
#include "window/gif_writer.hpp"

#include <QDir>
#include <QImage>
#include <QImageReader>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace cgstep {
namespace {

using test::expectRefused;
using test::How;
using test::Result;
using test::runCgstep;

const QRgb kRed = qRgb(255, 0, 0), kTeal = qRgb(0, 128, 128), kWhite = qRgb(255, 255, 255);

// 4×2: R T W R / W W T R, three colours.
QImage tinyImage()
{
    QImage img(4, 2, QImage::Format_RGB32);
    const QRgb rows[2][4] = {{kRed, kTeal, kWhite, kRed}, {kWhite, kWhite, kTeal, kRed}};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) img.setPixel(x, y, rows[y][x]);
    return img;
}

struct Frame {
    QImage image;
    int delayMs = 0;
};

// Every frame of a GIF as Qt's reader gives it, with the delay it reads before each.
std::vector<Frame> readGif(const QString& path, int* loopCount = nullptr, int* imageCount = nullptr)
{
    QImageReader reader(path);
    EXPECT_TRUE(reader.canRead()) << path.toStdString();
    if (imageCount) *imageCount = reader.imageCount();
    if (loopCount) *loopCount = reader.loopCount();
    std::vector<Frame> out;
    for (QImage img; reader.read(&img);) out.push_back({img.convertToFormat(QImage::Format_RGB32), reader.nextImageDelay()});
    return out;
}

const cg::LessonProgram& programOf(const QString& id)
{
    const Lesson* l = builtInCatalog().find(id);
    EXPECT_NE(l, nullptr) << id.toStdString();
    return *l->program;
}

} // namespace

TEST(GifWriter, TinyImageReadsBackWithItsFramesDelaysLoopAndColours)
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("tiny.gif"));
    GifWriter gif;
    ASSERT_TRUE(gif.open(file, QSize(4, 2))) << gif.error().toStdString();
    const QImage a = tinyImage();
    QImage b = a.mirrored(true, false);
    ASSERT_TRUE(gif.addFrame(a, 250));
    ASSERT_TRUE(gif.addFrame(b, 1000));
    ASSERT_TRUE(gif.addFrame(a, 104)); // GIF counts hundredths: 104 ms is 10 of them
    EXPECT_EQ(gif.frameCount(), 3);
    ASSERT_TRUE(gif.close()) << gif.error().toStdString();

    int loops = 0, count = 0;
    const auto frames = readGif(file, &loops, &count);
    EXPECT_EQ(count, 3);
    EXPECT_EQ(loops, -1); // NETSCAPE2.0 with 0: for ever, which Qt reads as −1
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[0].delayMs, 250);
    EXPECT_EQ(frames[1].delayMs, 1000);
    EXPECT_EQ(frames[2].delayMs, 100);
    const QImage* expected[] = {&a, &b, &a};
    for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(frames[k].image.size(), QSize(4, 2));
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 4; ++x)
                EXPECT_EQ(frames[k].image.pixel(x, y) | 0xff000000u, expected[k]->pixel(x, y) | 0xff000000u)
                    << "frame " << k << " pixel " << x << "," << y;
    }
}

TEST(GifWriter, AFrameOfAnotherSizeIsScaledToTheFilesSize)
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("scaled.gif"));
    GifWriter gif;
    ASSERT_TRUE(gif.open(file, QSize(4, 2)));
    QImage big(8, 4, QImage::Format_RGB32);
    big.fill(kTeal);
    ASSERT_TRUE(gif.addFrame(big, 100));
    ASSERT_TRUE(gif.close());
    const auto frames = readGif(file);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].image.size(), QSize(4, 2));
    EXPECT_EQ(frames[0].image.pixel(3, 1) | 0xff000000u, kTeal);
}

// 64×64 with 4096 colours: red along x, green along y. Median cut to 256 colours keeps every
// channel of every pixel within 32 levels (an eighth of the range) and the mean error per
// channel under 6.
TEST(GifWriter, ManyColoursGoThroughMedianCutWithinATolerance)
{
    QImage img(64, 64, QImage::Format_RGB32);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) img.setPixel(x, y, qRgb(x * 4, y * 4, 128));
    EXPECT_TRUE(exactPalette(img).palette.isEmpty());
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("many.gif"));
    GifWriter gif;
    ASSERT_TRUE(gif.open(file, img.size()));
    ASSERT_TRUE(gif.addFrame(img, 100));
    ASSERT_TRUE(gif.close());
    const auto frames = readGif(file);
    ASSERT_EQ(frames.size(), 1u);
    const QImage& back = frames[0].image;
    ASSERT_EQ(back.size(), img.size());
    int worst = 0;
    double sum = 0;
    QSet<QRgb> colours;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const QRgb o = img.pixel(x, y), r = back.pixel(x, y);
            colours.insert(r | 0xff000000u);
            for (int d : {qRed(o) - qRed(r), qGreen(o) - qGreen(r), qBlue(o) - qBlue(r)}) {
                worst = std::max(worst, std::abs(d));
                sum += std::abs(d);
            }
        }
    EXPECT_LE(colours.size(), 256);
    EXPECT_GT(colours.size(), 64); // the palette is used, not a handful of colours
    EXPECT_LE(worst, 32);
    EXPECT_LT(sum / (64 * 64 * 3), 6.0) << sum / (64 * 64 * 3);
}

TEST(GifWriter, AFileThatCannotBeWrittenSaysSo)
{
    GifWriter gif;
    EXPECT_FALSE(gif.open(QStringLiteral("/nonexistent-folder/x.gif"), QSize(4, 2)));
    EXPECT_TRUE(gif.error().contains(QLatin1String("/nonexistent-folder/x.gif"))) << gif.error().toStdString();
    EXPECT_FALSE(gif.addFrame(tinyImage(), 100));
}

TEST(GifWriter, ExactPaletteListsColoursInTheOrderTheyAppear)
{
    const IndexedFrame f = exactPalette(tinyImage());
    ASSERT_EQ(f.palette.size(), 3);
    EXPECT_EQ(f.palette[0], kRed);
    EXPECT_EQ(f.palette[1], kTeal);
    EXPECT_EQ(f.palette[2], kWhite);
    EXPECT_EQ(f.indices, QByteArray("\x00\x01\x02\x00\x02\x02\x01\x00", 8));
}

TEST(GifWriter, ExactPaletteHoldsAtMost256Colours)
{
    QImage img(16, 17, QImage::Format_RGB32);
    for (int i = 0; i < 16 * 17; ++i) img.setPixel(i % 16, i / 16, qRgb(i % 256, i / 256, 7));
    // 256 colours in the first 16 rows: exact; one more row brings the 257th: none.
    const IndexedFrame exact = exactPalette(img.copy(0, 0, 16, 16));
    ASSERT_EQ(exact.palette.size(), 256);
    EXPECT_EQ(exact.palette[255], qRgb(255, 0, 7));
    EXPECT_EQ(static_cast<unsigned char>(exact.indices[255]), 255);
    EXPECT_TRUE(exactPalette(img).palette.isEmpty());
    EXPECT_TRUE(exactPalette(img).indices.isEmpty());
}

TEST(Sweep, ValuesIncludeBothEnds)
{
    const Sweep s{"theta", 0, 90, 4, false};
    EXPECT_DOUBLE_EQ(s.value(0), 0);
    EXPECT_DOUBLE_EQ(s.value(1), 30);
    EXPECT_DOUBLE_EQ(s.value(2), 60);
    EXPECT_DOUBLE_EQ(s.value(3), 90);
    const Sweep down{"theta", 90, -90, 3, false};
    EXPECT_DOUBLE_EQ(down.value(0), 90);
    EXPECT_DOUBLE_EQ(down.value(1), 0);
    EXPECT_DOUBLE_EQ(down.value(2), -90);
}

TEST(Sweep, AWholeParameterIsRounded)
{
    // 1 to 60 in 4 frames: 1, 20.67, 40.33, 60.
    const Sweep s{"count", 1, 60, 4, true};
    EXPECT_EQ(s.value(0), 1);
    EXPECT_EQ(s.value(1), 21);
    EXPECT_EQ(s.value(2), 40);
    EXPECT_EQ(s.value(3), 60);
}

TEST(Sweep, ParsedFromTheCommandLinesForm)
{
    QString error;
    const auto s = parseSweep(programOf(QStringLiteral("L06")), QStringLiteral("L06"), QStringLiteral("theta=-90:90:7"), &error);
    ASSERT_TRUE(s) << error.toStdString();
    EXPECT_EQ(s->param, "theta");
    EXPECT_EQ(s->from, -90);
    EXPECT_EQ(s->to, 90);
    EXPECT_EQ(s->frames, 7);
    EXPECT_FALSE(s->whole);
    const auto count = parseSweep(programOf(QStringLiteral("L01")), QStringLiteral("L01"), QStringLiteral("count=1:60:600"), &error);
    ASSERT_TRUE(count) << error.toStdString();
    EXPECT_TRUE(count->whole);
    EXPECT_EQ(count->frames, 600);
    EXPECT_TRUE(parseSweep(programOf(QStringLiteral("L01")), QStringLiteral("L01"), QStringLiteral("count=1:60:2"), &error));
}

TEST(Sweep, RefusalsSayWhatIsAccepted)
{
    const QString form = QStringLiteral("(accepted: NAME=FROM:TO:FRAMES, as theta=0:360:73)");
    auto refused = [](const QString& lesson, const QString& text) {
        QString error;
        EXPECT_FALSE(parseSweep(programOf(lesson), lesson, text, &error)) << text.toStdString();
        return error.toStdString();
    };
    EXPECT_EQ(refused("L06", "theta"), ("--animate 'theta' is not NAME=FROM:TO:FRAMES " + form).toStdString());
    EXPECT_EQ(refused("L06", "theta=0:90"), ("--animate 'theta=0:90' is not NAME=FROM:TO:FRAMES " + form).toStdString());
    EXPECT_EQ(refused("L06", "theta=0:90:-3"), ("--animate 'theta=0:90:-3' is not NAME=FROM:TO:FRAMES " + form).toStdString());
    EXPECT_EQ(refused("L06", "psi=0:90:4"), "L06 has no parameter 'psi' to animate (parameters: theta, phi, D, d, S, PCF)");
    EXPECT_EQ(refused("L03", "display=0:3:4"), "--animate: L03's display is a choice, not a number to sweep");
    EXPECT_EQ(refused("L06", "theta=a:90:4"), ("--animate 'theta=a:90:4': FROM and TO must be numbers " + form).toStdString());
    EXPECT_EQ(refused("L06", "theta=0:400:4"),
              "--animate 'theta=0:400:4': 400 is out of theta's range (accepted: \u2212""360 to 360)");
    EXPECT_EQ(refused("L06", "phi=-5:90:4"),
              "--animate 'phi=-5:90:4': \u2212""5 is out of phi's range (accepted: 0 to 180)");
    EXPECT_EQ(refused("L06", "theta=0:90:1"), "--animate 'theta=0:90:1': 1 frames is out of range (accepted: 2 to 600)");
    EXPECT_EQ(refused("L06", "theta=0:90:601"),
              "--animate 'theta=0:90:601': 601 frames is out of range (accepted: 2 to 600)");
}

TEST(Sweep, AnimationFormatByTheFilesEnd)
{
    EXPECT_EQ(animationFormat(QStringLiteral("a/b.gif")), AnimationFormat::Gif);
    EXPECT_EQ(animationFormat(QStringLiteral("B.GIF")), AnimationFormat::Gif);
    EXPECT_EQ(animationFormat(QStringLiteral("c.Mp4")), AnimationFormat::Mp4);
    EXPECT_FALSE(animationFormat(QStringLiteral("c.png")));
    EXPECT_FALSE(animationFormat(QStringLiteral("gif")));
}

// The command line: one step of L06 while θ turns, read back frame by frame.
TEST(AnimatedExport, SweepOfOneStepWritesItsFrames)
{
    QTemporaryDir dir;
    const QString gif = dir.filePath(QStringLiteral("turn.gif"));
    const QStringList look = {QStringLiteral("--size"), QStringLiteral("800x600")};
    const Result r = runCgstep(QStringList{"export", "L06", "--step", "t2", "--animate", "theta=0:90:4", "--out", gif} + look);
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_EQ(r.out.toStdString(), "L06: 4 frames in " + gif.toStdString() + "\n");
    int loops = 0;
    const auto frames = readGif(gif, &loops);
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_EQ(loops, -1);
    for (const Frame& f : frames) {
        EXPECT_EQ(f.image.size(), frames[0].image.size()); // the window's, at least 800x600
        EXPECT_EQ(f.delayMs, 100);                         // ten frames a second
    }
    EXPECT_GE(frames[0].image.width(), 800);
    // The step stays t2 while θ goes 0, 30, 60, 90: the first and last frames look like the
    // PNGs of step t2 at θ = 0 and θ = 90, and unlike step t3's.
    auto png = [&](const QString& step, const QString& theta) {
        const QString out = dir.filePath(step + theta);
        const Result e = runCgstep(QStringList{"export", "L06", "--step", step, "--set", "theta=" + theta, "--out", out} + look);
        EXPECT_EQ(e.code, 0) << e.err.toStdString();
        const QStringList files = QDir(out).entryList({QStringLiteral("*.png")}, QDir::Files);
        EXPECT_EQ(files.size(), 1);
        return files.isEmpty() ? QImage() : QImage(QDir(out).filePath(files.first())).convertToFormat(QImage::Format_RGB32);
    };
    // The share of pixels that differ by more than the GIF's palette can explain.
    auto differ = [](const QImage& a, const QImage& b) {
        if (a.size() != b.size()) return 1.0;
        int n = 0;
        for (int y = 0; y < a.height(); ++y)
            for (int x = 0; x < a.width(); ++x) {
                const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
                if (std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q)) > 48) ++n;
            }
        return double(n) / (a.width() * a.height());
    };
    const QImage t2at0 = png(QStringLiteral("t2"), QStringLiteral("0")), t2at90 = png(QStringLiteral("t2"), QStringLiteral("90"));
    const QImage t3at0 = png(QStringLiteral("t3"), QStringLiteral("0"));
    // The sweep holds the world view's fit over all its values, so its frames differ a little
    // from a PNG of one value there; a step apart differs far more.
    const double first = differ(frames[0].image, t2at0), last = differ(frames[3].image, t2at90);
    EXPECT_LT(first, 0.01);
    EXPECT_LT(last, 0.01);
    EXPECT_GT(differ(frames[0].image, t3at0), 3 * std::max(first, last));
    EXPECT_GT(differ(frames[0].image, frames[3].image), 0.005); // θ moved something
}

TEST(AnimatedExport, StepsInOrderOneSecondEach)
{
    QTemporaryDir dir;
    const QString gif = dir.filePath(QStringLiteral("steps.gif"));
    const Result r = runCgstep({"export", "L01", "--size", "640x480", "--out", gif});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_EQ(r.out.toStdString(), "L01: 16 frames in " + gif.toStdString() + "\n");
    const auto frames = readGif(gif);
    ASSERT_EQ(frames.size(), 16u); // L01's 16 steps
    for (const Frame& f : frames) EXPECT_EQ(f.delayMs, 1000);
}

TEST(AnimatedExport, OneStepAsAPng)
{
    QTemporaryDir dir;
    const Result r = runCgstep({"export", "L01", "--step", "rotate", "--size", "640x480", "--out", dir.path()});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_EQ(QDir(dir.path()).entryList({QStringLiteral("*.png")}, QDir::Files),
              QStringList{QStringLiteral("L01-05-rotate.png")});
}

TEST(AnimatedExport, AnimateNeedsAStep)
{
    QTemporaryDir dir;
    const QString gif = dir.filePath(QStringLiteral("x.gif"));
    expectRefused({"export", "L06", "--animate", "theta=0:90:4", "--out", gif}, {"--animate needs --step STEP"});
    EXPECT_FALSE(QFile::exists(gif));
}

TEST(AnimatedExport, RefusedCombinations)
{
    QTemporaryDir dir;
    const QString gif = dir.filePath(QStringLiteral("x.gif"));
    expectRefused({"export", "L06", "--step", "t2", "--out", gif}, {"--step", "needs --animate"});
    expectRefused({"export", "L06", "--step", "t2", "--animate", "theta=0:90:4", "--out", dir.filePath("frames")},
                  {"--out", "FILE.gif or FILE.mp4"});
    expectRefused({"export", "all", "--out", gif}, {"one lesson", "'all'"});
    expectRefused({"export", "L06", "--step", "t2", "--animate", "theta=0:90:1", "--out", gif},
                  {"1 frames is out of range", "2 to 600"});
    EXPECT_FALSE(QFile::exists(gif));
}

TEST(AnimatedExport, Mp4WithoutFfmpegSaysSo)
{
    if (!QStandardPaths::findExecutable(QStringLiteral("ffmpeg")).isEmpty()) GTEST_SKIP() << "ffmpeg is installed";
    QTemporaryDir dir;
    const QString mp4 = dir.filePath(QStringLiteral("x.mp4"));
    const Result r = runCgstep({"export", "L06", "--step", "t2", "--animate", "theta=0:90:4", "--size", "640x480", "--out", mp4});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.toStdString(), "cgstep: an MP4 is written by the ffmpeg program, which is not installed "
                                   "(apt install ffmpeg); a .gif needs nothing more\n");
    EXPECT_TRUE(r.out.isEmpty());
    EXPECT_FALSE(QFile::exists(mp4));
}

} // namespace cgstep
