#include "script_loader.h"

#include "json_reader.h"

#include <simcore/definition_error.h>

#include <QCryptographicHash>
#include <QFile>

namespace curriculum {

namespace {

constexpr int kScriptFormatVersion = 1;

simcore::Vec3 vec3(const JsonReader& r, const QString& key)
{
    const JsonReader v = r.object(key);
    return {v.number(QStringLiteral("x")), v.number(QStringLiteral("y")), v.number(QStringLiteral("z"))};
}

}  // namespace

LoadedScript parseScript(const QString& file, const QByteArray& bytes)
{
    const JsonReader root = JsonReader::fromBytes(file, bytes);
    root.formatVersion(kScriptFormatVersion);
    LoadedScript out;
    out.source = file;
    out.contentHash = QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
    simcore::ScriptDef& d = out.def;
    const QString interp = root.string(QStringLiteral("interpolation"), QStringLiteral("linear"));
    if (interp == QLatin1String("linear")) d.interpolation = simcore::ScriptDef::Interpolation::Linear;
    else if (interp == QLatin1String("catmull_rom")) d.interpolation = simcore::ScriptDef::Interpolation::CatmullRom;
    else root.fail(QStringLiteral("interpolation"), QStringLiteral("must be linear or catmull_rom, got '%1'").arg(interp));
    d.sampleRate_hz = root.number(QStringLiteral("sample_rate_hz"), d.sampleRate_hz, 1.0, 10000.0);

    const QList<JsonReader> instruments = root.objects(QStringLiteral("instruments"));
    if (instruments.isEmpty()) root.fail(QStringLiteral("instruments"), QStringLiteral("must name at least one instrument"));
    for (const JsonReader& ins : instruments) {
        simcore::InstrumentScript s;
        const QString name = ins.string(QStringLiteral("instrument"));
        if (name == QLatin1String("left")) s.instrument = simcore::Instrument::Left;
        else if (name == QLatin1String("right")) s.instrument = simcore::Instrument::Right;
        else ins.fail(QStringLiteral("instrument"), QStringLiteral("must be left or right, got '%1'").arg(name));
        for (const auto& other : d.instruments)
            if (other.instrument == s.instrument) ins.fail(QStringLiteral("instrument"), QStringLiteral("'%1' is scripted twice").arg(name));
        const QList<JsonReader> frames = ins.objects(QStringLiteral("keyframes"));
        if (frames.isEmpty()) ins.fail(QStringLiteral("keyframes"), QStringLiteral("must not be empty"));
        for (const JsonReader& f : frames) {
            simcore::Keyframe k;
            k.time_s = f.number(QStringLiteral("t_s"), std::nullopt, 0.0, 86400.0);
            if (!s.keyframes.empty() && !(k.time_s > s.keyframes.back().time_s))
                f.fail(QStringLiteral("t_s"), QStringLiteral("must be later than the previous keyframe (%1)").arg(s.keyframes.back().time_s));
            k.pose.position_mm = vec3(f, QStringLiteral("position_mm"));
            if (f.has(QStringLiteral("orientation"))) {
                const JsonReader q = f.object(QStringLiteral("orientation"));
                const simcore::Quat quat(q.number(QStringLiteral("w")), q.number(QStringLiteral("x")), q.number(QStringLiteral("y")),
                                         q.number(QStringLiteral("z")));
                // Hand-written files carry rounded numbers: accept near-unit, store unit.
                if (std::abs(quat.norm() - 1.0) > 1e-3)
                    f.fail(QStringLiteral("orientation"), QStringLiteral("must be a unit quaternion (norm %1)").arg(quat.norm()));
                k.pose.orientation = quat.normalized();
            }
            k.jaw = f.number(QStringLiteral("jaw"), 1.0, 0.0, 1.0);
            s.keyframes.push_back(k);
        }
        d.instruments.push_back(std::move(s));
    }
    try {
        simcore::validate(d);
    } catch (const simcore::DefinitionError& e) {
        throw LoadError(file, QString::fromStdString(e.field()), QString::fromUtf8(e.what()));
    }
    return out;
}

LoadedScript loadScript(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) throw LoadError(path, {}, QStringLiteral("cannot read the script (%1)").arg(f.errorString()));
    return parseScript(path, f.readAll());
}

}  // namespace curriculum
