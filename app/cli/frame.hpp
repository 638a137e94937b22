// `cgstep frame`: a lesson's polygon scene as its eye sees it, filled pixel by pixel by the
// image-space algorithms of §2.3.3 (the z-buffer or the ray cast), each pixel in the colour of
// the face it shows and black where it shows none. The image itself, not a screenshot.
#pragma once

#include "algorithms/image_space.hpp"
#include "core/program.hpp"

#include <QImage>
#include <QSize>

#include <vector>

namespace cgstep {

enum class FrameMethod { ZBuffer, Raycast };

// The frame's pixels in their faces' colours (0xRRGGBB), row 0 at the top; RGB32.
QImage frameImage(const cg::FaceFrame& frame, const std::vector<cg::Face>& faces, int w, int h);

// The scene a lesson shows (a file's, or its `model`), seen by the parameters' eye, as a frame
// of `size` pixels over the screen's ±S.
QImage lessonFrame(const cg::LessonProgram& lesson, const cg::Scene& scene, const cg::Params& params, QSize size,
                   FrameMethod method);

} // namespace cgstep
