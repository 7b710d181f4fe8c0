// The compiled-in translations load and translate real strings of the shell.
#include <ui/translations.h>

#include <QtTest>

class TstTranslations : public QObject {
    Q_OBJECT
private slots:
    void loads_data();
    void loads();
};

void TstTranslations::loads_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("signIn");
    QTest::addColumn<QString>("quit");
    QTest::newRow("de") << "de" << QString::fromUtf8("Anmelden") << QString::fromUtf8("Beenden");
    QTest::newRow("es") << "es" << QString::fromUtf8("Iniciar sesión") << QString::fromUtf8("Salir");
}

void TstTranslations::loads()
{
    QFETCH(QString, language);
    QFETCH(QString, signIn);
    QFETCH(QString, quit);
    for (QTranslator* t : QCoreApplication::instance()->findChildren<QTranslator*>()) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
    QCOMPARE(ui::installTranslations(*QCoreApplication::instance(), language), language);
    QCOMPARE(QCoreApplication::translate("ui::LoginDialog", "Sign in"), signIn);
    QCOMPARE(QCoreApplication::translate("ui::SetupDialog", "Quit"), quit);
}

QTEST_MAIN(TstTranslations)
#include "tst_translations.moc"
