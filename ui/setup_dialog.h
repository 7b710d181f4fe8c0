#pragma once
#include <QDialog>

class QLabel;
class QLineEdit;

namespace db {
class AccountRepository;
}

namespace ui {

// First start: creates the administrator account. There is no default password.
class SetupDialog : public QDialog {
    Q_OBJECT
public:
    explicit SetupDialog(db::AccountRepository& accounts, QWidget* parent = nullptr);

private:
    void create();

    db::AccountRepository& accounts_;
    QLineEdit* name_;
    QLineEdit* displayName_;
    QLineEdit* password_;
    QLineEdit* confirm_;
    QLabel* message_;
};

}  // namespace ui
