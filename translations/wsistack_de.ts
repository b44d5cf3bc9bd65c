<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>RegisteredSections</name>
    <message>
        <location filename="../ui/main/RegisteredSections.cpp" line="+21"/>
        <source>no registration yet</source>
        <translation>noch keine Registrierung</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>this slice is not in the registration</source>
        <translation>dieser Schnitt ist nicht in der Registrierung</translation>
    </message>
</context>
<context>
    <name>wsi::ui</name>
    <message>
        <location filename="../ui/main/LaunchOptions.cpp" line="+28"/>
        <source>--roi: a side of %1 px is too small (at least %2 level-0 px)</source>
        <translation>--roi: eine Seite von %1 px ist zu klein (mindestens %2 Pixel auf Ebene 0)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>--roi needs a value x,y,w,h[,name]</source>
        <translation>--roi erwartet einen Wert x,y,w,h[,Name]</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>unknown option %1</source>
        <translation>unbekannte Option %1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::AlignmentCheckDock</name>
    <message>
        <location filename="../ui/check/AlignmentCheckDock.cpp" line="+14"/>
        <source>Alignment check</source>
        <translation>Ausrichtungsprüfung</translation>
    </message>
</context>
<context>
    <name>wsi::ui::AlignmentCheckView</name>
    <message>
        <location filename="../ui/check/AlignmentCheckControls.cpp" line="+41"/>
        <source>The registered ROI to check, or the whole stack at low magnification</source>
        <translation>Die zu prüfende registrierte ROI oder der gesamte Stapel bei geringer Vergrößerung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>◀</source>
        <translation>◀</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Previous section (PgUp or [)</source>
        <translation>Vorheriger Schnitt (PgUp oder [)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>▶</source>
        <translation>▶</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Next section (PgDn or ])</source>
        <translation>Nächster Schnitt (PgDn oder ])</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Side by side (S)</source>
        <translation>Nebeneinander (S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blend (B)</source>
        <translation>Überblenden (B)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Checkerboard (C)</source>
        <translation>Schachbrett (C)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Difference (D)</source>
        <translation>Differenz (D)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flicker (F)</source>
        <translation>Blinkvergleich (F)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Blend: weight of this section against the previous one</source>
        <translation>Überblenden: Gewichtung dieses Schnitts gegenüber dem vorherigen</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+38"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>Checkerboard tile size (rendered px)</source>
        <translation>Feldgröße des Schachbretts (gerenderte Pixel)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Resolution of the ROI render (level-0 px per shown px)</source>
        <translation>Auflösung der ROI-Darstellung (Ebene-0-Pixel je angezeigtem Pixel)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Auto (≤ 2048 px)</source>
        <translation>Auto (≤ 2048 px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1:%1</source>
        <translation>1:%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Fit the image to the view (wheel zooms, drag pans)</source>
        <translation>Bild in die Ansicht einpassen (Mausrad zoomt, Ziehen verschiebt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1:1</source>
        <translation>1:1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>One screen pixel per rendered pixel</source>
        <translation>Ein Bildschirmpixel je gerendertem Pixel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Detach</source>
        <translation>Abdocken</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show the alignment check in its own large window</source>
        <translation>Die Ausrichtungsprüfung in einem eigenen großen Fenster anzeigen</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Edit lumen</source>
        <translation>Lumen bearbeiten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint the lumen mask of this section with the brush (Shift: erase)</source>
        <translation>Die Lumenmaske dieses Schnitts mit dem Pinsel malen (Shift: radieren)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eraser</source>
        <translation>Radierer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The brush erases (the same as holding Shift)</source>
        <translation>Der Pinsel radiert (wie bei gedrückter Shift-Taste)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>radius </source>
        <translation>Radius </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Undo the last stroke (Ctrl+Z in the view)</source>
        <translation>Den letzten Pinselstrich rückgängig machen (Ctrl+Z in der Ansicht)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Redo (Ctrl+Shift+Z or Ctrl+Y in the view)</source>
        <translation>Wiederholen (Ctrl+Shift+Z oder Ctrl+Y in der Ansicht)</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Register the stack to check the alignment here.</source>
        <translation>Registrieren Sie den Stapel, um hier die Ausrichtung zu prüfen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Flagged pairs; click one to show it</source>
        <translation>Paare mit Hinweisen; zum Anzeigen auf ein Paar klicken</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../ui/check/AlignmentCheckView.cpp" line="+93"/>
        <source>Whole stack, merged field (low magnification)</source>
        <translation>Ganzer Stapel, zusammengeführtes Feld (geringe Vergrößerung)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole stack, whole-tissue transform (low magnification)</source>
        <translation>Ganzer Stapel, Transformation des ganzen Gewebes (geringe Vergrößerung)</translation>
    </message>
    <message>
        <location line="+179"/>
        <source>Rendering section %1…</source>
        <translation>Schnitt %1 wird gerendert…</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Section %1 / %2: %3 (green) over %4 (blue)</source>
        <translation>Schnitt %1 / %2: %3 (grün) über %4 (blau)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Section %1 / %2: %3 (the first: nothing to compare with)</source>
        <translation>Schnitt %1 / %2: %3 (erster Schnitt: kein Vergleich)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Pair %1–%2: no flags</source>
        <translation>Paar %1–%2: keine Hinweise</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pair %1–%2: %3</source>
        <translation>Paar %1–%2: %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot render section %1: %2</source>
        <translation>Schnitt %1 kann nicht gerendert werden: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 × %2 px at 1:%3, rendered in %4 ms</source>
        <translation>%1 × %2 px bei 1:%3, gerendert in %4 ms</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Rendering…</source>
        <translation>Wird gerendert…</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Pair %1–%2 — %3: %4</source>
        <translation>Paar %1–%2 — %3: %4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No pair is flagged.</source>
        <translation>Für kein Paar liegen Hinweise vor.</translation>
    </message>
</context>
<context>
    <name>wsi::ui::CoreJob</name>
    <message>
        <location filename="../ui/common/CoreJob.cpp" line="+17"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
    </message>
</context>
<context>
    <name>wsi::ui::DiceSeries</name>
    <message>
        <location filename="../ui/session/DiceSeries.cpp" line="+70"/>
        <source>segmented</source>
        <translation>segmentiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>imported</source>
        <translation>importiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>drawn</source>
        <translation>gezeichnet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>generator truth</source>
        <translation>Generator-Wahrheit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1, edited</source>
        <translation>%1, bearbeitet</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ExportActions</name>
    <message>
        <location filename="../ui/export/ExportActions.cpp" line="+19"/>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save Screenshot of View…</source>
        <translation>Screenshot der Ansicht speichern…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the registered stack, transforms, masks or Dice for other tools</source>
        <translation>Den registrierten Stapel, Transformationen, Masken oder Dice-Werte für andere Programme exportieren</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Save Screenshot of View</source>
        <translation>Screenshot der Ansicht speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save Screenshot</source>
        <translation>Screenshot speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1: cannot write the file</source>
        <translation>%1: Die Datei kann nicht geschrieben werden</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ExportDialog</name>
    <message>
        <location filename="../ui/export/ExportDialog.cpp" line="+37"/>
        <location line="+2"/>
        <source>Export</source>
        <comment>window title</comment>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The folder %1 already has files. Write the export into it? Files with the same names are replaced.</source>
        <translation>Der Ordner %1 enthält bereits Dateien. Den Export trotzdem dorthin schreiben? Dateien mit gleichem Namen werden ersetzt.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Exporting %1</source>
        <translation>Exportiere %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Registered ROI stack</source>
        <translation>Registrierter ROI-Stapel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole registered stack</source>
        <translation>Gesamter registrierter Stapel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Transforms (transforms.json)</source>
        <translation>Transformationen (transforms.json)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>elastix/transformix TransformParameters</source>
        <translation>elastix/transformix-TransformParameters</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Registered lumen masks</source>
        <translation>Registrierte Lumenmasken</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dice report (CSV)</source>
        <translation>Dice-Bericht (CSV)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>QuPath annotations (GeoJSON per slide: ROI boxes, lumen outlines)</source>
        <translation>QuPath-Annotationen (GeoJSON je Schnitt: ROI-Rahmen, Lumenumrisse)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merged field (displacement images, elastix DeformationFieldTransform)</source>
        <translation>Zusammengeführtes Feld (Verschiebungsbilder, elastix-DeformationFieldTransform)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Merged field (every ROI, smooth in between)</source>
        <translation>Zusammengeführtes Feld (jede ROI, dazwischen glatt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole-tissue transform</source>
        <translation>Transformation des ganzen Gewebes</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the whole registered stack carries each section into the reference frame: one smooth field that equals each ROI&apos;s transform over its box, or the single whole-tissue transform</source>
        <translation>Wie der ganze registrierte Stapel jeden Schnitt in den Referenzrahmen bringt: ein glattes Feld, das über jedem ROI-Rahmen dessen Transformation entspricht, oder die eine Transformation des ganzen Gewebes</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>TIFF stack (ImageJ/Fiji)</source>
        <translation>TIFF-Stapel (ImageJ/Fiji)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OME-TIFF</source>
        <translation>OME-TIFF</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>All ROIs (elastix, masks, Dice, GeoJSON)</source>
        <translation>Alle ROIs (elastix, Masken, Dice, GeoJSON)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Level-0 pixels per exported pixel (1 = full resolution)</source>
        <translation>Ebene-0-Pixel je exportiertem Pixel (1 = volle Auflösung)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> µm</source>
        <translation> µm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export</source>
        <comment>form label: what to export</comment>
        <translation>Inhalt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sections mapped by</source>
        <translation>Schnitte abgebildet durch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Downsample</source>
        <translation>Verkleinerungsfaktor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Section thickness</source>
        <translation>Schnittdicke</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Folder</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export</source>
        <comment>button: start the export</comment>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>No lumen masks yet: segment or import them first.</source>
        <translation>Noch keine Lumenmasken: Segmentieren oder importieren Sie diese zuerst.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Export into folder</source>
        <translation>In Ordner exportieren</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Exporting…</source>
        <translation>Wird exportiert…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Exported %n file(s) to %1 in %2 s.</source>
        <translation>
            <numerusform>%n Datei in %2 s nach %1 exportiert.</numerusform>
            <numerusform>%n Dateien in %2 s nach %1 exportiert.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Cancelled; nothing was written.</source>
        <translation>Abgebrochen; es wurde nichts geschrieben.</translation>
    </message>
</context>
<context>
    <name>wsi::ui::GeoJsonImport</name>
    <message numerus="yes">
        <location filename="../ui/lumen/GeoJsonImport.cpp" line="+49"/>
        <source>  %n shape(s) that are not polygons were skipped</source>
        <translation>
            <numerusform>  %n Form, die kein Polygon ist, übersprungen</numerusform>
            <numerusform>  %n Formen, die keine Polygone sind, übersprungen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+36"/>
        <source>  the outline “%1” on %2 lies in no ROI: ignored</source>
        <translation>  der Umriss „%1“ auf %2 liegt in keiner ROI: ignoriert</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1: no slide of that name in the stack: skipped</source>
        <translation>%1: kein Schnitt dieses Namens im Stapel: übersprungen</translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>%1 → section %2 (%3): %n ROI box(es), </source>
        <translation>
            <numerusform>%1 → Schnitt %2 (%3): %n ROI-Rahmen, </numerusform>
            <numerusform>%1 → Schnitt %2 (%3): %n ROI-Rahmen, </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n lumen outline(s)</source>
        <translation>
            <numerusform>%n Lumenumriss</numerusform>
            <numerusform>%n Lumenumrisse</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>  %n ROI outline(s) off the reference slide ignored (ROIs are drawn on the reference)</source>
        <translation>
            <numerusform>  %n ROI-Umriss außerhalb des Referenzschnitts ignoriert (ROIs werden auf der Referenz gezeichnet)</numerusform>
            <numerusform>  %n ROI-Umrisse außerhalb des Referenzschnitts ignoriert (ROIs werden auf der Referenz gezeichnet)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Lumen outlines need a registration: register first, then import them.</source>
        <translation>Lumenumrisse brauchen eine Registrierung: erst registrieren, dann importieren.</translation>
    </message>
</context>
<context>
    <name>wsi::ui::HelpMenu</name>
    <message>
        <location filename="../ui/help/HelpMenu.cpp" line="+40"/>
        <source>&lt;h3&gt;WSIStack %1&lt;/h3&gt;&lt;p&gt;Regional registration of serial whole-slide image stacks around a vessel, the alignment check, the lumen in 3D and the exports for Fiji, QuPath and ParaView.&lt;/p&gt;&lt;p&gt;Built with Qt %2 (running on %3), OpenCV %4, VTK %5.&lt;/p&gt;&lt;p&gt;The method: Paknezhad et al., “Regional Registration of Whole Slide Image Stacks Containing Highly Deformed Artefacts”.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;WSIStack %1&lt;/h3&gt;&lt;p&gt;Regionale Registrierung von Serienschnitt-Stapeln ganzer Objektträger um ein Gefäß, die Ausrichtungsprüfung, das Lumen in 3D und die Exporte für Fiji, QuPath und ParaView.&lt;/p&gt;&lt;p&gt;Erstellt mit Qt %2 (läuft mit %3), OpenCV %4, VTK %5.&lt;/p&gt;&lt;p&gt;Die Methode: Paknezhad et al., „Regional Registration of Whole Slide Image Stacks Containing Highly Deformed Artefacts“.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>WSIStack User Guide</source>
        <translation>WSIStack-Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;User Guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>User Guide</source>
        <translation>Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The user guide is not installed. It is docs/user-guide.md in the sources, or /usr/share/doc/wsistack/user-guide.md with the package.</source>
        <translation>Das Benutzerhandbuch ist nicht installiert. Es ist docs/user-guide.md in den Quellen oder /usr/share/doc/wsistack/user-guide.md mit dem Paket.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;About WSIStack</source>
        <translation>Ü&amp;ber WSIStack</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About WSIStack</source>
        <translation>Über WSIStack</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ImportActions</name>
    <message>
        <location filename="../ui/lumen/ImportActions.cpp" line="+20"/>
        <source>Import &amp;Lumen Masks…</source>
        <translation>&amp;Lumenmasken importieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Import &amp;QuPath Annotations (GeoJSON)…</source>
        <translation>&amp;QuPath-Annotationen importieren (GeoJSON)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lumen masks drawn elsewhere, one image per section, for the registered ROIs</source>
        <translation>Anderswo gezeichnete Lumenmasken, ein Bild je Schnitt, für die registrierten ROIs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rectangles of the reference slide become ROIs; polygons become lumen masks</source>
        <translation>Rechtecke des Referenzschnitts werden ROIs, Polygone Lumenmasken</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Import QuPath Annotations</source>
        <translation>QuPath-Annotationen importieren</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>QuPath annotations, one file per slide</source>
        <translation>QuPath-Annotationen, eine Datei je Schnitt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GeoJSON (*.geojson *.json);;All files (*)</source>
        <translation>GeoJSON (*.geojson *.json);;Alle Dateien (*)</translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>Importing %n GeoJSON file(s)…</source>
        <translation>
            <numerusform>Importiere %n GeoJSON-Datei…</numerusform>
            <numerusform>Importiere %n GeoJSON-Dateien…</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Nothing was imported: %1</source>
        <translation>Nichts wurde importiert: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The import was cancelled; nothing changed.</source>
        <translation>Der Import wurde abgebrochen; nichts hat sich geändert.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The result changed meanwhile: the outlines were not used.</source>
        <translation>Das Ergebnis hat sich inzwischen geändert: die Umrisse wurden nicht übernommen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>QuPath annotations imported</source>
        <translation>QuPath-Annotationen importiert</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Language</name>
    <message>
        <location filename="../ui/main/Language.cpp" line="+67"/>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>System</source>
        <translation>System</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The language will change the next time WSIStack starts.</source>
        <translation>Die Sprache wird beim nächsten Start von WSIStack umgestellt.</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Magnification</name>
    <message>
        <location filename="../ui/view/Magnification.cpp" line="+17"/>
        <source>%1×</source>
        <comment>objective magnification</comment>
        <translation>%1×</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MainActions</name>
    <message>
        <location filename="../ui/main/MainActions.cpp" line="+27"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Folder…</source>
        <translation>&amp;Ordner öffnen…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open F&amp;iles…</source>
        <translation>&amp;Dateien öffnen…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Recent Stacks</source>
        <translation>&amp;Zuletzt geöffnete Stapel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+7"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+8"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>&amp;Undo %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo %1</source>
        <translation>&amp;Wiederholen: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;ROI Tool</source>
        <translation>R&amp;OI-Werkzeug</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Draw, move and resize ROIs (R)</source>
        <translation>ROIs zeichnen, verschieben und in der Größe ändern (R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Delete ROI</source>
        <translation>ROI &amp;löschen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Use Current Slice as Re&amp;ference</source>
        <translation>Aktuellen Schnitt als Re&amp;ferenz verwenden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Register the stack onto the current slice; the ROIs are drawn on it (Ctrl+R)</source>
        <translation>Den Stapel auf den aktuellen Schnitt registrieren; die ROIs werden auf ihm gezeichnet (Strg+R)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom &amp;In</source>
        <translation>&amp;Vergrößern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Actual Size</source>
        <translation>O&amp;riginalgröße</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Fit to Window</source>
        <translation>An &amp;Fenster anpassen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Next Slice</source>
        <translation>&amp;Nächster Schnitt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Previous Slice</source>
        <translation>Vor&amp;heriger Schnitt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Registered Sections</source>
        <translation>&amp;Registrierte Schnitte</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Show every section in the reference frame, through its merged field (each ROI&apos;s transform over its box, smooth in between); off: the original slides</source>
        <translation>Jeden Schnitt im Referenzrahmen zeigen, durch sein zusammengeführtes Feld (über jedem ROI-Rahmen dessen Transformation, dazwischen glatt); aus: die Originalschnitte</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Magnification</source>
        <translation>&amp;Vergrößerung</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>This slide does not record its µm per pixel: no magnification.</source>
        <translation>Dieser Schnitt gibt seine µm pro Pixel nicht an: keine Vergrößerung.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the slide as at %1 (10 µm per screen pixel at 1×)</source>
        <translation>Den Schnitt wie bei %1 zeigen (10 µm pro Bildschirmpixel bei 1×)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Scale &amp;Bar</source>
        <translation>&amp;Maßstab</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Overview</source>
        <translation>Ü&amp;bersicht</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A thumbnail of the whole slide with the visible part framed; click it to move</source>
        <translation>Ein Vorschaubild des ganzen Schnitts mit dem sichtbaren Teil umrahmt; hineinklicken verschiebt die Ansicht</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Main</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1 files in %2</source>
        <translation>%1 Dateien in %2</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MainWindow</name>
    <message>
        <location filename="../ui/main/MainWindow.cpp" line="+41"/>
        <location line="+134"/>
        <source>WSIStack</source>
        <translation>WSIStack</translation>
    </message>
    <message>
        <location line="-130"/>
        <source>Work is running</source>
        <translation>Eine Arbeit läuft</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cannot read tiles: %1</source>
        <translation>Kacheln können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Slices</source>
        <translation>Schnitte</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>ROIs (level-0 px of the reference slice)</source>
        <translation>ROIs (Ebene-0-Pixel des Referenzschnitts)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ROIs</source>
        <translation>ROIs</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Cannot open the stack</source>
        <translation>Der Stapel kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>WSIStack — %1</source>
        <translation>WSIStack — %1</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1
Usage: wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…</source>
        <translation>%1
Aufruf: wsistack [ORDNER | DATEIEN…] [--roi x,y,w,h[,Name]]…</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Cannot open this slice:
%1</source>
        <translation>Dieser Schnitt kann nicht geöffnet werden:
%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the registration is out of date</source>
        <translation>die Registrierung ist veraltet</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>registered</source>
        <translation>registriert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>original: %1</source>
        <translation>Original: %1</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Opening another stack</source>
        <translation>Einen anderen Stapel zu öffnen</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Quitting</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <location line="-59"/>
        <source>Open a folder of slides</source>
        <translation>Ordner mit Schnitten öffnen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open slide files</source>
        <translation>Schnittdateien öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slides (*.svs *.tif *.tiff *.ndpi *.vms *.vmu *.scn *.mrxs *.bif *.svslide *.png *.jpg *.jpeg);;All files (*)</source>
        <translation>Schnitte (*.svs *.tif *.tiff *.ndpi *.vms *.vmu *.scn *.mrxs *.bif *.svslide *.png *.jpg *.jpeg);;Alle Dateien (*)</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MaskEditor</name>
    <message>
        <location filename="../ui/check/MaskEditor.cpp" line="+15"/>
        <source>Erase lumen</source>
        <translation>Lumen radieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint lumen</source>
        <translation>Lumen malen</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MaskImportDialog</name>
    <message>
        <location filename="../ui/lumen/MaskImportDialog.cpp" line="+25"/>
        <source>Import Lumen Masks</source>
        <translation>Lumenmasken importieren</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>From a folder</source>
        <translation>Aus einem Ordner</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These files, one per section in stack order</source>
        <translation>Diese Dateien, eine je Schnitt in Stapelreihenfolge</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no files chosen</source>
        <translation>keine Dateien gewählt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>{stem}: slide file name without extension, {index}: position in the stack (1-based), {index0}: 0-based, {index2}/{index3}: zero-padded, {roi}: ROI name; order: the folder&apos;s images in natural order, one per section</source>
        <translation>{stem}: Dateiname des Schnitts ohne Endung, {index}: Position im Stapel (ab 1), {index0}: ab 0, {index2}/{index3}: mit Nullen aufgefüllt, {roi}: ROI-Name; order: die Bilder des Ordners in natürlicher Reihenfolge, eines je Schnitt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Whole slide (any resolution; scaled to level 0)</source>
        <translation>Ganzer Schnitt (beliebige Auflösung; auf Ebene 0 skaliert)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The ROI box of the registered stack</source>
        <translation>Den ROI-Rahmen des registrierten Stapels</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Every ROI</source>
        <translation>Alle ROIs</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Folder</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File names</source>
        <translation>Dateinamen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Files</source>
        <translation>Dateien</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Masks cover</source>
        <translation>Masken bedecken</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The report of the import: which file each section got.</source>
        <translation>Der Bericht des Imports: welche Datei jeder Schnitt bekam.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Folder of lumen masks</source>
        <translation>Ordner der Lumenmasken</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Lumen masks, in section order</source>
        <translation>Lumenmasken in Schnittreihenfolge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Images (*.png *.tif *.tiff);;All files (*)</source>
        <translation>Bilder (*.png *.tif *.tiff);;Alle Dateien (*)</translation>
    </message>
    <message numerus="yes">
        <location line="+12"/>
        <source>%n file(s), the first %1</source>
        <translation>
            <numerusform>%n Datei, die erste %1</numerusform>
            <numerusform>%n Dateien, die erste %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Importing…</source>
        <translation>Importiere…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Cancelled; the masks are as they were.</source>
        <translation>Abgebrochen; die Masken sind wie zuvor.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Nothing was imported: %1</source>
        <translation>Nichts wurde importiert: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+12"/>
        <source>Imported the masks of %n ROI(s); their Dice is in the Results tab.</source>
        <translation>
            <numerusform>Die Masken von %n ROI importiert; ihr Dice steht im Reiter Ergebnisse.</numerusform>
            <numerusform>Die Masken von %n ROIs importiert; ihr Dice steht im Reiter Ergebnisse.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The result changed during the import: the masks were not used.</source>
        <translation>Das Ergebnis hat sich während des Imports geändert: die Masken wurden nicht übernommen.</translation>
    </message>
</context>
<context>
    <name>wsi::ui::OverviewNavigator</name>
    <message>
        <location filename="../ui/view/OverviewNavigator.cpp" line="+15"/>
        <source>Overview: click or drag to move the view</source>
        <translation>Übersicht: klicken oder ziehen, um die Ansicht zu verschieben</translation>
    </message>
</context>
<context>
    <name>wsi::ui::PairFlags</name>
    <message>
        <location filename="../ui/common/PairFlags.cpp" line="+24"/>
        <source>few matches at level %1: %2</source>
        <translation>wenige Übereinstimmungen auf Ebene %1: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>inconsistent with the skip pairs: %1</source>
        <translation>widerspricht den Sprungpaaren: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>box check: %1</source>
        <translation>Prüfung der Box: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+103"/>
        <source>tissue check: %1</source>
        <translation>Gewebeprüfung: %1</translation>
    </message>
    <message>
        <location line="-101"/>
        <source>regional: %1</source>
        <translation>regional: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>regional level %1 kept the incoming estimate: %2</source>
        <translation>regionale Registrierung hat auf Ebene %1 die eingehende Schätzung beibehalten: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>regional stage failed</source>
        <translation>regionale Registrierung fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>failed: %1</source>
        <translation>fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>low whole-tissue confidence (%1)</source>
        <translation>geringe Konfidenz der Gesamtgewebe-Registrierung (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>whole-tissue fallback: %1</source>
        <translation>Ersatzverfahren bei der Gesamtgewebe-Registrierung: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fallback: %1</source>
        <translation>Ersatzverfahren: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>fine stage kept the regional result: %1</source>
        <translation>Feinregistrierung hat das regionale Ergebnis beibehalten: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fallback</source>
        <translation>Ersatzverfahren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>low confidence</source>
        <translation>geringe Konfidenz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>few matches</source>
        <translation>wenige Übereinstimmungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dice drop</source>
        <translation>Dice-Einbruch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inconsistent</source>
        <translation>widersprüchlich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>misaligned</source>
        <translation>verschoben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>deformed</source>
        <translation>verformt</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Dice %1, median %2 (%3)</source>
        <translation>Dice %1, Median %2 (%3)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>kept</source>
        <translation>beibehalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>level %1: %2 matches of %3 / %4 key points, %5 proposals, %6 % agree</source>
        <translation>Ebene %1: %2 Übereinstimmungen aus %3 / %4 Schlüsselpunkten, %5 Vorschläge, %6 % stimmen überein</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>registered on %1 × %2 px around the box</source>
        <translation>auf %1 × %2 px um die Box registriert</translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>still apart after registration: %1 px (median of %n block(s)), %2 px at most</source>
        <translation>
            <numerusform>nach der Registrierung noch versetzt: %1 px (Median von %n Block), höchstens %2 px</numerusform>
            <numerusform>nach der Registrierung noch versetzt: %1 px (Median von %n Blöcken), höchstens %2 px</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>tissue check: an affine fit moves the box&apos;s central half %1 px from this result</source>
        <translation>Gewebeprüfung: eine affine Anpassung verschiebt die mittlere Hälfte der Box um %1 px gegenüber diesem Ergebnis</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ParamLabels</name>
    <message>
        <location filename="../ui/register/ParamLabels.cpp" line="+11"/>
        <source>Analysis max side</source>
        <translation>Max. Seitenlänge (Analyse)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Coarse angle step deg</source>
        <translation>Grobe Winkelschrittweite (°)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Coarse max side</source>
        <translation>Max. Seitenlänge (grob)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Coarse level scale</source>
        <translation>Skalierung der groben Stufe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cooling</source>
        <translation>Abkühlung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cost</source>
        <translation>Kostenfunktion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cost max side</source>
        <translation>Max. Seitenlänge (Kostenfunktion)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Disk radius px</source>
        <translation>Scheibenradius (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance penalty</source>
        <translation>Abstandsstrafe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Enabled</source>
        <translation>Aktiviert</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Fine</source>
        <translation>Feinregistrierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fine angle step deg</source>
        <translation>Feine Winkelschrittweite (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fine candidates</source>
        <translation>Kandidaten (fein)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>Transformationsmodell</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Guard samples</source>
        <translation>Kontrollstichproben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Histogram bins</source>
        <translation>Histogrammklassen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inlier tolerance px</source>
        <translation>Inlier-Toleranz (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keep area fraction</source>
        <translation>Behaltener Flächenanteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Kmeans samples</source>
        <translation>K-Means-Stichproben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Levels</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Max jump fraction</source>
        <translation>Max. Sprunganteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max keypoints</source>
        <translation>Max. Schlüsselpunkte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max pair shift fraction</source>
        <translation>Max. Verschiebungsanteil je Paar</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Max matches</source>
        <translation>Max. Übereinstimmungen</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>Candidate max side</source>
        <translation>Max. Seitenlänge der Kandidaten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Candidates</source>
        <translation>Kandidaten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cost samples</source>
        <translation>Abtastpunkte (Kostenfunktion)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Estimate hematoxylin</source>
        <translation>Hämatoxylin schätzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eta</source>
        <translation>Eta</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feature min inliers</source>
        <translation>Min. Inlier der Merkmale</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feature search</source>
        <translation>Merkmalssuche</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Flag deformation px</source>
        <translation>Markierung Verformung px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flag misfit px</source>
        <translation>Markierung Versatz px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flag residual px</source>
        <translation>Markierungsrest px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flag shift px</source>
        <translation>Markierungsverschiebung px</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Mask margin fraction</source>
        <translation>Maskenrand (Anteil)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max angle deg</source>
        <translation>Max. Winkel (Grad)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max iterations</source>
        <translation>Max. Iterationen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Max roi side</source>
        <translation>Max. ROI-Seitenlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max side</source>
        <translation>Max. Seitenlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max side px</source>
        <translation>Max. Seitenlänge (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max step length</source>
        <translation>Max. Schrittlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Metric</source>
        <translation>Metrik</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min area fraction</source>
        <translation>Min. Flächenanteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min context px</source>
        <translation>Min. Kontext px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min matches</source>
        <translation>Min. Übereinstimmungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min optical density</source>
        <translation>Min. optische Dichte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min separation deg</source>
        <translation>Min. Abstand (Grad)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min sweeps</source>
        <translation>Min. Durchläufe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min whole tissue confidence</source>
        <translation>Mindestkonfidenz Gesamtgewebe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Misfit min response</source>
        <translation>Versatz min. Korrelation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mu</source>
        <translation>Mu (μ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neighbours</source>
        <translation>Nachbarschaft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Percentile</source>
        <translation>Perzentil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phases</source>
        <translation>Phasen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Preprocess</source>
        <translation>Vorverarbeitung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pyramid levels</source>
        <translation>Pyramidenebenen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ratio test</source>
        <translation>Verhältnistest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference side</source>
        <translation>Referenz-Seitenlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refine</source>
        <translation>Verfeinern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refine candidates</source>
        <translation>Zu verfeinernde Kandidaten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refine inliers</source>
        <translation>Inlier verfeinern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refine max side</source>
        <translation>Max. Seitenlänge (Verfeinerung)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regional</source>
        <translation>Regionale Registrierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regional enabled</source>
        <translation>Regionale Registrierung aktiviert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reuse fixed images</source>
        <translation>Bilder des festen Schnitts wiederverwenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reuse max shift fraction</source>
        <translation>Max. Verschiebungsanteil für Wiederverwendung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robust scale px</source>
        <translation>Robuste Skala px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples</source>
        <translation>Stichproben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>Startwert (Zufall)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segment</source>
        <translation>Segmentierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Selection</source>
        <translation>Auswahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Separation deg</source>
        <translation>Mindestabstand (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift contrast threshold</source>
        <translation>SIFT-Kontrastschwelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift edge threshold</source>
        <translation>SIFT-Kantenschwelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift octave layers</source>
        <translation>SIFT-Oktavebenen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift sigma</source>
        <translation>SIFT-Sigma</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift upsample</source>
        <translation>SIFT-Hochskalierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sigma px</source>
        <translation>Sigma (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skip levels</source>
        <translation>Sprungpaar-Ebenen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skip pairs</source>
        <translation>Sprungpaare</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skip weight</source>
        <translation>Sprungpaar-Gewicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Spatial weight</source>
        <translation>Räumliche Gewichtung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stack</source>
        <translation>Stapel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain</source>
        <translation>Färbung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain gate</source>
        <translation>Färbungsprüfung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain gate min similarity</source>
        <translation>Färbungsprüfung: min. Ähnlichkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain gate tolerance</source>
        <translation>Färbungsprüfung: Toleranz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain search</source>
        <translation>Suche auf der Färbung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step a</source>
        <translation>Schrittweite a</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step alpha</source>
        <translation>Schrittweite Alpha</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sweeps</source>
        <translation>Durchläufe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Temperature</source>
        <translation>Temperatur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Texture search</source>
        <translation>Suche auf der Textur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tissue check</source>
        <translation>Gewebeprüfung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tissue min od</source>
        <translation>Gewebe: min. OD</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tissue threshold</source>
        <translation>Gewebeschwelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole tissue</source>
        <translation>Gesamtgewebe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Work max side</source>
        <translation>Max. Seitenlänge (Arbeitsbild)</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ParamsDialog</name>
    <message>
        <location filename="../ui/register/ParamsDialog.cpp" line="+70"/>
        <source>Registration parameters</source>
        <translation>Registrierungsparameter</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Please correct these parameters:</source>
        <translation>Bitte korrigieren Sie diese Parameter:</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ProjectController</name>
    <message>
        <location filename="../ui/project/ProjectController.cpp" line="+33"/>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The project “%1” has unsaved changes.</source>
        <translation>Das Projekt „%1“ hat ungespeicherte Änderungen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Do you want to save them?</source>
        <translation>Möchten Sie die Änderungen speichern?</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>WSIStack projects (*.wsiproj);;JSON files (*.json);;All files (*)</source>
        <translation>WSIStack-Projekte (*.wsiproj);;JSON-Dateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Open &amp;Project…</source>
        <translation>&amp;Projekt öffnen…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recent Pro&amp;jects</source>
        <translation>Zuletzt geöffnete Pro&amp;jekte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Project &amp;As…</source>
        <translation>Projekt speichern &amp;unter…</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 (not saved as a project)</source>
        <translation>%1 (nicht als Projekt gespeichert)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>WSIStack[*]</source>
        <translation>WSIStack[*]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>WSIStack — %1[*]</source>
        <translation>WSIStack — %1[*]</translation>
    </message>
    <message>
        <location line="+33"/>
        <location line="+24"/>
        <source>Cannot open the project</source>
        <translation>Das Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="-23"/>
        <location line="+24"/>
        <source>Cannot open the project %1:
%2</source>
        <translation>Das Projekt %1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <location line="-19"/>
        <source>Slides not found</source>
        <translation>Schnittdateien nicht gefunden</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>The project %1 refers to %n slide file(s) that do not exist (moved or renamed?):
%2

Put the slides back or correct their paths in the project file.</source>
        <translation>
            <numerusform>Das Projekt %1 verweist auf %n Schnittdatei, die nicht existiert (verschoben oder umbenannt?):
%2

Legen Sie die Schnittdatei an ihren Ort zurück oder korrigieren Sie ihren Pfad in der Projektdatei.</numerusform>
            <numerusform>Das Projekt %1 verweist auf %n Schnittdateien, die nicht existieren (verschoben oder umbenannt?):
%2

Legen Sie die Schnittdateien an ihren Ort zurück oder korrigieren Sie ihre Pfade in der Projektdatei.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Opening a project</source>
        <translation>Ein Projekt zu öffnen</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Result not restored</source>
        <translation>Ergebnis nicht wiederhergestellt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The registration result was not restored: %1.</source>
        <translation>Das Registrierungsergebnis wurde nicht wiederhergestellt: %1.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The project&apos;s reference slice %1 is not included; slice %2 is the reference.</source>
        <translation>Der Referenzschnitt %1 des Projekts ist ausgeschlossen; Schnitt %2 ist die Referenz.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Opened the project %1</source>
        <translation>Projekt %1 geöffnet</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save Project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a stack first: a project records a stack of slides.</source>
        <translation>Öffnen Sie zuerst einen Stapel: Ein Projekt speichert einen Stapel von Schnitten.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Cannot save the project</source>
        <translation>Das Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot save the project %1:
%2</source>
        <translation>Das Projekt %1 kann nicht gespeichert werden:
%2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Project saved to %1</source>
        <translation>Projekt gespeichert in %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/project/ProjectState.cpp" line="+123"/>
        <source>the project has %n active slices</source>
        <translation>
            <numerusform>das Projekt hat %n aktiven Schnitt</numerusform>
            <numerusform>das Projekt hat %n aktive Schnitte</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>the saved result is for %n slices, %1</source>
        <comment>%1 is &quot;the project has … active slices&quot;</comment>
        <translation>
            <numerusform>das gespeicherte Ergebnis gilt für %n Schnitt, %1</numerusform>
            <numerusform>das gespeicherte Ergebnis gilt für %n Schnitte, %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the saved result&apos;s slice %1 is %2, the project&apos;s is %3</source>
        <translation>Schnitt %1 ist im gespeicherten Ergebnis %2, im Projekt %3</translation>
    </message>
</context>
<context>
    <name>wsi::ui::RegisterPanel</name>
    <message>
        <location filename="../ui/register/RegisterPanel.cpp" line="+17"/>
        <location line="+156"/>
        <source>Register</source>
        <translation>Registrieren</translation>
    </message>
    <message>
        <location line="-155"/>
        <source>Parameters…</source>
        <translation>Parameter…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Register the stack around the ROIs</source>
        <translation>Den Stapel im Bereich der ROIs registrieren</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Idle</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dice not computed: %1</source>
        <translation>Dice nicht berechnet: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Open a stack first.</source>
        <translation>Öffnen Sie zuerst einen Stapel.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw an ROI on the reference slice first (ROI tool, R).</source>
        <translation>Zeichnen Sie zuerst eine ROI auf dem Referenzschnitt (ROI-Werkzeug, R).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Starting…</source>
        <translation>Wird gestartet…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>Note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Registering</source>
        <translation>Registrierung läuft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fine registration</source>
        <translation>Feinregistrierung</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 of %2</source>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 — %2 (%3)</source>
        <translation>%1 — %2 (%3)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Failed</source>
        <translation>Fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Registration failed</source>
        <translation>Registrierung fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>wsi::ui::RegistrationDocks</name>
    <message>
        <location filename="../ui/main/RegistrationDocks.cpp" line="+25"/>
        <source>Register</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Registration finished; saved to %1</source>
        <translation>Registrierung abgeschlossen; gespeichert in %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Registration finished, but the autosave failed: %1</source>
        <translation>Registrierung abgeschlossen, aber das automatische Speichern ist fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ResultsPanel</name>
    <message>
        <location filename="../ui/results/ResultsPanel.cpp" line="+27"/>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fallback</source>
        <translation>Ersatzverfahren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>skipped</source>
        <translation>übersprungen</translation>
    </message>
    <message>
        <location filename="../ui/results/DiceChart.cpp" line="+94"/>
        <location filename="../ui/results/ResultsPanel.cpp" line="+20"/>
        <source>Dice per consecutive pair</source>
        <translation>Dice benachbarter Schnitte</translation>
    </message>
    <message>
        <location filename="../ui/results/ResultsPanel.cpp" line="+11"/>
        <source>Pair</source>
        <translation>Paar</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Whole tissue</source>
        <translation>Gesamtgewebe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Angle (°)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regional</source>
        <translation>Regional</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stack residual (px)</source>
        <translation>Stapelrest (px)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>How far the pair lies from the placement solved over every pair and the skip pairs (Register ▸ Parameters ▸ Stack ▸ Skip pairs); empty when that is off.</source>
        <translation>Wie weit das Paar von der über alle Paare und die Sprungpaare gelösten Lage abweicht (Registrieren ▸ Parameter… ▸ Stapel ▸ Sprungpaare); leer, wenn das ausgeschaltet ist.</translation>
    </message>
    <message>
        <location line="+132"/>
        <source>Skip pair onto slice %1: %2 px from the solution</source>
        <translation>Sprungpaar auf Schnitt %1: %2 px von der Lösung</translation>
    </message>
    <message numerus="yes">
        <location line="+33"/>
        <source>— Dice drop at pair %1</source>
        <translation>
            <numerusform>— Dice-Einbruch beim Paar %1</numerusform>
            <numerusform>— Dice-Einbruch bei den Paaren %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Dice: no lumen masks yet — segment them (3D vessel ▸ Segment lumen) or import them (File ▸ Import Lumen Masks…).</source>
        <translation>Dice: noch keine Lumenmasken — segmentieren (3D-Gefäß ▸ Lumen segmentieren) oder importieren (Datei ▸ Lumenmasken importieren…).</translation>
    </message>
    <message>
        <location line="-174"/>
        <source>Fine</source>
        <translation>Fein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flags</source>
        <translation>Hinweise</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Agreement per level</source>
        <translation>Übereinstimmung je Ebene</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Share of the key-point proposals that agree with the chosen transform, coarse to fine (kept: the level kept the incoming estimate). Hover a cell for the matches per level.</source>
        <translation>Anteil der Schlüsselpunkt-Vorschläge, die mit der gewählten Transformation übereinstimmen, von grob nach fein (beibehalten: die Ebene behielt die eingehende Schätzung). Für die Übereinstimmungen je Ebene mit der Maus auf eine Zelle zeigen.</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>No registration yet.</source>
        <translation>Noch keine Registrierung.</translation>
    </message>
    <message>
        <location filename="../ui/results/DiceChart.cpp" line="-69"/>
        <source>consecutive pair (slices)</source>
        <translation>benachbartes Paar (Schnitte)</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../ui/results/ResultsPanel.cpp" line="+118"/>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <location line="+11"/>
        <location filename="../ui/results/ResultsPanel.cpp" line="-165"/>
        <source>Dice</source>
        <translation>Dice</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Dice drop</source>
        <translation>Dice-Einbruch</translation>
    </message>
    <message>
        <location filename="../ui/results/ResultsPanel.cpp" line="+116"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message numerus="yes">
        <location line="+36"/>
        <source>%n slices registered onto slice %1 in %2 s</source>
        <translation>
            <numerusform>%n Schnitt in %2 s auf Schnitt %1 registriert</numerusform>
            <numerusform>%n Schnitte in %2 s auf Schnitt %1 registriert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%1: Dice %2 ± %3 (%n pairs)</source>
        <translation>
            <numerusform>%1: Dice %2 ± %3 (%n Paar)</numerusform>
            <numerusform>%1: Dice %2 ± %3 (%n Paare)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::RoiListWidget</name>
    <message>
        <location filename="../ui/roi/RoiListWidget.cpp" line="+21"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Box (level-0 px)</source>
        <translation>Rahmen (Ebene-0-Pixel)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="+75"/>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
</context>
<context>
    <name>wsi::ui::RoiModel</name>
    <message>
        <location filename="../ui/roi/RoiModel.cpp" line="+18"/>
        <source>Add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Delete %1</source>
        <translation>%1 löschen</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>An ROI needs an area inside the slide: this box has none.</source>
        <translation>Eine ROI braucht eine Fläche im Schnitt: dieser Rahmen hat keine.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An ROI must be at least %1 × %1 level-0 px: %2 is too small.</source>
        <translation>Eine ROI muss mindestens %1 × %1 Pixel auf Ebene 0 groß sein: %2 ist zu klein.</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Rename to %1</source>
        <translation>Umbenennen in %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>x %1, y %2, %3 × %4 px</source>
        <translation>x %1, y %2, %3 × %4 px</translation>
    </message>
    <message>
        <location line="-60"/>
        <location line="+65"/>
        <source>%1 × %2 px</source>
        <translation>%1 × %2 px</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (%2 × %3 µm)</source>
        <translation>%1 (%2 × %3 µm)</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SectionRenderer</name>
    <message>
        <location filename="../ui/check/SectionRenderer.cpp" line="+61"/>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Session</name>
    <message>
        <location filename="../ui/session/Session.cpp" line="+62"/>
        <source>the order or selection of the slices</source>
        <translation>die Reihenfolge oder Auswahl der Schnitte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the reference slice</source>
        <translation>der Referenzschnitt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the ROIs</source>
        <translation>die ROIs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the parameters</source>
        <translation>die Parameter</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>This result is out of date: %1 changed since it was computed. Register again to update it.</source>
        <translation>Dieses Ergebnis ist veraltet: seit seiner Berechnung wurde geändert: %1. Registrieren Sie erneut, um es zu aktualisieren.</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+196"/>
        <source>, </source>
        <comment>list separator</comment>
        <translation>, </translation>
    </message>
    <message>
        <location line="-186"/>
        <source>Opening another stack</source>
        <translation>Einen anderen Stapel zu öffnen</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>An excluded slice cannot be the reference: include it first.</source>
        <translation>Ein ausgeschlossener Schnitt kann nicht die Referenz sein: erst wieder einschließen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Slice %1 is now the reference; the ROIs keep their level-0 coordinates on it.</source>
        <translation>Schnitt %1 ist jetzt die Referenz; die ROIs behalten ihre Koordinaten auf Ebene 0.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 cannot be read: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 cannot be read and was excluded from the stack: %2</source>
        <translation>%1 kann nicht gelesen werden und wurde aus dem Stapel ausgeschlossen: %2</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>A registration of another stack finished; its result was dropped.</source>
        <translation>Eine Registrierung eines anderen Stapels ist fertig; ihr Ergebnis wurde verworfen.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The new result replaces the previous one; its lumen masks were dropped.</source>
        <translation>Das neue Ergebnis ersetzt das vorige; dessen Lumenmasken wurden verworfen.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Lumen masks made for an earlier result were dropped.</source>
        <translation>Lumenmasken, die für ein früheres Ergebnis erstellt wurden, wurden verworfen.</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>a registration</source>
        <translation>Eine Registrierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the lumen segmentation</source>
        <translation>die Lumensegmentierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a mask import</source>
        <translation>ein Maskenimport</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 is running. %2 cancels it. Go on?</source>
        <translation>%1 läuft. %2 bricht sie ab. Fortfahren?</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>A registration is running on the current slices, reference, ROIs and parameters. Cancel it to make this change?</source>
        <translation>Eine Registrierung läuft mit den aktuellen Schnitten, der Referenz, den ROIs und Parametern. Abbrechen, um diese Änderung vorzunehmen?</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SliceOpener</name>
    <message>
        <location filename="../ui/main/SliceOpener.cpp" line="+25"/>
        <source>unknown error opening %1</source>
        <translation>unbekannter Fehler beim Öffnen von %1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SlideView</name>
    <message>
        <location filename="../ui/view/SlideView.cpp" line="+321"/>
        <source>Open a folder of slides (Ctrl+O) or drop slides here</source>
        <translation>Öffnen Sie einen Ordner mit Schnitten (Ctrl+O) oder legen Sie Schnitte hier ab</translation>
    </message>
    <message>
        <location filename="../ui/view/ScaleBar.cpp" line="+33"/>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <source>%1 µm</source>
        <translation>%1 µm</translation>
    </message>
</context>
<context>
    <name>wsi::ui::StatusLabels</name>
    <message>
        <location filename="../ui/main/StatusLabels.cpp" line="+33"/>
        <source>x %1, y %2 px</source>
        <translation>x %1, y %2 px</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 · %2, %3 µm</source>
        <translation>%1 · %2, %3 µm</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Zoom %1 %</source>
        <translation>Zoom %1 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 µm/px</source>
        <translation>%1 µm/px</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>µm/px unknown</source>
        <translation>µm/px unbekannt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Slice %1 / %2</source>
        <translation>Schnitt %1 / %2</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SuggestSettingsDialog</name>
    <message>
        <location filename="../ui/suggest/SuggestSettingsDialog.cpp" line="+24"/>
        <source>Suggestion Settings</source>
        <translation>Vorschlagseinstellungen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>µm</source>
        <translation>µm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>px (level 0)</source>
        <translation>px (Ebene 0)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Smallest lumen &amp;radius:</source>
        <translation>Kleinster Lumen&amp;radius:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>At &amp;most this many:</source>
        <translation>&amp;Höchstens so viele:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Lowest &amp;score shown:</source>
        <translation>Niedrigster angezeigter &amp;Wert:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Also find lumens &amp;full of blood by their wall</source>
        <translation>Auch blut&amp;gefüllte Lumina an ihrer Wand finden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lumens full of plasma or red cells are not pale; a wall denser than the tissue encloses them</source>
        <translation>Lumina voller Plasma oder Erythrozyten sind nicht hell; eine Wand, dichter als das Gewebe, umschließt sie</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Defaults</source>
        <translation>Standardwerte</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SuggestionOverlay</name>
    <message>
        <location filename="../ui/suggest/SuggestionOverlay.cpp" line="+60"/>
        <source>%1 · score %2</source>
        <translation>%1 · Wert %2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 · score %2 · filled lumen</source>
        <translation>%1 · Wert %2 · gefülltes Lumen</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ThumbnailStrip</name>
    <message>
        <location filename="../ui/main/ThumbnailStrip.cpp" line="+85"/>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>%1
Reference slice: the stack is registered onto it</source>
        <translation>%1
Referenzschnitt: Der Stapel wird auf ihn registriert</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>Exclude from the stack</source>
        <translation>Aus dem Stapel ausschließen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Include in the stack</source>
        <translation>In den Stapel aufnehmen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use as Reference Slice</source>
        <translation>Als Referenzschnitt verwenden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move left</source>
        <translation>Nach links verschieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move right</source>
        <translation>Nach rechts verschieben</translation>
    </message>
</context>
<context>
    <name>wsi::ui::TileLoader</name>
    <message>
        <location filename="../ui/view/TileLoader.cpp" line="+78"/>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Vessel3DDocks</name>
    <message>
        <location filename="../ui/vessel3d/Vessel3DDocks.cpp" line="+12"/>
        <source>3D vessel</source>
        <translation>3D-Gefäß</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselAnalysisPanel</name>
    <message>
        <location filename="../ui/vessel3d/DiameterChart.cpp" line="+49"/>
        <source>along the vessel (µm)</source>
        <translation>entlang des Gefäßes (µm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>along the vessel (px)</source>
        <translation>entlang des Gefäßes (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>diameter (µm)</source>
        <translation>Durchmesser (µm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>diameter (px)</source>
        <translation>Durchmesser (px)</translation>
    </message>
    <message>
        <location filename="../ui/vessel3d/VesselAnalysisPanel.cpp" line="+34"/>
        <location line="+96"/>
        <source>The vessels could not be analysed: %1</source>
        <translation>Die Gefäße konnten nicht analysiert werden: %1</translation>
    </message>
    <message>
        <location line="-95"/>
        <location line="+99"/>
        <source>Vessel analysis cancelled.</source>
        <translation>Gefäßanalyse abgebrochen.</translation>
    </message>
    <message>
        <location line="-89"/>
        <location filename="../ui/vessel3d/VesselFiguresTable.cpp" line="+58"/>
        <source>Diameter</source>
        <translation>Durchmesser</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Figures</source>
        <translation>Kennzahlen</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+140"/>
        <source>Analyse</source>
        <translation>Analysieren</translation>
    </message>
    <message>
        <location line="-139"/>
        <source>Centre line, diameter, length, tortuosity and branch points of every ROI&apos;s lumen</source>
        <translation>Mittellinie, Durchmesser, Länge, Tortuosität und Verzweigungspunkte des Lumens jeder ROI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the vessel analysis</source>
        <translation>Die Gefäßanalyse anhalten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export analysis…</source>
        <translation>Analyse exportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the figures (JSON, CSV) or the centre lines (VTP)</source>
        <translation>Die Kennzahlen (JSON, CSV) oder die Mittellinien (VTP) schreiben</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Analysing the vessels…</source>
        <translation>Die Gefäße werden analysiert…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cancelling the vessel analysis…</source>
        <translation>Die Gefäßanalyse wird abgebrochen…</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Analysing %1…</source>
        <translation>%1 wird analysiert…</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>Analysed %n ROI(s).</source>
        <translation>
            <numerusform>%n ROI analysiert.</numerusform>
            <numerusform>%n ROIs analysiert.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Out of date: the masks or the section thickness changed since; analyse again.</source>
        <translation>Veraltet: Masken oder Schnittdicke haben sich seitdem geändert; erneut analysieren.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Analyse again</source>
        <translation>Erneut analysieren</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Vessel analysis: needs lumen masks.</source>
        <translation>Gefäßanalyse: benötigt Lumenmasken.</translation>
    </message>
    <message>
        <location line="+35"/>
        <location line="+10"/>
        <source>Export vessel analysis</source>
        <translation>Gefäßanalyse exportieren</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Figures and centre lines, JSON + CSV (*.json);;Figures, CSV (*.csv);;Centre lines, VTK XML polydata (*.vtp)</source>
        <translation>Kennzahlen und Mittellinien, JSON + CSV (*.json);;Kennzahlen, CSV (*.csv);;Mittellinien, VTK-XML-Polydata (*.vtp)</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>Exported %n file(s): %1</source>
        <translation>
            <numerusform>%n Datei exportiert: %1</numerusform>
            <numerusform>%n Dateien exportiert: %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The analysis could not be written: %1</source>
        <translation>Die Analyse konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/vessel3d/VesselFiguresTable.cpp" line="-38"/>
        <source>%1 µm²</source>
        <translation>%1 µm²</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 px²</source>
        <translation>%1 px²</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1: not analysed: %2</source>
        <translation>%1: nicht analysiert: %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: length %2 (trunk %3), tortuosity %4, diameter %5 (smallest %6), volume %7</source>
        <translation>%1: Länge %2 (Stamm %3), Tortuosität %4, Durchmesser %5 (kleinster %6), Volumen %7</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, surface %1</source>
        <translation>, Oberfläche %1</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>, %n branch point(s)</source>
        <translation>
            <numerusform>, %n Verzweigungspunkt</numerusform>
            <numerusform>, %n Verzweigungspunkte</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(µm/px unknown: level-0 px)</source>
        <translation>(µm/px unbekannt: Pixel auf Ebene 0)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trunk</source>
        <translation>Stamm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tortuosity</source>
        <translation>Tortuosität</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smallest</source>
        <translation>Kleinster</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Volume</source>
        <translation>Volumen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Surface</source>
        <translation>Oberfläche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Branch points</source>
        <translation>Verzweigungspunkte</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>not analysed: %1</source>
        <translation>nicht analysiert: %1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselDock</name>
    <message>
        <location filename="../ui/vessel3d/VesselDock.cpp" line="+68"/>
        <source> µm</source>
        <translation> µm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance between consecutive sections</source>
        <translation>Abstand zwischen benachbarten Schnitten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export mesh…</source>
        <translation>Netz exportieren…</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+256"/>
        <source>Segment lumen</source>
        <translation>Lumen segmentieren</translation>
    </message>
    <message>
        <location line="-255"/>
        <location line="+256"/>
        <source>Find the lumen in every registered section (semi-automatic)</source>
        <translation>Das Lumen in jedem registrierten Schnitt finden (halbautomatisch)</translation>
    </message>
    <message>
        <location line="-254"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the lumen segmentation; the masks stay as they were</source>
        <translation>Die Lumensegmentierung anhalten; die Masken bleiben wie sie waren</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Section thickness</source>
        <translation>Schnittdicke</translation>
    </message>
    <message>
        <location line="+37"/>
        <location line="+133"/>
        <source>Segmenting the lumen…</source>
        <translation>Lumen wird segmentiert…</translation>
    </message>
    <message>
        <location line="-124"/>
        <source>Cancelling the lumen segmentation…</source>
        <translation>Breche die Lumensegmentierung ab…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The lumen could not be segmented: %1</source>
        <translation>Das Lumen konnte nicht segmentiert werden: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lumen segmentation cancelled; the masks are as they were.</source>
        <translation>Lumensegmentierung abgebrochen; die Masken sind wie zuvor.</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Lumen segmented in %n ROI(s).</source>
        <translation>
            <numerusform>Lumen in %n ROI segmentiert.</numerusform>
            <numerusform>Lumen in %n ROIs segmentiert.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>no lumen found</source>
        <translation>kein Lumen gefunden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 section %2: %3</source>
        <translation>%1 Schnitt %2: %3</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Building the 3D surface…</source>
        <translation>3D-Oberfläche wird erstellt…</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>stacking the masks</source>
        <translation>stapele die Masken</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>extracting the surface</source>
        <translation>extrahiere die Oberfläche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>smoothing</source>
        <translation>glätte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simplifying</source>
        <translation>vereinfache</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>shading</source>
        <translation>schattiere</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Building the 3D surface of %1…</source>
        <translation>3D-Oberfläche von %1 wird erstellt…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Building the 3D surface: %1…</source>
        <translation>Baue die 3D-Oberfläche: %1…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Building the 3D surface of %1: %2…</source>
        <translation>Baue die 3D-Oberfläche von %1: %2…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rendering the section images of %1…</source>
        <translation>Schnittbilder von %1 werden gerendert…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Segmenting the lumen: section %1 of %2 (%3)…</source>
        <translation>Segmentiere das Lumen: Schnitt %1 von %2 (%3)…</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1: no lumen in the masks</source>
        <translation>%1: kein Lumen in den Masken</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The 3D surface could not be built: %1</source>
        <translation>Die 3D-Oberfläche konnte nicht erstellt werden: %1</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Segment again</source>
        <translation>Erneut segmentieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Segment every ROI again; the masks, including edits, are replaced</source>
        <translation>Jede ROI erneut segmentieren; die Masken samt Bearbeitungen werden ersetzt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No lumen masks yet: segment or import them to see the vessel in 3D.</source>
        <translation>Noch keine Lumenmasken: für die 3D-Ansicht segmentieren oder importieren.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Register the stack and add lumen masks to see the vessel in 3D.</source>
        <translation>Für die 3D-Ansicht den Stapel registrieren und Lumenmasken hinzufügen.</translation>
    </message>
    <message>
        <location line="+20"/>
        <location line="+9"/>
        <source>Export mesh</source>
        <translation>Netz exportieren</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>STL (*.stl);;PLY (*.ply);;VTK XML polydata (*.vtp);;Wavefront OBJ (*.obj)</source>
        <translation>STL (*.stl);;PLY (*.ply);;VTK-XML-PolyData (*.vtp);;Wavefront OBJ (*.obj)</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Exported %n mesh file(s): %1</source>
        <translation>
            <numerusform>%n Netzdatei exportiert: %1</numerusform>
            <numerusform>%n Netzdateien exportiert: %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The mesh could not be written: %1</source>
        <translation>Das Netz konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/vessel3d/MeshSummary.cpp" line="+20"/>
        <source>%1 px³</source>
        <translation>%1 px³</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 mm³</source>
        <translation>%1 mm³</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 µm³</source>
        <translation>%1 µm³</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 µm</source>
        <translation>%1 µm</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%1: volume %2, length %3, %n triangles</source>
        <translation>
            <numerusform>%1: Volumen %2, Länge %3, %n Dreieck</numerusform>
            <numerusform>%1: Volumen %2, Länge %3, %n Dreiecke</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(µm/px unknown: level-0 px)</source>
        <translation>(µm/px unbekannt: Pixel auf Ebene 0)</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselSuggestActions</name>
    <message>
        <location filename="../ui/suggest/VesselSuggestActions.cpp" line="+32"/>
        <source>Suggest &amp;Vessels</source>
        <translation>&amp;Gefäße vorschlagen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Find candidate vessel lumens on the reference slice (Ctrl+Shift+V)</source>
        <translation>Mögliche Gefäßlumen auf dem Referenzschnitt finden (Strg+Umschalt+V)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Suggestion Settings…</source>
        <translation>Vorschlagseinstellungen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What Suggest Vessels looks for: the smallest lumen, how many, the lowest score</source>
        <translation>Wonach „Gefäße vorschlagen“ sucht: das kleinste Lumen, wie viele, der niedrigste Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dismiss Suggestions</source>
        <translation>Vorschläge verwerfen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>No vessels suggested: %1</source>
        <translation>Keine Gefäße vorgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vessel suggestion cancelled.</source>
        <translation>Gefäßvorschlag abgebrochen.</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+34"/>
        <source>Suggesting vessels…</source>
        <translation>Gefäße werden gesucht…</translation>
    </message>
    <message>
        <location line="-31"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the vessel suggestion</source>
        <translation>Den Gefäßvorschlag anhalten</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>No vessels found on the reference slice.</source>
        <translation>Auf dem Referenzschnitt wurden keine Gefäße gefunden.</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n vessel(s) suggested: ✓ makes one an ROI, ✕ dismisses it.</source>
        <translation>
            <numerusform>%n Gefäß vorgeschlagen: ✓ macht es zur ROI, ✕ verwirft es.</numerusform>
            <numerusform>%n Gefäße vorgeschlagen: ✓ macht eines zur ROI, ✕ verwirft es.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The suggestion was not made an ROI (the ROIs cannot change now).</source>
        <translation>Der Vorschlag wurde nicht zur ROI (die ROIs können jetzt nicht geändert werden).</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselView</name>
    <message>
        <location filename="../ui/vessel3d/VesselView.cpp" line="+45"/>
        <source>Registered</source>
        <translation>Registriert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unregistered</source>
        <translation>Nicht registriert</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Reset camera</source>
        <translation>Kamera zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole vessel again (left drag rotates, right drag or wheel zooms, middle drag pans)</source>
        <translation>Wieder das ganze Gefäß zeigen (Ziehen mit linker Maustaste dreht, mit rechter Maustaste oder Mausrad zoomt, mit mittlerer Maustaste verschiebt)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Screenshot…</source>
        <translation>Screenshot…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Before/after</source>
        <translation>Vorher/nachher</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the unregistered stack beside the registered one</source>
        <translation>Den nicht registrierten Stapel neben dem registrierten zeigen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sections</source>
        <translation>Schnitte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the registered ROI image of each section as a plane</source>
        <translation>Das registrierte ROI-Bild jedes Schnitts als Bildebene im Raum zeigen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Stretch or compress the stack in z</source>
        <translation>Den Stapel in z-Richtung strecken oder stauchen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Z scale</source>
        <translation>Z-Skalierung</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+58"/>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Save 3D view</source>
        <translation>3D-Ansicht speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Screenshot</source>
        <translation>Screenshot</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
</context>
</TS>
