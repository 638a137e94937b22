// The way from window to screen (§2.1.4.2–2.1.4.4): window → viewport as three matrices, the
// y flip of a screen whose origin is top left, and the Screen Coordinate Factor of pixels that
// are not square.
#pragma once

#include "core/matrix.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cg {

// p · Tw · S · Tv = (S1(x − Xwmin) + Xvmin, S2(y − Ywmin) + Yvmin).
struct WindowToViewport {
    Mat3 Tw, S, Tv, W;
    double S1 = 1, S2 = 1; // viewport extent over window extent, along x and along y
};

// Nothing when the window has no width or height: S1 or S2 would divide by zero.
std::optional<WindowToViewport> windowToViewport(const Rect& window, const Rect& viewport);

// F = diag(1, −1, 1): y down, as on the IBM PC's screen.
Mat3 flipY();

// A display of the thesis's time: dots across and down, and the screen's physical width and
// height (any one unit).
struct Display {
    std::string id;
    int dotsAcross = 640, dotsDown = 480;
    double width = 4, height = 3;
};

// CGA 640×200, Hercules 720×348, the DigiImage 256×256 frame, a modern square-pixel screen.
const std::vector<Display>& displays();

// SCF = (V / Nv) / (H / Nh): a dot's height over its width. It multiplies x only.
double screenCoordinateFactor(const Display& d);

} // namespace cg
