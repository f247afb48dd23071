<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>sp::ConnectDialog</name>
    <message numerus="yes">
        <location filename="../app/desktop/robot/connect_dialog.cpp" line="+158"/>
        <source>%n serial port(s) found. Pseudo-terminals are not listed: type their path.</source>
        <translation>
            <numerusform>%n serial port found. Pseudo-terminals are not listed: type their path.</numerusform>
            <numerusform>%n serial ports found. Pseudo-terminals are not listed: type their path.</numerusform>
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
        <location filename="../widgets/map/map_view.cpp" line="+617"/>
        <source>The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; the trail fades over the last %n position(s), at least %1 m apart.</source>
        <translation>
            <numerusform>The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; the trail fades over the last %n position, at least %1 m apart.</numerusform>
            <numerusform>The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; the trail fades over the last %n positions, at least %1 m apart.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::RobotConnection</name>
    <message numerus="yes">
        <location filename="../app/desktop/robot/robot_connection.cpp" line="+202"/>
        <source>The robot did not answer MAV_CMD_MISSION_START: no COMMAND_ACK to %n tries, %1 ms apart.</source>
        <translation>
            <numerusform>The robot did not answer MAV_CMD_MISSION_START: no COMMAND_ACK to %n try within %1 ms.</numerusform>
            <numerusform>The robot did not answer MAV_CMD_MISSION_START: no COMMAND_ACK to %n tries, %1 ms apart.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::RobotMenu</name>
    <message numerus="yes">
        <location filename="../app/desktop/robot/robot_menu.cpp" line="+118"/>
        <source>Upload verified: %n item(s).</source>
        <translation>
            <numerusform>Upload verified: %n item.</numerusform>
            <numerusform>Upload verified: %n items.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::UploadDialog</name>
    <message numerus="yes">
        <location filename="../app/desktop/robot/upload_dialog.cpp" line="+144"/>
        <source>The path checks failed: %n error(s). Fix the plan (see the check report), or override below.</source>
        <translation>
            <numerusform>The path checks failed: %n error. Fix the plan (see the check report), or override below.</numerusform>
            <numerusform>The path checks failed: %n errors. Fix the plan (see the check report), or override below.</numerusform>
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
    <message numerus="yes">
        <location line="+74"/>
        <source>%n item(s): home, %1 NAV_WAYPOINT and %2 DO_CHANGE_SPEED; the legs stay within %3 m of the spline (largest deviation %4 m).</source>
        <translation>
            <numerusform>%n item: home, %1 NAV_WAYPOINT and %2 DO_CHANGE_SPEED; the legs stay within %3 m of the spline (largest deviation %4 m).</numerusform>
            <numerusform>%n items: home, %1 NAV_WAYPOINT and %2 DO_CHANGE_SPEED; the legs stay within %3 m of the spline (largest deviation %4 m).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+61"/>
        <source>Ready to upload %n item(s).</source>
        <translation>
            <numerusform>Ready to upload %n item.</numerusform>
            <numerusform>Ready to upload %n items.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+45"/>
        <source>Uploading %n item(s); at most %1 s.</source>
        <translation>
            <numerusform>Uploading %n item; at most %1 s.</numerusform>
            <numerusform>Uploading %n items; at most %1 s.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+44"/>
        <source>Verified: %n item(s)</source>
        <translation>
            <numerusform>Verified: %n item</numerusform>
            <numerusform>Verified: %n items</numerusform>
        </translation>
    </message>
</context>
</TS>
