#pragma once
#include <db/user.h>

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;

namespace db {
class Database;
}

namespace ui {

// An administrator creates an account: name, display name, role, cohort and a
// first password (typed twice).
class NewAccountDialog : public QDialog {
    Q_OBJECT
public:
    NewAccountDialog(db::Database& db, const db::User& admin, QWidget* parent = nullptr);

private:
    void create();

    db::Database& db_;
    db::User admin_;
    QLineEdit* name_;
    QLineEdit* displayName_;
    QComboBox* role_;
    QComboBox* cohort_;
    QLineEdit* password_;
    QLineEdit* repeat_;
    QLabel* message_;
};

}  // namespace ui
