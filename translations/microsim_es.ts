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
        <source>--autopilot is not available yet: this build has no simulation runtime.</source>
        <translation>--autopilot aún no está disponible: esta versión no incluye el motor de simulación.</translation>
    </message>
    <message>
        <source>Invalid --stereo, --size or --frames value.</source>
        <translation>Valor no válido para --stereo, --size o --frames.</translation>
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
            <numerusform>Demasiados intentos fallidos. Vuelva a intentarlo en %n segundo.</numerusform><numerusform>Demasiados intentos fallidos. Vuelva a intentarlo en %n segundos.</numerusform></translation>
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