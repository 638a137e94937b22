#include "lessons/light_setup.hpp"

#include "algorithms/sphere_image.hpp"
#include "algorithms/sphere_shading.hpp"
#include "models/uv_sphere.hpp"
#include "transforms/spherical.hpp"

#include <algorithm>

namespace cg {

namespace {

// The grey rule with a channel's own ka and kd: the light, ks, n and k stay as they are.
LightCoefficients channelOf(LightCoefficients c, const Params& p, const std::string& suffix)
{
    c.ka = p.at("ka_" + suffix);
    c.kd = p.at("kd_" + suffix);
    return c;
}

// The largest of Ic, Im, Iy over the exact sphere's pixels in the lesson's frame, whatever size a
// frame asks for, so that the frame and the lesson's image agree; never 0, so that it can divide.
double largestChannel(const LightSetup& s)
{
    double most = 1e-12;
    visitExactSphere(s.v, s.light, s.frame, [&](std::size_t, const PixelShader& shadeWith) {
        for (const LightCoefficients& c : s.channels) most = std::max(most, shadeWith(c).total);
    });
    return most;
}

} // namespace

double brightestOf(const LightCoefficients& c, double D)
{
    // No light at all (Ia·ka = Ip = 0) still needs a scale: then everything is black.
    return std::max(1e-12, c.Ia * c.ka + c.Ip * (c.kd + c.ks) / (D - 1 + c.k));
}

LightSetup::LightSetup(const Params& p)
    : eye{p.at("theta"), p.at("phi"), p.at("D"), p.at("d"), p.at("S")}, v(eye.v()), f(eyeFrame(v)),
      light(toRectangular({p.at("light_D"), p.at("light_theta"), p.at("light_phi")})),
      c{p.at("Ia"), p.at("ka"), p.at("Ip"), p.at("kd"), p.at("ks"), p.at("n"), p.at("k")},
      channels{channelOf(c, p, kChannels[0]), channelOf(c, p, kChannels[1]), channelOf(c, p, kChannels[2])},
      frame{static_cast<int>(p.at("size")), static_cast<int>(p.at("size")), eye.S, eye.d},
      brightest(brightestOf(c, eye.D))
{
    colourWhite = largestChannel(*this); // once every other member is set
}

const std::vector<std::string>& sphereMethods()
{
    static const std::vector<std::string> ids = {"exact", "flat", "gouraud", "per_pixel"};
    return ids;
}

std::vector<std::uint32_t> channelPixels(const LightSetup& s, const Params& p, std::string_view method, int width,
                                         int height, const ChannelColour& colour)
{
    const FrameSpec frame{width, height, s.eye.S, s.eye.d};
    std::vector<std::uint32_t> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    const PixelVisit paint = [&](std::size_t i, const PixelShader& shadeWith) {
        pixels[i] = colour(shadeWith(s.channels[0]).total, shadeWith(s.channels[1]).total,
                           shadeWith(s.channels[2]).total);
    };
    if (method == "exact") {
        visitExactSphere(s.v, s.light, frame, paint);
        return pixels;
    }
    const SphereShading how = method == "flat"      ? SphereShading::FlatCentre
                              : method == "gouraud" ? SphereShading::Gouraud
                                                    : SphereShading::PerPixel;
    const SphereMesh mesh = uvSphere(static_cast<int>(p.at("rings")), static_cast<int>(p.at("segments")));
    visitShadedSphere(mesh, how, s.v, s.light, frame, paint);
    return pixels;
}

} // namespace cg
