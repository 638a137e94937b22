// Raster: the thesis's 600-facet sphere (30 rings × 20 segments) at 256², every facet sent to
// the z-buffer (no culling), each flat in its own grey: the frame is the transform to eye
// space, one shade per facet, the clear and the fill. The figure to reach is 0.2 ms.
// Its error is the coverage against the analytic sphere, which no flat facet can shade better.
#include "algorithms/image_space.hpp"
#include "lab/image_metrics.hpp"
#include "lab/lab_sphere.hpp"
#include "lab/stages.hpp"
#include "models/uv_sphere.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>

namespace lab {

namespace {

// The facets to eye space, into `eye`: kept from frame to frame, as a renderer keeps its vertex
// buffers, so that a frame allocates none.
void toEye(const cg::SphereMesh& mesh, const cg::Mat4& T, std::vector<cg::Face>& eye)
{
    eye.resize(mesh.facets.size());
    for (std::size_t i = 0; i < eye.size(); ++i) {
        const std::vector<cg::Vec3>& from = mesh.facets[i].vertices;
        eye[i].vertices.resize(from.size());
        for (std::size_t k = 0; k < from.size(); ++k) eye[i].vertices[k] = cg::apply(from[k], T);
        eye[i].rgb = mesh.facets[i].rgb;
    }
}

// One frame: the facets to eye space, a grey per facet by its own normal at its centre, the
// z-buffer, and the grey of each pixel's facet.
std::vector<std::uint8_t> flatFrame(const cg::SphereMesh& mesh, const LabSphere& s, std::vector<cg::Face>& eye,
                                    std::vector<bool>* covered)
{
    toEye(mesh, s.view.T, eye);
    const cg::Vec3 light = cg::apply(s.light, s.view.T), centre = cg::apply(cg::Vec3{}, s.view.T);
    // grey[0] is the background's, grey[i + 1] facet i's: each pixel's is then grey[face + 1],
    // looked up without a branch (at the sphere's edge it would go either way).
    std::vector<std::uint8_t> grey(eye.size() + 1, 0);
    for (std::size_t i = 0; i < eye.size(); ++i) {
        cg::Vec3 mid;
        for (const cg::Vec3& v : eye[i].vertices) mid = mid + (1.0 / static_cast<double>(eye[i].vertices.size())) * v;
        // The facet's own normal, outward (eye space is mirrored, so the vertices' turn is not).
        const cg::Vec3 n = cg::newellNormal(eye[i].vertices);
        const cg::ShadingTerms t = cg::shade(mid, cg::dot(n, mid - centre) < 0 ? -n : n, light, {}, s.c);
        grey[i + 1] = static_cast<std::uint8_t>(std::min(255.0, 255 * t.total / s.white));
    }
    const cg::FaceFrame faces = cg::zbufferFrame(eye, s.frame);
    std::vector<std::uint8_t> pixels(faces.size());
    // Through plain pointers: a byte stored through the vector's own could alias its pointers, and
    // the compiler would load them again for every pixel.
    const int* face = faces.data();
    const std::uint8_t* level = grey.data();
    std::uint8_t* out = pixels.data();
    for (std::size_t i = 0; i < faces.size(); ++i) out[i] = level[face[i] + 1];
    if (covered) {
        covered->resize(faces.size());
        for (std::size_t i = 0; i < faces.size(); ++i) (*covered)[i] = faces[i] >= 0;
    }
    return pixels;
}

} // namespace

Rows rasterStage(const StageOptions& o)
{
    const int size = o.tinySize > 0 ? o.tinySize : 256;
    const LabSphere s = labSphere(size);
    const cg::SphereMesh mesh = cg::uvSphere(30, 20);
    std::vector<bool> covered;
    std::vector<cg::Face> eye;
    flatFrame(mesh, s, eye, &covered);
    Row r{"raster",
          "zbuffer",
          {{"size", size}, {"facets", static_cast<double>(mesh.facets.size())}, {"culled", 0}},
          0,
          0,
          0,
          coverageError(covered, exactImage(s).covered),
          "pixel_fraction"};
    setTimes(r, timeRuns([&] { flatFrame(mesh, s, eye, nullptr); }, o.timing, o.control));
    o.control.report(1);
    return {r};
}

} // namespace lab
