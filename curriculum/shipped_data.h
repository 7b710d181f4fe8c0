#pragma once
// Where shipped data lives: Qt resources under :/curriculum/<kind>/<name>.json,
// compiled into every binary so that nothing needs installing.
#include <QString>
#include <QStringList>

namespace curriculum {

// A built-in name of that kind ("scenes", "lessons", "autopilot") becomes its
// resource path; anything else is taken as a file system path.
QString resolveShipped(const QString& kind, const QString& nameOrPath);
QStringList shippedNames(const QString& kind);

struct ShippedFile {
    QString path;      // resource or file path actually read
    QByteArray bytes;
};
// Reads a built-in file by name or any file by path; throws LoadError saying that
// there is no built-in `noun` of that name and no readable file.
ShippedFile readShipped(const QString& kind, const QString& nameOrPath, const QString& noun);

}  // namespace curriculum
