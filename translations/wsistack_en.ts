<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>wsi::ui::ExportDialog</name>
    <message numerus="yes">
        <location filename="../ui/export/ExportDialog.cpp" line="+178"/>
        <source>Exported %n file(s) to %1 in %2 s.</source>
        <translation>
            <numerusform>Exported %n file to %1 in %2 s.</numerusform>
            <numerusform>Exported %n files to %1 in %2 s.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::ProjectController</name>
    <message numerus="yes">
        <location filename="../ui/project/ProjectController.cpp" line="+204"/>
        <source>The project %1 refers to %n slide file(s) that do not exist (moved or renamed?):
%2

Put the slides back or correct their paths in the project file.</source>
        <translation>
            <numerusform>The project %1 refers to %n slide file that does not exist (moved or renamed?):
%2

Put the slides back or correct their paths in the project file.</numerusform>
            <numerusform>The project %1 refers to %n slide files that do not exist (moved or renamed?):
%2

Put the slides back or correct their paths in the project file.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/project/ProjectState.cpp" line="+127"/>
        <source>the project has %n active slices</source>
        <translation>
            <numerusform>the project has %n active slice</numerusform>
            <numerusform>the project has %n active slices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>the saved result is for %n slices, %1</source>
        <comment>%1 is &quot;the project has … active slices&quot;</comment>
        <translation>
            <numerusform>the saved result is for %n slice, %1</numerusform>
            <numerusform>the saved result is for %n slices, %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::ResultsPanel</name>
    <message numerus="yes">
        <location filename="../ui/results/ResultsPanel.cpp" line="+178"/>
        <source>%n slices registered onto slice %1 in %2 s</source>
        <translation>
            <numerusform>%n slice registered onto slice %1 in %2 s</numerusform>
            <numerusform>%n slices registered onto slice %1 in %2 s</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>%1: Dice %2 ± %3 (%n pairs)</source>
        <translation>
            <numerusform>%1: Dice %2 ± %3 (%n pair)</numerusform>
            <numerusform>%1: Dice %2 ± %3 (%n pairs)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselDock</name>
    <message numerus="yes">
        <location filename="../ui/vessel3d/VesselDock.cpp" line="+122"/>
        <source>Lumen segmented in %n ROI(s).</source>
        <translation>
            <numerusform>Lumen segmented in %n ROI.</numerusform>
            <numerusform>Lumen segmented in %n ROIs.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+112"/>
        <source>%1: volume %2 µm³, length %3 µm, %n triangles</source>
        <translation>
            <numerusform>%1: volume %2 µm³, length %3 µm, %n triangle</numerusform>
            <numerusform>%1: volume %2 µm³, length %3 µm, %n triangles</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+57"/>
        <source>Exported %n mesh file(s): %1</source>
        <translation>
            <numerusform>Exported %n mesh file: %1</numerusform>
            <numerusform>Exported %n mesh files: %1</numerusform>
        </translation>
    </message>
</context>
</TS>
