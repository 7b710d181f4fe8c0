#include <simcore/definition_error.h>
#include <simcore/suture/suture_def.h>

#include <cmath>
#include <numbers>
#include <string>

namespace simcore {

SutureDef defaultSutureDef() { return SutureDef{}; }

namespace {
void need(bool ok, const char* field, const std::string& reason)
{
    if (!ok) throw DefinitionError(std::string("SutureDef.") + field, reason);
}
}  // namespace

void validate(const SutureDef& d)
{
    need(d.length_mm >= 20.0, "length_mm", "must be at least 20 mm, got " + std::to_string(d.length_mm));
    // 0.1 mm is the limit where the thread is in contact or knotted (the default);
    // coarser threads are accepted for kinematic uses and benchmarks.
    need(d.segmentLength_mm > 0 && d.segmentLength_mm <= 0.5, "segmentLength_mm",
         "must be in (0, 0.5] mm, got " + std::to_string(d.segmentLength_mm));
    need(d.diameter_mm > 0 && d.diameter_mm < d.segmentLength_mm, "diameter_mm",
         "must be positive and below segmentLength_mm, got " + std::to_string(d.diameter_mm));
    need(d.axialStiffness_uN > 0, "axialStiffness_uN", "must be positive");
    need(d.breakingTension_uN > 0, "breakingTension_uN", "must be positive");
    need(d.density_g_per_mm3 > 0, "density_g_per_mm3", "must be positive");
    need(d.needleChord_mm > 0, "needleChord_mm", "must be positive");
    need(d.needleArcFraction > 0 && d.needleArcFraction <= 0.75, "needleArcFraction",
         "must be in (0, 0.75], got " + std::to_string(d.needleArcFraction));
    need(d.needleEdges >= 1 && d.needleEdges <= 256, "needleEdges", "must be in [1, 256]");
    need(d.needleMass_g > 0, "needleMass_g", "must be positive");
    need(d.velocityDamping >= 0 && d.velocityDamping <= 1, "velocityDamping", "must be in [0, 1]");
    need(std::isfinite(d.sinkSpeed_mm_per_s) && d.sinkSpeed_mm_per_s >= 0, "sinkSpeed_mm_per_s", "must be finite and >= 0");
    need(d.contactIterations >= 1 && d.contactIterations <= 64, "contactIterations", "must be in [1, 64]");
}

double needleRadius(const SutureDef& d)
{
    return d.needleChord_mm / (2.0 * std::sin(std::numbers::pi * d.needleArcFraction));
}

double needleArcLength(const SutureDef& d)
{
    return needleRadius(d) * 2.0 * std::numbers::pi * d.needleArcFraction;
}

}  // namespace simcore
