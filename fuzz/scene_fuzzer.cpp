// The scene reader: every input is read as an L02 scene (window and segments), an L03 scene
// (zooms) and a scene of faces (L08–L10). A refusal must say why; an accepted scene must read
// back the same from what Save scene… writes; and the lessons run on it (L02's clipper, L03's
// zooms, L08–L10 on faces) end with every number finite, traced and silent alike.
#include "finite.hpp"
#include "fuzz_common.hpp"
#include "session/scene_file.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static const cg::Scene likes[] = {fuzz::defaultScene("L02"), fuzz::defaultScene("L03"), cg::PolygonScene{}};
    // A copy, as readSceneFile's readAll() gives: the reader may rely on the trailing NUL.
    const QByteArray text(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    for (const cg::Scene& like : likes) {
        QString error;
        const auto scene = cgstep::parseScene(text, like, QStringLiteral("fuzz.json"), &error);
        if (!scene) {
            fuzz::check(!error.isEmpty(), "a refused scene has a message");
            continue;
        }
        fuzz::check(scene->index() == like.index(), "the scene is of the lesson's kind");
        QString again;
        const auto back = cgstep::parseScene(cgstep::sceneToJson(*scene), like, QStringLiteral("saved.json"), &again);
        fuzz::check(back.has_value(), "a saved scene reads back");
        fuzz::check(back && *back == *scene, "a saved scene reads back the same");
        std::vector<const char*> ids = {std::holds_alternative<cg::ClipScene>(like) ? "L02" : "L03"};
        if (const auto* p = std::get_if<cg::PolygonScene>(&*scene)) {
            // L08–L10 walk every face and every pair: a small scene keeps each run quick.
            if (p->polygons.size() > 40) continue;
            ids = {"L08", "L09", "L10"};
        }
        for (const char* id : ids) {
            const cg::LessonProgram* program = cg::findLessonProgram(id);
            // The scene's own view where the lesson's ranges allow it, as the window takes it.
            cg::Params params = program->defaults();
            for (const auto& [name, v] : cg::sceneView(*scene))
                if (program->check(name, v) == cg::ParamProblem::None) params[name] = v;
            cg::Recorder traced, silent = cg::Recorder::silent();
            program->run(params, *scene, traced);
            program->run(params, *scene, silent);
            fuzz::check(traced.answers() == silent.answers(), "traced and silent runs agree");
            for (const cg::Step& s : traced.steps())
                for (const cg::Record& r : s.records)
                    fuzz::check(cg::test::notFinite(r).empty(), "every number is finite");
        }
    }
    return 0;
}
