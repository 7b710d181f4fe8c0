#include "settings_repository.h"

#include "access_control.h"
#include "audit_log.h"
#include "database.h"

namespace db {

namespace {
const QString kIdleLock = QStringLiteral("ui.idle_lock_minutes");
}

QString SettingsRepository::value(const QString& key, const QString& fallback)
{
    const QVariant v = db_.scalar(QStringLiteral("SELECT setting_value FROM settings WHERE setting_key = ?"), {key});
    return v.isValid() ? v.toString() : fallback;
}

void SettingsRepository::setValue(const User& actor, const QString& key, const QString& value)
{
    const Actor a = resolveActor(db_, actor);
    requireAdmin(a, QStringLiteral("change settings"));
    WriteTransaction tx(db_);
    // Portable upsert: delete then insert inside one transaction.
    db_.query(QStringLiteral("DELETE FROM settings WHERE setting_key = ?"), {key});
    db_.query(QStringLiteral("INSERT INTO settings (setting_key, setting_value) VALUES (?, ?)"), {key, text(value)});
    appendAudit(db_, a, QStringLiteral("setting.change"), QStringLiteral("setting:%1").arg(key), QJsonObject{{"value", value}});
    tx.commit();
}

int SettingsRepository::idleLockMinutes()
{
    bool ok = false;
    const int m = value(kIdleLock).toInt(&ok);
    return ok && m >= 0 ? m : 10;
}

void SettingsRepository::setIdleLockMinutes(const User& actor, int minutes)
{
    if (minutes < 0 || minutes > 24 * 60) throw DbError(QStringLiteral("the idle lock is 0 (never) to 1440 minutes"));
    setValue(actor, kIdleLock, QString::number(minutes));
}

}  // namespace db
