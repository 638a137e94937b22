// The Lab on the command line: `cgstep bench [--json] [--quick]` measures every stage and prints
// its rows (with --ui the window's steps instead, ui_bench.hpp); `cgstep mesh --size N
// --shading S --max-coverage-error E --max-level-error G [--json]` finds the coarsest sphere
// mesh meeting both bounds at N × N pixels.
#pragma once

#include "algorithms/sphere_shading.hpp"
#include "lab/mesh_search.hpp"

#include <QString>
#include <QStringList>

namespace cgstep {

struct Options;

// What `mesh` searches for, checked before Qt starts.
struct MeshOptions {
    int size = 256;
    cg::SphereShading shading = cg::SphereShading::Gouraud;
    lab::MeshBounds bounds;
};

namespace limits {
constexpr int kMinMeshSize = 16, kMaxMeshSize = 1024;
}

// The refusal of the first bad or missing value of `mesh`, or an empty string with *m filled.
QString checkMeshOptions(const Options& o, MeshOptions* m);

// The refusal of --lesson or --lang given to bench without --ui, or an empty string.
QString checkBenchOptions(const Options& o);

// Each prints its output with `print`; the result is the exit code, *error set when not 0.
int runBench(const Options& o, const QStringList& args, void (*print)(const QString&), QString* error);
int runMesh(const Options& o, const QStringList& args, const MeshOptions& m, void (*print)(const QString&),
            QString* error);

} // namespace cgstep
