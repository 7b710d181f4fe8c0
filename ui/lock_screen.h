#pragma once
#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;

namespace ui {

// What the main window shows instead of its content while locked: the signed-in
// user's name with a password field, or, after "Sign in as another user" (or a
// restore, which signs everyone out), an empty name field. It only collects the
// credentials; the main window checks them (with the lockout) and decides.
class LockScreen : public QWidget {
    Q_OBJECT
public:
    explicit LockScreen(QWidget* parent = nullptr);

    // Locked by `displayName` (user `name`); an empty name means nobody is
    // signed in. `notice` explains why (empty: the idle lock).
    void prepare(const QString& name, const QString& displayName, const QString& notice = {});
    void showMessage(const QString& message);

signals:
    void signInRequested(const QString& name, const QString& password);

private:
    void submit();
    void switchUser();

    QString lockedBy_;
    QLabel* heading_;
    QLabel* notice_;
    QLineEdit* name_;
    QLineEdit* password_;
    QPushButton* unlock_;
    QPushButton* other_;
    QLabel* message_;
};

}  // namespace ui
