#pragma once
// Scene files (curriculum/scenes/*.json, format documented in the README) into
// simcore::SceneDef.
#include "load_error.h"

#include <simcore/scene_def.h>

#include <QString>
#include <QStringList>

namespace curriculum {

struct LoadedScene {
    simcore::SceneDef def;
    QString source;       // resource or file path it came from
    QString title;        // for display
    QByteArray contentHash;  // SHA-256 hex of the file's bytes: identifies the scene in records
};

// A built-in scene name ("vessel-handling") or a path to a scene file.
// Throws LoadError naming the file, field and reason.
LoadedScene loadScene(const QString& nameOrPath);

// Parses scene JSON; `file` is used in error messages.
LoadedScene parseScene(const QString& file, const QByteArray& bytes);

QStringList builtInSceneNames();

}  // namespace curriculum
