#include "session/lab_names.hpp"

#include <QCoreApplication>

#include <map>

namespace cgstep {

namespace {

using Words = std::map<std::string, const char*>;

QString lookUp(const Words& words, const std::string& id)
{
    const auto it = words.find(id);
    return it == words.end() ? QString::fromStdString(id) : QCoreApplication::translate("Lab", it->second);
}

} // namespace

QString stageName(const std::string& id)
{
    static const Words words = {
        {"sphere", QT_TRANSLATE_NOOP("Lab", "the sphere's levels (L12)")},
        {"shading", QT_TRANSLATE_NOOP("Lab", "shading a faceted sphere (L11)")},
        {"hidden", QT_TRANSLATE_NOOP("Lab", "hidden lines and surfaces (L09, L10)")},
        {"intersection", QT_TRANSLATE_NOOP("Lab", "edge intersection (L09)")},
        {"containment", QT_TRANSLATE_NOOP("Lab", "containment (L09)")},
        {"depth", QT_TRANSLATE_NOOP("Lab", "normalised depth (L07)")},
        {"raster", QT_TRANSLATE_NOOP("Lab", "the 600 facets rasterised")},
    };
    return lookUp(words, id);
}

QString methodName(const std::string& id)
{
    static const Words words = {
        {"thesis", QT_TRANSLATE_NOOP("Lab", "as printed")},
        {"corrected", QT_TRANSLATE_NOOP("Lab", "corrected")},
        {"direct", QT_TRANSLATE_NOOP("Lab", "direct")},
        {"flat_endpoint1", QT_TRANSLATE_NOOP("Lab", "flat, normal at endpoint 1")},
        {"flat_centre", QT_TRANSLATE_NOOP("Lab", "flat, normal at the centre")},
        {"gouraud", QT_TRANSLATE_NOOP("Lab", "Gouraud")},
        {"per_pixel", QT_TRANSLATE_NOOP("Lab", "per pixel")},
        {"exact", QT_TRANSLATE_NOOP("Lab", "exact sphere")},
        {"pairs", QT_TRANSLATE_NOOP("Lab", "pair tests")},
        {"masking", QT_TRANSLATE_NOOP("Lab", "masking")},
        {"zbuffer", QT_TRANSLATE_NOOP("Lab", "z-buffer")},
        {"raycast", QT_TRANSLATE_NOOP("Lab", "ray cast")},
        {"determinant", QT_TRANSLATE_NOOP("Lab", "determinant")},
        {"slope", QT_TRANSLATE_NOOP("Lab", "slope")},
        {"angle_sum", QT_TRANSLATE_NOOP("Lab", "angle sum")},
        {"halfplane", QT_TRANSLATE_NOOP("Lab", "half planes")},
        {"level_span", QT_TRANSLATE_NOOP("Lab", "depth one level covers")},
        {"pair_order", QT_TRANSLATE_NOOP("Lab", "pairs ordered")},
    };
    return lookUp(words, id);
}

QString unitName(const std::string& id)
{
    static const Words words = {
        {"grey_levels", QT_TRANSLATE_NOOP("Lab", "grey levels")},
        {"pixel_fraction", QT_TRANSLATE_NOOP("Lab", "fraction of pixels")},
        {"edge_length_fraction", QT_TRANSLATE_NOOP("Lab", "fraction of edge length")},
        {"failed_fraction", QT_TRANSLATE_NOOP("Lab", "fraction failed")},
        {"misclassified_fraction", QT_TRANSLATE_NOOP("Lab", "fraction misclassified")},
        {"misordered_fraction", QT_TRANSLATE_NOOP("Lab", "fraction ordered wrongly")},
        {"depth_units", QT_TRANSLATE_NOOP("Lab", "depth units")},
    };
    return lookUp(words, id);
}

QString paramName(const std::string& id)
{
    static const Words words = {
        {"polygons", QT_TRANSLATE_NOOP("Lab", "polygons")},
        {"size", QT_TRANSLATE_NOOP("Lab", "image size")},
        {"facets", QT_TRANSLATE_NOOP("Lab", "facets")},
        {"distance", QT_TRANSLATE_NOOP("Lab", "distance from the failing case")},
        {"K1", QT_TRANSLATE_NOOP("Lab", "K1")},
        {"K2", QT_TRANSLATE_NOOP("Lab", "K2")},
        {"precision", QT_TRANSLATE_NOOP("Lab", "precision")},
    };
    return lookUp(words, id);
}

} // namespace cgstep
