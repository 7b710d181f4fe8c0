<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <source>MicroSim</source>
        <translation>MicroSim</translation>
    </message>
    <message>
        <source>The database cannot be opened:
%1</source>
        <translation>Die Datenbank kann nicht geöffnet werden:
%1</translation>
    </message>
</context>
<context>
    <name>ui::LoginDialog</name>
    <message>
        <source>MicroSim — Sign in</source>
        <translation>MicroSim — Anmelden</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Benutzername</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>Sign in</source>
        <translation>Anmelden</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>Sign in to practise or review microvascular anastomosis.</source>
        <translation>Melden Sie sich an, um mikrovaskuläre Anastomosen zu üben oder zu beurteilen.</translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation>Geben Sie Ihren Benutzernamen ein.</translation>
    </message>
    <message>
        <source>The database could not be read: %1</source>
        <translation>Die Datenbank konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Unknown user name or wrong password.</source>
        <translation>Unbekannter Benutzername oder falsches Passwort.</translation>
    </message>
</context>
<context>
    <name>ui::MainWindow</name>
    <message>
        <source>MicroSim — %1</source>
        <translation>MicroSim — %1</translation>
    </message>
    <message>
        <source>Signed in as %1 (%2)</source>
        <translation>Angemeldet als %1 (%2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Reset view</source>
        <translation>Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About MicroSim</source>
        <translation>&amp;Über MicroSim</translation>
    </message>
    <message>
        <source>About MicroSim</source>
        <translation>Über MicroSim</translation>
    </message>
    <message>
        <source>MicroSim %1
A simulator for training microvascular anastomosis.</source>
        <translation>MicroSim %1
Ein Simulator für das Training mikrovaskulärer Anastomosen.</translation>
    </message>
    <message>
        <source>This lesson cannot be opened: %1</source>
        <translation>Diese Lektion kann nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>This lesson's scene is invalid: %1</source>
        <translation>Die Szene dieser Lektion ist ungültig: %1</translation>
    </message>
</context>
<context>
    <name>ui::SetupDialog</name>
    <message>
        <source>MicroSim — First start</source>
        <translation>MicroSim — Erster Start</translation>
    </message>
    <message>
        <source>Administrator user name</source>
        <translation>Benutzername des Administrators</translation>
    </message>
    <message>
        <source>Display name</source>
        <translation>Anzeigename</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>Repeat password</source>
        <translation>Passwort wiederholen</translation>
    </message>
    <message>
        <source>Create administrator</source>
        <translation>Administrator anlegen</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>This workstation has no accounts yet. Create the administrator, who then adds supervisors and trainees.</source>
        <translation>Dieser Arbeitsplatz hat noch keine Konten. Legen Sie den Administrator an, der dann Betreuer und Weiterbildungsassistenten hinzufügt.</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Geben Sie einen Benutzernamen ein.</translation>
    </message>
    <message numerus="yes">
        <source>The password needs at least %n characters.</source>
        <translation>
            <numerusform>Das Passwort muss mindestens %n Zeichen haben.</numerusform><numerusform>Das Passwort muss mindestens %n Zeichen haben.</numerusform></translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation>Die beiden Passwörter stimmen nicht überein.</translation>
    </message>
    <message>
        <source>The account could not be created: %1</source>
        <translation>Das Konto konnte nicht angelegt werden: %1</translation>
    </message>
</context>
</TS>