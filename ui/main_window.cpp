#include "main_window.h"

#include "viewport/viewport_widget.h"

#include <curriculum/lesson.h>
#include <simcore/definition_error.h>

#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

namespace ui {

MainWindow::MainWindow(const db::User& user, QWidget* parent) : QMainWindow(parent), user_(user)
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("MicroSim — %1").arg(user.displayName));

    lessons_ = new QListWidget(this);
    lessons_->setObjectName(QStringLiteral("lessonList"));
    for (const QString& id : curriculum::builtInLessonIds()) {
        QString title = id;
        try {
            title = curriculum::loadLesson(id).title;
        } catch (const curriculum::LoadError&) {
            // Listed by id; opening it reports the reason.
        }
        auto* item = new QListWidgetItem(title, lessons_);
        item->setData(Qt::UserRole, id);
    }
    connect(lessons_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        if (item) openLesson(item->data(Qt::UserRole).toString());
    });

    lessonTitle_ = new QLabel(this);
    lessonTitle_->setObjectName(QStringLiteral("lessonTitle"));
    viewport_ = new ViewportWidget(this);

    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(lessonTitle_);
    rightLayout->addWidget(viewport_, 1);

    auto* split = new QSplitter(this);
    split->addWidget(lessons_);
    split->addWidget(right);
    split->setStretchFactor(1, 1);
    setCentralWidget(split);
    buildMenus();
    statusBar()->showMessage(tr("Signed in as %1 (%2)").arg(user.displayName, db::roleName(user.role)));
    resize(1280, 800);

    if (lessons_->count() > 0) lessons_->setCurrentRow(0);
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::quit);
    quit->setObjectName(QStringLiteral("actionQuit"));
    quit->setShortcut(QKeySequence::Quit);
    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* reset = view->addAction(tr("&Reset view"), viewport_, &ViewportWidget::resetView);
    reset->setObjectName(QStringLiteral("actionResetView"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About MicroSim"), this, [this] {
        QMessageBox::about(this, tr("About MicroSim"),
                           tr("MicroSim %1\nA simulator for training microvascular anastomosis.")
                               .arg(QApplication::applicationVersion()));
    });
}

bool MainWindow::openLesson(const QString& lessonId)
{
    try {
        const curriculum::Lesson lesson = curriculum::loadLesson(lessonId);
        const curriculum::LoadedScene scene = curriculum::loadScene(lesson.sceneName);
        viewport_->showSnapshot(simcore::restSnapshot(scene.def));
        viewport_->resetView();
        lessonTitle_->setText(lesson.title);
        return true;
    } catch (const curriculum::LoadError& e) {
        lessonTitle_->setText(tr("This lesson cannot be opened: %1").arg(e.message()));
    } catch (const simcore::DefinitionError& e) {
        lessonTitle_->setText(tr("This lesson's scene is invalid: %1").arg(QString::fromUtf8(e.what())));
    }
    return false;
}

}  // namespace ui
