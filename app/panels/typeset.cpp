#include "panels/typeset.hpp"

#include "panels/matrix_grid.hpp"

#include <QFontMetricsF>
#include <QPainter>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <vector>

namespace cgstep {

namespace {

const QColor kText(0x10, 0x10, 0x10);
const QColor kEntry(0x1f, 0x4e, 0x79);
constexpr QChar kNbsp(0x00a0);
constexpr QChar kWordJoiner(0x2060); // no break on either side, and no width

bool isThai(QChar c) { return c.unicode() >= 0x0E00 && c.unicode() <= 0x0E7F; }

// Splits "a, f(b, c), d" at the commas outside brackets and parentheses.
QStringList splitTopLevel(const QString& s, QChar sep)
{
    QStringList out;
    int depth = 0;
    QString cur;
    for (QChar c : s) {
        if (c == u'(' || c == u'[') ++depth;
        if (c == u')' || c == u']') --depth;
        if (c == sep && depth == 0) {
            out << cur.trimmed();
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.trimmed().isEmpty() || !out.isEmpty()) out << cur.trimmed();
    return out;
}

// A piece of a formula: text, or a matrix (rows of cells).
struct Piece {
    QString text;
    QList<QStringList> rows; // a matrix when not empty
};

// "[x y] · [[a, b], [c, d]] = (…)" → text "", matrix [x y], text " · ", matrix …, text " = (…)".
QList<Piece> parseFormula(const QString& f)
{
    QList<Piece> out;
    QString text;
    for (qsizetype i = 0; i < f.size();) {
        if (f[i] != u'[') {
            text += f[i++];
            continue;
        }
        // The matching bracket.
        int depth = 0;
        qsizetype j = i;
        for (; j < f.size(); ++j) {
            if (f[j] == u'[') ++depth;
            if (f[j] == u']' && --depth == 0) break;
        }
        if (j >= f.size()) {
            text += f.mid(i);
            break;
        }
        const QString inner = f.mid(i + 1, j - i - 1).trimmed();
        Piece m;
        if (inner.startsWith(u'[')) {
            // [[a, b], [c, d]]: rows inside brackets, cells split at top-level commas.
            for (QString row : splitTopLevel(inner, u',')) {
                if (row.startsWith(u'[')) row.remove(0, 1);
                if (row.endsWith(u']')) row.chop(1);
                m.rows << splitTopLevel(row, u',');
            }
        } else {
            // [x y 1] or [x, y]: a row vector.
            m.rows << (inner.contains(u',') ? splitTopLevel(inner, u',') : inner.split(u' ', Qt::SkipEmptyParts));
        }
        for (QStringList& r : m.rows)
            for (QString& c : r) c = c.trimmed();
        if (!text.isEmpty()) out << Piece{text, {}};
        text.clear();
        out << m;
        i = j + 1;
    }
    if (!text.isEmpty()) out << Piece{text, {}};
    // "T1·T2 = " before a matrix is a name and a sign: split, the sign may start the next line.
    for (qsizetype k = 0; k + 1 < out.size(); ++k) {
        const QString t = out[k].text;
        const qsizetype eq = t.lastIndexOf(QLatin1String(" = "));
        if (out[k].rows.isEmpty() && eq > 0 && t.mid(eq + 3).trimmed().isEmpty() && !out[k + 1].rows.isEmpty()) {
            out[k].text = t.left(eq);
            out.insert(k + 1, Piece{QStringLiteral(" = "), {}});
        }
    }
    return out;
}

struct Laid {
    Piece piece;
    MatrixGrid grid;
    double width = 0, height = 0;
};

} // namespace

bool isTypesetFormula(const QString& code)
{
    if (code.contains(u'"') || code.contains(u'{')) return false; // JSON or a placeholder, not maths
    static const QRegularExpression vector(QStringLiteral(R"(\[[^\[\]{}"]+\])"));
    return code.contains(QLatin1String("[[")) || vector.match(code).hasMatch();
}

QImage renderFormula(const QString& formula, const QFont& font, double width, double dpr)
{
    const QFontMetricsF fm(font);
    QList<Laid> laid;
    for (const Piece& p : parseFormula(formula)) {
        Laid l{p, {}, 0, 0};
        if (p.rows.isEmpty()) {
            l.width = fm.horizontalAdvance(p.text);
            l.height = fm.height();
        } else {
            QStringList cells;
            int cols = 0;
            for (const QStringList& r : p.rows) cols = std::max(cols, static_cast<int>(r.size()));
            for (const QStringList& r : p.rows)
                for (int c = 0; c < cols; ++c) cells << r.value(c);
            l.grid = MatrixGrid(cells, static_cast<int>(p.rows.size()), cols, font, false, kEntry);
            l.width = l.grid.width() + 2;
            l.height = l.grid.height();
        }
        laid << l;
    }
    // Lines: a new one before each " = " once the line would pass the column's width.
    QList<QList<Laid>> lines{{}};
    double lineWidth = 0;
    const double room = std::max(80.0, width - 6);
    for (qsizetype k = 0; k < laid.size(); ++k) {
        const Laid& l = laid[k];
        const bool equals = l.piece.rows.isEmpty() && l.piece.text.trimmed().startsWith(u'=');
        // The sign goes to the next line with what follows it when the two would not fit here.
        const double next = k + 1 < laid.size() ? laid[k + 1].width : 0;
        if (equals && !lines.last().isEmpty() && lineWidth + l.width + next > room) {
            lines << QList<Laid>{};
            lineWidth = 0;
        }
        lines.last() << l;
        lineWidth += l.width;
    }
    double w = 0, h = 0;
    QList<double> heights;

    for (const auto& line : lines) {
        double lw = 0, lh = fm.height();
        for (const Laid& l : line) lw += l.width, lh = std::max(lh, l.height);
        w = std::max(w, lw);
        heights << lh;
        h += lh + 4;
    }
    // Still too wide (one matrix wider than the column): the whole picture a little smaller, but
    // never so small that a projector loses it; wider than that, it is the lesson's to shorten.
    const double scale = std::clamp(room / w, kSmallestFormula, 1.0);
    QImage img(QSize(static_cast<int>(std::ceil(w * scale * dpr)) + 2, static_cast<int>(std::ceil(h * scale * dpr)) + 2),
               QImage::Format_ARGB32_Premultiplied);
    img.setDevicePixelRatio(dpr);
    img.fill(Qt::transparent);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    p.scale(scale, scale);
    double y = 0;
    for (int li = 0; li < lines.size(); ++li) {
        double x = 0;
        for (const Laid& l : lines[li]) {
            const double top = y + (heights[li] - l.height) / 2;
            if (l.piece.rows.isEmpty()) {
                p.setFont(font);
                p.setPen(kText);
                p.drawText(QRectF(x, top, l.width + 1, l.height), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextDontClip, l.piece.text);
            } else {
                l.grid.paint(p, QPointF(x + 1, top));
            }
            x += l.width;
        }
        y += heights[li] + 4;
    }
    return img;
}

namespace {

// A long formula in a code span may break only after the commas of its outermost brackets and
// around its "=", and with `atSums` (when it has no such commas) after a "+" or "−" of its outer
// two levels inside a long bracket, never inside a term: "(R̂ · V̂)^n" and "(r + k)" stay whole.
QString breakOnlyAtSigns(const QString& code, bool atSums = false)
{
    constexpr qsizetype kShortGroup = 24; // a bracket this long or less is one term
    // The length of the innermost bracket round each character (the whole formula's outside any).
    std::vector<qsizetype> group(static_cast<std::size_t>(code.size()), code.size());
    std::vector<qsizetype> open;
    for (qsizetype i = 0; i < code.size(); ++i) {
        if (code[i] == u'(' || code[i] == u'[') open.push_back(i);
        if ((code[i] == u')' || code[i] == u']') && !open.empty()) {
            for (qsizetype j = open.back(); j <= i; ++j)
                group[static_cast<std::size_t>(j)] = std::min(group[static_cast<std::size_t>(j)], i - open.back() + 1);
            open.pop_back();
        }
    }
    // A tuple or a matrix row opens at its commas only, never inside one of its parts.
    int level = 0;
    for (const QChar c : code) {
        if (c == u'(' || c == u'[') ++level;
        if (c == u')' || c == u']') --level;
        if (c == u',' && level <= 1) atSums = false;
    }
    QString out;
    int depth = 0;
    for (qsizetype i = 0; i < code.size(); ++i) {
        const QChar c = code[i];
        if (c == u'(' || c == u'[') ++depth;
        if (c == u')' || c == u']') --depth;
        const bool afterComma = i > 0 && code[i - 1] == u',';
        const bool afterSum = atSums && i > 0 && (code[i - 1] == u'+' || code[i - 1] == u'\u2212') &&
                              group[static_cast<std::size_t>(i)] > kShortGroup;
        const bool breakable = c == u' ' && ((depth <= 1 && (afterComma || afterSum)) ||
                                             (i + 1 < code.size() && code[i + 1] == u'=') || (i > 0 && code[i - 1] == u'='));
        out += c == u' ' && !breakable ? kNbsp : c;
    }
    return out;
}

// A list item or a table row: a picture on its own line would end the list or the table.
bool inListOrTable(const QString& line)
{
    static const QRegularExpression item(QStringLiteral(R"(^\s*([-*+]|\d+[.)])\s|^\s*\|)"));
    return item.match(line).hasMatch();
}

// A chain the rules above glued that is longer than a short line ("T(1)·T(2) + B(1)·B(2) + … +
// L(1)·L(2)") may break after its outermost "+", "−" and "=", as a printed formula does;
// otherwise the line breaker would cut it anywhere, even before a ")".
QString openLongChains(const QString& s)
{
    constexpr qsizetype kLong = 30;
    QString out = s;
    qsizetype start = 0;
    for (qsizetype i = 0; i <= out.size(); ++i) {
        if (i < out.size() && out[i] != u' ' && out[i] != u'\n') continue;
        if (i - start > kLong) {
            int depth = 0;
            for (qsizetype j = start; j < i; ++j) {
                const QChar c = out[j];
                if (c == u'(' || c == u'[') ++depth;
                if (c == u')' || c == u']') --depth;
                const bool afterSign = j >= start + 2 && out[j - 2] == kNbsp && QStringLiteral("+−=").contains(out[j - 1]);
                if (c == kNbsp && depth == 0 && afterSign) out[j] = u' ';
            }
        }
        start = i + 1;
    }
    return out;
}

} // namespace

QString keepTogether(const QString& text, bool thai)
{
    QString s = text;
    // A tuple free of Thai, "(x, −y)" or "(px cos α − py sin α, px sin α + py cos α, pz)": no
    // break inside a short one, and in a long one only after its commas.
    static const QRegularExpression tuple(QStringLiteral(R"(\([^()\n]{1,120}\))"));
    QString out;
    qsizetype last = 0;
    for (auto it = tuple.globalMatch(s); it.hasNext();) {
        const auto m = it.next();
        QString t = m.captured(0);
        if (std::none_of(t.begin(), t.end(), isThai)) t = t.size() <= 40 ? t.replace(u' ', kNbsp) : breakOnlyAtSigns(t);
        out += s.mid(last, m.capturedStart() - last) + t;
        last = m.capturedEnd();
    }
    out += s.mid(last);
    s = out;
    // Around a sign between two short symbols ("θ = 90", "x + L", "s ≈ 0.71"): no break.
    static const QRegularExpression sign(
        QStringLiteral(R"((?<=[^\s\x{0E00}-\x{0E7F}*|]) ([=+−·×/<>≤≥≠≈→]) (?=[^\s\x{0E00}-\x{0E7F}*|]))"));
    s.replace(sign, QString(kNbsp) + QStringLiteral("\\1") + kNbsp);
    // A sign between Thai words is bound to both ("โดย + หมายถึง OR"): no line starts or ends with it.
    static const QRegularExpression signWords(
        QStringLiteral(R"((?<=[\x{0E00}-\x{0E7F}]) ([=+−·≈→]) (?=[\x{0E00}-\x{0E7F}]))"));
    s.replace(signWords, QString(kNbsp) + QStringLiteral("\\1") + kNbsp);
    // A sign before a Thai word stays with the word ("x + หมายถึง"), not alone at a line's end.
    static const QRegularExpression signWord(QStringLiteral(R"( ([=+−·≈→]) (?=[\x{0E00}-\x{0E7F}]))"));
    s.replace(signWord, QStringLiteral(" \\1") + kNbsp);
    // No break around a slash between two symbols ("d·ye/ze", "K1/(K1 + K2)", "H/Nh").
    static const QRegularExpression slash(QStringLiteral(R"((?<=[^\s])/(?=[A-Za-z(\x{03b1}-\x{03c9}]))"));
    s.replace(slash, QStringLiteral("/") + kWordJoiner);
    if (thai) {
        // In a Thai line, numbers and signs are laid out by libthai, which breaks after any sign
        // it does not know, so "−3.4" could end a line with its "−" alone: the ASCII hyphen-minus
        // keeps its number; "4/640" and "d/10" keep together only with a space either side of the slash.
        static const QRegularExpression minus(QStringLiteral(R"(\x{2212}(?=[0-9]))"));
        s.replace(minus, QStringLiteral("-"));
        static const QRegularExpression fraction(QStringLiteral(R"((?<=[0-9A-Za-z)])/\x{2060}?(?=[0-9A-Za-z(]))"));
        s.replace(fraction, QString(kNbsp) + u'/' + kNbsp);
    }
    // Two names in capitals are one name ("IBM PC").
    static const QRegularExpression caps(QStringLiteral(R"(\b([A-Z]{2,5}) (?=[A-Z]{2,5}\b))"));
    s.replace(caps, QStringLiteral("\\1") + kNbsp);
    // A function stays with what it multiplies ("X cosθ", "D sinφ"); an arrow with what it follows.
    static const QRegularExpression function(QStringLiteral(R"((?<=[^\s\x{0E00}-\x{0E7F}]) (?=(?:sin|cos|tan)[\x{03b1}-\x{03c9} (]))"));
    s.replace(function, QString(kNbsp));
    s.replace(QStringLiteral(" \u2192"), QString(kNbsp) + QChar(0x2192));
    // "ๆ" repeats the word before it and never starts a line.
    s.replace(QStringLiteral(" \u0e46"), QString(kNbsp) + QChar(0x0e46));
    // A Thai word, a space, then a short symbol ("แกน X", "หมุนไป −α"): the symbol stays with the word.
    static const QRegularExpression bind(
        QStringLiteral(R"((?<=[\x{0E00}-\x{0E7F}]) (?=[^\s\x{0E00}-\x{0E7F}*|#]{1,6}(?:[\s,.;:)]|$)))"));
    s.replace(bind, QString(kNbsp));
    return openLongChains(s);
}

bool isTallFormula(const QString& formula)
{
    const QList<Piece> pieces = parseFormula(formula);
    return std::any_of(pieces.begin(), pieces.end(), [](const Piece& p) { return p.rows.size() >= 2; });
}



Typeset typesetMarkdown(const QString& markdown, const QFont& font, double width, double dpr)
{
    Typeset t;
    static const QRegularExpression code(QStringLiteral("`([^`\\n]+)`"));
    const QStringList lines = markdown.split(u'\n');
    QStringList out;
    bool fenced = false;
    for (const QString& line : lines) {
        if (line.startsWith(QLatin1String("```"))) fenced = !fenced;
        if (fenced || line.startsWith(QLatin1String("```"))) {
            out << line;
            continue;
        }
        QString done;
        qsizetype last = 0;
        const bool thai = std::any_of(line.begin(), line.end(), isThai);
        for (auto it = code.globalMatch(line); it.hasNext();) {
            const auto m = it.next();
            QString before = line.mid(last, m.capturedStart() - last);
            QString f = m.captured(1);
            // "T = `[[…]]`": the name and its sign belong to the formula, so that no line ends in "T =".
            static const QRegularExpression named(QStringLiteral(R"(((?:[^\s\x{0E00}-\x{0E7F}`]{1,14} = )+)$)"));
            if (const auto n = named.match(before); n.hasMatch() && isTypesetFormula(f)) {
                f = n.captured(1) + f;
                before.chop(n.capturedLength(1));
            }
            done += keepTogether(before, thai);
            // What follows the span closely (a comma, a full stop) stays on its line.
            QString after;
            if (m.capturedEnd() < line.size() && QStringLiteral(",.;:)").contains(line[m.capturedEnd()])) after = kWordJoiner;
            if (isTypesetFormula(f)) {
                t.images.push_back(renderFormula(f, font, width, dpr));
                const QString image = QStringLiteral("![=](formula:%1)").arg(t.images.size() - 1);
                // A matrix of several rows is set apart on its own line, as on a board; a row
                // vector stays in the sentence.
                if (isTallFormula(f) && !inListOrTable(line)) {
                    // Its punctuation goes with it: no line of the text may start with ", which".
                    qsizetype end = m.capturedEnd();
                    QString mark;
                    while (end < line.size() && QStringLiteral(",.;:").contains(line[end])) mark += line[end++];
                    done += QStringLiteral("\n\n") + image + mark + QStringLiteral("\n\n");
                    last = end;
                    continue;
                } else {
                    done += image + after;
                }
            } else if (f.size() <= 34) {
                done += u'`' + QString(f).replace(u' ', kNbsp) + u'`' + after; // short: never broken
            } else {
                done += u'`' + breakOnlyAtSigns(f, true) + u'`' + after;
            }
            last = m.capturedEnd();
        }
        done += keepTogether(line.mid(last), thai);
        out << done;
    }
    t.markdown = out.join(u'\n');
    return t;
}

} // namespace cgstep
