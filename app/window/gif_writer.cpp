#include "window/gif_writer.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QHash>

#include <gif_lib.h>

#include <algorithm>
#include <vector>

namespace cgstep {

struct GifWriter::File {
    GifFileType* gif = nullptr;
};

namespace {

QString gifError(int code)
{
    const char* s = GifErrorString(code);
    return s ? QString::fromLatin1(s) : QStringLiteral("giflib error %1").arg(code);
}

// GIF's colour tables hold a power of two entries, at least 2.
int tableSize(int colours)
{
    int n = 2;
    while (n < colours) n *= 2;
    return n;
}

// The frame's colours and indices: exact when it has at most 256, else giflib's median cut.
IndexedFrame indexed(const QImage& rgb)
{
    IndexedFrame f = exactPalette(rgb);
    if (!f.palette.isEmpty()) return f;
    const int w = rgb.width(), h = rgb.height();
    std::vector<GifByteType> r(static_cast<std::size_t>(w) * h), g(r.size()), b(r.size());
    for (int y = 0; y < h; ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            r[i] = static_cast<GifByteType>(qRed(line[x]));
            g[i] = static_cast<GifByteType>(qGreen(line[x]));
            b[i] = static_cast<GifByteType>(qBlue(line[x]));
        }
    }
    int count = 256;
    std::vector<GifColorType> map(256);
    f.indices.resize(static_cast<qsizetype>(r.size()));
    GifQuantizeBuffer(static_cast<unsigned>(w), static_cast<unsigned>(h), &count, r.data(), g.data(), b.data(),
                      reinterpret_cast<GifByteType*>(f.indices.data()), map.data());
    for (int i = 0; i < count; ++i) f.palette << qRgb(map[i].Red, map[i].Green, map[i].Blue);
    return f;
}

} // namespace

IndexedFrame exactPalette(const QImage& image)
{
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    IndexedFrame f;
    QHash<QRgb, int> index;
    f.indices.resize(static_cast<qsizetype>(rgb.width()) * rgb.height());
    char* out = f.indices.data();
    for (int y = 0; y < rgb.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x) {
            const QRgb c = line[x] | 0xff000000u;
            auto it = index.constFind(c);
            if (it == index.constEnd()) {
                if (f.palette.size() == 256) return {};
                it = index.insert(c, static_cast<int>(f.palette.size()));
                f.palette << c;
            }
            *out++ = static_cast<char>(it.value());
        }
    }
    return f;
}

GifWriter::GifWriter() = default;

GifWriter::~GifWriter()
{
    if (file_ && file_->gif) EGifCloseFile(file_->gif, nullptr);
}

bool GifWriter::open(const QString& path, QSize size)
{
    int code = 0;
    GifFileType* gif = EGifOpenFileName(QFile::encodeName(path).constData(), false, &code);
    if (!gif) {
        error_ = QCoreApplication::translate("Export", "cannot write %1: %2").arg(path, gifError(code));
        return false;
    }
    file_ = std::make_unique<File>();
    file_->gif = gif;
    size_ = size;
    EGifSetGifVersion(gif, true); // GIF89a: delays and looping
    if (EGifPutScreenDesc(gif, size.width(), size.height(), 8, 0, nullptr) == GIF_ERROR) {
        error_ = gifError(gif->Error);
        return false;
    }
    // NETSCAPE2.0 with a loop count of 0: play for ever.
    static const char app[] = "NETSCAPE2.0";
    static const unsigned char loop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif, 11, app) == GIF_ERROR || EGifPutExtensionBlock(gif, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif) == GIF_ERROR) {
        error_ = gifError(gif->Error);
        return false;
    }
    return true;
}

bool GifWriter::addFrame(const QImage& frame, int delayMs)
{
    if (!file_ || !file_->gif) return false;
    GifFileType* gif = file_->gif;
    QImage rgb = frame.convertToFormat(QImage::Format_RGB32);
    if (rgb.size() != size_) rgb = rgb.scaled(size_, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    const IndexedFrame f = indexed(rgb);

    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.DelayTime = std::max(1, (delayMs + 5) / 10);
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    const size_t len = EGifGCBToExtension(&gcb, ext);
    std::vector<GifColorType> colours(static_cast<std::size_t>(tableSize(static_cast<int>(f.palette.size()))));
    for (qsizetype i = 0; i < f.palette.size(); ++i)
        colours[static_cast<std::size_t>(i)] = {static_cast<GifByteType>(qRed(f.palette[i])),
                                                static_cast<GifByteType>(qGreen(f.palette[i])),
                                                static_cast<GifByteType>(qBlue(f.palette[i]))};
    ColorMapObject* map = GifMakeMapObject(static_cast<int>(colours.size()), colours.data());
    bool ok = map && EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(len), ext) != GIF_ERROR &&
              EGifPutImageDesc(gif, 0, 0, size_.width(), size_.height(), false, map) != GIF_ERROR;
    for (int y = 0; ok && y < size_.height(); ++y) {
        auto* line = reinterpret_cast<GifPixelType*>(const_cast<char*>(f.indices.constData())) +
                     static_cast<std::size_t>(y) * size_.width();
        ok = EGifPutLine(gif, line, size_.width()) != GIF_ERROR;
    }
    if (map) GifFreeMapObject(map);
    if (!ok) {
        error_ = gifError(gif->Error);
        return false;
    }
    ++frames_;
    return true;
}

bool GifWriter::close()
{
    if (!file_ || !file_->gif) return false;
    int code = 0;
    const bool ok = EGifCloseFile(file_->gif, &code) != GIF_ERROR;
    file_->gif = nullptr;
    if (!ok) error_ = gifError(code);
    return ok;
}

} // namespace cgstep
