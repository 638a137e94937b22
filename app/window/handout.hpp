// A lesson's handout as a PDF (QPdfWriter): a title page with the lesson, the thesis's section,
// the date and the steps, then one landscape A4 page per step: its title, its text, its views
// as lines and text (not pixels), its matrices and decisions, laid out as the window lays them
// out. Text stays text with its fonts embedded, so pdftotext gives the Thai back.
#pragma once

#include "session/lesson_catalog.hpp"

#include <QByteArray>
#include <QSize>
#include <QString>

#include <vector>

namespace cgstep {

class MainWindow;

struct HandoutOptions {
    QString file;
    QString lang = QStringLiteral("en");
    QSize window{1440, 900}; // the window's size while each step is laid out: one the text is fitted at
};

// Writes the handout of `lessons` (one after another) into one PDF; its page count, or −1 with
// *error set. The window's lesson, step, language and size are put back afterwards.
int writeHandout(MainWindow& window, const std::vector<const Lesson*>& lessons, const HandoutOptions& options,
                 QString* error);

// Thai fonts of the Tlwg family (Waree, Loma) reach a lowered or shifted tone mark through the
// Private Use Area (U+F700…U+F71A); each such entry of the PDF's uncompressed ToUnicode maps
// (between "begincmap" and "endcmap") is given its Thai character back, at the same length, so
// the file's offsets stay right: "<F70B>" becomes "<0E49>" (◌้). Bytes outside the maps stay.
QByteArray restoreThaiMarks(QByteArray pdf);

} // namespace cgstep
