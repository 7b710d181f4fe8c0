// After sign-in: the lesson list holds the built-in lessons and choosing one
// draws its scene in the viewport.
#include <curriculum/lesson.h>
#include <ui/main_window.h>
#include <ui/viewport/viewport_widget.h>

#include <QLabel>
#include <QListWidget>
#include <QSignalSpy>
#include <QtTest>

namespace {
db::User trainee()
{
    db::User u;
    u.id = 1;
    u.name = QStringLiteral("resident1");
    u.displayName = QStringLiteral("Ana");
    u.role = db::Role::Trainee;
    return u;
}
}  // namespace

class TstMainWindow : public QObject {
    Q_OBJECT
private slots:
    void listsLessonsAndDrawsTheFirst();
    void badLessonIsReportedNotFatal();
};

void TstMainWindow::listsLessonsAndDrawsTheFirst()
{
    ui::MainWindow w(trainee());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* list = w.findChild<QListWidget*>(QStringLiteral("lessonList"));
    QVERIFY(list);
    QCOMPARE(list->count(), curriculum::builtInLessonIds().size());
    QCOMPARE(list->currentItem()->data(Qt::UserRole).toString(), curriculum::builtInLessonIds().first());
    QCOMPARE(w.findChild<QLabel*>(QStringLiteral("lessonTitle"))->text(),
             curriculum::loadLesson(curriculum::builtInLessonIds().first()).title);

    // The middle of the image shows tissue, not the background mat (an
    // end-to-end scene has its narrow gap at the very centre: look along the row).
    QImage img;
    for (int i = 0; i < 5; ++i) {
        QSignalSpy spy(w.viewport(), &ui::ViewportWidget::captured);
        w.viewport()->requestCapture();
        QVERIFY(spy.wait(10000));
        img = spy.takeFirst().at(0).value<QImage>();
    }
    int tissue = 0, looked = 0;
    for (int x = img.width() * 3 / 10; x < img.width() * 7 / 10; ++x, ++looked) {
        const QColor c = img.pixelColor(x, img.height() / 2);
        if (c.rgb() != ui::ViewportWidget::backgroundColour().rgb() && c.red() > c.blue() + 40) ++tissue;
    }
    QVERIFY2(tissue > looked / 2, qPrintable(QString("%1 of %2 pixels show tissue").arg(tissue).arg(looked)));
}

void TstMainWindow::badLessonIsReportedNotFatal()
{
    ui::MainWindow w(trainee());
    QVERIFY(!w.openLesson(QStringLiteral("/nonexistent/lesson.json")));
    QVERIFY(w.findChild<QLabel*>(QStringLiteral("lessonTitle"))->text().contains(QStringLiteral("/nonexistent/lesson.json")));
}

QTEST_MAIN(TstMainWindow)
#include "tst_main_window.moc"
