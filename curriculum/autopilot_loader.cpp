#include "autopilot_loader.h"

#include "json_reader.h"
#include "shipped_data.h"

#include <simcore/runtime/grasp_lift_autopilot.h>
#include <simcore/runtime/knot_tying_autopilot.h>
#include <simcore/runtime/stitch_autopilot.h>
#include <simcore/definition_error.h>

#include <QCryptographicHash>

namespace curriculum {

namespace {

constexpr int kAutopilotFormatVersion = 1;

simcore::Instrument readHand(const JsonReader& o)
{
    const QString hand = o.string(QStringLiteral("hand"), QStringLiteral("left"));
    if (hand == QLatin1String("left")) return simcore::Instrument::Left;
    if (hand == QLatin1String("right")) return simcore::Instrument::Right;
    o.fail(QStringLiteral("hand"), QStringLiteral("must be 'left' or 'right', got '%1'").arg(hand));
}

std::unique_ptr<simcore::Autopilot> readGraspLift(const JsonReader& o)
{
    simcore::GraspLiftDef d;
    d.vessel = o.string(QStringLiteral("vessel"), QString::fromStdString(d.vessel)).toStdString();
    d.hand = readHand(o);
    d.fromCut_mm = o.number(QStringLiteral("from_cut_mm"), d.fromCut_mm, 0.0, 100.0);
    d.bite_mm = o.number(QStringLiteral("bite_mm"), d.bite_mm, 0.001, 5.0);
    d.approachHeight_mm = o.number(QStringLiteral("approach_height_mm"), d.approachHeight_mm, 0.01, 50.0);
    d.lift_mm = o.number(QStringLiteral("lift_mm"), d.lift_mm, 0.001, 10.0);
    d.approach_s = o.number(QStringLiteral("approach_s"), d.approach_s, 0.01, 600.0);
    d.descend_s = o.number(QStringLiteral("descend_s"), d.descend_s, 0.01, 600.0);
    d.jaw_s = o.number(QStringLiteral("jaw_s"), d.jaw_s, 0.01, 60.0);
    d.lift_s = o.number(QStringLiteral("lift_s"), d.lift_s, 0.01, 600.0);
    d.hold_s = o.number(QStringLiteral("hold_s"), d.hold_s, 0.01, 600.0);
    d.withdraw_s = o.number(QStringLiteral("withdraw_s"), d.withdraw_s, 0.01, 600.0);
    d.sampleRate_hz = o.number(QStringLiteral("sample_rate_hz"), d.sampleRate_hz, 1.0, 2000.0);
    return std::make_unique<simcore::GraspLiftAutopilot>(d);
}

// The stitch autopilot (type "stitch" or "expert"); keys in the README and docs/runtime.md.
std::unique_ptr<simcore::Autopilot> readStitch(const JsonReader& o)
{
    simcore::StitchDef d;
    d.vesselA = o.string(QStringLiteral("vessel_a"), QString::fromStdString(d.vesselA)).toStdString();
    d.vesselB = o.string(QStringLiteral("vessel_b"), QString::fromStdString(d.vesselB)).toStdString();
    const QString driver = o.string(QStringLiteral("driver"), QStringLiteral("right"));
    if (driver != QLatin1String("left") && driver != QLatin1String("right"))
        o.fail(QStringLiteral("driver"), QStringLiteral("must be 'left' or 'right', got '%1'").arg(driver));
    d.driver = driver == QLatin1String("left") ? simcore::Instrument::Left : simcore::Instrument::Right;
    d.catcher = driver == QLatin1String("left") ? simcore::Instrument::Right : simcore::Instrument::Left;
    if (o.has(QStringLiteral("stitches"))) {
        d.angles_deg.clear();
        for (const JsonReader& s : o.objects(QStringLiteral("stitches")))
            d.angles_deg.push_back(s.number(QStringLiteral("angle_deg"), std::nullopt, -90.0, 90.0));
    }
    d.biteWalls = o.number(QStringLiteral("bite_walls"), d.biteWalls, 0.5, 20.0);
    d.entryError_deg = o.number(QStringLiteral("entry_error_deg"), d.entryError_deg, -59.0, 59.0);
    d.backWall = o.boolean(QStringLiteral("back_wall"), d.backWall);
    d.breakThread = o.boolean(QStringLiteral("break_thread"), d.breakThread);
    d.breakGrasp_mm = o.number(QStringLiteral("break_grasp_mm"), d.breakGrasp_mm, 0.5, 20.0);
    d.breakReach_mm = o.number(QStringLiteral("break_reach_mm"), d.breakReach_mm, 0.05, 2.0);
    d.breakPull_mm = o.number(QStringLiteral("break_pull_mm"), d.breakPull_mm, 0.1, 50.0);
    d.lumenDepth_mm = o.number(QStringLiteral("lumen_depth_mm"), d.lumenDepth_mm, 0.01, 1.0);
    d.wallClearance_mm = o.number(QStringLiteral("wall_clearance_mm"), d.wallClearance_mm, 0.01, 5.0);
    d.approachArc_mm = o.number(QStringLiteral("approach_arc_mm"), d.approachArc_mm, 0.01, 5.0);
    d.clearance_mm = o.number(QStringLiteral("clearance_mm"), d.clearance_mm, 0.01, 20.0);
    d.emerge_mm = o.number(QStringLiteral("emerge_mm"), d.emerge_mm, 0.05, 4.0);
    d.catchFromTip_mm = o.number(QStringLiteral("catch_from_tip_mm"), d.catchFromTip_mm, 0.01, 4.0);
    d.catchReach_mm = o.number(QStringLiteral("catch_reach_mm"), d.catchReach_mm, 0.01, 3.0);
    d.swageClearance_mm = o.number(QStringLiteral("swage_clearance_mm"), d.swageClearance_mm, 0.01, 10.0);
    d.tail_mm = o.number(QStringLiteral("tail_mm"), d.tail_mm, 0.1, 50.0);
    d.maxPull_mm = o.number(QStringLiteral("max_pull_mm"), d.maxPull_mm, 1.0, 200.0);
    d.safeRadius_mm = o.number(QStringLiteral("safe_radius_mm"), d.safeRadius_mm, 0.5, 50.0);
    d.waitOut_mm = o.number(QStringLiteral("wait_out_mm"), d.waitOut_mm, 0.01, 50.0);
    d.waitAlong_mm = o.number(QStringLiteral("wait_along_mm"), d.waitAlong_mm, 0.01, 50.0);
    d.stitch_s = o.number(QStringLiteral("stitch_s"), d.stitch_s, 1.0, 3600.0);
    d.moveSpeed_mm_per_s = o.number(QStringLiteral("move_speed_mm_per_s"), d.moveSpeed_mm_per_s, 0.01, 100.0);
    d.driveSpeed_mm_per_s = o.number(QStringLiteral("drive_speed_mm_per_s"), d.driveSpeed_mm_per_s, 0.01, 20.0);
    d.turnSpeed_deg_per_s = o.number(QStringLiteral("turn_speed_deg_per_s"), d.turnSpeed_deg_per_s, 1.0, 2000.0);
    d.extractSpeed_mm_per_s = o.number(QStringLiteral("extract_speed_mm_per_s"), d.extractSpeed_mm_per_s, 0.01, 50.0);
    d.pullSpeed_mm_per_s = o.number(QStringLiteral("pull_speed_mm_per_s"), d.pullSpeed_mm_per_s, 0.01, 100.0);
    d.jaw_s = o.number(QStringLiteral("jaw_s"), d.jaw_s, 0.01, 60.0);
    d.readyHold_s = o.number(QStringLiteral("ready_hold_s"), d.readyHold_s, 0.01, 600.0);
    d.sampleRate_hz = o.number(QStringLiteral("sample_rate_hz"), d.sampleRate_hz, 1.0, 2000.0);
    return std::make_unique<simcore::StitchAutopilot>(d);
}

// Knot tying: "throws" is an array of {"wraps": 1|2, "winding": 1|-1}; the rest
// are KnotTyingDef's fields in snake case with their units.
std::unique_ptr<simcore::Autopilot> readKnotTying(const JsonReader& o)
{
    simcore::KnotTyingDef d;
    d.suture = o.string(QStringLiteral("suture"), QString::fromStdString(d.suture)).toStdString();
    d.wrapHand = readHand(o);
    d.throws.clear();
    for (const JsonReader& t : o.objects(QStringLiteral("throws")))
        d.throws.push_back({t.integer(QStringLiteral("wraps"), 1, 1, 3), t.integer(QStringLiteral("winding"), 1, -1, 1)});
    auto num = [&](const char* key, double& field, double lo, double hi) { field = o.number(QLatin1String(key), field, lo, hi); };
    num("long_grasp_mm", d.longGrasp_mm, 0.5, 50.0);
    num("short_grasp_mm", d.shortGrasp_mm, 0.0, 50.0);
    num("wrap_height_mm", d.wrapHeight_mm, 0.1, 20.0);
    num("wrap_offset_mm", d.wrapOffset_mm, -10.0, 10.0);
    num("wrap_back_mm", d.wrapBack_mm, 0.1, 20.0);
    num("wrap_radius_mm", d.wrapRadius_mm, 0.1, 20.0);
    num("pitch_deg", d.pitch_deg, 0.0, 79.0);
    num("reach_opening", d.reachOpening, 0.31, 1.0);
    num("draw_back_mm", d.drawBack_mm, 0.1, 20.0);
    num("slack_mm", d.slack_mm, 0.0, 20.0);
    num("pull_height_mm", d.pullHeight_mm, 0.0, 20.0);
    num("approach_height_mm", d.approachHeight_mm, 0.01, 20.0);
    num("lift_away_mm", d.liftAway_mm, 0.01, 50.0);
    num("move_s", d.move_s, 0.01, 60.0);
    num("descend_s", d.descend_s, 0.01, 60.0);
    num("jaw_s", d.jaw_s, 0.01, 60.0);
    num("lift_s", d.lift_s, 0.01, 60.0);
    num("wrap_s", d.wrap_s, 0.01, 60.0);
    num("reach_s", d.reach_s, 0.01, 60.0);
    num("draw_s", d.draw_s, 0.01, 60.0);
    num("tighten_s", d.tighten_s, 0.01, 60.0);
    num("away_s", d.away_s, 0.01, 60.0);
    num("settle_s", d.settle_s, 0.01, 600.0);
    num("sample_rate_hz", d.sampleRate_hz, 1.0, 2000.0);
    return std::make_unique<simcore::KnotTyingAutopilot>(d);
}

}  // namespace

LoadedAutopilot parseAutopilot(const QString& file, const QByteArray& bytes)
{
    const JsonReader root = JsonReader::fromBytes(file, bytes);
    root.formatVersion(kAutopilotFormatVersion);
    LoadedAutopilot out;
    out.source = file;
    out.name = root.string(QStringLiteral("name"));
    out.contentHash = QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
    const QString type = root.string(QStringLiteral("type"));
    try {
        if (type == QLatin1String("grasp_lift")) out.pilot = readGraspLift(root);
        else if (type == QLatin1String("stitch") || type == QLatin1String("expert")) out.pilot = readStitch(root);
        else if (type == QLatin1String("knot_tying")) out.pilot = readKnotTying(root);
        else root.fail(QStringLiteral("type"), QStringLiteral("unknown autopilot type '%1' (known: grasp_lift, stitch, expert, knot_tying)").arg(type));
    } catch (const simcore::DefinitionError& e) {
        throw LoadError(file, QString::fromStdString(e.field()), QString::fromUtf8(e.what()));
    }
    return out;
}

LoadedAutopilot loadAutopilot(const QString& nameOrPath)
{
    const ShippedFile f = readShipped(QStringLiteral("autopilot"), nameOrPath, QStringLiteral("autopilot"));
    return parseAutopilot(f.path, f.bytes);
}

QStringList builtInAutopilotNames() { return shippedNames(QStringLiteral("autopilot")); }

}  // namespace curriculum
