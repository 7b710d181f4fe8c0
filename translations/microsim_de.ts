<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QObject</name>
    <message>
        <source>MicroSim — Damaged database</source>
        <translation>MicroSim — Beschädigte Datenbank</translation>
    </message>
    <message>
        <source>The database %1 failed its integrity check. It has not been changed.</source>
        <translation>Die Datenbank %1 hat die Integritätsprüfung nicht bestanden. Sie wurde nicht verändert.</translation>
    </message>
    <message>
        <source>The newest backup is %1 (%2). Restoring it keeps the damaged file beside it.</source>
        <translation>Die neueste Sicherung ist %1 (%2). Beim Wiederherstellen bleibt die beschädigte Datei daneben erhalten.</translation>
    </message>
    <message>
        <source>Restore newest backup</source>
        <translation>Neueste Sicherung wiederherstellen</translation>
    </message>
    <message>
        <source>No backup was found. Ask your administrator for help.</source>
        <translation>Es wurde keine Sicherung gefunden. Wenden Sie sich an Ihren Administrator.</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>MicroSim</source>
        <translation>MicroSim</translation>
    </message>
    <message>
        <source>The backup was restored. The damaged file was kept as %1.</source>
        <translation>Die Sicherung wurde wiederhergestellt. Die beschädigte Datei wurde als %1 aufbewahrt.</translation>
    </message>
    <message>
        <source>The backup could not be restored: %1</source>
        <translation>Die Sicherung konnte nicht wiederhergestellt werden: %1</translation>
    </message>
</context>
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
    <message>
        <source>The scene cannot be loaded: %1</source>
        <translation>Die Szene kann nicht geladen werden: %1</translation>
    </message>
    <message>
        <source>The scene is invalid: %1</source>
        <translation>Die Szene ist ungültig: %1</translation>
    </message>
    <message>
        <source>Cannot write the screenshot %1</source>
        <translation>Das Bildschirmfoto %1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>No frames were rendered within 3 minutes.</source>
        <translation>Innerhalb von 3 Minuten wurde kein Bild gezeichnet.</translation>
    </message>
    <message>
        <source>Invalid --stereo, --size or --frames value.</source>
        <translation>Ungültiger Wert für --stereo, --size oder --frames.</translation>
    </message>
    <message>
        <source>The scene or autopilot cannot be loaded: %1</source>
        <translation>Die Szene oder der Autopilot kann nicht geladen werden: %1</translation>
    </message>
</context>
<context>
    <name>microsim</name>
    <message>
        <source>MicroSim microvascular anastomosis simulator</source>
        <translation>MicroSim – Simulator für mikrovaskuläre Anastomosen</translation>
    </message>
    <message>
        <source>Database file (default: the user's data directory).</source>
        <translation>Datenbankdatei (Standard: das Datenverzeichnis des Benutzers).</translation>
    </message>
    <message>
        <source>User interface language (en, de, es).</source>
        <translation>Sprache der Benutzeroberfläche (en, de, es).</translation>
    </message>
    <message>
        <source>Login-free viewing mode: show this scene (no database, no dialog).</source>
        <translation>Ansichtsmodus ohne Anmeldung: diese Szene zeigen (keine Datenbank, kein Dialog).</translation>
    </message>
    <message>
        <source>Drive the instruments by this autopilot.</source>
        <translation>Die Instrumente von diesem Autopiloten führen lassen.</translation>
    </message>
    <message>
        <source>mono, side-by-side, cross-eyed, anaglyph or quad-buffer.</source>
        <translation>mono, side-by-side, cross-eyed, anaglyph oder quad-buffer.</translation>
    </message>
    <message>
        <source>Viewport size in pixels (default 1280x720).</source>
        <translation>Größe der Ansicht in Pixeln (Standard 1280x720).</translation>
    </message>
    <message>
        <source>Save the last frame as PNG.</source>
        <translation>Das letzte Bild als PNG speichern.</translation>
    </message>
    <message>
        <source>Frames to render before the screenshot/report.</source>
        <translation>Zu zeichnende Bilder vor dem Bildschirmfoto bzw. Bericht.</translation>
    </message>
    <message>
        <source>Print only a JSON document {fps_mean, fps_p5, frames} on stdout.</source>
        <translation>Nur ein JSON-Dokument {fps_mean, fps_p5, frames} auf stdout ausgeben.</translation>
    </message>
    <message>
        <source>Measurement load: ripple the vessels and move the instruments every frame (no physics).</source>
        <translation>Messlast: die Gefäße wellen und die Instrumente in jedem Bild bewegen (ohne Physik).</translation>
    </message>
    <message>
        <source>Stereo base in mm (default 24).</source>
        <translation>Stereobasis in mm (Standard 24).</translation>
    </message>
    <message>
        <source>Convergence distance in mm (default 200).</source>
        <translation>Konvergenzabstand in mm (Standard 200).</translation>
    </message>
</context>
<context>
    <name>ui::AccountsDialog</name>
    <message>
        <source>Trainee</source>
        <translation>Weiterbildungsassistent(in)</translation>
    </message>
    <message>
        <source>Supervisor</source>
        <translation>Supervisor(in)</translation>
    </message>
    <message>
        <source>Administrator</source>
        <translation>Administrator(in)</translation>
    </message>
    <message>
        <source>Accounts</source>
        <translation>Konten</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Benutzername</translation>
    </message>
    <message>
        <source>Display name</source>
        <translation>Anzeigename</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <source>Cohorts</source>
        <translation>Kohorten</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>New account…</source>
        <translation>Neues Konto…</translation>
    </message>
    <message>
        <source>Reset password…</source>
        <translation>Passwort zurücksetzen…</translation>
    </message>
    <message>
        <source>Deactivate</source>
        <translation>Deaktivieren</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Deactivated accounts cannot sign in; their records are kept.</source>
        <translation>Deaktivierte Konten können sich nicht anmelden; ihre Daten bleiben erhalten.</translation>
    </message>
    <message>
        <source>The accounts could not be read: %1</source>
        <translation>Die Konten konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>active</source>
        <translation>aktiv</translation>
    </message>
    <message>
        <source>deactivated</source>
        <translation>deaktiviert</translation>
    </message>
    <message>
        <source>Reactivate</source>
        <translation>Wieder aktivieren</translation>
    </message>
    <message>
        <source>The account was created.</source>
        <translation>Das Konto wurde angelegt.</translation>
    </message>
    <message>
        <source>The password of %1 was reset.</source>
        <translation>Das Passwort von %1 wurde zurückgesetzt.</translation>
    </message>
    <message>
        <source>The account could not be changed: %1</source>
        <translation>Das Konto konnte nicht geändert werden: %1</translation>
    </message>
    <message>
        <source>%1 can sign in again.</source>
        <translation>%1 kann sich wieder anmelden.</translation>
    </message>
    <message>
        <source>%1 was deactivated; the records are kept.</source>
        <translation>%1 wurde deaktiviert; die Daten bleiben erhalten.</translation>
    </message>
</context>
<context>
    <name>ui::HelpPanel</name>
    <message>
        <source>&lt;b&gt;Controls&lt;/b&gt;</source>
        <translation>&lt;b&gt;Steuerung&lt;/b&gt;</translation>
    </message>
</context>
<context>
    <name>ui::HudPanel</name>
    <message>
        <source>Mono</source>
        <translation>Mono</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>Nebeneinander</translation>
    </message>
    <message>
        <source>Cross-eyed</source>
        <translation>Kreuzblick</translation>
    </message>
    <message>
        <source>Anaglyph red/cyan</source>
        <translation>Anaglyphe rot/cyan</translation>
    </message>
    <message>
        <source>Quad-buffer</source>
        <translation>Quad-Buffer</translation>
    </message>
    <message>
        <source>Stereo:</source>
        <translation>Stereo:</translation>
    </message>
    <message>
        <source>Free practice</source>
        <translation>Freies Üben</translation>
    </message>
    <message>
        <source>Step: %1</source>
        <translation>Schritt: %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>No metrics yet</source>
        <translation>Noch keine Messwerte</translation>
    </message>
    <message>
        <source>Display: %1 fps (%2 new frames/s)</source>
        <translation>Anzeige: %1 Bilder/s (%2 neue Bilder/s)</translation>
    </message>
    <message>
        <source>Simulation: %1 steps/s, lag %2 ms</source>
        <translation>Simulation: %1 Schritte/s, Verzögerung %2 ms</translation>
    </message>
    <message>
        <source>Simulation: not running</source>
        <translation>Simulation: läuft nicht</translation>
    </message>
    <message>
        <source>Forceps</source>
        <translation>Pinzette</translation>
    </message>
    <message>
        <source>Needle holder</source>
        <translation>Nadelhalter</translation>
    </message>
    <message>
        <source>mouse and keyboard</source>
        <translation>Maus und Tastatur</translation>
    </message>
    <message>
        <source>tracking</source>
        <translation>wird verfolgt</translation>
    </message>
    <message>
        <source>signal lost</source>
        <translation>Signal verloren</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
</context>
<context>
    <name>ui::InstrumentInput</name>
    <message>
        <source>1 / 2 / Tab</source>
        <translation>1 / 2 / Tab</translation>
    </message>
    <message>
        <source>Select forceps / needle holder / the other instrument</source>
        <translation>Pinzette / Nadelhalter / das andere Instrument wählen</translation>
    </message>
    <message>
        <source>Arrow keys</source>
        <translation>Pfeiltasten</translation>
    </message>
    <message>
        <source>Move the instrument in the view plane (Shift: fine)</source>
        <translation>Instrument in der Bildebene bewegen (Umschalt: fein)</translation>
    </message>
    <message>
        <source>Page Up / Page Down</source>
        <translation>Bild auf / Bild ab</translation>
    </message>
    <message>
        <source>Move the instrument towards / away from the microscope</source>
        <translation>Instrument zum Mikroskop hin / davon weg bewegen</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Ziehen mit links</translation>
    </message>
    <message>
        <source>Move the instrument in the view plane</source>
        <translation>Instrument in der Bildebene bewegen</translation>
    </message>
    <message>
        <source>Ctrl + left drag</source>
        <translation>Strg + Ziehen mit links</translation>
    </message>
    <message>
        <source>Move the instrument in depth</source>
        <translation>Instrument in der Tiefe bewegen</translation>
    </message>
    <message>
        <source>Q / E, W / S, A / D</source>
        <translation>Q / E, W / S, A / D</translation>
    </message>
    <message>
        <source>Rotate the instrument about the view axis, the image x axis, the image y axis</source>
        <translation>Instrument um die Blickachse, die x-Achse des Bildes, die y-Achse des Bildes drehen</translation>
    </message>
    <message>
        <source>O / C</source>
        <translation>O / C</translation>
    </message>
    <message>
        <source>Open / close the jaws</source>
        <translation>Branchen öffnen / schließen</translation>
    </message>
    <message>
        <source>Right drag</source>
        <translation>Ziehen mit rechts</translation>
    </message>
    <message>
        <source>Orbit the microscope about the focus</source>
        <translation>Mikroskop um den Fokuspunkt schwenken</translation>
    </message>
    <message>
        <source>Middle drag</source>
        <translation>Ziehen mit der mittleren Taste</translation>
    </message>
    <message>
        <source>Move the focus point</source>
        <translation>Fokuspunkt verschieben</translation>
    </message>
    <message>
        <source>Mouse wheel, + / -</source>
        <translation>Mausrad, + / -</translation>
    </message>
    <message>
        <source>Magnification ×5 to ×25</source>
        <translation>Vergrößerung ×5 bis ×25</translation>
    </message>
    <message>
        <source>R</source>
        <translation>R</translation>
    </message>
    <message>
        <source>Reset the view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <source>F1 / H</source>
        <translation>F1 / H</translation>
    </message>
    <message>
        <source>Show or hide this help</source>
        <translation>Diese Hilfe ein- oder ausblenden</translation>
    </message>
</context>
<context>
    <name>ui::LockScreen</name>
    <message>
        <source>Sign in as another user</source>
        <translation>Als anderer Benutzer anmelden</translation>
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
        <source>MicroSim — Sign in</source>
        <translation>MicroSim — Anmelden</translation>
    </message>
    <message>
        <source>Sign in</source>
        <translation>Anmelden</translation>
    </message>
    <message>
        <source>Locked by %1</source>
        <translation>Gesperrt von %1</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>Entsperren</translation>
    </message>
    <message>
        <source>This workstation was locked. Enter your password to continue where you left off.</source>
        <translation>Dieser Arbeitsplatz wurde gesperrt. Geben Sie Ihr Passwort ein, um dort weiterzumachen, wo Sie aufgehört haben.</translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation>Geben Sie Ihren Benutzernamen ein.</translation>
    </message>
    <message>
        <source>Signing in as another user ends %1's session.</source>
        <translation>Die Anmeldung als anderer Benutzer beendet die Sitzung von %1.</translation>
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
    <message numerus="yes">
        <source>Too many failed attempts. Try again in %n second(s).</source>
        <translation>
            <numerusform>Zu viele Fehlversuche. Versuchen Sie es in %n Sekunde erneut.</numerusform>
            <numerusform>Zu viele Fehlversuche. Versuchen Sie es in %n Sekunden erneut.</numerusform>
        </translation>
    </message>
    <message>
        <source>This account has been deactivated. Ask an administrator.</source>
        <translation>Dieses Konto wurde deaktiviert. Wenden Sie sich an einen Administrator.</translation>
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
    <message>
        <source>Change &amp;password…</source>
        <translation>&amp;Passwort ändern…</translation>
    </message>
    <message>
        <source>&amp;Lock</source>
        <translation>&amp;Sperren</translation>
    </message>
    <message>
        <source>&amp;Administration</source>
        <translation>&amp;Verwaltung</translation>
    </message>
    <message>
        <source>&amp;Back up database…</source>
        <translation>Datenbank &amp;sichern…</translation>
    </message>
    <message>
        <source>&amp;Restore from backup…</source>
        <translation>Aus Sicherung &amp;wiederherstellen…</translation>
    </message>
    <message>
        <source>&amp;Accounts…</source>
        <translation>&amp;Konten…</translation>
    </message>
    <message>
        <source>&amp;Idle lock time…</source>
        <translation>Sperre bei &amp;Inaktivität…</translation>
    </message>
    <message>
        <source>MicroSim — Locked</source>
        <translation>MicroSim — Gesperrt</translation>
    </message>
    <message>
        <source>The database could not be read: %1</source>
        <translation>Die Datenbank konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>MicroSim databases (*.sqlite);;All files (*)</source>
        <translation>MicroSim-Datenbanken (*.sqlite);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Back up database</source>
        <translation>Datenbank sichern</translation>
    </message>
    <message>
        <source>Restore from backup</source>
        <translation>Aus Sicherung wiederherstellen</translation>
    </message>
    <message>
        <source>Your password was changed.</source>
        <translation>Ihr Passwort wurde geändert.</translation>
    </message>
    <message>
        <source>Backup written to %1</source>
        <translation>Sicherung geschrieben nach %1</translation>
    </message>
    <message>
        <source>The backup could not be written: %1</source>
        <translation>Die Sicherung konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>Replace the database with the backup %1?</source>
        <translation>Die Datenbank durch die Sicherung %1 ersetzen?</translation>
    </message>
    <message>
        <source>The current database is not deleted: it is kept beside it. Your session ends and everyone signs in again with the accounts of the backup.</source>
        <translation>Die aktuelle Datenbank wird nicht gelöscht, sondern daneben aufbewahrt. Ihre Sitzung endet, und alle melden sich mit den Konten der Sicherung neu an.</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>The database was restored from %1; the previous file was kept as %2. Sign in again.</source>
        <translation>Die Datenbank wurde aus %1 wiederhergestellt; die bisherige Datei wurde als %2 aufbewahrt. Melden Sie sich erneut an.</translation>
    </message>
    <message>
        <source>The database cannot be opened again: %1
MicroSim quits.</source>
        <translation>Die Datenbank kann nicht wieder geöffnet werden: %1
MicroSim wird beendet.</translation>
    </message>
    <message>
        <source>The backup could not be restored: %1
The database was not changed.</source>
        <translation>Die Sicherung konnte nicht wiederhergestellt werden: %1
Die Datenbank wurde nicht verändert.</translation>
    </message>
    <message>
        <source>Idle lock time</source>
        <translation>Sperre bei Inaktivität</translation>
    </message>
    <message>
        <source>Lock the screen after this many minutes without input (0 = never):</source>
        <translation>Bildschirm nach so vielen Minuten ohne Eingabe sperren (0 = nie):</translation>
    </message>
    <message numerus="yes">
        <source>The screen now locks after %n minute(s) without input.</source>
        <translation>
            <numerusform>Der Bildschirm wird jetzt nach %n Minute ohne Eingabe gesperrt.</numerusform>
            <numerusform>Der Bildschirm wird jetzt nach %n Minuten ohne Eingabe gesperrt.</numerusform>
        </translation>
    </message>
    <message>
        <source>The setting could not be changed: %1</source>
        <translation>Die Einstellung konnte nicht geändert werden: %1</translation>
    </message>
</context>
<context>
    <name>ui::NewAccountDialog</name>
    <message>
        <source>New account</source>
        <translation>Neues Konto</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Benutzername</translation>
    </message>
    <message>
        <source>Display name</source>
        <translation>Anzeigename</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <source>Cohort (new names are created)</source>
        <translation>Kohorte (neue Namen werden angelegt)</translation>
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
        <source>Create account</source>
        <translation>Konto anlegen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Geben Sie einen Benutzernamen ein.</translation>
    </message>
    <message numerus="yes">
        <source>The password needs at least %n characters.</source>
        <translation>
            <numerusform>Das Passwort braucht mindestens %n Zeichen.</numerusform>
            <numerusform>Das Passwort braucht mindestens %n Zeichen.</numerusform>
        </translation>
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
<context>
    <name>ui::PasswordDialog</name>
    <message>
        <source>Change password</source>
        <translation>Passwort ändern</translation>
    </message>
    <message>
        <source>Reset password of %1</source>
        <translation>Passwort von %1 zurücksetzen</translation>
    </message>
    <message>
        <source>Current password</source>
        <translation>Aktuelles Passwort</translation>
    </message>
    <message>
        <source>New password</source>
        <translation>Neues Passwort</translation>
    </message>
    <message>
        <source>Repeat new password</source>
        <translation>Neues Passwort wiederholen</translation>
    </message>
    <message>
        <source>Set password</source>
        <translation>Passwort setzen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Signed in as %1.</source>
        <translation>Angemeldet als %1.</translation>
    </message>
    <message>
        <source>The new password replaces the old one at once and clears a lockout.</source>
        <translation>Das neue Passwort ersetzt das alte sofort und hebt eine Sperre auf.</translation>
    </message>
    <message numerus="yes">
        <source>The password needs at least %n characters.</source>
        <translation>
            <numerusform>Das Passwort braucht mindestens %n Zeichen.</numerusform>
            <numerusform>Das Passwort braucht mindestens %n Zeichen.</numerusform>
        </translation>
    </message>
    <message>
        <source>The two new passwords differ.</source>
        <translation>Die beiden neuen Passwörter stimmen nicht überein.</translation>
    </message>
    <message>
        <source>The current password is wrong.</source>
        <translation>Das aktuelle Passwort ist falsch.</translation>
    </message>
    <message>
        <source>The password could not be set: %1</source>
        <translation>Das Passwort konnte nicht gesetzt werden: %1</translation>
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
            <numerusform>Das Passwort muss mindestens %n Zeichen haben.</numerusform>
            <numerusform>Das Passwort muss mindestens %n Zeichen haben.</numerusform>
        </translation>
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
<context>
    <name>ui::ViewerWindow</name>
    <message>
        <source>MicroSim viewer</source>
        <translation>MicroSim-Betrachter</translation>
    </message>
</context>
<context>
    <name>ui::ViewportWidget</name>
    <message>
        <source>Quad-buffer stereo is not supported by this renderer; showing mono.</source>
        <translation>Quad-Buffer-Stereo wird von diesem Renderer nicht unterstützt; Anzeige in Mono.</translation>
    </message>
    <message>
        <source>This display offers no stereo buffers; showing mono.</source>
        <translation>Diese Anzeige bietet keine Stereo-Puffer; Anzeige in Mono.</translation>
    </message>
</context>
</TS>