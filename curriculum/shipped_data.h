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

}  // namespace curriculum
