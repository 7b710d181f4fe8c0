#pragma once
#include <QDialog>

#include <functional>

class QLabel;
class QLineEdit;

namespace ui {

// Asks for a new password twice (and, for one's own password, the current one)
// and hands them to `apply`, which throws db::DbError when the data layer
// refuses; the dialog then stays open with the reason.
class PasswordDialog : public QDialog {
    Q_OBJECT
public:
    enum class Mode {
        Change,  // the signed-in user's own password: asks for the current one
        Reset,   // an administrator sets another user's password
    };
    using Apply = std::function<void(const QString& currentPassword, const QString& newPassword)>;

    PasswordDialog(Mode mode, const QString& userName, Apply apply, QWidget* parent = nullptr);

private:
    void submit();

    Mode mode_;
    Apply apply_;
    QLineEdit* current_ = nullptr;
    QLineEdit* new_;
    QLineEdit* repeat_;
    QLabel* message_;
};

}  // namespace ui
