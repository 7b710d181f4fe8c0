<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>QObject</name>
    <message>
        <source>MicroSim — Damaged database</source>
        <translation>MicroSim — Base de datos dañada</translation>
    </message>
    <message>
        <source>The database %1 failed its integrity check. It has not been changed.</source>
        <translation>La base de datos %1 no superó la comprobación de integridad. No se ha modificado.</translation>
    </message>
    <message>
        <source>The newest backup is %1 (%2). Restoring it keeps the damaged file beside it.</source>
        <translation>La copia de seguridad más reciente es %1 (%2). Al restaurarla se conserva el archivo dañado a su lado.</translation>
    </message>
    <message>
        <source>Restore newest backup</source>
        <translation>Restaurar la copia más reciente</translation>
    </message>
    <message>
        <source>No backup was found. Ask your administrator for help.</source>
        <translation>No se encontró ninguna copia de seguridad. Pida ayuda a su administrador.</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Salir</translation>
    </message>
    <message>
        <source>MicroSim</source>
        <translation>MicroSim</translation>
    </message>
    <message>
        <source>The backup was restored. The damaged file was kept as %1.</source>
        <translation>Se restauró la copia de seguridad. El archivo dañado se conservó como %1.</translation>
    </message>
    <message>
        <source>The backup could not be restored: %1</source>
        <translation>No se pudo restaurar la copia de seguridad: %1</translation>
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
        <translation>No se puede abrir la base de datos:
%1</translation>
    </message>
    <message>
        <source>The scene cannot be loaded: %1</source>
        <translation>No se puede cargar la escena: %1</translation>
    </message>
    <message>
        <source>The scene is invalid: %1</source>
        <translation>La escena no es válida: %1</translation>
    </message>
    <message>
        <source>Cannot write the screenshot %1</source>
        <translation>No se puede escribir la captura %1</translation>
    </message>
    <message>
        <source>No frames were rendered within 3 minutes.</source>
        <translation>No se dibujó ningún fotograma en 3 minutos.</translation>
    </message>
    <message>
        <source>Invalid --stereo, --size or --frames value.</source>
        <translation>Valor no válido para --stereo, --size o --frames.</translation>
    </message>
    <message>
        <source>The scene or autopilot cannot be loaded: %1</source>
        <translation>No se puede cargar la escena o el piloto automático: %1</translation>
    </message>
</context>
<context>
    <name>microsim</name>
    <message>
        <source>MicroSim microvascular anastomosis simulator</source>
        <translation>MicroSim – simulador de anastomosis microvascular</translation>
    </message>
    <message>
        <source>Database file (default: the user's data directory).</source>
        <translation>Archivo de base de datos (por defecto: el directorio de datos del usuario).</translation>
    </message>
    <message>
        <source>User interface language (en, de, es).</source>
        <translation>Idioma de la interfaz (en, de, es).</translation>
    </message>
    <message>
        <source>Login-free viewing mode: show this scene (no database, no dialog).</source>
        <translation>Modo de visualización sin inicio de sesión: mostrar esta escena (sin base de datos ni diálogos).</translation>
    </message>
    <message>
        <source>Drive the instruments by this autopilot.</source>
        <translation>Mover los instrumentos con este piloto automático.</translation>
    </message>
    <message>
        <source>mono, side-by-side, cross-eyed, anaglyph or quad-buffer.</source>
        <translation>mono, side-by-side, cross-eyed, anaglyph o quad-buffer.</translation>
    </message>
    <message>
        <source>Viewport size in pixels (default 1280x720).</source>
        <translation>Tamaño de la vista en píxeles (por defecto 1280x720).</translation>
    </message>
    <message>
        <source>Save the last frame as PNG.</source>
        <translation>Guardar el último fotograma como PNG.</translation>
    </message>
    <message>
        <source>Frames to render before the screenshot/report.</source>
        <translation>Fotogramas a dibujar antes de la captura o el informe.</translation>
    </message>
    <message>
        <source>Print only a JSON document {fps_mean, fps_p5, frames} on stdout.</source>
        <translation>Imprimir solo un documento JSON {fps_mean, fps_p5, frames} en stdout.</translation>
    </message>
    <message>
        <source>Measurement load: ripple the vessels and move the instruments every frame (no physics).</source>
        <translation>Carga de medición: ondular los vasos y mover los instrumentos en cada fotograma (sin física).</translation>
    </message>
    <message>
        <source>Stereo base in mm (default 24).</source>
        <translation>Base estéreo en mm (por defecto 24).</translation>
    </message>
    <message>
        <source>Convergence distance in mm (default 200).</source>
        <translation>Distancia de convergencia en mm (por defecto 200).</translation>
    </message>
</context>
<context>
    <name>ui::AccountsDialog</name>
    <message>
        <source>Trainee</source>
        <translation>Residente</translation>
    </message>
    <message>
        <source>Supervisor</source>
        <translation>Supervisor(a)</translation>
    </message>
    <message>
        <source>Administrator</source>
        <translation>Administrador(a)</translation>
    </message>
    <message>
        <source>Accounts</source>
        <translation>Cuentas</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Nombre de usuario</translation>
    </message>
    <message>
        <source>Display name</source>
        <translation>Nombre visible</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rol</translation>
    </message>
    <message>
        <source>Cohorts</source>
        <translation>Cohortes</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>New account…</source>
        <translation>Cuenta nueva…</translation>
    </message>
    <message>
        <source>Reset password…</source>
        <translation>Restablecer contraseña…</translation>
    </message>
    <message>
        <source>Deactivate</source>
        <translation>Desactivar</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Cerrar</translation>
    </message>
    <message>
        <source>Deactivated accounts cannot sign in; their records are kept.</source>
        <translation>Las cuentas desactivadas no pueden iniciar sesión; sus registros se conservan.</translation>
    </message>
    <message>
        <source>The accounts could not be read: %1</source>
        <translation>No se pudieron leer las cuentas: %1</translation>
    </message>
    <message>
        <source>active</source>
        <translation>activa</translation>
    </message>
    <message>
        <source>deactivated</source>
        <translation>desactivada</translation>
    </message>
    <message>
        <source>Reactivate</source>
        <translation>Reactivar</translation>
    </message>
    <message>
        <source>The account was created.</source>
        <translation>La cuenta se ha creado.</translation>
    </message>
    <message>
        <source>The password of %1 was reset.</source>
        <translation>Se ha restablecido la contraseña de %1.</translation>
    </message>
    <message>
        <source>The account could not be changed: %1</source>
        <translation>No se pudo modificar la cuenta: %1</translation>
    </message>
    <message>
        <source>%1 can sign in again.</source>
        <translation>%1 puede volver a iniciar sesión.</translation>
    </message>
    <message>
        <source>%1 was deactivated; the records are kept.</source>
        <translation>%1 se ha desactivado; los registros se conservan.</translation>
    </message>
</context>
<context>
    <name>ui::HelpPanel</name>
    <message>
        <source>&lt;b&gt;Controls&lt;/b&gt;</source>
        <translation>&lt;b&gt;Controles&lt;/b&gt;</translation>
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
        <translation>Lado a lado</translation>
    </message>
    <message>
        <source>Cross-eyed</source>
        <translation>Visión cruzada</translation>
    </message>
    <message>
        <source>Anaglyph red/cyan</source>
        <translation>Anaglifo rojo/cian</translation>
    </message>
    <message>
        <source>Quad-buffer</source>
        <translation>Cuádruple búfer</translation>
    </message>
    <message>
        <source>Stereo:</source>
        <translation>Estéreo:</translation>
    </message>
    <message>
        <source>Free practice</source>
        <translation>Práctica libre</translation>
    </message>
    <message>
        <source>Step: %1</source>
        <translation>Paso: %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>No metrics yet</source>
        <translation>Aún no hay métricas</translation>
    </message>
    <message>
        <source>Display: %1 fps (%2 new frames/s)</source>
        <translation>Pantalla: %1 fps (%2 fotogramas nuevos/s)</translation>
    </message>
    <message>
        <source>Simulation: %1 steps/s, lag %2 ms</source>
        <translation>Simulación: %1 pasos/s, retardo %2 ms</translation>
    </message>
    <message>
        <source>Simulation: not running</source>
        <translation>Simulación: detenida</translation>
    </message>
    <message>
        <source>Forceps</source>
        <translation>Pinza</translation>
    </message>
    <message>
        <source>Needle holder</source>
        <translation>Portaagujas</translation>
    </message>
    <message>
        <source>mouse and keyboard</source>
        <translation>ratón y teclado</translation>
    </message>
    <message>
        <source>tracking</source>
        <translation>con seguimiento</translation>
    </message>
    <message>
        <source>signal lost</source>
        <translation>señal perdida</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>no conectado</translation>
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
        <translation>Elegir pinza / portaagujas / el otro instrumento</translation>
    </message>
    <message>
        <source>Arrow keys</source>
        <translation>Teclas de flecha</translation>
    </message>
    <message>
        <source>Move the instrument in the view plane (Shift: fine)</source>
        <translation>Mover el instrumento en el plano de la imagen (Mayús: fino)</translation>
    </message>
    <message>
        <source>Page Up / Page Down</source>
        <translation>Re Pág / Av Pág</translation>
    </message>
    <message>
        <source>Move the instrument towards / away from the microscope</source>
        <translation>Acercar / alejar el instrumento del microscopio</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Arrastrar con el botón izquierdo</translation>
    </message>
    <message>
        <source>Move the instrument in the view plane</source>
        <translation>Mover el instrumento en el plano de la imagen</translation>
    </message>
    <message>
        <source>Ctrl + left drag</source>
        <translation>Ctrl + arrastrar con el botón izquierdo</translation>
    </message>
    <message>
        <source>Move the instrument in depth</source>
        <translation>Mover el instrumento en profundidad</translation>
    </message>
    <message>
        <source>Q / E, W / S, A / D</source>
        <translation>Q / E, W / S, A / D</translation>
    </message>
    <message>
        <source>Rotate the instrument about the view axis, the image x axis, the image y axis</source>
        <translation>Girar el instrumento alrededor del eje de visión, del eje x de la imagen, del eje y de la imagen</translation>
    </message>
    <message>
        <source>O / C</source>
        <translation>O / C</translation>
    </message>
    <message>
        <source>Open / close the jaws</source>
        <translation>Abrir / cerrar las mordazas</translation>
    </message>
    <message>
        <source>Right drag</source>
        <translation>Arrastrar con el botón derecho</translation>
    </message>
    <message>
        <source>Orbit the microscope about the focus</source>
        <translation>Orbitar el microscopio alrededor del foco</translation>
    </message>
    <message>
        <source>Middle drag</source>
        <translation>Arrastrar con el botón central</translation>
    </message>
    <message>
        <source>Move the focus point</source>
        <translation>Mover el punto de enfoque</translation>
    </message>
    <message>
        <source>Mouse wheel, + / -</source>
        <translation>Rueda del ratón, + / -</translation>
    </message>
    <message>
        <source>Magnification ×5 to ×25</source>
        <translation>Aumento de ×5 a ×25</translation>
    </message>
    <message>
        <source>R</source>
        <translation>R</translation>
    </message>
    <message>
        <source>Reset the view</source>
        <translation>Restablecer la vista</translation>
    </message>
    <message>
        <source>F1 / H</source>
        <translation>F1 / H</translation>
    </message>
    <message>
        <source>Show or hide this help</source>
        <translation>Mostrar u ocultar esta ayuda</translation>
    </message>
</context>
<context>
    <name>ui::LockScreen</name>
    <message>
        <source>Sign in as another user</source>
        <translation>Iniciar sesión con otro usuario</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Nombre de usuario</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Contraseña</translation>
    </message>
    <message>
        <source>MicroSim — Sign in</source>
        <translation>MicroSim — Iniciar sesión</translation>
    </message>
    <message>
        <source>Sign in</source>
        <translation>Iniciar sesión</translation>
    </message>
    <message>
        <source>Locked by %1</source>
        <translation>Bloqueado por %1</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>Desbloquear</translation>
    </message>
    <message>
        <source>This workstation was locked. Enter your password to continue where you left off.</source>
        <translation>Este puesto de trabajo se ha bloqueado. Introduzca su contraseña para continuar donde lo dejó.</translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation>Introduzca su nombre de usuario.</translation>
    </message>
    <message>
        <source>Signing in as another user ends %1's session.</source>
        <translation>Iniciar sesión con otro usuario cierra la sesión de %1.</translation>
    </message>
</context>
<context>
    <name>ui::LoginDialog</name>
    <message>
        <source>MicroSim — Sign in</source>
        <translation>MicroSim — Iniciar sesión</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Nombre de usuario</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Contraseña</translation>
    </message>
    <message>
        <source>Sign in</source>
        <translation>Iniciar sesión</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Salir</translation>
    </message>
    <message>
        <source>Sign in to practise or review microvascular anastomosis.</source>
        <translation>Inicie sesión para practicar o evaluar anastomosis microvasculares.</translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation>Introduzca su nombre de usuario.</translation>
    </message>
    <message>
        <source>The database could not be read: %1</source>
        <translation>No se pudo leer la base de datos: %1</translation>
    </message>
    <message>
        <source>Unknown user name or wrong password.</source>
        <translation>Nombre de usuario desconocido o contraseña incorrecta.</translation>
    </message>
    <message numerus="yes">
        <source>Too many failed attempts. Try again in %n second(s).</source>
        <translation>
            <numerusform>Demasiados intentos fallidos. Vuelva a intentarlo en %n segundo.</numerusform>
            <numerusform>Demasiados intentos fallidos. Vuelva a intentarlo en %n segundos.</numerusform>
        </translation>
    </message>
    <message>
        <source>This account has been deactivated. Ask an administrator.</source>
        <translation>Esta cuenta ha sido desactivada. Consulte a un administrador.</translation>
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
        <translation>Sesión iniciada como %1 (%2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Reset view</source>
        <translation>&amp;Restablecer vista</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>&amp;About MicroSim</source>
        <translation>&amp;Acerca de MicroSim</translation>
    </message>
    <message>
        <source>About MicroSim</source>
        <translation>Acerca de MicroSim</translation>
    </message>
    <message>
        <source>MicroSim %1
A simulator for training microvascular anastomosis.</source>
        <translation>MicroSim %1
Un simulador para el entrenamiento en anastomosis microvascular.</translation>
    </message>
    <message>
        <source>This lesson cannot be opened: %1</source>
        <translation>No se puede abrir esta lección: %1</translation>
    </message>
    <message>
        <source>This lesson's scene is invalid: %1</source>
        <translation>La escena de esta lección no es válida: %1</translation>
    </message>
    <message>
        <source>Change &amp;password…</source>
        <translation>Cambiar &amp;contraseña…</translation>
    </message>
    <message>
        <source>&amp;Lock</source>
        <translation>&amp;Bloquear</translation>
    </message>
    <message>
        <source>&amp;Administration</source>
        <translation>&amp;Administración</translation>
    </message>
    <message>
        <source>&amp;Back up database…</source>
        <translation>&amp;Copia de seguridad de la base de datos…</translation>
    </message>
    <message>
        <source>&amp;Restore from backup…</source>
        <translation>&amp;Restaurar desde copia de seguridad…</translation>
    </message>
    <message>
        <source>&amp;Accounts…</source>
        <translation>C&amp;uentas…</translation>
    </message>
    <message>
        <source>&amp;Idle lock time…</source>
        <translation>Bloqueo por &amp;inactividad…</translation>
    </message>
    <message>
        <source>MicroSim — Locked</source>
        <translation>MicroSim — Bloqueado</translation>
    </message>
    <message>
        <source>The database could not be read: %1</source>
        <translation>No se pudo leer la base de datos: %1</translation>
    </message>
    <message>
        <source>MicroSim databases (*.sqlite);;All files (*)</source>
        <translation>Bases de datos de MicroSim (*.sqlite);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Back up database</source>
        <translation>Copia de seguridad de la base de datos</translation>
    </message>
    <message>
        <source>Restore from backup</source>
        <translation>Restaurar desde copia de seguridad</translation>
    </message>
    <message>
        <source>Your password was changed.</source>
        <translation>Su contraseña se ha cambiado.</translation>
    </message>
    <message>
        <source>Backup written to %1</source>
        <translation>Copia de seguridad guardada en %1</translation>
    </message>
    <message>
        <source>The backup could not be written: %1</source>
        <translation>No se pudo guardar la copia de seguridad: %1</translation>
    </message>
    <message>
        <source>Replace the database with the backup %1?</source>
        <translation>¿Sustituir la base de datos por la copia de seguridad %1?</translation>
    </message>
    <message>
        <source>The current database is not deleted: it is kept beside it. Your session ends and everyone signs in again with the accounts of the backup.</source>
        <translation>La base de datos actual no se borra: se conserva a su lado. Su sesión termina y todos vuelven a iniciar sesión con las cuentas de la copia de seguridad.</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>Restaurar</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>The database was restored from %1; the previous file was kept as %2. Sign in again.</source>
        <translation>La base de datos se ha restaurado desde %1; el archivo anterior se ha conservado como %2. Vuelva a iniciar sesión.</translation>
    </message>
    <message>
        <source>The database cannot be opened again: %1
MicroSim quits.</source>
        <translation>No se puede volver a abrir la base de datos: %1
MicroSim se cerrará.</translation>
    </message>
    <message>
        <source>The backup could not be restored: %1
The database was not changed.</source>
        <translation>No se pudo restaurar la copia de seguridad: %1
La base de datos no se ha modificado.</translation>
    </message>
    <message>
        <source>Idle lock time</source>
        <translation>Bloqueo por inactividad</translation>
    </message>
    <message>
        <source>Lock the screen after this many minutes without input (0 = never):</source>
        <translation>Bloquear la pantalla tras estos minutos sin actividad (0 = nunca):</translation>
    </message>
    <message numerus="yes">
        <source>The screen now locks after %n minute(s) without input.</source>
        <translation>
            <numerusform>La pantalla se bloqueará ahora tras %n minuto sin actividad.</numerusform>
            <numerusform>La pantalla se bloqueará ahora tras %n minutos sin actividad.</numerusform>
        </translation>
    </message>
    <message>
        <source>The setting could not be changed: %1</source>
        <translation>No se pudo cambiar el ajuste: %1</translation>
    </message>
</context>
<context>
    <name>ui::NewAccountDialog</name>
    <message>
        <source>New account</source>
        <translation>Cuenta nueva</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Nombre de usuario</translation>
    </message>
    <message>
        <source>Display name</source>
        <translation>Nombre visible</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rol</translation>
    </message>
    <message>
        <source>Cohort (new names are created)</source>
        <translation>Cohorte (los nombres nuevos se crean)</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Contraseña</translation>
    </message>
    <message>
        <source>Repeat password</source>
        <translation>Repetir contraseña</translation>
    </message>
    <message>
        <source>Create account</source>
        <translation>Crear cuenta</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Introduzca un nombre de usuario.</translation>
    </message>
    <message numerus="yes">
        <source>The password needs at least %n characters.</source>
        <translation>
            <numerusform>La contraseña necesita al menos %n carácter.</numerusform>
            <numerusform>La contraseña necesita al menos %n caracteres.</numerusform>
        </translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation>Las dos contraseñas no coinciden.</translation>
    </message>
    <message>
        <source>The account could not be created: %1</source>
        <translation>No se pudo crear la cuenta: %1</translation>
    </message>
</context>
<context>
    <name>ui::PasswordDialog</name>
    <message>
        <source>Change password</source>
        <translation>Cambiar contraseña</translation>
    </message>
    <message>
        <source>Reset password of %1</source>
        <translation>Restablecer la contraseña de %1</translation>
    </message>
    <message>
        <source>Current password</source>
        <translation>Contraseña actual</translation>
    </message>
    <message>
        <source>New password</source>
        <translation>Contraseña nueva</translation>
    </message>
    <message>
        <source>Repeat new password</source>
        <translation>Repetir la contraseña nueva</translation>
    </message>
    <message>
        <source>Set password</source>
        <translation>Establecer contraseña</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Signed in as %1.</source>
        <translation>Sesión iniciada como %1.</translation>
    </message>
    <message>
        <source>The new password replaces the old one at once and clears a lockout.</source>
        <translation>La contraseña nueva sustituye a la anterior de inmediato y anula un bloqueo.</translation>
    </message>
    <message numerus="yes">
        <source>The password needs at least %n characters.</source>
        <translation>
            <numerusform>La contraseña necesita al menos %n carácter.</numerusform>
            <numerusform>La contraseña necesita al menos %n caracteres.</numerusform>
        </translation>
    </message>
    <message>
        <source>The two new passwords differ.</source>
        <translation>Las dos contraseñas nuevas no coinciden.</translation>
    </message>
    <message>
        <source>The current password is wrong.</source>
        <translation>La contraseña actual es incorrecta.</translation>
    </message>
    <message>
        <source>The password could not be set: %1</source>
        <translation>No se pudo establecer la contraseña: %1</translation>
    </message>
</context>
<context>
    <name>ui::SetupDialog</name>
    <message>
        <source>MicroSim — First start</source>
        <translation>MicroSim — Primer inicio</translation>
    </message>
    <message>
        <source>Administrator user name</source>
        <translation>Nombre de usuario del administrador</translation>
    </message>
    <message>
        <source>Display name</source>
        <translation>Nombre visible</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Contraseña</translation>
    </message>
    <message>
        <source>Repeat password</source>
        <translation>Repita la contraseña</translation>
    </message>
    <message>
        <source>Create administrator</source>
        <translation>Crear administrador</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Salir</translation>
    </message>
    <message>
        <source>This workstation has no accounts yet. Create the administrator, who then adds supervisors and trainees.</source>
        <translation>Esta estación de trabajo aún no tiene cuentas. Cree el administrador, que después añadirá supervisores y residentes.</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Introduzca un nombre de usuario.</translation>
    </message>
    <message numerus="yes">
        <source>The password needs at least %n characters.</source>
        <translation>
            <numerusform>La contraseña necesita al menos %n carácter.</numerusform>
            <numerusform>La contraseña necesita al menos %n caracteres.</numerusform>
        </translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation>Las dos contraseñas no coinciden.</translation>
    </message>
    <message>
        <source>The account could not be created: %1</source>
        <translation>No se pudo crear la cuenta: %1</translation>
    </message>
</context>
<context>
    <name>ui::ViewerWindow</name>
    <message>
        <source>MicroSim viewer</source>
        <translation>Visor de MicroSim</translation>
    </message>
</context>
<context>
    <name>ui::ViewportWidget</name>
    <message>
        <source>Quad-buffer stereo is not supported by this renderer; showing mono.</source>
        <translation>Este renderizador no admite estéreo de cuádruple búfer; se muestra en mono.</translation>
    </message>
    <message>
        <source>This display offers no stereo buffers; showing mono.</source>
        <translation>Esta pantalla no ofrece búferes estéreo; se muestra en mono.</translation>
    </message>
</context>
</TS>