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
struct ViewportFromWindow {
    Mat3 Tw, S, Tv, W;
    double S1 = 1, S2 = 1; // viewport extent over window extent, along x and along y
};

// Nothing when the window has no width or height (S1 or S2 would divide by zero or overflow),
// or the viewport none (the whole picture would fall on a line): see hasExtent.
std::optional<ViewportFromWindow> viewportFromWindow(const Rect& window, const Rect& viewport);

// The same window with one scale s = min(S1, S2) for both axes, centred in `viewport`: the
// undistorted picture against the distorted one. Wu = Tw · Su · Tvu, with Su = scale(s, s) and
// Tvu = translate(Xc, Yc), (Xc, Yc) where the window's corner lands: the viewport's corner plus
// half the spare room, Xc = Xvmin + (Xvmax − Xvmin − s·(Xwmax − Xwmin)) / 2 and the same along y.
struct UniformViewportFromWindow {
    double s = 1;
    Vec2 corner; // (Xc, Yc)
    Mat3 Su, Tvu, Wu;
};
UniformViewportFromWindow uniformViewportFromWindow(const Rect& window, const Rect& viewport);

// A rectangle drawn on the viewport of zoom window `window`, back in world units (§2.1.4.4):
// the next, smaller zoom window.
// Nothing when `window` or the zoom window it gives has no mapping (viewportFromWindow).
std::optional<Rect> windowFromViewportRect(const Rect& window, const Rect& viewport, const Rect& drawn);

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

// A circle of 0.32·Nv dots about the screen's centre as it comes out on `d`, in physical units
// (dots × dot size, `unit` per unit of d's width and height) from `offset`, with x multiplied by
// `factor`: 1 draws what the program thinks is a circle, SCF one that comes out round.
std::vector<Vec2> circleOnDisplay(const Display& d, double factor, Vec2 offset, double unit);

} // namespace cg
