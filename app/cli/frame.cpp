#include "cli/frame.hpp"

#include <algorithm>

namespace cgstep {

QImage frameImage(const cg::FrameImage& frame)
{
    const int w = frame.width, h = frame.height;
    QImage img(w, h, frame.grey ? QImage::Format_Grayscale8 : QImage::Format_RGB32);
    for (int y = 0; y < h; ++y) {
        const std::uint32_t* row = frame.pixels.data() + static_cast<std::size_t>(y) * w;
        if (frame.grey) {
            uchar* line = img.scanLine(y);
            for (int x = 0; x < w; ++x) line[x] = static_cast<uchar>(std::min<std::uint32_t>(row[x], 255));
        } else {
            auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
            for (int x = 0; x < w; ++x) line[x] = 0xff000000u | (row[x] & 0xffffffu);
        }
    }
    return img;
}

} // namespace cgstep
