#include "cli/frame.hpp"

#include "lessons/face_view.hpp"

namespace cgstep {

QImage frameImage(const cg::FaceFrame& frame, const std::vector<cg::Face>& faces, int w, int h)
{
    QImage img(w, h, QImage::Format_RGB32);
    for (int y = 0; y < h; ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
        for (int x = 0; x < w; ++x) {
            const int k = frame[static_cast<std::size_t>(y) * w + x];
            line[x] =
                0xff000000u |
                (k >= 0 && static_cast<std::size_t>(k) < faces.size() ? faces[static_cast<std::size_t>(k)].rgb : 0u);
        }
    }
    return img;
}

QImage lessonFrame(const cg::LessonProgram& lesson, const cg::Scene& scene, const cg::Params& params, QSize size,
                   FrameMethod method)
{
    const cg::Viewer eye = cg::viewerOf(params);
    const std::vector<cg::Face> faces = cg::eyeFaces(cg::seeScene(cg::sceneToShow(scene, lesson, params), eye));
    const cg::FrameSpec spec{size.width(), size.height(), eye.S, eye.d};
    const cg::FaceFrame frame =
        method == FrameMethod::Raycast ? cg::raycastFrame(faces, spec) : cg::zbufferFrame(faces, spec);
    return frameImage(frame, faces, size.width(), size.height());
}

} // namespace cgstep
