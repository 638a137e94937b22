#include "panels/matrix_panel.hpp"

#include "panels/rich_label.hpp"
#include "panels/typeset.hpp"
#include "session/lesson_text.hpp"
#include "session/number_format.hpp"

#include <QEvent>
#include <QLabel>
#include <QPainter>
#include <QTextDocument>
#include <QVBoxLayout>

namespace cgstep {

QString headText(const cg::MatrixRecord& m, const QString& symbol);

namespace {
constexpr double kGap = 12, kIndent = 22;
const QColor kCaption(0x55, 0x55, 0x55);
const QColor kSymbol(0x1f, 0x4e, 0x79);
} // namespace

MatrixView::MatrixView(const cg::MatrixRecord& m, const QString& caption, const QString& symbol, QWidget* parent)
    : QWidget(parent), m_(m), caption_(caption), symbol_(symbol)
{
    for (double v : m.values) numbers_ << formatNumber(v);
    for (const auto& s : m.symbolic) symbols_ << QString::fromStdString(s);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    setAvailableWidth(100000);
}

QStringList MatrixView::shownNumbers() const { return numbers_; }

QString MatrixView::shownText() const { return caption_ + u'\n' + headText(m_, symbol_) + u'\n' + symbols_.join(u' '); }

QFont MatrixView::numberFont() const
{
    QFont f(QStringLiteral("DejaVu Sans Mono"));
    f.setStyleHint(QFont::Monospace);
    f.setPointSizeF(font().pointSizeF());
    return f;
}

QFont MatrixView::symbolFont() const
{
    QFont f = font();
    f.setPointSizeF(font().pointSizeF() * 0.92); // symbolic entries run long: "L cos θ − M sin θ − L"
    return f;
}

QFont MatrixView::captionFont() const
{
    QFont f = font();
    f.setPointSizeF(font().pointSizeF() * 0.9);
    return f;
}

// The caption wraps to the panel's width rather than losing its end.
double MatrixView::captionHeight() const
{
    const QRectF r = QFontMetricsF(captionFont()).boundingRect(QRectF(0, 0, std::max(40, captionWidth_), 1e5),
                                                               Qt::TextWordWrap, caption_);
    return r.height() + 4;
}

const MatrixView::Grids& MatrixView::grids() const
{
    if (!grids_ || gridsFont_ != font()) {
        grids_ = Grids{MatrixGrid(numbers_, m_.rows, m_.cols, numberFont(), true, QColor(0x10, 0x10, 0x10)),
                       symbols_.isEmpty() ? MatrixGrid() : MatrixGrid(symbols_, m_.rows, m_.cols, symbolFont(), false, kSymbol)};
        gridsFont_ = font();
    }
    return *grids_;
}

// "T1" or, for a product, "T = T1 · T2 · T3"; `symbol` when the lesson writes the name another way.
QString headText(const cg::MatrixRecord& m, const QString& symbol)
{
    QString left = symbol.isEmpty() ? QString::fromStdString(m.name) : symbol;
    if (m.isProduct()) {
        QStringList f;
        for (const auto& n : m.factors) f << QString::fromStdString(n);
        left += QStringLiteral(" = ") + f.join(QStringLiteral(" \u00b7 "));
    }
    return left;
}

QFont MatrixView::headFont() const
{
    QFont bold = font();
    bold.setBold(true);
    return bold;
}

double MatrixView::leftWidth() const
{
    return QFontMetricsF(headFont()).horizontalAdvance(headText(m_, symbol_) + QStringLiteral(" = "));
}

double MatrixView::wideWidth() const
{
    const MatrixGrid& n = numberGrid();
    if (symbols_.isEmpty()) return leftWidth() + n.width();
    return leftWidth() + symbolGrid().width() + 3 * kGap + n.width();
}

double MatrixView::narrowWidth() const
{
    // Name on its own line; below it "= symbols" and "= numbers", indented by the "= ".
    double w = numberGrid().width();
    if (!symbols_.isEmpty()) w = std::max(w, symbolGrid().width());
    return std::max(kIndent + w, QFontMetricsF(headFont()).horizontalAdvance(headText(m_, symbol_)));
}

// "T1 = [symbols]" on one row, "= [numbers]" under the symbols: for a matrix with symbols when
// the three do not fit on one row.
double MatrixView::halfWidth() const
{
    return leftWidth() + std::max(symbolGrid().width(), numberGrid().width());
}

int MatrixView::heightFor(Layout layout) const
{
    const MatrixGrid& n = numberGrid();
    const double s = symbols_.isEmpty() ? 0 : symbolGrid().height();
    double h = captionHeight();
    switch (layout) {
    case Layout::Wide: h += std::max(s, n.height()); break;
    case Layout::Half: h += s + kGap + n.height(); break;
    case Layout::Stacked: h += QFontMetricsF(headFont()).height() + 4 + (s > 0 ? s + kGap : 0) + n.height(); break;
    }
    return static_cast<int>(std::ceil(h + 12));
}

void MatrixView::setAvailableWidth(int w)
{
    captionWidth_ = w;
    // As compact as the width allows: one row, then the numbers under the symbols, then stacked.
    layout_ = wideWidth() + 8 <= w ? Layout::Wide : !symbols_.isEmpty() && halfWidth() + 8 <= w ? Layout::Half : Layout::Stacked;
    const double need = layout_ == Layout::Wide ? wideWidth() : layout_ == Layout::Half ? halfWidth() : narrowWidth();
    size_ = QSize(static_cast<int>(std::ceil(need)) + 8, heightFor(layout_));
    setMinimumSize(size_);
    setMaximumHeight(size_.height());
    updateGeometry();
    update();
}

void MatrixView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    p.setFont(captionFont());
    p.setPen(kCaption);
    p.drawText(QRectF(0, 0, std::max(40, captionWidth_), captionHeight()), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap | Qt::TextDontClip,
               caption_);

    const MatrixGrid& n = numberGrid();
    const bool hasSym = !symbols_.isEmpty();
    const MatrixGrid& s = symbolGrid();
    double y = captionHeight() + 4;
    auto equals = [&](double x, double top, double h) {
        p.setFont(headFont());
        p.setPen(QColor(0x10, 0x10, 0x10));
        p.drawText(QRectF(x, top, kIndent, h), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextDontClip, QStringLiteral("="));
    };

    if (layout_ == Layout::Half) {
        // Row 1: "T1 = [symbols]"; row 2: "= [numbers]", the sign under the first one.
        p.setFont(headFont());
        p.setPen(QColor(0x10, 0x10, 0x10));
        p.drawText(QRectF(0, y, leftWidth(), s.height()), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextDontClip,
                   headText(m_, symbol_) + QStringLiteral(" ="));
        s.paint(p, QPointF(leftWidth(), y));
        y += s.height() + kGap;
        const double sign = leftWidth() - QFontMetricsF(headFont()).horizontalAdvance(QStringLiteral("= "));
        equals(sign, y, n.height());
        n.paint(p, QPointF(leftWidth(), y));
        return;
    }
    if (layout_ == Layout::Wide) {
        const double rowsH = std::max(hasSym ? s.height() : 0.0, n.height());
        p.setFont(headFont());
        p.setPen(QColor(0x10, 0x10, 0x10));
        p.drawText(QRectF(0, y, leftWidth(), rowsH), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextDontClip,
                   headText(m_, symbol_) + QStringLiteral(" ="));
        double x = leftWidth();
        if (hasSym) {
            s.paint(p, QPointF(x, y + (rowsH - s.height()) / 2));
            x += s.width() + kGap;
            equals(x, y, rowsH);
            x += 2 * kGap;
        }
        n.paint(p, QPointF(x, y + (rowsH - n.height()) / 2));
        return;
    }
    const double headH = QFontMetricsF(headFont()).height();
    p.setFont(headFont());
    p.setPen(QColor(0x10, 0x10, 0x10));
    p.drawText(QRectF(0, y, width(), headH), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextDontClip, headText(m_, symbol_));
    y += headH + 4;
    if (hasSym) {
        equals(0, y, s.height());
        s.paint(p, QPointF(kIndent, y));
        y += s.height() + kGap;
    }
    equals(0, y, n.height());
    n.paint(p, QPointF(kIndent, y));
}

// A points record as a table, one row per point, "—" for a point with no value; the columns
// are named by the label NAME.columns ("Xe, Ye, Ze") or x, y, z.
static QString pointsTable(const cg::PointsRecord& t, const MatrixPanel::LabelFor& label)
{
    const QString name = QString::fromStdString(t.name);
    QStringList cols = label(name + QStringLiteral(".columns")).split(QStringLiteral(", "));
    if (cols.size() != t.dim) cols = t.dim == 3 ? QStringList{"x", "y", "z"} : QStringList{"x", "y"};
    QString html = QStringLiteral("<b>%1</b><table cellspacing='0' cellpadding='2'><tr><th align='right'>#</th>")
                       .arg(label(name).toHtmlEscaped());
    for (const QString& c : cols)
        html += QStringLiteral("<th align='right'>&nbsp;&nbsp;%1</th>").arg(c.toHtmlEscaped());
    html += QStringLiteral("</tr>");
    // Rows are numbered from 0 as the vertices are, unless the lesson names them ("u, v, n, l").
    const QString rowKey = name + QStringLiteral(".rows");
    QStringList rows = label(rowKey) == rowKey ? QStringList{} : label(rowKey).split(QStringLiteral(", "));
    for (std::size_t i = 0; i < t.points.size(); ++i) {
        html += QStringLiteral("<tr><td align='right'>%1</td>")
                    .arg(i < static_cast<std::size_t>(rows.size()) ? rows[static_cast<qsizetype>(i)].toHtmlEscaped()
                                                                  : QString::number(i));
        const auto& q = t.points[i];
        const double v[3] = {q ? q->x : 0, q ? q->y : 0, q ? q->z : 0};
        for (int k = 0; k < t.dim; ++k)
            html += QStringLiteral("<td align='right'>&nbsp;&nbsp;%1</td>")
                        .arg(q ? formatNumber(v[k]) : QStringLiteral("\u2014"));
        html += QStringLiteral("</tr>");
    }
    return html + QStringLiteral("</table>");
}

// A decision is a row of a table when the lesson names the columns of its test
// (test.TEST.columns: "#, P1, P2, …"), one per input in order and the last for the outcome.
static bool isTableRow(const cg::DecisionRecord& d, const MatrixPanel::LabelFor& label)
{
    const QString key = QStringLiteral("test.%1.columns").arg(QString::fromStdString(d.test));
    return label(key) != key;
}

static QString decisionTableHead(const cg::DecisionRecord& d, const MatrixPanel::LabelFor& label)
{
    QString html = QStringLiteral("<table cellspacing='0' cellpadding='3'><tr>");
    for (const QString& c : label(QStringLiteral("test.%1.columns").arg(QString::fromStdString(d.test))).split(QStringLiteral(", ")))
        html += QStringLiteral("<th align='left'>%1</th>").arg(c.toHtmlEscaped());
    return html + QStringLiteral("</tr>");
}

// The inputs in order, then the outcome in bold; the first cell links to the step it was decided on.
static QString decisionTableRow(const cg::DecisionRecord& d, const MatrixPanel::LabelFor& label)
{
    QString html = QStringLiteral("<tr>");
    bool first = true;
    for (const auto& [k, v] : d.inputs) {
        QString cell = formatValue(v).toHtmlEscaped();
        if (first && !d.link.empty())
            cell = QStringLiteral("<a href='step:%1'>%2</a>").arg(QString::fromStdString(d.link).toHtmlEscaped(), cell);
        html += QStringLiteral("<td>%1</td>").arg(cell);
        first = false;
    }
    const QString outcome = label(QStringLiteral("outcome.") + QString::fromStdString(d.outcome));
    return html + QStringLiteral("<td><b>%1</b></td></tr>").arg(outcome.toHtmlEscaped());
}

MatrixPanel::MatrixPanel(QWidget* parent) : QWidget(parent)
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(8, 8, 8, 8);
    outer->setSpacing(10);
    // Scalars are what the matrices are built from, so they come first; decisions conclude.
    auto richLabel = [this] {
        auto* l = new RichLabel(this);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        return l;
    };
    scalars_ = richLabel();
    outer->addWidget(scalars_);
    matrices_ = new QVBoxLayout;
    matrices_->setSpacing(14);
    outer->addLayout(matrices_);
    values_ = richLabel();
    values_->setTextInteractionFlags(Qt::LinksAccessibleByMouse | Qt::LinksAccessibleByKeyboard);
    connect(values_, &QLabel::linkActivated, this, [this](const QString& link) {
        if (link.startsWith(QLatin1String("step:"))) emit stepLinkActivated(link.mid(5));
    });
    outer->addWidget(values_);
    empty_ = new QLabel(this);
    empty_->setWordWrap(true);
    empty_->setStyleSheet(QStringLiteral("color: #777"));
    outer->addWidget(empty_);
    outer->addStretch(1);
    retranslate();
}

void MatrixPanel::setStep(const cg::Step* step, const LabelFor& label)
{
    while (QLayoutItem* item = matrices_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    QStringList scalars, lines;
    int count = 0;
    qsizetype tableAt = -1; // the decision table being filled, in `lines`
    std::string tableTest;
    QList<qsizetype> tables;
    if (step) {
        for (const cg::Record& r : step->records) {
            if (const auto* m = std::get_if<cg::MatrixRecord>(&r)) {
                // A name the lesson writes another way: NAME.symbol ("Ta_printed" → "Ta*").
                const QString name = QString::fromStdString(m->name), symbolKey = name + QStringLiteral(".symbol");
                const QString symbol = label(symbolKey);
                auto* view = new MatrixView(*m, label(name), symbol == symbolKey ? QString() : symbol, this);
                matrices_->addWidget(view);
                ++count;
            } else if (const auto* s = std::get_if<cg::ScalarRecord>(&r)) {
                const QString name = QString::fromStdString(s->name);
                // The formula's brackets never broken across lines: "(Xwmax − Xwmin)" stays whole.
                // A count or a value with no formula is just "name: value".
                const QString value = formatNumber(s->value) + QString::fromStdString(s->unit);
                QString line = s->formula.empty()
                                   ? QStringLiteral("<b>%1</b>: <b>%2</b>").arg(label(name).toHtmlEscaped(), value)
                                   : QStringLiteral("<b>%1</b>: %2\u00a0=\u00a0<b>%3</b>")
                                         .arg(label(name).toHtmlEscaped(),
                                              keepTogether(QString::fromStdString(s->formula)).toHtmlEscaped(), value);
                scalars << line;
            } else if (const auto* d = std::get_if<cg::DecisionRecord>(&r); d && isTableRow(*d, label)) {
                // Decisions of one test that the lesson gives columns for: one table, a row each.
                if (tableAt < 0 || tableAt != lines.size() - 1 || tableTest != d->test) {
                    lines << decisionTableHead(*d, label);
                    tableAt = lines.size() - 1, tableTest = d->test;
                    tables << tableAt;
                }
                lines[tableAt] += decisionTableRow(*d, label);
            } else if (const auto* d = std::get_if<cg::DecisionRecord>(&r)) {
                QHash<QString, QString> inputs;
                for (const auto& [k, v] : d->inputs) inputs.insert(QString::fromStdString(k), formatValue(v));
                const QString test = QStringLiteral("test.") + QString::fromStdString(d->test);
                const QString outcome = QStringLiteral("outcome.") + QString::fromStdString(d->outcome);
                const QString line = QStringLiteral("%1 \u2192 <b>%2</b>")
                                         .arg(fillPlaceholders(label(test), inputs).toHtmlEscaped(),
                                              fillPlaceholders(label(outcome), inputs).toHtmlEscaped());
                // A row of a decision table goes to the step it was decided on.
                lines << (d->link.empty() ? line
                                          : QStringLiteral("<a href='step:%1'>%2</a>")
                                                .arg(QString::fromStdString(d->link).toHtmlEscaped(), line));
            } else if (const auto* t = std::get_if<cg::PointsRecord>(&r); t && t->table) {
                lines << pointsTable(*t, label);
            } else if (const auto* g = std::get_if<cg::SegmentRecord>(&r)) {
                QStringList parts;
                for (const auto& [a, b] : g->parts())
                    parts << QStringLiteral("(%1, %2) \u2013 (%3, %4)")
                                 .arg(formatNumber(a.x), formatNumber(a.y), formatNumber(b.x), formatNumber(b.y));
                const QString part = parts.isEmpty() ? label(QStringLiteral("outcome.none")) : parts.join(QStringLiteral("; "));
                // One line per segment, named by NAME.row and its inputs where the lesson gives it
                // ("face {polygon}, edge {edge}"), by its caption otherwise.
                const QString name = QString::fromStdString(g->name), rowKey = name + QStringLiteral(".row");
                QHash<QString, QString> inputs;
                for (const auto& [k, v] : g->inputs) inputs.insert(QString::fromStdString(k), formatValue(v));
                const QString row = label(rowKey) == rowKey ? label(name) : fillPlaceholders(label(rowKey), inputs);
                lines << QStringLiteral("%1: <b>%2</b>").arg(row.toHtmlEscaped(), part.toHtmlEscaped());
            }
        }
    }
    for (qsizetype t : tables) lines[t] += QStringLiteral("</table>");
    scalars_->setText(scalars.join(QStringLiteral("<br/>")));
    scalars_->setVisible(!scalars.isEmpty());
    values_->setText(lines.join(QStringLiteral("<br/>")));
    values_->setVisible(!lines.isEmpty());
    hasContent_ = count > 0 || !lines.isEmpty() || !scalars.isEmpty();
    empty_->setVisible(!hasContent_);
    refit();
}

QList<MatrixView*> MatrixPanel::matrixViews() const { return findChildren<MatrixView*>(); }

QString MatrixPanel::valuesText() const { return scalars_->text() + QStringLiteral("<br/>") + values_->text(); }

void MatrixPanel::layOutMatrices()
{
    // The scroll area's viewport, not this panel: the panel grows when a matrix needs more room.
    const QWidget* area = parentWidget() ? parentWidget() : this;
    const int w = area->width() - layout()->contentsMargins().left() - layout()->contentsMargins().right();
    for (MatrixView* v : matrixViews()) v->setAvailableWidth(w);
}

int MatrixPanel::contentHeight(int width) const
{
    int h = layout()->contentsMargins().top() + layout()->contentsMargins().bottom();
    const int inner = width - layout()->contentsMargins().left() - layout()->contentsMargins().right();
    int shown = 0;
    for (QWidget* w : {static_cast<QWidget*>(scalars_), static_cast<QWidget*>(values_), static_cast<QWidget*>(empty_)})
        if (!w->isHidden()) h += w->heightForWidth(inner), ++shown;
    for (MatrixView* v : matrixViews()) {
        h += v->sizeHint().height() + matrices_->spacing(), ++shown;
        if (v->sizeHint().width() > inner) h += 100000; // too wide: it would need a scroll bar too
    }
    return h + layout()->spacing() * std::max(0, shown - 1);
}

// The largest text size, from the window's own down to two thirds of it, at which everything fits.
void MatrixPanel::refit()
{
    if (fitting_) return;
    fitting_ = true;
    const QWidget* area = parentWidget() ? parentWidget() : this;
    const QFont base = window() ? window()->font() : font();
    for (double s : {1.0, 0.93, 0.86, 0.8, 0.74, 0.68}) {
        scale_ = s;
        QFont f = base;
        f.setPointSizeF(base.pointSizeF() * s);
        setFont(f);
        layOutMatrices();
        if (contentHeight(area->width()) <= area->height()) break;
    }
    fitting_ = false;
}

bool MatrixPanel::fitsRoom() const
{
    const QWidget* area = parentWidget() ? parentWidget() : this;
    return contentHeight(area->width()) <= area->height();
}

QStringList MatrixPanel::shownTexts() const
{
    QStringList out;
    for (MatrixView* v : matrixViews()) out << v->shownText();
    for (const QLabel* l : {scalars_, values_, empty_})
        if (!l->isHidden()) {
            QTextDocument d;
            d.setHtml(l->text());
            out << d.toPlainText();
        }
    return out;
}

void MatrixPanel::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    layOutMatrices();
}

bool MatrixPanel::eventFilter(QObject* o, QEvent* e)
{
    // The room is the scroll area's viewport: refit when it changes size.
    if (o == parentWidget() && e->type() == QEvent::Resize) refit();
    return QWidget::eventFilter(o, e);
}

void MatrixPanel::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

void MatrixPanel::retranslate() { empty_->setText(tr("This step has no matrix: it is about the drawing.")); }

} // namespace cgstep
