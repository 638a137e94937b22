// Mesa's software renderer (llvmpipe through OSMesa, legacy GL) drawing the faces the engine's
// z-buffer draws in raster_bench.cpp, in the same binary so that the two are timed in one run.
// Built only when pkg-config finds osmesa (Debian: libosmesa6-dev). llvmpipe rasterises on
// LP_NUM_THREADS threads (all cores by default); LP_NUM_THREADS=0 keeps it on the calling one.
//
// The same projection: a vertex (Xe, Ye, Ze) of the engine's left-handed eye space is GL's
// (Xe, Ye, −Ze), and the frustum's near rectangle is the screen ±S at d scaled to the near plane,
// so GL's pixel centres are the engine's. Each face is flat in a colour that is its index + 1,
// so the image read back is a frame of face indices, compared with the z-buffer's pixel by pixel.
#include "sphere_scene.hpp"

#include <GL/osmesa.h>
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace {

// The sphere lies within Ze 4 … 6; near and far well outside it, so nothing is clipped.
constexpr double nearZ = 1, farZ = 20;

struct Vertex {
    float x, y, z;
    std::uint8_t rgba[4];
};

// Each face as a fan of triangles, every vertex in its face's colour (flat shading takes the
// last vertex's).
std::vector<Vertex> triangles(const std::vector<cg::Face>& faces)
{
    std::vector<Vertex> v;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const auto id = static_cast<std::uint32_t>(i + 1);
        const auto at = [&](std::size_t k) {
            const cg::Vec3 p = faces[i].vertices[k];
            return Vertex{static_cast<float>(p.x),
                          static_cast<float>(p.y),
                          static_cast<float>(-p.z),
                          {static_cast<std::uint8_t>(id), static_cast<std::uint8_t>(id >> 8),
                           static_cast<std::uint8_t>(id >> 16), 255}};
        };
        for (std::size_t k = 1; k + 1 < faces[i].vertices.size(); ++k) v.insert(v.end(), {at(0), at(k), at(k + 1)});
    }
    return v;
}

struct Context {
    std::unique_ptr<std::remove_pointer_t<OSMesaContext>, decltype(&OSMesaDestroyContext)> ctx{
        OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr), &OSMesaDestroyContext};
    std::vector<std::uint8_t> pixels;
};

// A context drawing into `pixels` (bottom row first), set up for `frame`.
bool makeCurrent(Context& c, const cg::FrameSpec& frame)
{
    c.pixels.assign(static_cast<std::size_t>(frame.width) * frame.height * 4, 0);
    if (!c.ctx || !OSMesaMakeCurrent(c.ctx.get(), c.pixels.data(), GL_UNSIGNED_BYTE, frame.width, frame.height))
        return false;
    glViewport(0, 0, frame.width, frame.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double x = frame.S * nearZ / frame.d, y = x * frame.height / frame.width;
    glFrustum(-x, x, -y, y, nearZ, farZ);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS); // ties keep the earlier face, as the z-buffer's do
    glDisable(GL_DITHER);
    glShadeModel(GL_FLAT);
    glClearColor(0, 0, 0, 0);
    return true;
}

void draw(GLsizei count)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, count);
    glFinish();
}

// The pixels that show another face than the z-buffer's frame (rows flipped: GL's start at the bottom).
int differing(const Context& c, const cg::FaceFrame& zbuffer, const cg::FrameSpec& frame)
{
    int n = 0;
    for (int r = 0; r < frame.height; ++r)
        for (int col = 0; col < frame.width; ++col) {
            const std::uint8_t* p = &c.pixels[(static_cast<std::size_t>(frame.height - 1 - r) * frame.width + col) * 4];
            const int face = static_cast<int>(p[0] | p[1] << 8 | p[2] << 16) - 1;
            n += face != zbuffer[static_cast<std::size_t>(r) * frame.width + col];
        }
    return n;
}

// Arguments as BM_SphereZBuffer's: the frame's side, and 1 to draw only the front faces.
void BM_SphereOSMesa(benchmark::State& state)
{
    const auto faces = bench::sphereEyeFaces(state.range(1) != 0);
    const cg::FrameSpec frame = bench::sphereFrame(static_cast<int>(state.range(0)));
    Context c;
    if (!makeCurrent(c, frame)) {
        state.SkipWithError("OSMesa: no context");
        return;
    }
    const std::vector<Vertex> v = triangles(faces);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), &v[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), v[0].rgba);
    const auto count = static_cast<GLsizei>(v.size());
    for (auto _ : state) draw(count);
    state.counters["faces"] = static_cast<double>(faces.size());
    state.counters["differing"] = differing(c, cg::zbufferFrame(faces, frame), frame);
    state.SetLabel(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
}
BENCHMARK(BM_SphereOSMesa)
    ->ArgNames({"size", "culled"})
    ->ArgsProduct({{256, 1024}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

} // namespace
