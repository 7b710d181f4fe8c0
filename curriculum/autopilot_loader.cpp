#include "autopilot_loader.h"

#include "json_reader.h"
#include "shipped_data.h"

#include <simcore/runtime/grasp_lift_autopilot.h>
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
        else root.fail(QStringLiteral("type"), QStringLiteral("unknown autopilot type '%1' (known: grasp_lift)").arg(type));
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
