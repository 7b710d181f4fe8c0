#pragma once
#include <db/user.h>

#include <QDialog>

#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;

namespace db {
class Database;
}

namespace ui {

// The administrator's account list: add accounts, reset a password,
// deactivate or reactivate an account (records are kept). The data layer checks
// the role again on every call; this dialog only offers what an admin may do.
class AccountsDialog : public QDialog {
    Q_OBJECT
public:
    AccountsDialog(db::Database& db, const db::User& admin, QWidget* parent = nullptr);

    // "Trainee", "Supervisor", "Administrator" in the interface language.
    static QString roleLabel(db::Role role);

    void reload();
    // Selects the row of the user with that login name; false when not listed.
    bool select(const QString& name);

private:
    const db::User* selected() const;
    void updateButtons();
    void addAccount();
    void resetPassword();
    void toggleActive();
    void report(const QString& message);

    db::Database& db_;
    db::User admin_;
    std::vector<db::User> users_;
    QTableWidget* table_;
    QPushButton* add_;
    QPushButton* reset_;
    QPushButton* toggle_;
    QLabel* message_;
};

}  // namespace ui
