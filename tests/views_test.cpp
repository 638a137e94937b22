// The pieces the views and panels share: the label layout, the styles by role, the typeset
// formulas and the text kept together. Hand-made cases with numbers a reader can check.
#include "catalog.hpp"
#include "panels/typeset.hpp"
#include "views/space_view.hpp"
#include "views/drawing_style.hpp"
#include "views/label_layout.hpp"
#include "views/plane_view.hpp"
#include "views/record_painter.hpp"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <QPicture>
#include <QWheelEvent>
#include <gtest/gtest.h>

namespace cgstep {

namespace {
constexpr QChar kNbsp(0x00a0);

bool overlaps(const QList<TextBox>& b)
{
    for (qsizetype i = 0; i < b.size(); ++i)
        for (qsizetype j = i + 1; j < b.size(); ++j)
            if (b[i].rect.intersects(b[j].rect)) return true;
    return false;
}
} // namespace

TEST(LabelLayout, LabelsOfOnePointGoToDifferentPlaces)
{
    LabelLayout l(QRectF(0, 0, 400, 300));
    const QFont f;
    for (const char* t : {"P1", "P2", "P3", "P4"}) l.request({QPointF(200, 150), QString::fromLatin1(t), f, Qt::black, 6, false});
    l.place();
    EXPECT_EQ(l.boxes().size(), 4);
    EXPECT_FALSE(overlaps(l.boxes()));
    // The first goes where a hand would put it: up and to the right of the point.
    EXPECT_GT(l.boxes()[0].rect.left(), 200);
    EXPECT_LT(l.boxes()[0].rect.bottom(), 150);
}

TEST(LabelLayout, KeepsOffFixedTextsMarksAndTheEdge)
{
    LabelLayout l(QRectF(0, 0, 400, 300));
    const QFont f;
    const QRectF tick(210, 120, 60, 20), mark(190, 140, 20, 20);
    l.fixed(tick, QStringLiteral("10"));
    l.block(mark);
    l.request({QPointF(200, 150), QStringLiteral("vertex"), f, Qt::black, 6, false});
    l.request({QPointF(398, 2), QStringLiteral("corner"), f, Qt::black, 6, false}); // at the edge
    l.place();
    const QList<TextBox> b = l.boxes();
    ASSERT_EQ(b.size(), 3);
    for (const TextBox& t : b.mid(1)) {
        EXPECT_FALSE(t.rect.intersects(tick)) << t.text.toStdString();
        EXPECT_FALSE(t.rect.intersects(mark)) << t.text.toStdString();
        EXPECT_TRUE(QRectF(0, 0, 400, 300).contains(t.rect)) << t.text.toStdString();
    }
}

TEST(LabelLayout, ACentredLabelSitsOnItsAnchorWhenFree)
{
    LabelLayout l(QRectF(0, 0, 400, 300));
    l.request({QPointF(100, 100), QStringLiteral("0000"), QFont(), Qt::black, 8, true});
    l.place();
    EXPECT_NEAR(l.boxes()[0].rect.center().x(), 100, 0.5);
    EXPECT_NEAR(l.boxes()[0].rect.center().y(), 100, 0.5);
}

TEST(Styles, TheSubjectIsTheBoldestAndTheReferenceGrey)
{
    const QColor blue = resultHue(0);
    const Style subject = roleStyle(cg::Role::Subject, blue), result = roleStyle(cg::Role::Result, blue),
                reference = roleStyle(cg::Role::Reference, blue), ghost = roleStyle(cg::Role::Ghost, blue),
                discarded = roleStyle(cg::Role::Discarded, blue);
    for (const Style& s : {result, reference, ghost, discarded}) EXPECT_GT(subject.width, s.width);
    EXPECT_EQ(subject.colour, kSubjectColour);
    EXPECT_EQ(reference.colour, kReferenceColour);
    EXPECT_EQ(result.colour, blue);
    EXPECT_NE(ghost.dash, Qt::SolidLine);
    EXPECT_NE(discarded.dash, Qt::SolidLine);
    EXPECT_LT(discarded.width, result.width);
}

// On every step of every lesson (defaults), no two drawings of one view that a legend lists look
// alike, and a step with a subject draws it boldest.
TEST(Styles, NoTwoLegendEntriesOfAStepLookAlike)
{
    for (const Lesson& lesson : builtInCatalog().lessons) {
        cg::Recorder rec;
        lesson.program->run(lesson.program->defaults(), lesson.program->defaultScene(), rec);
        Palette palette;
        palette.assign(rec.steps());
        for (const cg::Step& s : rec.steps()) {
            const std::vector<Style> styles = palette.stepStyles(s);
            std::vector<const cg::PointsRecord*> recs;
            for (const cg::Record& r : s.records)
                if (const auto* p = std::get_if<cg::PointsRecord>(&r)) recs.push_back(p);
            ASSERT_EQ(styles.size(), recs.size());
            double boldest = 0, subject = 0;
            for (std::size_t i = 0; i < recs.size(); ++i) {
                if (recs[i]->shape == cg::Shape::Labels || recs[i]->table) continue;
                boldest = std::max(boldest, styles[i].width);
                if (recs[i]->role == cg::Role::Subject) subject = std::max(subject, styles[i].width);
                for (std::size_t j = i + 1; j < recs.size(); ++j) {
                    const bool sameClass = (recs[i]->shape == cg::Shape::Markers) == (recs[j]->shape == cg::Shape::Markers) &&
                                           (recs[i]->shape == cg::Shape::Arrows) == (recs[j]->shape == cg::Shape::Arrows) &&
                                           (recs[i]->shape == cg::Shape::Polygon) == (recs[j]->shape == cg::Shape::Polygon);
                    if (recs[j]->shape == cg::Shape::Labels || recs[i]->dim != recs[j]->dim || recs[i]->name == recs[j]->name || !sameClass)
                        continue;
                    EXPECT_FALSE(styles[i].looksLike(styles[j], recs[i]->shape == cg::Shape::Markers))
                        << lesson.id.toStdString() << " " << s.id << ": " << recs[i]->name << " and " << recs[j]->name;
                }
            }
            if (subject > 0) EXPECT_EQ(subject, boldest) << lesson.id.toStdString() << " " << s.id;
        }
    }
}

// Regression (found by the soak test): a dashed line millions of pixels long was stroked whole,
// off the device too, and a paint took seconds. What is stroked now stays within the device and
// its 32 px of room. A picture records what is drawn; an empty one is a device at the origin.
TEST(RecordPainter, ALongDashedLineIsStrokedOnlyNearTheDevice)
{
    struct Identity : Projection {
        std::optional<QPointF> point(const cg::Vec3& p) const override { return QPointF(p.x, p.y); }
        std::optional<QLineF> line(const cg::Vec3& a, const cg::Vec3& b) const override
        {
            return QLineF(a.x, a.y, b.x, b.y);
        }
    } identity;
    QPicture picture;
    QPainter p(&picture);
    LabelLayout labels(QRectF(0, 0, 1, 1));
    RecordPainter painter(p, identity, labels, QFont(), [](const std::string& t) { return QString::fromStdString(t); });
    Style dashed;
    dashed.dash = Qt::DashLine;
    painter.draw({"long", 2, {cg::Vec3{-1e7, 3, 0}, cg::Vec3{1e7, 5, 0}}, cg::Shape::Segments, cg::Role::Ghost},
                 dashed);
    p.end();
    const QRect drawn = picture.boundingRect();
    EXPECT_GE(drawn.left(), -40);
    EXPECT_LE(drawn.right(), 40);
}

namespace {

// A step with a 2 × 2 picture over (−1, −1)–(1, 1): red, green over blue, yellow; and a marker
// at (0.25, 0.25) ((0.25, −0.25) when y is down), in the green square, which must be over it.
cg::Step pictureStep(cg::ViewKind view, bool yDown)
{
    cg::Step s{"picture", "picture", {}, {}, {}, {}};
    s.options.view = view;
    s.options.yDown = yDown;
    s.records.emplace_back(cg::ImageRecord{"img", 2, 2, {0xff0000, 0x00ff00, 0x0000ff, 0xffff00}, {-1, -1, 1, 1}});
    s.records.emplace_back(cg::PointsRecord{
        "dot", 2, {cg::Vec3{0.25, yDown ? -0.25 : 0.25, 0}}, cg::Shape::Markers, cg::Role::Subject, 0, {""}});
    return s;
}

QRgb pixel(const QImage& img, QPointF at) { return img.pixel(at.toPoint()) & 0xffffff; }

} // namespace

// The fit by hand, in a 400 × 200 canvas: the picture and the origin's square, (−1, −1)–(1, 1),
// with 4 % more on each side is 2.16 units; the height less two 16 px margins holds 168 px, so
// 77.78 px a unit about the centre (200, 100), the legend being free in a corner. A quadrant's
// centre is 38.9 px from the middle. Row 0 is at the top whether y is up or down.
TEST(PlaneView, DrawsAPictureUnderItsPointsWithRowZeroOnTop)
{
    const double u = 168 / 2.16 / 2; // half a unit, in pixels
    const QPointF tl(200 - u, 100 - u), tr(200 + u, 100 - u), bl(200 - u, 100 + u), br(200 + u, 100 + u);
    for (const auto& [view, yDown] :
         {std::pair{cg::ViewKind::Plane, false}, {cg::ViewKind::Space, false}, {cg::ViewKind::Plane, true}}) {
        const cg::Step step = pictureStep(view, yDown);
        PlaneView v;
        v.resize(400, 200);
        v.setLessonSteps({step}, [](const cg::Step&, const QString& n) { return n; });
        v.setStep(&step, [](const QString& n) { return n; });
        const QPointF topRight = v.toScreen({0.5, yDown ? -0.5 : 0.5});
        EXPECT_NEAR(topRight.x(), tr.x(), 0.01);
        EXPECT_NEAR(topRight.y(), tr.y(), 0.01);
        QImage img(400, 200, QImage::Format_RGB32);
        v.render(&img);
        EXPECT_EQ(pixel(img, tl), 0xff0000u) << yDown;
        EXPECT_EQ(pixel(img, tr), 0x00ff00u) << yDown;
        EXPECT_EQ(pixel(img, bl), 0x0000ffu) << yDown;
        EXPECT_EQ(pixel(img, br), 0xffff00u) << yDown;
        EXPECT_EQ(pixel(img, v.toScreen({0.25, yDown ? -0.25 : 0.25})), kSubjectColour.rgb() & 0xffffff) << yDown;
        // The legend's swatch is the picture, small: its red and its yellow are there.
        const QImage legend = img.copy(v.legendRect().toRect());
        bool red = false, yellow = false;
        for (int y = 0; y < legend.height(); ++y)
            for (int x = 0; x < legend.width(); ++x)
                red |= pixel(legend, {double(x), double(y)}) == 0xff0000,
                    yellow |= pixel(legend, {double(x), double(y)}) == 0xffff00;
        EXPECT_TRUE(red && yellow) << yDown;
        EXPECT_FALSE(v.legendRect().intersects(v.onScreen({-1, -1, 1, 1}))) << yDown;
    }
}

// A picture as wide as the canvas leaves no corner free: the legend goes beside or above it.
TEST(PlaneView, TheLegendKeepsOffAWidePicture)
{
    cg::Step step = pictureStep(cg::ViewKind::Plane, false);
    std::get<cg::ImageRecord>(step.records[0]).at = {-2, -1, 2, 1};
    PlaneView v;
    v.resize(400, 200);
    v.setLessonSteps({step}, [](const cg::Step&, const QString& n) { return n; });
    v.setStep(&step, [](const QString& n) { return n; });
    QImage img(400, 200, QImage::Format_RGB32);
    v.render(&img);
    ASSERT_FALSE(v.legendRect().isNull());
    EXPECT_FALSE(v.legendRect().intersects(v.onScreen({-2, -1, 2, 1})));
}

// Zoomed in 95,000 times about the middle, one picture pixel is millions of screen pixels wide:
// the four squares still meet at the middle.
TEST(PlaneView, APictureZoomedFarInStillMeetsAtItsMiddle)
{
    const cg::Step step = pictureStep(cg::ViewKind::Plane, false);
    PlaneView v;
    v.resize(400, 200);
    v.setLessonSteps({step}, [](const cg::Step&, const QString& n) { return n; });
    v.setStep(&step, [](const QString& n) { return n; });
    // The wheel, turned 82 notches (1.15 each) at the middle.
    QWheelEvent wheel({200, 100}, {200, 100}, {}, {0, 120 * 82}, Qt::NoButton, {}, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&v, &wheel);
    ASSERT_NEAR(v.toScreen({0, 0}).x(), 200, 1e-6);
    ASSERT_NEAR(v.toScreen({0, 0}).y(), 100, 1e-6);
    QImage img(400, 200, QImage::Format_RGB32);
    v.render(&img);
    EXPECT_EQ(pixel(img, {197.5, 97.5}), 0xff0000u);
    EXPECT_EQ(pixel(img, {202.5, 97.5}), 0x00ff00u);
    EXPECT_EQ(pixel(img, {197.5, 102.5}), 0x0000ffu);
    EXPECT_EQ(pixel(img, {202.5, 102.5}), 0xffff00u);
}

TEST(Typeset, FormulasWithMatricesOrVectorsArePictures)
{
    EXPECT_TRUE(isTypesetFormula(QStringLiteral("[[1, 0], [0, 1]]")));
    EXPECT_TRUE(isTypesetFormula(QStringLiteral("[x y] · R = (x cos θ − y sin θ, x sin θ + y cos θ)")));
    EXPECT_FALSE(isTypesetFormula(QStringLiteral("p' = p · M")));
    EXPECT_FALSE(isTypesetFormula(QStringLiteral("{\"window\": [0, 0, 4, 3]}"))); // JSON, not maths
}

TEST(Typeset, ANarrowColumnSplitsAFormulaAtItsEqualsSigns)
{
    const QFont f;
    const QString formula = QStringLiteral("T = T1·T2 = [[cos θ, sin θ, 0], [−sin θ, cos θ, 0], [L, M, 1]] = [[1, 0, 0], [0, 1, 0], [3, 2, 1]]");
    const QImage wide = renderFormula(formula, f, 2000, 1), narrow = renderFormula(formula, f, 260, 1);
    EXPECT_LE(narrow.width(), 262);
    EXPECT_GT(narrow.height(), wide.height()); // more than one line
    // At 2 device pixels per pixel the picture has twice the pixels, and the same size on screen.
    const QImage sharp = renderFormula(formula, f, 2000, 2);
    EXPECT_NEAR(sharp.width() / sharp.devicePixelRatio(), wide.width(), 2);
}

TEST(Typeset, TuplesAndShortFormulasStayWhole)
{
    EXPECT_EQ(keepTogether(QStringLiteral("goes to (0.366, 1.366) now")),
              QStringLiteral("goes to (0.366,") + kNbsp + QStringLiteral("1.366) now"));
    EXPECT_EQ(keepTogether(QStringLiteral("set θ = 90 and")), QStringLiteral("set θ") + kNbsp + u'=' + kNbsp + QStringLiteral("90 and"));
    // A Thai word keeps the symbol after it; English words do not need it.
    EXPECT_EQ(keepTogether(QStringLiteral("หมุนรอบแกน X แล้ว")), QStringLiteral("หมุนรอบแกน") + kNbsp + QStringLiteral("X แล้ว"));
    EXPECT_EQ(keepTogether(QStringLiteral("about the X axis")), QStringLiteral("about the X axis"));
    // A slash keeps its two sides; in a Thai line a negative number keeps its sign (libthai
    // would break after U+2212) and a fraction its slash; "ๆ" keeps its word.
    constexpr QChar wj(0x2060);
    EXPECT_EQ(keepTogether(QStringLiteral("d·ye/ze")), QStringLiteral("d·ye/") + wj + QStringLiteral("ze"));
    EXPECT_EQ(keepTogether(QStringLiteral("ไปที่ −8.45"), true), QStringLiteral("ไปที่") + kNbsp + QStringLiteral("-8.45"));
    EXPECT_EQ(keepTogether(QStringLiteral("−8.45"), false), QStringLiteral("−8.45"));
    EXPECT_EQ(keepTogether(QStringLiteral("ค่า 4/640"), true), QStringLiteral("ค่า 4") + kNbsp + u'/' + kNbsp + QStringLiteral("640"));
    EXPECT_EQ(keepTogether(QStringLiteral("ตรง ๆ")), QStringLiteral("ตรง") + kNbsp + QChar(0x0e46));
    EXPECT_EQ(keepTogether(QStringLiteral("IBM PC")), QStringLiteral("IBM") + kNbsp + QStringLiteral("PC"));
    // A sign between two Thai words is bound to both: no line starts with "+ หมายถึง".
    EXPECT_EQ(keepTogether(QStringLiteral("โดย + หมายถึง OR"), true),
              QStringLiteral("โดย") + kNbsp + u'+' + kNbsp + QStringLiteral("หมายถึง") + kNbsp + QStringLiteral("OR"));
}

TEST(Typeset, ALongChainBreaksOnlyAfterItsOutermostSigns)
{
    // Four products glued by the rules for short signs would be one unbreakable 45-character
    // word, cut anywhere; it opens after each "+", never inside a product or its brackets.
    const QString s = keepTogether(QStringLiteral("T(1)·T(2) + B(1)·B(2) + R(1)·R(2) + L(1)·L(2), where"));
    EXPECT_EQ(s, QStringLiteral("T(1)·T(2)") + kNbsp + QStringLiteral("+ B(1)·B(2)") + kNbsp + QStringLiteral("+ R(1)·R(2)") +
                     kNbsp + QStringLiteral("+ L(1)·L(2), where"));
    // A short one stays whole.
    EXPECT_EQ(keepTogether(QStringLiteral("x + L")), QStringLiteral("x") + kNbsp + u'+' + kNbsp + u'L');
}

// Regression (L11 at 1440×900): a long formula in a code span broke inside "(R̂ · V̂)^n"; it may
// open only after "=" and after the "+" of its outer two levels, every other space kept.
TEST(Typeset, ALongCodeFormulaOpensAfterItsOuterSums)
{
    const Typeset t =
        typesetMarkdown(QStringLiteral("`I = Ia·ka + Ip·(kd·(L\u0302 · N\u0302) + ks·(R\u0302 · V\u0302)^n) / (r + k)`\n"), QFont(), 300, 1);
    const QString nb(kNbsp);
    EXPECT_TRUE(t.images.empty());
    EXPECT_TRUE(t.markdown.contains(QStringLiteral("`I = Ia·ka") + nb + QStringLiteral("+ Ip·(kd·(L\u0302") + nb + QStringLiteral("·") + nb +
                                    QStringLiteral("N\u0302)") + nb + QStringLiteral("+ ks·(R\u0302") + nb + QStringLiteral("·") + nb +
                                    QStringLiteral("V\u0302)^n)") + nb + QStringLiteral("/") + nb + QStringLiteral("(r") + nb + QStringLiteral("+") + nb +
                                    QStringLiteral("k)`")))
        << t.markdown.toStdString();
    // A tuple opens at its commas only (L04's rotated point broke after a "+" in a coordinate).
    const Typeset tuple = typesetMarkdown(QStringLiteral("`(x cos α \u2212 y sin α, x sin α + y cos α, z)`\n"), QFont(), 300, 1);
    EXPECT_TRUE(tuple.markdown.contains(QStringLiteral("α,") + u' ' + QStringLiteral("x") + nb + QStringLiteral("sin") + nb + QStringLiteral("α") + nb +
                                        QStringLiteral("+") + nb + QStringLiteral("y")))
        << tuple.markdown.toStdString();
}

TEST(Typeset, CodeAndFormulasBecomePicturesInTheMarkdown)
{
    const Typeset t = typesetMarkdown(QStringLiteral("S = `[[sx, 0], [0, sy]]` and `p' = p · M`\n"), QFont(), 300, 2);
    ASSERT_EQ(t.images.size(), 1u);
    // The name and its sign go into the picture with the matrix, so that "S =" never ends a line;
    // a matrix of several rows stands on a line of its own.
    EXPECT_TRUE(t.markdown.startsWith(QLatin1String("\n\n![=](formula:0)\n\n"))) << t.markdown.toStdString();
    // A row vector stays in its sentence.
    const Typeset row = typesetMarkdown(QStringLiteral("the point `[x y 1]` moves\n"), QFont(), 300, 2);
    EXPECT_TRUE(row.markdown.startsWith(QLatin1String("the point ![=](formula:0) moves"))) << row.markdown.toStdString();
    EXPECT_TRUE(t.markdown.contains(QStringLiteral("`p'") + kNbsp + u'=')) << t.markdown.toStdString();
}

} // namespace cgstep

// A scene 2e7 across once drew a ground grid of a million lines, and the window hung.
TEST(SpaceViewGround, TheGridHasAboutTheSameNumberOfLinesAtAnySize)
{
    EXPECT_EQ(cgstep::groundStep(5), 1);
    EXPECT_EQ(cgstep::groundStep(25), 2);
    EXPECT_EQ(cgstep::groundStep(60), 5);
    EXPECT_EQ(cgstep::groundStep(2e7), 2e6);
    for (double r : {1.0, 7.0, 33.0, 480.0, 2e7, 1e12}) EXPECT_LE(0.6 * r / cgstep::groundStep(r), 15) << r;
}
