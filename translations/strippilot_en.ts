<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>sp::CheckReportDock</name>
    <message numerus="yes">
        <location filename="../widgets/docks/check_report_dock.cpp" line="+164"/>
        <source>%n row(s): %1</source>
        <translation>
            <numerusform>%n row: %1</numerusform>
            <numerusform>%n rows: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n row(s): %1, %2 findings</source>
        <translation>
            <numerusform>%n row: %1, %2 findings</numerusform>
            <numerusform>%n rows: %1, %2 findings</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n finding(s): %1</source>
        <translation>
            <numerusform>%n finding: %1</numerusform>
            <numerusform>%n findings: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Row %1: %2 (and %n more)</source>
        <translation>
            <numerusform>Row %1: %2 (and %n more)</numerusform>
            <numerusform>Row %1: %2 (and %n more)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>%n planning remark(s)</source>
        <translation>
            <numerusform>%n planning remark</numerusform>
            <numerusform>%n planning remarks</numerusform>
        </translation>
    </message>
</context>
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
        <location filename="../app/desktop/files/export_dialog.cpp" line="+156"/>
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
    <message numerus="yes">
        <location line="+106"/>
        <source>%n file(s) to export exist already and would be replaced:</source>
        <translation>
            <numerusform>%n file to export exists already and would be replaced:</numerusform>
            <numerusform>%n files to export exist already and would be replaced:</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::MainWindow</name>
    <message numerus="yes">
        <location filename="../app/desktop/main_window.cpp" line="+677"/>
        <source>The version, the platform and the last %n log line(s) are on the clipboard. Paste them into your report, with what you did, what you expected and what happened.</source>
        <translation>
            <numerusform>The version, the platform and the last %n log line are on the clipboard. Paste them into your report, with what you did, what you expected and what happened.</numerusform>
            <numerusform>The version, the platform and the last %n log lines are on the clipboard. Paste them into your report, with what you did, what you expected and what happened.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::MapView</name>
    <message numerus="yes">
        <location filename="../widgets/map/layers/live_robot_layer.cpp" line="+67"/>
        <source>The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; the trail fades over the last %n position(s), at least %1 m apart.</source>
        <translation>
            <numerusform>The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; the trail fades over the last %n position, at least %1 m apart.</numerusform>
            <numerusform>The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; the trail fades over the last %n positions, at least %1 m apart.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/map/layers/findings_layer.cpp" line="+161"/>
        <source>%n findings here (%1 errors); zoom in to tell them apart:</source>
        <translation>
            <numerusform>%n finding here (%1 errors); zoom in to tell them apart:</numerusform>
            <numerusform>%n findings here (%1 errors); zoom in to tell them apart:</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>… and %n more</source>
        <translation>
            <numerusform>… and %n more</numerusform>
            <numerusform>… and %n more</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::Planner</name>
    <message numerus="yes">
        <location filename="../core/plan/straight_rows.cpp" line="+95"/>
        <source> and %n more</source>
        <translation>
            <numerusform> and %n more</numerusform>
            <numerusform> and %n more</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+356"/>
        <source>%n turn(s) bend with a radius of %1, less than r_m = %2: a turn of radius r_m would not fit the headland of w_b = %3, and this is the largest that fits (%4).</source>
        <translation>
            <numerusform>%n turn bends with a radius of %1, less than r_m = %2: a turn of radius r_m would not fit the headland of w_b = %3, and this is the largest that fits (%4).</numerusform>
            <numerusform>%n turns bend with a radius of %1, less than r_m = %2: a turn of radius r_m would not fit the headland of w_b = %3, and this is the largest that fits (%4).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>%n turn(s) are K-turns with reverse legs, since no forward turn fits the headland of w_b = %1 (%2).</source>
        <translation>
            <numerusform>%n turn is a K-turn with reverse legs, since no forward turn fits the headland of w_b = %1 (%2).</numerusform>
            <numerusform>%n turns are K-turns with reverse legs, since no forward turn fits the headland of w_b = %1 (%2).</numerusform>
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
        <location filename="../app/desktop/robot/robot_menu.cpp" line="+120"/>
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
