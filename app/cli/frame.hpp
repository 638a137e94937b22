// `cgstep frame`: the picture a lesson computes pixel by pixel (cg::LessonProgram::frame), as
// an image to write: L08–L10's polygon scene filled by the z-buffer or the ray cast, L11's
// shaded sphere, L12's DigiImage frame memory. The image itself, not a screenshot.
#pragma once

#include "core/program.hpp"

#include <QImage>

namespace cgstep {

// RGB32 from 0xRRGGBB pixels, or Grayscale8 from a grey frame's levels; row 0 at the top.
QImage frameImage(const cg::FrameImage& frame);

} // namespace cgstep
