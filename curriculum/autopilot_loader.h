#pragma once
// Autopilot files (curriculum/autopilot/*.json, format in the README) into
// simcore autopilots.
#include "load_error.h"

#include <simcore/runtime/autopilot.h>

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <memory>

namespace curriculum {

struct LoadedAutopilot {
    std::unique_ptr<simcore::Autopilot> pilot;
    QString name;
    QString source;
    QByteArray contentHash;  // SHA-256 hex of the file's bytes
};

// A built-in autopilot name or a path to an autopilot file. Throws LoadError.
LoadedAutopilot loadAutopilot(const QString& nameOrPath);
LoadedAutopilot parseAutopilot(const QString& file, const QByteArray& bytes);
QStringList builtInAutopilotNames();

}  // namespace curriculum
