#include "lock_screen.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace ui {

LockScreen::LockScreen(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("lockScreen"));
    heading_ = new QLabel(this);
    heading_->setObjectName(QStringLiteral("lockHeading"));
    heading_->setWordWrap(true);
    QFont big = heading_->font();
    big.setPointSizeF(big.pointSizeF() * 1.4);
    heading_->setFont(big);
    notice_ = new QLabel(this);
    notice_->setObjectName(QStringLiteral("lockNotice"));
    notice_->setWordWrap(true);
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("lockName"));
    password_ = new QLineEdit(this);
    password_->setObjectName(QStringLiteral("lockPassword"));
    password_->setEchoMode(QLineEdit::Password);
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("lockMessage"));
    message_->setWordWrap(true);
    unlock_ = new QPushButton(this);
    unlock_->setObjectName(QStringLiteral("lockUnlock"));
    unlock_->setDefault(true);
    other_ = new QPushButton(tr("Sign in as another user"), this);
    other_->setObjectName(QStringLiteral("lockOtherUser"));
    connect(unlock_, &QPushButton::clicked, this, &LockScreen::submit);
    connect(password_, &QLineEdit::returnPressed, this, &LockScreen::submit);
    connect(name_, &QLineEdit::returnPressed, password_, qOverload<>(&QWidget::setFocus));
    connect(other_, &QPushButton::clicked, this, &LockScreen::switchUser);

    auto* form = new QFormLayout;
    form->addRow(tr("User name"), name_);
    form->addRow(tr("Password"), password_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(other_);
    buttons->addStretch(1);
    buttons->addWidget(unlock_);

    auto* panel = new QWidget(this);
    panel->setMaximumWidth(480);
    auto* inner = new QVBoxLayout(panel);
    inner->addWidget(heading_);
    inner->addWidget(notice_);
    inner->addLayout(form);
    inner->addWidget(message_);
    inner->addLayout(buttons);

    auto* outer = new QVBoxLayout(this);
    outer->addStretch(1);
    outer->addWidget(panel, 0, Qt::AlignHCenter);
    outer->addStretch(2);
}

void LockScreen::prepare(const QString& name, const QString& displayName, const QString& notice)
{
    lockedBy_ = name;
    password_->clear();
    message_->clear();
    name_->setText(name);
    name_->setReadOnly(!name.isEmpty());
    other_->setVisible(!name.isEmpty());
    if (name.isEmpty()) {
        heading_->setText(tr("MicroSim — Sign in"));
        unlock_->setText(tr("Sign in"));
    } else {
        heading_->setText(tr("Locked by %1").arg(displayName.isEmpty() ? name : displayName));
        unlock_->setText(tr("Unlock"));
    }
    notice_->setText(notice.isEmpty() && !name.isEmpty()
                         ? tr("This workstation was locked. Enter your password to continue where you left off.")
                         : notice);
    (name.isEmpty() ? name_ : password_)->setFocus();
}

void LockScreen::showMessage(const QString& message) { message_->setText(message); }

void LockScreen::submit()
{
    const QString name = name_->text().trimmed();
    if (name.isEmpty()) {
        message_->setText(tr("Enter your user name."));
        name_->setFocus();
        return;
    }
    const QString password = password_->text();
    password_->clear();  // never left on screen, whatever the answer
    emit signInRequested(name, password);
    password_->setFocus();
}

void LockScreen::switchUser()
{
    name_->setReadOnly(false);
    name_->clear();
    password_->clear();
    message_->setText(tr("Signing in as another user ends %1's session.").arg(lockedBy_));
    unlock_->setText(tr("Sign in"));
    name_->setFocus();
}

}  // namespace ui
