#include "shipped_data.h"

#include "load_error.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace curriculum {

QString resolveShipped(const QString& kind, const QString& nameOrPath)
{
    const QString resource = QStringLiteral(":/curriculum/%1/%2.json").arg(kind, nameOrPath);
    if (!nameOrPath.contains('/') && QFileInfo::exists(resource)) return resource;
    return nameOrPath;
}

QStringList shippedNames(const QString& kind)
{
    QStringList names;
    const QDir dir(QStringLiteral(":/curriculum/%1").arg(kind));
    for (const QFileInfo& fi : dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        names << fi.completeBaseName();
    return names;
}

ShippedFile readShipped(const QString& kind, const QString& nameOrPath, const QString& noun)
{
    const QString path = resolveShipped(kind, nameOrPath);
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw LoadError(nameOrPath, {}, QStringLiteral("no built-in %1 of that name and no readable file (%2)").arg(noun, f.errorString()));
    return {path, f.readAll()};
}

}  // namespace curriculum
