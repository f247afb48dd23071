<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>sp::ConnectDialog</name>
    <message numerus="yes">
        <location filename="../app/desktop/robot/connect_dialog.cpp" line="+156"/>
        <source>%n serial port(s) found. Pseudo-terminals are not listed: type their path.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::ExportDialog</name>
    <message numerus="yes">
        <location filename="../app/desktop/files/export_dialog.cpp" line="+151"/>
        <source>The path checks failed: %n error(s)</source>
        <translation>
            <numerusform>The path checks failed: %n error</numerusform>
            <numerusform>The path checks failed: %n errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>The path checks passed with %n warning(s).</source>
        <translation>
            <numerusform>The path checks passed with %n warning.</numerusform>
            <numerusform>The path checks passed with %n warnings.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::MapView</name>
    <message numerus="yes">
        <location filename="../widgets/map/map_view.cpp" line="+536"/>
        <source>The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; the trail fades over the last %n position(s), at least %1 m apart.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::RobotConnection</name>
    <message numerus="yes">
        <location filename="../app/desktop/robot/robot_connection.cpp" line="+201"/>
        <source>The robot did not answer MAV_CMD_MISSION_START: no COMMAND_ACK to %n tries, %1 ms apart.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::UploadDialog</name>
    <message numerus="yes">
        <location filename="../app/desktop/robot/upload_dialog.cpp" line="+138"/>
        <source>The path checks failed: %n error(s). Fix the plan (see the check report), or override below.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>The path checks passed with %n warning(s).</source>
        <translation type="unfinished">
            <numerusform>The path checks passed with %n warning.</numerusform>
            <numerusform>The path checks passed with %n warnings.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+69"/>
        <source>%n item(s): home, %1 waypoints and %2 speed changes; the legs stay within %3 m of the spline (largest deviation %4 m).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+95"/>
        <source>Uploading %n item(s); at most %1 s.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+44"/>
        <source>Verified: %n item(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
</TS>
