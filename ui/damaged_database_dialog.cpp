#include "damaged_database_dialog.h"

#include <db/database.h>
#include <db/errors.h>
#include <db/maintenance.h>

#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>

namespace ui {

bool offerRestoreFromBackup(const QString& databasePath, const QStringList& problems, QWidget* parent)
{
    const QStringList backups = db::listBackups(db::Database::backupDirFor(databasePath));
    QMessageBox box(QMessageBox::Critical, QObject::tr("MicroSim — Damaged database"),
                    QObject::tr("The database %1 failed its integrity check. It has not been changed.").arg(databasePath),
                    QMessageBox::NoButton, parent);
    box.setObjectName(QStringLiteral("damagedDatabaseBox"));
    box.setDetailedText(problems.join(QLatin1Char('\n')));
    QPushButton* restore = nullptr;
    if (!backups.isEmpty()) {
        box.setInformativeText(QObject::tr("The newest backup is %1 (%2). Restoring it keeps the damaged file beside it.")
                                   .arg(QFileInfo(backups.first()).fileName(),
                                        QFileInfo(backups.first()).lastModified().toString(Qt::ISODate)));
        restore = box.addButton(QObject::tr("Restore newest backup"), QMessageBox::AcceptRole);
    } else {
        box.setInformativeText(QObject::tr("No backup was found. Ask your administrator for help."));
    }
    box.addButton(QObject::tr("Quit"), QMessageBox::RejectRole);
    box.exec();
    if (!restore || box.clickedButton() != restore) return false;
    try {
        const db::RestoreResult r = db::restoreDatabase(backups.first(), databasePath);
        QMessageBox::information(parent, QObject::tr("MicroSim"),
                                 QObject::tr("The backup was restored. The damaged file was kept as %1.").arg(r.setAside));
        return true;
    } catch (const db::DbError& e) {
        QMessageBox::critical(parent, QObject::tr("MicroSim"), QObject::tr("The backup could not be restored: %1").arg(e.message()));
        return false;
    }
}

}  // namespace ui
