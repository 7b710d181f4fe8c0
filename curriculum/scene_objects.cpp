#include "scene_objects.h"

#include <simcore/tissue/quasi_static.h>

#include <cmath>

namespace curriculum {

simcore::Vec3 readVec3(const JsonReader& r, const QString& key, const simcore::Vec3& fallback)
{
    if (!r.has(key)) return fallback;
    const JsonReader v = r.object(key);
    return {v.number(QStringLiteral("x")), v.number(QStringLiteral("y")), v.number(QStringLiteral("z"))};
}

namespace {

simcore::Vec3 readDirection(const JsonReader& r, const QString& key, const simcore::Vec3& fallback)
{
    const simcore::Vec3 d = readVec3(r, key, fallback);
    if (d.norm() < 1e-9) r.fail(key, QStringLiteral("must be a non-zero direction"));
    return d.normalized();
}

simcore::Quat readOrientation(const JsonReader& r, const QString& key)
{
    if (!r.has(key)) return simcore::Quat::Identity();
    const JsonReader q = r.object(key);
    simcore::Quat out(q.number(QStringLiteral("w")), q.number(QStringLiteral("x")), q.number(QStringLiteral("y")),
                      q.number(QStringLiteral("z")));
    if (out.norm() < 1e-9) r.fail(key, QStringLiteral("must be a non-zero quaternion"));
    return out.normalized();
}

}  // namespace

simcore::VesselDef readVessel(const JsonReader& o)
{
    simcore::VesselDef d = simcore::defaultVesselDef();
    d.outerRadius_mm = o.number(QStringLiteral("outer_radius_mm"), d.outerRadius_mm, 0.05, 10.0);
    d.wallThickness_mm = o.number(QStringLiteral("wall_thickness_mm"), d.wallThickness_mm, 0.01, 5.0);
    d.length_mm = o.number(QStringLiteral("length_mm"), d.length_mm, 0.1, 100.0);
    d.rings = o.integer(QStringLiteral("rings"), d.rings, 2, 2000);
    d.nodesPerRing = o.integer(QStringLiteral("nodes_per_ring"), d.nodesPerRing, 3, 2000);
    d.youngsModulus_MPa = o.number(QStringLiteral("youngs_modulus_mpa"), d.youngsModulus_MPa, 1e-4, 1e3);
    d.stiffening = o.number(QStringLiteral("stiffening"), d.stiffening, 0.0, 100.0);
    d.density_g_per_mm3 = o.number(QStringLiteral("density_g_per_mm3"), d.density_g_per_mm3, 1e-6, 1.0);
    d.damping_per_s = o.number(QStringLiteral("damping_per_s"), d.damping_per_s, 0.0, 1e6);
    d.clampStart = o.boolean(QStringLiteral("clamp_start"), d.clampStart);
    d.clampEnd = o.boolean(QStringLiteral("clamp_end"), d.clampEnd);
    d.origin = readVec3(o, QStringLiteral("origin_mm"), d.origin);
    d.axis = readDirection(o, QStringLiteral("axis"), d.axis);
    if (d.wallThickness_mm >= d.outerRadius_mm)
        o.fail(QStringLiteral("wall_thickness_mm"), QStringLiteral("must be less than outer_radius_mm (%1)").arg(d.outerRadius_mm));
    return d;
}

simcore::VesselDef readMembrane(const JsonReader& o)
{
    simcore::VesselDef d = simcore::defaultVesselDef();
    d.shape = simcore::VesselShape::Sheet;
    d.width_mm = o.number(QStringLiteral("width_mm"), d.width_mm, 0.1, 200.0);
    d.wallThickness_mm = o.number(QStringLiteral("thickness_mm"), 0.15, 0.01, 5.0);
    d.length_mm = o.number(QStringLiteral("length_mm"), 3.0, 0.1, 100.0);
    d.rings = o.integer(QStringLiteral("rows"), 20, 2, 2000);
    d.nodesPerRing = o.integer(QStringLiteral("nodes_across"), 30, 3, 2000);
    d.youngsModulus_MPa = o.number(QStringLiteral("youngs_modulus_mpa"), d.youngsModulus_MPa, 1e-4, 1e3);
    d.stiffening = o.number(QStringLiteral("stiffening"), d.stiffening, 0.0, 100.0);
    d.density_g_per_mm3 = o.number(QStringLiteral("density_g_per_mm3"), d.density_g_per_mm3, 1e-6, 1.0);
    d.damping_per_s = o.number(QStringLiteral("damping_per_s"), d.damping_per_s, 0.0, 1e6);
    d.clampStart = o.boolean(QStringLiteral("clamp_far_edge"), true);
    d.clampEnd = false;  // the slit edge is free: that is where the needle goes
    d.clampSides = o.boolean(QStringLiteral("clamp_sides"), d.clampSides);
    d.origin = readVec3(o, QStringLiteral("origin_mm"), d.origin);
    d.axis = readDirection(o, QStringLiteral("axis"), d.axis);
    if (std::abs(d.axis.z()) > 0.9)
        o.fail(QStringLiteral("axis"), QStringLiteral("must run along the table (a membrane lies flat, its upper face towards +z)"));
    return d;
}

simcore::SutureObjectDef readSuture(const JsonReader& o, const std::string& name)
{
    simcore::SutureObjectDef d;
    d.name = name;
    simcore::SutureDef& s = d.suture;
    s.length_mm = o.number(QStringLiteral("length_mm"), s.length_mm, 20.0, 500.0);
    s.segmentLength_mm = o.number(QStringLiteral("segment_length_mm"), s.segmentLength_mm, 0.02, 0.5);
    s.diameter_mm = o.number(QStringLiteral("diameter_mm"), s.diameter_mm, 0.005, 0.5);
    s.breakingTension_uN = 1e6 * o.number(QStringLiteral("breaking_tension_n"), s.breakingTension_uN * 1e-6, 1e-3, 100.0);
    s.needleChord_mm = o.number(QStringLiteral("needle_chord_mm"), s.needleChord_mm, 0.5, 30.0);
    s.needleArcFraction = o.number(QStringLiteral("needle_arc_fraction"), s.needleArcFraction, 0.05, 0.75);
    // The medium: 0 in air; an irrigated field is saline, where the thread sinks at its drag-limited speed.
    s.sinkSpeed_mm_per_s = o.number(QStringLiteral("sink_speed_mm_per_s"), s.sinkSpeed_mm_per_s, 0.0, 100.0);
    d.swage_mm = readVec3(o, QStringLiteral("swage_mm"), d.swage_mm);
    d.direction = readDirection(o, QStringLiteral("direction"), d.direction);
    d.needleSide = readDirection(o, QStringLiteral("needle_side"), d.needleSide);
    d.heldBy = o.string(QStringLiteral("held_by"), QString()).toStdString();
    if (o.has(QStringLiteral("pre_pierced")))
        for (const JsonReader& pp : o.objects(QStringLiteral("pre_pierced"))) {
            if (!pp.has(QStringLiteral("point_mm"))) pp.fail(QStringLiteral("point_mm"), QStringLiteral("is required"));
            d.prePierced.push_back({pp.string(QStringLiteral("vessel")).toStdString(), readVec3(pp, QStringLiteral("point_mm"), {})});
        }
    if (o.has(QStringLiteral("path_mm")))
        for (const JsonReader& pt : o.objects(QStringLiteral("path_mm"))) {
            const simcore::Vec3 p(pt.number(QStringLiteral("x")), pt.number(QStringLiteral("y")), pt.number(QStringLiteral("z")));
            const simcore::Vec3 before = d.path_mm.empty() ? d.swage_mm : d.path_mm.back();
            if ((p - before).norm() < 1e-9)
                o.fail(QStringLiteral("path_mm"), QStringLiteral("point %1 repeats the point before it (or the swage)").arg(d.path_mm.size()));
            d.path_mm.push_back(p);
        }
    if (std::abs(d.needleSide.dot(d.direction)) > 0.999)
        o.fail(QStringLiteral("needle_side"), QStringLiteral("must not be parallel to direction"));
    return d;
}

simcore::InstrumentObjectDef readInstrument(const JsonReader& o, const std::string& name)
{
    simcore::InstrumentObjectDef d;
    d.name = name;
    const QString tool = o.string(QStringLiteral("tool"));
    if (tool == QLatin1String("forceps")) d.tool = simcore::defaultForcepsDef();
    else if (tool == QLatin1String("needle_holder")) d.tool = simcore::defaultNeedleHolderDef();
    else if (tool == QLatin1String("micro_scissors")) d.tool = simcore::defaultMicroScissorsDef();
    else o.fail(QStringLiteral("tool"), QStringLiteral("unknown tool '%1' (known: forceps, needle_holder, micro_scissors)").arg(tool));
    d.tool.name = name;
    const QString hand = o.string(QStringLiteral("hand"));
    if (hand == QLatin1String("left")) d.hand = simcore::Instrument::Left;
    else if (hand == QLatin1String("right")) d.hand = simcore::Instrument::Right;
    else o.fail(QStringLiteral("hand"), QStringLiteral("must be 'left' or 'right', got '%1'").arg(hand));
    d.tool.jawLength_mm = o.number(QStringLiteral("jaw_length_mm"), d.tool.jawLength_mm, 0.2, 30.0);
    d.tool.jawWidth_mm = o.number(QStringLiteral("jaw_width_mm"), d.tool.jawWidth_mm, 0.05, 10.0);
    d.tool.maxOpening_deg = o.number(QStringLiteral("max_opening_deg"), d.tool.maxOpening_deg, 1.0, 120.0);
    d.restPose.position_mm = readVec3(o, QStringLiteral("rest_position_mm"), d.restPose.position_mm);
    d.restPose.orientation = readOrientation(o, QStringLiteral("rest_orientation"));
    return d;
}

simcore::TissueSolverDef readTissueSolver(const JsonReader& o)
{
    simcore::TissueSolverDef d;
    d.solver = o.string(QStringLiteral("solver"), QString::fromStdString(d.solver)).toStdString();
    if (d.solver != "newton-pcg" && d.solver != "relaxation" && d.solver != "newton-direct")
        o.fail(QStringLiteral("solver"), QStringLiteral("unknown solver (known: newton-pcg, relaxation, newton-direct)"));
    d.iterationsPerStep = o.integer(QStringLiteral("iterations_per_step"), d.iterationsPerStep, 1, 1000);
    d.sleepMotion_mm = o.number(QStringLiteral("sleep_motion_mm"), d.sleepMotion_mm, 0.0, 1.0);
    return d;
}

}  // namespace curriculum
