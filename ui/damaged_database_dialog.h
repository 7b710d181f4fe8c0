#pragma once
#include <QString>
#include <QStringList>

class QWidget;

namespace ui {

// Shown when the database file fails its integrity check at start. Offers the
// newest backup; restoring never overwrites the damaged file (the data layer sets
// it aside). Returns true when a backup was restored and the program may retry.
bool offerRestoreFromBackup(const QString& databasePath, const QStringList& problems, QWidget* parent = nullptr);

}  // namespace ui
