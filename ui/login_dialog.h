#pragma once
#include <db/user.h>

#include <QDialog>

#include <optional>

class QLabel;
class QLineEdit;
class QPushButton;

namespace db {
class AccountRepository;
struct LoginResult;
}

namespace ui {

// Asks for a user name and password and checks them through the account
// repository. Accepted only with a valid, active account.
class LoginDialog : public QDialog {
    Q_OBJECT
public:
    explicit LoginDialog(db::AccountRepository& accounts, QWidget* parent = nullptr);
    const std::optional<db::User>& user() const { return user_; }

    // What to tell the person after a refused sign-in (also used by the lock
    // screen); empty for LoginStatus::Ok.
    static QString messageFor(const db::LoginResult& result);

private:
    void tryLogin();

    db::AccountRepository& accounts_;
    QLineEdit* name_;
    QLineEdit* password_;
    QLabel* message_;
    QPushButton* login_;
    std::optional<db::User> user_;
};

}  // namespace ui
