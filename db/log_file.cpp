#include "log_file.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMutex>
#include <QStandardPaths>

namespace db {

namespace {
struct LogState {
    QMutex mutex;
    QString path;
    qint64 maxBytes = 0;
    int keep = 0;
    QtMessageHandler previous = nullptr;
    bool installed = false;
};
LogState& state()
{
    static LogState s;
    return s;
}

void rotate(const LogState& s)
{
    QFile::remove(QStringLiteral("%1.%2").arg(s.path).arg(s.keep));
    for (int i = s.keep - 1; i >= 1; --i) QFile::rename(QStringLiteral("%1.%2").arg(s.path).arg(i), QStringLiteral("%1.%2").arg(s.path).arg(i + 1));
    QFile::rename(s.path, s.path + QStringLiteral(".1"));
}

void handler(QtMsgType type, const QMessageLogContext& ctx, const QString& msg)
{
    LogState& s = state();
    if (type != QtDebugMsg && type != QtInfoMsg) {
        QMutexLocker lock(&s.mutex);
        if (QFileInfo(s.path).size() >= s.maxBytes) rotate(s);
        QFile f(s.path);
        if (f.open(QIODevice::Append | QIODevice::Text, QFileDevice::ReadOwner | QFileDevice::WriteOwner)) {
            const char* level = type == QtWarningMsg ? "warning" : type == QtCriticalMsg ? "critical" : "fatal";
            f.write(QStringLiteral("%1 %2 %3\n")
                        .arg(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs), QLatin1String(level), msg)
                        .toUtf8());
        }
    }
    if (s.previous) s.previous(type, ctx, msg);
}
}  // namespace

QString defaultLogPath()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/microsim.log");
}

void installLogFile(const QString& path, qint64 maxBytes, int keep)
{
    LogState& s = state();
    {
        QMutexLocker lock(&s.mutex);
        s.path = QFileInfo(path).absoluteFilePath();
        s.maxBytes = maxBytes;
        s.keep = keep < 1 ? 1 : keep;
        QDir().mkpath(QFileInfo(s.path).absolutePath());
        if (s.installed) return;
        s.installed = true;
    }
    s.previous = qInstallMessageHandler(handler);
}

void uninstallLogFile()
{
    LogState& s = state();
    if (!s.installed) return;
    qInstallMessageHandler(s.previous);
    s.previous = nullptr;
    s.installed = false;
}

}  // namespace db
