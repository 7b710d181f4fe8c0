#include "scene_loader.h"

#include "json_reader.h"
#include "shipped_data.h"

#include <simcore/definition_error.h>

#include <QCryptographicHash>

namespace curriculum {

namespace {

constexpr int kSceneFormatVersion = 1;

simcore::Vec3 vec3(const JsonReader& r, const QString& key, const simcore::Vec3& fallback)
{
    if (!r.has(key)) return fallback;
    const JsonReader v = r.object(key);
    return {v.number(QStringLiteral("x")), v.number(QStringLiteral("y")), v.number(QStringLiteral("z"))};
}

simcore::VesselDef vesselDef(const JsonReader& o)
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
    d.origin = vec3(o, QStringLiteral("origin_mm"), d.origin);
    d.axis = vec3(o, QStringLiteral("axis"), d.axis);
    if (d.wallThickness_mm >= d.outerRadius_mm)
        o.fail(QStringLiteral("wall_thickness_mm"), QStringLiteral("must be less than outer_radius_mm (%1)").arg(d.outerRadius_mm));
    if (d.axis.norm() < 1e-9) o.fail(QStringLiteral("axis"), QStringLiteral("must be a non-zero direction"));
    return d;
}

}  // namespace

LoadedScene parseScene(const QString& file, const QByteArray& bytes)
{
    const JsonReader root = JsonReader::fromBytes(file, bytes);
    root.formatVersion(kSceneFormatVersion);
    LoadedScene out;
    out.source = file;
    out.def.name = root.string(QStringLiteral("name")).toStdString();
    out.title = root.string(QStringLiteral("title"), QString::fromStdString(out.def.name));
    out.contentHash = QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();

    QStringList names;
    for (const JsonReader& o : root.objects(QStringLiteral("objects"))) {
        const QString name = o.string(QStringLiteral("name"));
        if (name.isEmpty()) o.fail(QStringLiteral("name"), QStringLiteral("must not be empty"));
        if (names.contains(name)) o.fail(QStringLiteral("name"), QStringLiteral("'%1' is used twice").arg(name));
        names << name;
        const QString type = o.string(QStringLiteral("type"));
        if (type == QLatin1String("vessel")) {
            out.def.vessels.push_back({name.toStdString(), vesselDef(o)});
        } else {
            o.fail(QStringLiteral("type"), QStringLiteral("unknown object type '%1' (known: vessel)").arg(type));
        }
    }
    return out;
}

LoadedScene loadScene(const QString& nameOrPath)
{
    const ShippedFile f = readShipped(QStringLiteral("scenes"), nameOrPath, QStringLiteral("scene"));
    return parseScene(f.path, f.bytes);
}

QStringList builtInSceneNames() { return shippedNames(QStringLiteral("scenes")); }

}  // namespace curriculum
