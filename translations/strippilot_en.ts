<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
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
</TS>
