<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>wsi::ui::ExportDialog</name>
    <message numerus="yes">
        <location filename="../ui/export/ExportDialog.cpp" line="+200"/>
        <source>Exported %n file(s) to %1 in %2 s.</source>
        <translation>
            <numerusform>Exported %n file to %1 in %2 s.</numerusform>
            <numerusform>Exported %n files to %1 in %2 s.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::GeoJsonImport</name>
    <message numerus="yes">
        <location filename="../ui/lumen/GeoJsonImport.cpp" line="+49"/>
        <source>  %n shape(s) that are not polygons were skipped</source>
        <translation>
            <numerusform>  %n shape that is not a polygon was skipped</numerusform>
            <numerusform>  %n shapes that are not polygons were skipped</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+75"/>
        <source>%1 → section %2 (%3): %n ROI box(es), </source>
        <translation>
            <numerusform>%1 → section %2 (%3): %n ROI box, </numerusform>
            <numerusform>%1 → section %2 (%3): %n ROI boxes, </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n lumen outline(s)</source>
        <translation>
            <numerusform>%n lumen outline</numerusform>
            <numerusform>%n lumen outlines</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>  %n ROI outline(s) off the reference slide ignored (ROIs are drawn on the reference)</source>
        <translation>
            <numerusform>  %n ROI outline off the reference slide ignored (ROIs are drawn on the reference)</numerusform>
            <numerusform>  %n ROI outlines off the reference slide ignored (ROIs are drawn on the reference)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::ImportActions</name>
    <message numerus="yes">
        <location filename="../ui/lumen/ImportActions.cpp" line="+77"/>
        <source>Importing %n GeoJSON file(s)…</source>
        <translation>
            <numerusform>Importing %n GeoJSON file…</numerusform>
            <numerusform>Importing %n GeoJSON files…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::MaskImportDialog</name>
    <message numerus="yes">
        <location filename="../ui/lumen/MaskImportDialog.cpp" line="+103"/>
        <source>%n file(s), the first %1</source>
        <translation>
            <numerusform>%n file, %1</numerusform>
            <numerusform>%n files, the first %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+56"/>
        <source>Imported the masks of %n ROI(s); their Dice is in the Results tab.</source>
        <translation>
            <numerusform>Imported the masks of %n ROI; their Dice is in the Results tab.</numerusform>
            <numerusform>Imported the masks of %n ROIs; their Dice is in the Results tab.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::PairFlags</name>
    <message numerus="yes">
        <location filename="../ui/common/PairFlags.cpp" line="+125"/>
        <source>still apart after registration: %1 px (median of %n block(s)), %2 px at most</source>
        <translation>
            <numerusform>still apart after registration: %1 px (median of %n block), %2 px at most</numerusform>
            <numerusform>still apart after registration: %1 px (median of %n blocks), %2 px at most</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::ProjectController</name>
    <message numerus="yes">
        <location filename="../ui/project/ProjectController.cpp" line="+136"/>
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
        <location filename="../ui/project/ProjectState.cpp" line="+123"/>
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
        <location filename="../ui/results/ResultsPanel.cpp" line="+214"/>
        <source>%n slices registered onto slice %1 in %2 s</source>
        <translation>
            <numerusform>%n slice registered onto slice %1 in %2 s</numerusform>
            <numerusform>%n slices registered onto slice %1 in %2 s</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%1: Dice %2 ± %3 (%n pairs)</source>
        <translation>
            <numerusform>%1: Dice %2 ± %3 (%n pair)</numerusform>
            <numerusform>%1: Dice %2 ± %3 (%n pairs)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>— Dice drop at pair %1</source>
        <translation>
            <numerusform>— Dice drop at pair %1</numerusform>
            <numerusform>— Dice drop at pairs %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselAnalysisPanel</name>
    <message numerus="yes">
        <location filename="../ui/vessel3d/VesselAnalysisPanel.cpp" line="+141"/>
        <source>Analysed %n ROI(s).</source>
        <translation>
            <numerusform>Analysed %n ROI.</numerusform>
            <numerusform>Analysed %n ROIs.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+108"/>
        <source>Exported %n file(s): %1</source>
        <translation>
            <numerusform>Exported %n file: %1</numerusform>
            <numerusform>Exported %n files: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/vessel3d/VesselFiguresTable.cpp" line="+48"/>
        <source>, %n branch point(s)</source>
        <translation>
            <numerusform>, %n branch point</numerusform>
            <numerusform>, %n branch points</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselDock</name>
    <message numerus="yes">
        <location filename="../ui/vessel3d/VesselDock.cpp" line="+141"/>
        <source>Lumen segmented in %n ROI(s).</source>
        <translation>
            <numerusform>Lumen segmented in %n ROI.</numerusform>
            <numerusform>Lumen segmented in %n ROIs.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+223"/>
        <source>Exported %n mesh file(s): %1</source>
        <translation>
            <numerusform>Exported %n mesh file: %1</numerusform>
            <numerusform>Exported %n mesh files: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/vessel3d/MeshSummary.cpp" line="+34"/>
        <source>%1: volume %2, length %3, %n triangles</source>
        <translation>
            <numerusform>%1: volume %2, length %3, %n triangle</numerusform>
            <numerusform>%1: volume %2, length %3, %n triangles</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselSuggestActions</name>
    <message numerus="yes">
        <location filename="../ui/suggest/VesselSuggestActions.cpp" line="+115"/>
        <source>%n vessel(s) suggested: ✓ makes one an ROI, ✕ dismisses it.</source>
        <translation>
            <numerusform>%n vessel suggested: ✓ makes it an ROI, ✕ dismisses it.</numerusform>
            <numerusform>%n vessels suggested: ✓ makes one an ROI, ✕ dismisses it.</numerusform>
        </translation>
    </message>
</context>
</TS>
