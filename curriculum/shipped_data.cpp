#include "shipped_data.h"

#include <QDir>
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

}  // namespace curriculum
