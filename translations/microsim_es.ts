<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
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
            <numerusform>La contraseña necesita al menos %n carácter.</numerusform><numerusform>La contraseña necesita al menos %n caracteres.</numerusform></translation>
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
</TS>