#include <simcore/scene_jitter.h>

#include <cmath>
#include <numbers>

namespace simcore {

namespace {

// splitmix64: fixed output for a fixed seed, unlike std::uniform_real_distribution.
class Stream {
public:
    explicit Stream(std::uint64_t seed) : s_(seed) {}
    double uniform()  // [0, 1)
    {
        std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return double(z >> 11) * 0x1.0p-53;
    }
    double symmetric() { return 2.0 * uniform() - 1.0; }

private:
    std::uint64_t s_;
};

}  // namespace

std::vector<VesselJitter> jitterScene(SceneDef& scene, std::uint64_t seed, const JitterDef& def)
{
    Stream rng(seed);
    std::vector<VesselJitter> out;
    for (VesselObjectDef& v : scene.vessels) {
        VesselDef& d = v.vessel;
        const Vec3 axis = d.axis.normalized();
        const Vec3 cut = d.origin + axis * d.length_mm;
        VesselJitter j;
        j.vessel = v.name;
        Vec3 u;
        do u = Vec3(rng.symmetric(), rng.symmetric(), rng.symmetric());
        while (u.squaredNorm() > 1.0);
        j.shift_mm = def.maxShift_mm * u;
        // Reflected back across the limit plane: stays in the ball, keeps the spread.
        const double into = j.shift_mm.dot(axis);
        if (into > def.maxIntoGap_mm) j.shift_mm -= 2.0 * (into - def.maxIntoGap_mm) * axis;
        // A direction perpendicular to the axis, uniform around it.
        const Vec3 helper = std::abs(axis.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
        const Vec3 e1 = axis.cross(helper).normalized(), e2 = axis.cross(e1);
        const double phi = 2.0 * std::numbers::pi * rng.uniform();
        j.turnAxis = std::cos(phi) * e1 + std::sin(phi) * e2;
        j.turn_deg = def.maxTurn_deg * rng.uniform();
        const Eigen::AngleAxisd turn(j.turn_deg * std::numbers::pi / 180.0, j.turnAxis);
        const Vec3 newAxis = (turn * axis).normalized();
        const Vec3 newCut = cut + j.shift_mm;
        d.axis = newAxis;
        d.origin = newCut - newAxis * d.length_mm;
        out.push_back(j);
    }
    return out;
}

}  // namespace simcore
