#include "models/wireframe.hpp"

namespace cg {

std::vector<Vec3> Wireframe::edgePoints(const std::vector<Vec3>& at) const
{
    std::vector<Vec3> out;
    out.reserve(edges.size() * 2);
    for (auto [a, b] : edges) {
        out.push_back(at[static_cast<std::size_t>(a)]);
        out.push_back(at[static_cast<std::size_t>(b)]);
    }
    return out;
}

const Wireframe& house()
{
    static const Wireframe h = [] {
        Wireframe w;
        w.vertices = {
            {0, 0, 0},       {4, 0, 0},       {4, 3, 0},       {0, 3, 0},       // 0–3 floor
            {0, 0, 2.5},     {4, 0, 2.5},     {4, 3, 2.5},     {0, 3, 2.5},     // 4–7 eaves
            {0, 1.5, 4},     {4, 1.5, 4},                                       // 8–9 ridge
            {2.8, 0.4, 2.9}, {3.4, 0.4, 2.9}, {3.4, 0.8, 3.3}, {2.8, 0.8, 3.3}, // 10–13 chimney foot, on the roof
            {2.8, 0.4, 4.4}, {3.4, 0.4, 4.4}, {3.4, 0.8, 4.4}, {2.8, 0.8, 4.4}, // 14–17 chimney top
        };
        w.edges = {
            {0, 1},   {1, 2},   {2, 3},   {3, 0},           // floor
            {4, 5},   {5, 6},   {6, 7},   {7, 4},           // eaves
            {0, 4},   {1, 5},   {2, 6},   {3, 7},           // corners
            {8, 9},   {4, 8},   {7, 8},   {5, 9},   {6, 9}, // roof
            {10, 11}, {11, 12}, {12, 13}, {13, 10}, {14, 15}, {15, 16},
            {16, 17}, {17, 14}, {10, 14}, {11, 15}, {12, 16}, {13, 17}, // chimney
        };
        return w;
    }();
    return h;
}

} // namespace cg
