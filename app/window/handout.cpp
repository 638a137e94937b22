#include "window/handout.hpp"

#include "panels/matrix_panel.hpp"
#include "panels/text_panel.hpp"
#include "session/language.hpp"
#include "session/lesson_session.hpp"
#include "views/chart_view.hpp"
#include "views/step_view.hpp"
#include "window/export.hpp"
#include "window/main_window.hpp"

#include <QCoreApplication>
#include <QDate>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QPageLayout>
#include <QPainter>
#include <QPalette>
#include <QPdfWriter>

#include <algorithm>
#include <memory>
#include <climits>

namespace cgstep {

namespace {

constexpr double kMarginMm = 12;

// The application's font (its Latin and Thai families, set once by setUpApplicationLook) at a size.
QFont font(double points, bool bold = false)
{
    QFont f;
    f.setPointSizeF(points);
    f.setBold(bold);
    return f;
}

// The date as the handout's language writes it ("17 ธันวาคม 2569" in Thai: the Buddhist era).
QString today(const QString& lang)
{
    const QDate d = QDate::currentDate();
    if (lang == QLatin1String("th"))
        return QStringLiteral("%1 %2 %3").arg(d.day()).arg(QLocale(QLocale::Thai, QLocale::Thailand).monthName(d.month())).arg(d.year() + 543);
    return QLocale(QLocale::English, QLocale::UnitedKingdom).toString(d, QStringLiteral("d MMMM yyyy"));
}

// A widget of the window drawn at its place: `origin` is the top left of what is drawn, in
// window coordinates, and the painter is already scaled to the page.
void drawWidget(QPainter& p, QWidget* w, QWidget* window, QPoint origin, StepView* view = nullptr)
{
    if (!w || !w->isVisible() || w->width() <= 0 || w->height() <= 0) return;
    const QPoint at = w->mapTo(window, QPoint(0, 0)) - origin;
    p.save();
    p.translate(at);
    p.setClipRect(QRect(QPoint(0, 0), w->size()));
    if (view)
        view->drawVector(&p);
    else
        w->render(&p, {}, {}, QWidget::DrawChildren);
    p.restore();
}

QRect placeIn(QWidget* w, QWidget* window)
{
    return QRect(w->mapTo(window, QPoint(0, 0)), w->size());
}

class Pages {
public:
    // The page's painter is the chart's kind (ChartView::pagePainter), so that a chart draws
    // itself onto the page as lines and text.
    explicit Pages(QPdfWriter& writer) : writer_(writer), owned_(ChartView::pagePainter(&writer)), painter_(*owned_) {}
    QPainter& painter() { return painter_; }
    bool ok() const { return painter_.isActive(); }
    // The printable part of the page, in device units.
    QRect content() const { return QRect(0, 0, writer_.width(), writer_.height()); }
    void next()
    {
        if (count_ > 0) writer_.newPage();
        ++count_;
    }
    int count() const { return count_; }
    void footer(const QString& left)
    {
        const QRect r = content();
        painter_.setFont(font(8));
        painter_.setPen(QColor(0x60, 0x60, 0x60));
        const int h = painter_.fontMetrics().height();
        const QRect line(r.left(), r.bottom() - h, r.width(), h);
        painter_.drawText(line, Qt::AlignLeft | Qt::AlignVCenter, left);
        painter_.drawText(line, Qt::AlignRight | Qt::AlignVCenter, QCoreApplication::translate("Handout", "page %1").arg(count_));
    }
    int footerHeight() { painter_.setFont(font(8)); return painter_.fontMetrics().height() * 2; }

private:
    QPdfWriter& writer_;
    ChartView::PagePainter owned_;
    QPainter& painter_;
    int count_ = 0;
};

void titlePage(Pages& pages, const Lesson& lesson, LessonSession& s, const QString& lang)
{
    pages.next();
    QPainter& p = pages.painter();
    const QRect r = pages.content();
    int y = r.top() + r.height() / 8;
    auto line = [&](const QString& text, const QFont& f, QColor colour = Qt::black) {
        p.setFont(f);
        p.setPen(colour);
        const QRect box = p.boundingRect(QRect(r.left(), y, r.width(), r.height()), Qt::AlignLeft | Qt::TextWordWrap, text);
        p.drawText(box, Qt::AlignLeft | Qt::TextWordWrap, text);
        y = box.bottom() + p.fontMetrics().height() / 2;
    };
    line(QStringLiteral("%1 · %2").arg(lesson.id, lesson.title(lang)), font(26, true));
    //: The handout's title page: the thesis's sections this lesson covers.
    line(QCoreApplication::translate("Handout", "The thesis: %1").arg(lesson.thesis.value(lang)), font(13), QColor(0x40, 0x40, 0x40));
    //: The thesis the lessons follow: its Thai title and where it was written.
    line(QCoreApplication::translate("Handout", "Computer graphics (คอมพิวเตอร์กราฟิก), KMITL, 1988"), font(11), QColor(0x40, 0x40, 0x40));
    line(today(lang), font(11), QColor(0x40, 0x40, 0x40));
    y += p.fontMetrics().height();
    //: The handout's title page: the heading over the list of the lesson's steps.
    line(QCoreApplication::translate("Handout", "Steps"), font(14, true));
    // The steps in columns when they are many.
    p.setFont(font(10));
    const int rowH = p.fontMetrics().height() * 5 / 4;
    const int rows = std::max(1, (r.bottom() - pages.footerHeight() - y) / rowH);
    const int columns = (s.stepCount() + rows - 1) / rows;
    const int colW = r.width() / std::max(1, columns);
    p.setFont(font(10));
    p.setPen(Qt::black);
    for (int i = 0; i < s.stepCount(); ++i) {
        const QRect cell(r.left() + (i / rows) * colW, y + (i % rows) * rowH, colW - rowH, rowH);
        p.drawText(cell, Qt::AlignLeft | Qt::AlignVCenter,
                   p.fontMetrics().elidedText(QStringLiteral("%1. %2").arg(i + 1).arg(s.stepTitle(i)), Qt::ElideRight, cell.width()));
    }
    pages.footer(QStringLiteral("cgstep · %1").arg(lesson.id));
}

// One page: the step's title over the window's text, views and values, scaled to the page.
void stepPage(Pages& pages, MainWindow& window, const Lesson& lesson, int index)
{
    LessonSession& s = *window.session();
    pages.next();
    QPainter& p = pages.painter();
    const QRect r = pages.content();
    p.setFont(font(13, true));
    p.setPen(Qt::black);
    const QString heading = QStringLiteral("%1 · %2 / %3  %4").arg(lesson.id).arg(index + 1).arg(s.stepCount()).arg(s.stepTitle(index));
    const int headH = p.fontMetrics().height() * 3 / 2;
    p.drawText(QRect(r.left(), r.top(), r.width(), headH), Qt::AlignLeft | Qt::AlignTop,
               p.fontMetrics().elidedText(heading, Qt::ElideRight, r.width()));

    // What a reader of the step needs: its text, the views it shows, its matrices and values.
    QWidget* parts[] = {window.textPanel(), window.matrixPanel()};
    QRect views;
    for (StepView* v : window.stepViews())
        if (v->widget()->isVisible()) views |= placeIn(v->widget(), &window);
    // Each column starts at the top of the page: the views keep their places among themselves,
    // the text and the values move up (the lesson list over the text is not printed).
    int left = views.isEmpty() ? INT_MAX : views.left(), right = views.isEmpty() ? INT_MIN : views.right();
    int height = views.height();
    for (QWidget* w : parts)
        if (w->isVisible()) {
            const QRect at = placeIn(w, &window);
            left = std::min(left, at.left());
            right = std::max(right, at.right());
            height = std::max(height, at.height());
        }
    if (left > right || height <= 0) return;
    const QSize area(right - left + 1, height);
    const QRect target(r.left(), r.top() + headH, r.width(), r.height() - headH - pages.footerHeight());
    const double k = std::min(double(target.width()) / area.width(), double(target.height()) / area.height());
    p.save();
    p.translate(target.topLeft());
    p.scale(k, k);
    for (QWidget* w : parts) drawWidget(p, w, &window, QPoint(left, placeIn(w, &window).top()));
    for (StepView* v : window.stepViews())
        if (v->widget()->isVisible()) {
            v->prepareGrab(1);
            drawWidget(p, v->widget(), &window, QPoint(left, views.top()), v);
            p.setPen(QPen(QColor(0xc8, 0xc8, 0xc8), 1));
            p.setBrush(Qt::NoBrush);
            p.drawRect(placeIn(v->widget(), &window).translated(-left, -views.top()));
        }
    p.restore();
    pages.footer(QStringLiteral("cgstep · %1 · %2").arg(lesson.id, lesson.title(Language::instance().current())));
}

// Thai fonts of the Tlwg family (Waree, Loma) draw a lowered or shifted tone mark with a glyph
// they reach through the Private Use Area (U+F700…U+F71A, the convention of Thai fonts since
// Windows 95), and Qt's ToUnicode maps those glyphs back to it: copied text then loses its marks.
// Each such entry of the (uncompressed) ToUnicode maps is given its Thai character back; the
// entries keep their length, so the file's offsets stay right.
QByteArray thaiForPrivateUse(int code)
{
    static const char16_t kThai[] = {0x0E10, 0x0E34, 0x0E35, 0x0E36, 0x0E37, 0x0E48, 0x0E49, 0x0E4A, 0x0E4B,
                                     0x0E4C, 0x0E48, 0x0E49, 0x0E4A, 0x0E4B, 0x0E4C, 0x0E0D, 0x0E31, 0x0E4D,
                                     0x0E47, 0x0E48, 0x0E49, 0x0E4A, 0x0E4B, 0x0E4C, 0x0E38, 0x0E39, 0x0E3A};
    if (code < 0xF700 || code > 0xF71A) return {};
    return QByteArray::number(static_cast<int>(kThai[code - 0xF700]), 16).toUpper().rightJustified(4, '0');
}

bool restoreThaiMarksInFile(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadWrite)) return false;
    const QByteArray before = f.readAll();
    const QByteArray pdf = restoreThaiMarks(before);
    if (pdf == before) return true;
    return f.seek(0) && f.write(pdf) == pdf.size();
}

} // namespace

QByteArray restoreThaiMarks(QByteArray pdf)
{
    for (qsizetype at = 0; (at = pdf.indexOf("begincmap", at)) >= 0;) {
        const qsizetype end = pdf.indexOf("endcmap", at);
        if (end < 0) break;
        for (qsizetype i = at; (i = pdf.indexOf("<F7", i)) >= 0 && i < end; i += 6) {
            if (i + 5 >= pdf.size() || pdf[i + 5] != '>') continue;
            bool ok = false;
            const QByteArray thai = thaiForPrivateUse(pdf.mid(i + 1, 4).toInt(&ok, 16));
            if (!ok || thai.isEmpty()) continue;
            pdf.replace(i + 1, 4, thai);
        }
        at = end;
    }
    return pdf;
}

int writeHandout(MainWindow& window, const std::vector<const Lesson*>& lessons, const HandoutOptions& options,
                 QString* error)
{
    if (const QString dir = QFileInfo(options.file).absolutePath(); !QDir().mkpath(dir)) {
        *error = QCoreApplication::translate("Export", "cannot create the folder %1").arg(dir);
        return -1;
    }
    QPdfWriter writer(options.file);
    // The widgets' own resolution, so that their fonts keep their size beside their lines (the
    // page stays vector: the resolution only sets the units of the painter).
    writer.setResolution(window.logicalDpiX());
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Landscape,
                                     QMarginsF(kMarginMm, kMarginMm, kMarginMm, kMarginMm), QPageLayout::Millimeter));
    writer.setCreator(QStringLiteral("cgstep"));
    ExportOptions look;
    look.lang = options.lang;
    look.size = options.window;
    // The document's title is written when painting begins, so it is set before.
    if (lessons.size() == 1)
        writer.setTitle(QStringLiteral("%1 · %2").arg(lessons.front()->id, lessons.front()->title(options.lang)));
    int pages = 0;
    // Paper is white: the panels' window grey is left off the page.
    const QPalette screen = window.palette();
    QPalette paper = screen;
    paper.setColor(QPalette::Window, Qt::white);
    window.setPalette(paper);
    {
        Pages out(writer);
        if (!out.ok()) {
            window.setPalette(screen);
            *error = QCoreApplication::translate("Export", "cannot write %1").arg(options.file);
            return -1;
        }
        for (const Lesson* lesson : lessons) {
            WindowForExport dressed(window, *lesson, look);
            titlePage(out, *lesson, *window.session(), options.lang);
            for (int i = 0; i < window.session()->stepCount(); ++i) {
                dressed.showStep(i); // laid out as the screenshot would be
                stepPage(out, window, *lesson, i);
            }
        }
        pages = out.count();
    }
    window.setPalette(screen);
    if (!restoreThaiMarksInFile(options.file)) {
        *error = QCoreApplication::translate("Export", "cannot write %1").arg(options.file);
        return -1;
    }
    return pages;
}

} // namespace cgstep
