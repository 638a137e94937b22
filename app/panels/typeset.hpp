// Lesson text set as a teacher writes it on the board. A `formula` that holds a [[matrix]] or a
// [row vector] becomes one picture, its matrices drawn as the values panel draws them, split at
// its "=" signs only when the column is too narrow; a short formula or tuple never breaks; in
// Thai a symbol stays with the word before it, so that no line starts with a lone "X" or "−α".
#pragma once

#include <QFont>
#include <QImage>
#include <QString>

#include <vector>

namespace cgstep {

struct Typeset {
    QString markdown;            // the formulas replaced by images ![](formula:N)
    std::vector<QImage> images;  // image N, at the device pixel ratio asked for
};

// `width` is the text column's, in pixels; `dpr` the device pixels per pixel of the pictures.
Typeset typesetMarkdown(const QString& markdown, const QFont& font, double width, double dpr);

// The formula drawn as one picture: text in `font`, each [[a, b], [c, d]] and [x y] as a matrix;
// split at its "=" signs and, if it must, set smaller (down to kSmallestFormula) to fit `width`.
inline constexpr double kSmallestFormula = 0.72;
QImage renderFormula(const QString& formula, const QFont& font, double width, double dpr);

// Non-breaking spaces (and word joiners) where a break would cut a tuple, a short formula, or a
// symbol from the Thai word before it; `thai` for a line with Thai in it, which libthai breaks.
// Applied to text outside code spans.
QString keepTogether(const QString& text, bool thai = false);

// Whether a code span is a formula to draw as a picture (it holds a matrix or a row vector), and
// whether it is tall (a matrix of several rows), to be set on a line of its own.
bool isTypesetFormula(const QString& code);
bool isTallFormula(const QString& formula);

} // namespace cgstep
