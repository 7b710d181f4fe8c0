#pragma once
// Tracker scripts (keyframes per instrument, format documented in
// docs/runtime.md, "Script files") into simcore::ScriptDef.
#include "load_error.h"

#include <simcore/tracker/script_def.h>

#include <QByteArray>
#include <QString>

namespace curriculum {

struct LoadedScript {
    simcore::ScriptDef def;
    QString source;          // file path it came from
    QByteArray contentHash;  // SHA-256 hex of the file's bytes
};

// Throws LoadError naming the file, field and reason.
LoadedScript loadScript(const QString& path);
LoadedScript parseScript(const QString& file, const QByteArray& bytes);

}  // namespace curriculum
