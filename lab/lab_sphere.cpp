#include "lab/lab_sphere.hpp"

#include "lab/image_metrics.hpp"
#include "lessons/light_setup.hpp"
#include "transforms/spherical.hpp"

namespace lab {

LabSphere labSphere(int size)
{
    // L11's defaults: the eye at θ −60°, φ 70°, D 5, the screen at d 5 with half width 1.3, the
    // light at θ −20°, φ 50°, distance 6.
    LabSphere s;
    s.view = cg::eyeFromWorld(-60, 70, 5);
    s.light = cg::toRectangular({6, -20, 50});
    s.c = {1, 0.2, 12, 0.6, 0.4, 12, 1};
    s.frame = {size, size, 1.3, 5};
    s.white = cg::brightestOf(s.c, 5);
    return s;
}

std::vector<double> greyLevels(const cg::SphereImage& im, double white)
{
    std::vector<double> g(im.total.size(), 0.0);
    for (std::size_t i = 0; i < g.size(); ++i)
        if (im.covered[i]) g[i] = 255 * im.total[i] / white;
    return g;
}

cg::SphereImage exactImage(const LabSphere& s) { return cg::exactSphereImage(s.view, s.light, s.c, s.frame); }

cg::SphereImage meshImage(const LabSphere& s, const cg::SphereMesh& mesh, cg::SphereShading how)
{
    return cg::shadedSphereImage(mesh, how, s.view, s.light, s.c, s.frame);
}

MeshError meshError(const cg::SphereImage& got, const cg::SphereImage& exact, double white)
{
    return {coverageError(got.covered, exact.covered),
            meanLevelError(greyLevels(got, white), got.covered, greyLevels(exact, white), exact.covered)};
}

} // namespace lab
