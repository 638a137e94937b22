// An animated GIF, frame by frame, through giflib: each frame gets its own palette of at most
// 256 colours (exact when the frame has no more, median cut when it has), and the file loops.
#pragma once

#include <QImage>
#include <QString>

#include <memory>

namespace cgstep {

class GifWriter {
public:
    GifWriter();
    ~GifWriter();
    GifWriter(const GifWriter&) = delete;
    GifWriter& operator=(const GifWriter&) = delete;

    // Opens `path` for frames of `size`; false with error() set when the file cannot be written.
    bool open(const QString& path, QSize size);
    // Adds a frame shown for `delayMs` (rounded to GIF's hundredths of a second); the image is
    // scaled to the size given to open() when it differs.
    bool addFrame(const QImage& frame, int delayMs);
    // Writes the end of the file; false with error() set when that failed.
    bool close();
    QString error() const { return error_; }
    int frameCount() const { return frames_; }

private:
    struct File;
    std::unique_ptr<File> file_;
    QSize size_;
    int frames_ = 0;
    QString error_;
};

// The palette of `image` when it has at most 256 colours, as indices into it; empty otherwise.
// Kept apart so that a test can check the exact path without giflib.
struct IndexedFrame {
    QList<QRgb> palette;
    QByteArray indices; // width × height, row by row
};
IndexedFrame exactPalette(const QImage& image);

} // namespace cgstep
