#include "transforms/spherical.hpp"

#include "core/angles.hpp"

#include <cmath>

namespace cg {

Vec3 toRectangular(const Spherical& s)
{
    const double st = sinDeg(s.thetaDeg), ct = cosDeg(s.thetaDeg), sp = sinDeg(s.phiDeg), cp = cosDeg(s.phiDeg);
    return {s.D * sp * ct, s.D * sp * st, s.D * cp};
}

SphericalResult toSpherical(Vec3 p)
{
    SphericalResult r;
    const double rho = std::hypot(p.x, p.y); // distance from the Z axis
    r.s.D = std::hypot(rho, p.z);
    if (r.s.D == 0) {
        r.thetaDefined = r.phiDefined = false;
        return r;
    }
    r.s.phiDeg = degrees(std::atan2(rho, p.z)); // 0…180, exact at the poles
    if (rho == 0) {
        r.thetaDefined = false;
        return r;
    }
    r.s.thetaDeg = degrees(std::atan2(p.y, p.x));
    return r;
}

} // namespace cg
