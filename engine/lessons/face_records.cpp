#include "lessons/face_records.hpp"

#include "lessons/space_records.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace cg {

namespace {

const char* roleName(Role r)
{
    switch (r) {
    case Role::Subject: return "face";
    case Role::Result: return "front_faces";
    case Role::Reference: return "faces";
    case Role::Ghost: return "back_faces";
    case Role::Discarded: return "removed_faces";
    }
    return "faces";
}

Vec3 centreOf(const std::vector<Vec3>& v)
{
    Vec3 c;
    for (const Vec3& p : v) c = c + (1.0 / static_cast<double>(v.size())) * p;
    return c;
}

template <class P>
void addEdges(std::vector<P>& out, const std::vector<P>& v)
{
    for (std::size_t k = 0; k < v.size(); ++k) {
        out.push_back(v[k]);
        out.push_back(v[(k + 1) % v.size()]);
    }
}

// The size of the scene: how long the drawn vectors may be and still fit beside it.
double sceneSize(const std::vector<Vec3>& v)
{
    Vec3 lo = v.front(), hi = v.front();
    for (const Vec3& p : v) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-9});
}

} // namespace

StepOptions faceSpaceStep()
{
    StepOptions o = spaceStep();
    o.frame = "faces";
    o.fit = {"face", "faces", "front_faces", "back_faces", "removed_faces"};
    return o;
}

void recordFaces(Recorder& rec, const PolygonScene& scene, const SeenScene& seen, const FaceRoles& roles)
{
    if (!rec.tracing()) return;
    for (Role role : {Role::Discarded, Role::Ghost, Role::Reference, Role::Result}) {
        std::vector<Vec3> world;
        std::vector<Vec2> screen;
        for (std::size_t i = 0; i < roles.size(); ++i) {
            if (roles[i] != role) continue;
            addEdges(world, scene.polygons[i].vertices);
            addEdges(screen, seen.faces[i].screen);
        }
        if (world.empty()) continue;
        record3(rec, roleName(role), world, Shape::Segments, role);
        if (!screen.empty()) rec.points(roleName(role), screen, Shape::Segments, role);
    }
    // The face under study last, so that it is drawn over the others.
    for (std::size_t i = 0; i < roles.size(); ++i) {
        if (roles[i] != Role::Subject) continue;
        record3(rec, "face", scene.polygons[i].vertices, Shape::Polygon, Role::Subject);
        if (seen.faces[i].screen.size() >= 3) rec.points("face", seen.faces[i].screen, Shape::Polygon, Role::Subject);
    }
}

void recordFaceScene(Recorder& rec, const PolygonScene& scene, const SeenScene& seen, const FaceRoles& roles)
{
    recordWorldAxes(rec, 2);
    recordScreenEdge(rec, seen.eye.S);
    record3(rec, "eye_position", {eyeFrame(seen.v).at}, Shape::Markers, Role::Reference, {"E"});
    recordFaces(rec, scene, seen, roles);
}

void everyEdgeStep(Recorder& rec, const PolygonScene& scene, const SeenScene& seen)
{
    rec.beginStep("scene");
    rec.scalar("face_count", static_cast<double>(scene.polygons.size()));
    recordFaceScene(rec, scene, seen, FaceRoles(scene.polygons.size(), Role::Result));
    recordFaceNumbers(rec, scene, seen);
}

void recordFaceNumbers(Recorder& rec, const PolygonScene& scene, const SeenScene& seen)
{
    if (!rec.tracing()) return;
    std::vector<Vec3> world;
    PointsRecord screen{"face_numbers", 2, {}, Shape::Labels, Role::Reference};
    std::vector<std::string> texts;
    for (std::size_t i = 0; i < scene.polygons.size(); ++i) {
        world.push_back(centreOf(scene.polygons[i].vertices));
        texts.push_back(std::to_string(i));
        // A face wholly behind the near plane has no place on the screen.
        const auto& s = seen.faces[i].screen;
        if (s.empty()) continue;
        Vec2 c;
        for (const Vec2& q : s) c = c + (1.0 / static_cast<double>(s.size())) * q;
        screen.points.emplace_back(Vec3{c.x, c.y, 0});
        screen.texts.push_back(std::to_string(i));
    }
    record3(rec, "face_numbers", world, Shape::Labels, Role::Reference, texts);
    rec.points(std::move(screen));
}

void recordVectorTable(Recorder& rec, const std::string& name, const std::vector<Vec3>& vectors)
{
    if (!rec.tracing()) return;
    PointsRecord t{name, 3, {}, Shape::Labels, Role::Reference};
    for (const Vec3& v : vectors) t.points.emplace_back(v);
    t.table = true;
    rec.points(std::move(t));
}

void recordFaceVectors(Recorder& rec, const Face& face, const BackfaceTest& t, Vec3 eye)
{
    if (!rec.tracing()) return;
    const Vec3 p0 = face.vertices[0], c = centreOf(face.vertices);
    // n is twice the face's area long; drawn at half the face's size, it shows the way it points.
    const double nLength = 0.5 * sceneSize(face.vertices);
    const Vec3 n = (nLength / std::max(length(t.n), 1e-300)) * t.n;
    record3(rec, "edge_vectors", {p0, p0 + t.u, p0, p0 + t.v}, Shape::Arrows, Role::Subject);
    record3(rec, "normal", {c, c + n}, Shape::Arrows, Role::Result);
    record3(rec, "to_face", {eye, p0}, Shape::Arrows, Role::Reference);
    record3(rec, "vector_names", {p0 + 1.1 * t.u, p0 + 1.1 * t.v, c + 1.15 * n, eye + 0.5 * t.l}, Shape::Labels,
            Role::Subject, {"u", "v", "n", "l"});
    std::vector<std::string> numbers;
    for (std::size_t k = 0; k < face.vertices.size(); ++k) numbers.push_back(std::to_string(k));
    record3(rec, "vertex_numbers", face.vertices, Shape::Labels, Role::Subject, numbers);
}

void recordVerdict(Recorder& rec, const Face& face, const SeenFace& seen, const std::string& text,
                   const std::string& inWorld)
{
    if (!rec.tracing()) return;
    record3(rec, "verdict", {centreOf(face.vertices)}, Shape::Labels, Role::Subject, {inWorld});
    if (seen.screen.empty()) return;
    Vec2 c;
    PointsRecord numbers{"vertex_numbers", 2, {}, Shape::Labels, Role::Subject};
    for (std::size_t k = 0; k < seen.screen.size(); ++k) {
        c = c + (1.0 / static_cast<double>(seen.screen.size())) * seen.screen[k];
        numbers.points.emplace_back(Vec3{seen.screen[k].x, seen.screen[k].y, 0});
        numbers.texts.push_back(std::to_string(k));
    }
    PointsRecord verdict{"verdict", 2, {Vec3{c.x, c.y, 0}}, Shape::Labels, Role::Subject};
    verdict.texts = {text};
    rec.points(std::move(verdict));
    // A cut face has other vertices than the scene's: number them only when they are the same.
    if (seen.cut == NearCut::Whole) rec.points(std::move(numbers));
}

void nearPlaneStep(Recorder& rec, const PolygonScene& scene, const SeenScene& seen)
{
    const bool any = std::any_of(seen.faces.begin(), seen.faces.end(),
                                 [](const SeenFace& f) { return f.cut != NearCut::Whole; });
    if (!any) return;
    rec.beginStep("near_plane");
    rec.scalar("near", seen.eye.near(), "Ze = d / 10");
    FaceRoles roles(scene.polygons.size(), Role::Reference);
    for (const SeenFace& f : seen.faces) {
        if (f.cut == NearCut::Whole) continue;
        rec.decision("near_cut", {{"polygon", static_cast<std::int64_t>(f.polygon)}},
                     f.cut == NearCut::Cut ? "cut" : "behind");
        roles[f.polygon] = f.cut == NearCut::Cut ? Role::Result : Role::Discarded;
    }
    recordFaceScene(rec, scene, seen, roles);
}

} // namespace cg
