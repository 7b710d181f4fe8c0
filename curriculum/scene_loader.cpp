#include "scene_loader.h"

#include "json_reader.h"
#include "scene_objects.h"
#include "shipped_data.h"

#include <simcore/definition_error.h>

#include <QCryptographicHash>

namespace curriculum {

namespace {

constexpr int kSceneFormatVersion = 1;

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
        const std::string n = name.toStdString();
        if (type == QLatin1String("vessel")) {
            out.def.vessels.push_back({n, readVessel(o)});
        } else if (type == QLatin1String("membrane")) {
            out.def.vessels.push_back({n, readMembrane(o)});
        } else if (type == QLatin1String("suture")) {
            if (out.def.suture) o.fail(QStringLiteral("type"), QStringLiteral("a scene holds one suture"));
            out.def.suture = readSuture(o, n);
        } else if (type == QLatin1String("instrument")) {
            out.def.instruments.push_back(readInstrument(o, n));
        } else {
            o.fail(QStringLiteral("type"), QStringLiteral("unknown object type '%1' (known: vessel, membrane, suture, instrument)").arg(type));
        }
    }
    if (root.has(QStringLiteral("interactions")))
        for (const JsonReader& r : root.objects(QStringLiteral("interactions"))) {
            const QString a = r.string(QStringLiteral("a")), b = r.string(QStringLiteral("b"));
            if (!names.contains(a)) r.fail(QStringLiteral("a"), QStringLiteral("no object named '%1'").arg(a));
            if (!names.contains(b)) r.fail(QStringLiteral("b"), QStringLiteral("no object named '%1'").arg(b));
            out.def.interactions.push_back({a.toStdString(), b.toStdString()});
        }
    if (root.has(QStringLiteral("tissue"))) out.def.tissue = readTissueSolver(root.object(QStringLiteral("tissue")));
    out.def.floorZ_mm = root.number(QStringLiteral("floor_z_mm"), out.def.floorZ_mm, -100.0, 100.0);
    try {
        simcore::validate(out.def);
    } catch (const simcore::DefinitionError& e) {
        // The simcore field names the definition; the reason is what the author needs.
        throw LoadError(file, QString::fromStdString(e.field()), QString::fromUtf8(e.what()));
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
