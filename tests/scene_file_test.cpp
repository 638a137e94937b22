// Scene files (--scene, File → Open scene…): a good file read exactly; a bad one refused with
// one message that names the file, the line and the field.
#include "session/json_locate.hpp"
#include "session/scene_file.hpp"

#include <gtest/gtest.h>

namespace cgstep {

namespace {

const cg::Scene kClip = cg::ClipScene{};
const cg::Scene kZoom = cg::ZoomScene{};
const cg::Scene kPolygons = cg::PolygonScene{};

// The message for `text`, or "" when it was accepted.
std::string refusal(const char* text, const cg::Scene& like = kClip)
{
    QString error;
    const auto s = parseScene(QByteArray(text), like, QStringLiteral("scene.json"), &error);
    EXPECT_EQ(s.has_value(), error.isEmpty());
    return error.toStdString();
}

} // namespace

TEST(SceneFile, GoodClipScene)
{
    QString error;
    const auto s = parseScene(R"({"window": [2, 2, 10, 8],
        "segments": [[3, 3, 8, 6], [0, 4, 8, 12], [5, 5, 5, 5]]})",
                              kClip, QStringLiteral("s.json"), &error);
    ASSERT_TRUE(s) << error.toStdString();
    const auto& c = std::get<cg::ClipScene>(*s);
    EXPECT_EQ(c.window, (cg::Rect{2, 2, 10, 8}));
    ASSERT_EQ(c.segments.size(), 3u);
    EXPECT_EQ(c.segments[1].b, (cg::Vec2{8, 12}));
    // What a file holds reads back as the same scene.
    const auto again = parseScene(sceneToJson(*s), kClip, QStringLiteral("again.json"), &error);
    ASSERT_TRUE(again);
    EXPECT_EQ(std::get<cg::ClipScene>(*again), c);
}

TEST(SceneFile, SyntaxErrorNamesTheLine)
{
    EXPECT_EQ(refusal("{\n  \"window\": [2, 2, 10, 8],\n  \"segments\": [[1, 2, 3, 4]\n}"),
              "scene.json:4: JSON syntax: unterminated array");
}

TEST(SceneFile, WindowMustHaveExtent)
{
    const std::string e = refusal("{\n\"window\": [10, 2, 2, 8],\n\"segments\": []}");
    EXPECT_EQ(e, "scene.json:2: window: xmin (10) must be less than xmax (2)");
    EXPECT_EQ(refusal(R"({"window": [0, 5, 10, 5], "segments": []})"),
              "scene.json:1: window: ymin (5) must be less than ymax (5)");
}

TEST(SceneFile, SegmentWithoutFourNumbers)
{
    const std::string e = refusal("{\"window\": [2, 2, 10, 8],\n \"segments\": [\n  [1, 2, 3, 4],\n  [1, 2, 3]\n ]}");
    EXPECT_EQ(e, "scene.json:4: segments[1]: needs 4 numbers [x1, y1, x2, y2], not 3");
}

TEST(SceneFile, NumberThatIsNotANumberOrNotFinite)
{
    EXPECT_EQ(refusal("{\"window\": [2, 2, 10, 8], \"segments\": [\n[1, \"two\", 3, 4]]}"),
              "scene.json:2: segments[0][1]: is not a number");
    // 1e999 would overflow to infinity: Qt's parser refuses it as a number.
    const std::string inf = refusal("{\"window\": [2, 2, 1e999, 8], \"segments\": []}");
    EXPECT_EQ(inf, "scene.json:1: JSON syntax: illegal number");
}

TEST(SceneFile, MissingPartsAndWrongKinds)
{
    EXPECT_EQ(refusal(R"({"segments": []})"),
              "scene.json:1: window: needs 4 numbers [xmin, ymin, xmax, ymax]; it is missing");
    EXPECT_EQ(refusal(R"({"window": [2, 2, 10, 8]})"), "scene.json:1: segments: is missing");
    EXPECT_EQ(refusal(R"([1, 2])"), "scene.json:1: a scene is one JSON object");
    EXPECT_EQ(refusal(R"({"zooms": [[1, 1, 2]]})", kZoom),
              "scene.json:1: zooms[0]: needs 4 numbers [xmin, ymin, xmax, ymax], not 3");
}

TEST(SceneFile, GoodZoomScene)
{
    QString error;
    const auto s = parseScene(R"({"zooms": [[4, 3, 10, 8], [5, 4, 7, 5]]})", kZoom, QStringLiteral("z.json"), &error);
    ASSERT_TRUE(s) << error.toStdString();
    EXPECT_EQ(std::get<cg::ZoomScene>(*s).zooms.size(), 2u);
}

// Regressions: numbers a scene may not hold, though finite. 1e308 in a segment once gave a
// clipped point null with visible: true, a window of ±1e308 null regions, and a zoom window
// 1e-310 wide null everywhere.
TEST(SceneFile, CoordinatesBeyondTheLimitAreRefused)
{
    EXPECT_EQ(refusal("{\"window\": [2, 2, 10, 8], \"segments\": [\n[1, 1e308, 3, 4]]}"),
              "scene.json:2: segments[0][1]: is 1e+308, beyond \u00b11e12, the largest coordinate a scene may have");
    EXPECT_EQ(refusal(R"({"window": [-1e308, -1e308, 1e308, 1e308], "segments": []})"),
              "scene.json:1: window[0]: is -1e+308, beyond \u00b11e12, the largest coordinate a scene may have");
    // At the limit itself: accepted.
    EXPECT_EQ(refusal(R"({"window": [-1e12, -1e12, 1e12, 1e12], "segments": [[-1e12, 1e12, 1e12, -1e12]]})"), "");
}

TEST(SceneFile, RectanglesTooSmallForAMappingAreRefused)
{
    EXPECT_EQ(refusal(R"({"zooms": [[4, 3, 4.0000001, 8], [0, 0, 1e-310, 1e-310]]})", kZoom),
              "scene.json:1: zooms[1]: is 1e-310 \u00d7 1e-310, too small: a width and a height of at least 1e-9, "
              "or 1e-9 of its coordinates when they are larger than 1");
    // 1e-9 of its size: a window near 1e6 needs a width of 1e-3.
    EXPECT_NE(refusal(R"({"window": [1e6, 0, 1000000.0005, 1], "segments": []})"), "");
    EXPECT_EQ(refusal(R"({"window": [1e6, 0, 1000000.002, 1], "segments": []})"), "");
}

TEST(SceneFile, TooManySegmentsOrZoomsAreRefused)
{
    auto many = [](const char* key, const char* entry, int n, const char* window) {
        QByteArray t = QByteArray("{") + window + "\"" + key + "\": [";
        for (int i = 0; i < n; ++i) t += QByteArray(i ? ", " : "") + entry;
        return t + "]}";
    };
    const QByteArray ok = many("segments", "[1, 2, 3, 4]", 1000, "\"window\": [2, 2, 10, 8], ");
    EXPECT_EQ(refusal(ok.constData()), "");
    const QByteArray over = many("segments", "[1, 2, 3, 4]", 1001, "\"window\": [2, 2, 10, 8], ");
    EXPECT_EQ(refusal(over.constData()), "scene.json:1: segments: has 1001 entries; a scene may have at most 1000");
    const QByteArray zooms = many("zooms", "[4, 3, 10, 8]", 101, "");
    EXPECT_EQ(refusal(zooms.constData(), kZoom), "scene.json:1: zooms: has 101 entries; a scene may have at most 100");
}

// Regression: a scene file is read no further than a scene can need (/dev/zero never ends).
TEST(SceneFile, AFileThatNeverEndsIsRefused)
{
    QString error;
    EXPECT_FALSE(readSceneFile(QStringLiteral("/dev/zero"), kClip, &error));
    EXPECT_EQ(error.toStdString(), "/dev/zero: is larger than 4 MB, the most a scene file may be");
}

TEST(SceneFile, GoodPolygonSceneReadsBackTheSame)
{
    QString error;
    const auto s = parseScene(R"({"polygons": [
        {"vertices": [[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0]], "color": "#1f77B4"},
        {"vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1]]}],
        "view": {"theta": 35, "D": 20}})",
                              kPolygons, QStringLiteral("p.json"), &error);
    ASSERT_TRUE(s) << error.toStdString();
    const auto& p = std::get<cg::PolygonScene>(*s);
    ASSERT_EQ(p.polygons.size(), 2u);
    EXPECT_EQ(p.polygons[0].rgb, 0x1f77b4u);
    EXPECT_EQ(p.polygons[1].rgb, 0x808080u); // no colour given: grey
    EXPECT_EQ(p.polygons[0].vertices[2], (cg::Vec3{2, 2, 0}));
    EXPECT_EQ(p.view.at("theta"), 35);
    EXPECT_EQ(p.view.size(), 2u);
    const auto again = parseScene(sceneToJson(*s), kPolygons, QStringLiteral("again.json"), &error);
    ASSERT_TRUE(again) << error.toStdString();
    EXPECT_EQ(std::get<cg::PolygonScene>(*again), p);
}

TEST(SceneFile, BadFacesAreRefusedByIndexAndReason)
{
    auto face = [](const char* vertices, const char* extra = "") {
        return refusal(
            (std::string("{\"polygons\": [{\"vertices\": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]},\n{\"vertices\": ") +
             vertices + extra + "}]}")
                .c_str(),
            kPolygons);
    };
    EXPECT_EQ(face("[[0, 0, 0], [1, 0, 0]]"), "scene.json:2: polygons[1]: has fewer than 3 vertices");
    EXPECT_EQ(face("[[0, 0, 0], [1, 1, 1], [2, 2, 2]]"),
              "scene.json:2: polygons[1]: has all its vertices on one line: no plane");
    EXPECT_EQ(face("[[0, 0, 0], [2, 0, 0], [2, 2, 1], [0, 2, 0]]"),
              "scene.json:2: polygons[1]: is not flat: a vertex lies off the plane of the others");
    EXPECT_EQ(face("[[0, 0, 0], [2, 0, 0], [1, 1, 0], [2, 2, 0], [0, 2, 0]]"),
              "scene.json:2: polygons[1]: is not convex");
    EXPECT_EQ(face("[[0, 0, 0], [0, 0, 0], [0, 1, 0]]"),
              "scene.json:2: polygons[1]: repeats a vertex: an edge of zero length");
    EXPECT_EQ(face("[[0, 0, 0], [1, 0, 0], [0, 1, 0]]", ", \"color\": \"red\""),
              "scene.json:2: polygons[1].color: is not a colour #rrggbb");
    EXPECT_EQ(face("[[0, 0, 0], [1, 0, 1e13], [0, 1, 0]]"),
              "scene.json:2: polygons[1].vertices[1][2]: is 1e+13, beyond \u00b11e12, the largest coordinate a scene "
              "may have");
    EXPECT_EQ(face("[[0, 0, 0], [1, 0], [0, 1, 0]]"),
              "scene.json:2: polygons[1].vertices[1]: needs 3 numbers [x, y, z], not 2");
    EXPECT_EQ(refusal(R"({"polygons": [], "view": {"zoom": 2}})", kPolygons),
              "scene.json:1: view.zoom: is not one of theta, phi, D, d, S");
}

TEST(SceneFile, AtMost5000Polygons)
{
    QByteArray t = "{\"polygons\": [";
    for (int i = 0; i < 5001; ++i) t += QByteArray(i ? ", " : "") + "{\"vertices\": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}";
    t += "]}";
    EXPECT_EQ(refusal(t.constData(), kPolygons),
              "scene.json:1: polygons: has 5001 entries; a scene may have at most 5000");
}

TEST(JsonLocate, PathsToLines)
{
    const QByteArray t = "{\n \"a\": [1,\n  {\"b\": \"x\"},\n  [3, 4]],\n \"c\": {\"d\": 5}\n}";
    EXPECT_EQ(jsonLine(t, {QStringLiteral("a")}), 2);
    EXPECT_EQ(jsonLine(t, {QStringLiteral("a"), 1}), 3);
    EXPECT_EQ(jsonLine(t, {QStringLiteral("a"), 1, QStringLiteral("b")}), 3);
    EXPECT_EQ(jsonLine(t, {QStringLiteral("a"), 2, 1}), 4);
    EXPECT_EQ(jsonLine(t, {QStringLiteral("c"), QStringLiteral("d")}), 5);
    EXPECT_EQ(jsonOffset(t, {QStringLiteral("zz")}), -1);
    EXPECT_EQ(jsonPathText({QStringLiteral("segments"), 2, 1}), QStringLiteral("segments[2][1]"));
}

} // namespace cgstep
