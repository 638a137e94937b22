// What L08–L10 draw of a polygon scene: its faces in the world view and as the eye sees them on
// the screen, each by the part it plays on the step; face numbers; the vectors of the back-face
// test; the near-plane step.
#pragma once

#include "algorithms/backface.hpp"
#include "core/record.hpp"
#include "lessons/face_view.hpp"

#include <vector>

namespace cg {

// The part each face of the scene plays on a step, by index: Subject (the face under study,
// drawn as an outline with its first vertex marked), Reference, Result, Ghost (a back face not
// yet removed, dashed), Discarded (removed, faint).
using FaceRoles = std::vector<Role>;

// The options of a 3D step of L08–L10: the world view beside the screen view, which fits the
// faces (the screen's edge may be far larger), holding still from step to step.
StepOptions faceSpaceStep();

// Each role's faces as one record of edges in both views, named face, faces, front_faces,
// back_faces and removed_faces.
void recordFaces(Recorder& rec, const PolygonScene& scene, const SeenScene& seen, const FaceRoles& roles);

// What every step of L08 and L09 draws: the world's axes, the screen's edge, the eye and the
// faces by role.
void recordFaceScene(Recorder& rec, const PolygonScene& scene, const SeenScene& seen, const FaceRoles& roles);

// The first step of L08 and L09: the scene as it is, every edge drawn (figs 3.2, 2.16), each face
// numbered. Which of them should not be seen?
void everyEdgeStep(Recorder& rec, const PolygonScene& scene, const SeenScene& seen);

// The face numbers at the faces' centres, in both views.
void recordFaceNumbers(Recorder& rec, const PolygonScene& scene, const SeenScene& seen);

// Vectors as a table of x, y, z, its rows named by the label NAME.rows; nothing drawn.
void recordVectorTable(Recorder& rec, const std::string& name, const std::vector<Vec3>& vectors);

// u and v along the face's first edges, n from its centre, l from the eye to its first vertex,
// each named at its tip; the face's vertex numbers.
void recordFaceVectors(Recorder& rec, const Face& face, const BackfaceTest& t, Vec3 eye);

// `text` at the face's centre in both views (the verdict of a test, "n · l = 76 → {outcome.back}"),
// and the face's vertex numbers on the screen.
// In the world view only `inWorld` is written (the outcome), so that it stays off the vectors.
void recordVerdict(Recorder& rec, const Face& face, const SeenFace& seen, const std::string& text,
                   const std::string& inWorld);

// A step near_plane when some face crosses the plane Ze = d/10 or lies behind it: a decision
// near_cut (cut, behind) for each. Nothing when every face is in front.
void nearPlaneStep(Recorder& rec, const PolygonScene& scene, const SeenScene& seen);

} // namespace cg
