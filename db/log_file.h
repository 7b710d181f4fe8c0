#pragma once
// The program's log file in the user's data directory: warnings, criticals and
// fatals (never passwords: the data layer never puts one in a message), rotated
// at maxBytes into log.1 ... log.<keep>.
#include <QString>

namespace db {

QString defaultLogPath();  // <AppDataLocation>/microsim.log
// Installs a Qt message handler; messages still reach the previous handler
// (stderr). Call once, early in main().
void installLogFile(const QString& path = defaultLogPath(), qint64 maxBytes = 1 << 20, int keep = 3);
// Removes the handler (tests).
void uninstallLogFile();

}  // namespace db
