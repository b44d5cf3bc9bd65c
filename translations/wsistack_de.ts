<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>wsi::ui</name>
    <message>
        <location filename="../ui/main/LaunchOptions.cpp" line="+13"/>
        <source>--roi needs x,y,w,h[,name], got &quot;%1&quot;</source>
        <translation>--roi erwartet x,y,w,h[,Name], erhalten: „%1“</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>--roi: &quot;%1&quot; is not a valid %2</source>
        <translation>--roi: „%1“ ist keine gültige %2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>coordinate</source>
        <translation>Koordinate</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>size</source>
        <translation>Größe</translation>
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
    <message>
        <location line="+8"/>
        <source>ROI %1</source>
        <translation>ROI %1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::AlignmentCheckDock</name>
    <message>
        <location filename="../ui/check/AlignmentCheckDock.cpp" line="+13"/>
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
        <location line="+37"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="-36"/>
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
        <location line="+21"/>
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
        <location line="+16"/>
        <source>Register the stack to check the alignment here.</source>
        <translation>Registrieren Sie den Stapel, um hier die Ausrichtung zu prüfen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Flagged pairs; click one to show it</source>
        <translation>Paare mit Hinweisen; zum Anzeigen auf ein Paar klicken</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../ui/check/AlignmentCheckView.cpp" line="+89"/>
        <source>ROI %1</source>
        <translation>ROI %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Whole stack (low magnification)</source>
        <translation>Gesamter Stapel (geringe Vergrößerung)</translation>
    </message>
    <message>
        <location line="+165"/>
        <source>Rendering section %1…</source>
        <translation>Schnitt %1 wird gerendert…</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Section %1 / %2: %3 (green) over %4 (blue)</source>
        <translation>Schnitt %1 / %2: %3 (grün) über %4 (blau)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Section %1 / %2: %3 (the first: nothing to compare with)</source>
        <translation>Schnitt %1 / %2: %3 (erster Schnitt: kein Vergleich)</translation>
    </message>
    <message>
        <location line="+4"/>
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
        <location line="+2"/>
        <source>Rendering…</source>
        <translation>Wird gerendert…</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Pair %1–%2 — %3: %4</source>
        <translation>Paar %1–%2 — %3: %4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No pair is flagged.</source>
        <translation>Für kein Paar liegen Hinweise vor.</translation>
    </message>
</context>
<context>
    <name>wsi::ui::CoreJob</name>
    <message>
        <location filename="../ui/common/CoreJob.cpp" line="+24"/>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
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
        <location line="+49"/>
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
        <location filename="../ui/export/ExportDialog.cpp" line="+29"/>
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
        <location line="+15"/>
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
        <location line="+2"/>
        <source>TIFF stack (ImageJ/Fiji)</source>
        <translation>TIFF-Stapel (ImageJ/Fiji)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OME-TIFF</source>
        <translation>OME-TIFF</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>All ROIs (elastix, masks, Dice)</source>
        <translation>Alle ROIs (elastix, Masken, Dice)</translation>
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
        <location line="+26"/>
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
    <name>wsi::ui::Language</name>
    <message>
        <location filename="../ui/main/Language.cpp" line="+66"/>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <location line="+29"/>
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
    <name>wsi::ui::MainActions</name>
    <message>
        <location filename="../ui/main/MainActions.cpp" line="+24"/>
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
        <location line="+5"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location line="+5"/>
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
        <location line="+4"/>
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
        <location line="+6"/>
        <source>Main</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 files in %2</source>
        <translation>%1 Dateien in %2</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MainWindow</name>
    <message>
        <location filename="../ui/main/MainWindow.cpp" line="+37"/>
        <location line="+152"/>
        <source>WSIStack</source>
        <translation>WSIStack</translation>
    </message>
    <message>
        <location line="-132"/>
        <source>Cannot read tiles: %1</source>
        <translation>Kacheln können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x %1, y %2 px</source>
        <translation>x %1, y %2 px</translation>
    </message>
    <message>
        <location line="+14"/>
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
        <location line="+43"/>
        <source>An excluded slice cannot be the reference: include it first.</source>
        <translation>Ein ausgeschlossener Schnitt kann nicht die Referenz sein: Nehmen Sie ihn zuerst wieder auf.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Slice %1 is now the reference; the ROIs keep their level-0 coordinates on it.</source>
        <translation>Schnitt %1 ist jetzt die Referenz; die ROIs behalten ihre Ebene-0-Koordinaten auf ihm.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Cannot open the stack</source>
        <translation>Der Stapel kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>WSIStack — %1</source>
        <translation>WSIStack — %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>%1
Usage: wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…</source>
        <translation>%1
Aufruf: wsistack [ORDNER | DATEIEN…] [--roi x,y,w,h[,Name]]…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Cannot open this slice:
%1</source>
        <translation>Dieser Schnitt kann nicht geöffnet werden:
%1</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Zoom %1 %</source>
        <translation>Zoom %1 %</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 µm/px</source>
        <translation>%1 µm/px</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>µm/px unknown</source>
        <translation>µm/px unbekannt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slice %1 / %2</source>
        <translation>Schnitt %1 / %2</translation>
    </message>
    <message>
        <location line="+5"/>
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
    <name>wsi::ui::PairFlags</name>
    <message>
        <location filename="../ui/check/PairFlags.cpp" line="+17"/>
        <source>few matches at level %1: %2</source>
        <translation>wenige Übereinstimmungen auf Ebene %1: %2</translation>
    </message>
    <message>
        <location line="+2"/>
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
        <location line="+4"/>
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
        <location line="+5"/>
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
</context>
<context>
    <name>wsi::ui::ParamLabels</name>
    <message>
        <location filename="../ui/register/ParamLabels.cpp" line="+11"/>
        <source>Analysis max side</source>
        <translation>Max. Seitenlänge (Analyse)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coarse angle step deg</source>
        <translation>Grobe Winkelschrittweite (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coarse max side</source>
        <translation>Max. Seitenlänge (grob)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coarse level scale</source>
        <translation>Skalierung der groben Stufe</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+1"/>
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
        <location line="+1"/>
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
        <location line="+1"/>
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
        <location line="+1"/>
        <source>Max jump fraction</source>
        <translation>Max. Sprunganteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max keypoints</source>
        <translation>Max. Schlüsselpunkte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max pair shift fraction</source>
        <translation>Max. Verschiebungsanteil je Paar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max matches</source>
        <translation>Max. Übereinstimmungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max roi side</source>
        <translation>Max. ROI-Seitenlänge</translation>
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
        <source>Min area fraction</source>
        <translation>Min. Flächenanteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min matches</source>
        <translation>Min. Übereinstimmungen</translation>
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
        <source>Spatial weight</source>
        <translation>Räumliche Gewichtung</translation>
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
        <location filename="../ui/register/ParamsDialog.cpp" line="+68"/>
        <source>Registration parameters</source>
        <translation>Registrierungsparameter</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Please correct these parameters:</source>
        <translation>Bitte korrigieren Sie diese Parameter:</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ProjectController</name>
    <message>
        <location filename="../ui/project/ProjectController.cpp" line="+57"/>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The project “%1” has unsaved changes.</source>
        <translation>Das Projekt „%1“ hat ungespeicherte Änderungen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Do you want to save them?</source>
        <translation>Möchten Sie die Änderungen speichern?</translation>
    </message>
    <message>
        <location line="+7"/>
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
        <location line="+120"/>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location line="-105"/>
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
        <location line="+39"/>
        <source>%1 (not saved as a project)</source>
        <translation>%1 (nicht als Projekt gespeichert)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>WSIStack[*]</source>
        <translation>WSIStack[*]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>WSIStack — %1[*]</source>
        <translation>WSIStack — %1[*]</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>A registration is running. Wait for it or cancel it before opening a project.</source>
        <translation>Eine Registrierung läuft. Warten Sie, bis sie abgeschlossen ist, oder brechen Sie sie ab, bevor Sie ein Projekt öffnen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot open the project</source>
        <translation>Das Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot open the project %1:
%2</source>
        <translation>Das Projekt %1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <location line="+5"/>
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
        <location line="+32"/>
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
        <location line="+5"/>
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
        <location line="+12"/>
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
        <location filename="../ui/project/ProjectState.cpp" line="+127"/>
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
        <location line="+10"/>
        <source>the saved result&apos;s slice %1 is %2, the project&apos;s is %3</source>
        <translation>Schnitt %1 ist im gespeicherten Ergebnis %2, im Projekt %3</translation>
    </message>
</context>
<context>
    <name>wsi::ui::RegisterPanel</name>
    <message>
        <location filename="../ui/register/RegisterPanel.cpp" line="+16"/>
        <source>Register</source>
        <translation>Registrieren</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+11"/>
        <source>Open a stack first.</source>
        <translation>Öffnen Sie zuerst einen Stapel.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw an ROI on the reference slice first.</source>
        <translation>Zeichnen Sie zuerst eine ROI auf dem Referenzschnitt.</translation>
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
        <location line="+15"/>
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
        <location line="+17"/>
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
        <location filename="../ui/main/RegistrationDocks.cpp" line="+31"/>
        <source>Register</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <location line="+40"/>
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
        <location filename="../ui/results/ResultsPanel.cpp" line="+23"/>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+82"/>
        <source>fallback</source>
        <translation>Ersatzverfahren</translation>
    </message>
    <message>
        <location line="-81"/>
        <location line="+79"/>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <location line="-78"/>
        <source>skipped</source>
        <translation>übersprungen</translation>
    </message>
    <message>
        <location line="+25"/>
        <location line="+89"/>
        <source>Dice per consecutive pair</source>
        <translation>Dice benachbarter Schnitte</translation>
    </message>
    <message>
        <location line="-83"/>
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
        <source>Matches per level</source>
        <translation>Übereinstimmungen je Ebene</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Fine</source>
        <translation>Fein</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Flags</source>
        <translation>Hinweise</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>No registration yet.</source>
        <translation>Noch keine Registrierung.</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>few matches</source>
        <translation>wenige Übereinstimmungen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>consecutive pair (slices)</source>
        <translation>benachbartes Paar (Schnitte)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Dice</source>
        <translation>Dice</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Dice per consecutive pair (no lumen masks known)</source>
        <translation>Dice benachbarter Schnitte (keine Lumenmasken bekannt)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>%n slices registered onto slice %1 in %2 s</source>
        <translation>
            <numerusform>%n Schnitt in %2 s auf Schnitt %1 registriert</numerusform>
            <numerusform>%n Schnitte in %2 s auf Schnitt %1 registriert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>%1: Dice %2 ± %3 (%n pairs)</source>
        <translation>
            <numerusform>%1: Dice %2 ± %3 (%n Paar)</numerusform>
            <numerusform>%1: Dice %2 ± %3 (%n Paare)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Dice: no lumen masks known for this stack.</source>
        <translation>Dice: Für diesen Stapel sind keine Lumenmasken bekannt.</translation>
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
        <location filename="../ui/roi/RoiModel.cpp" line="+14"/>
        <source>Add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Delete %1</source>
        <translation>%1 löschen</translation>
    </message>
    <message>
        <location line="+66"/>
        <location line="+1"/>
        <source>ROI %1</source>
        <translation>ROI %1</translation>
    </message>
    <message>
        <location line="+15"/>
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
        <location line="+5"/>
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
        <location filename="../ui/check/SectionRenderer.cpp" line="+57"/>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SliceOpener</name>
    <message>
        <location filename="../ui/main/SliceOpener.cpp" line="+23"/>
        <source>unknown error opening %1</source>
        <translation>unbekannter Fehler beim Öffnen von %1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SlideView</name>
    <message>
        <location filename="../ui/view/SlideView.cpp" line="+294"/>
        <source>Open a folder of slides (Ctrl+O) or drop slides here</source>
        <translation>Öffnen Sie einen Ordner mit Schnitten (Ctrl+O) oder legen Sie Schnitte hier ab</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ThumbnailStrip</name>
    <message>
        <location filename="../ui/main/ThumbnailStrip.cpp" line="+120"/>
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
        <location filename="../ui/vessel3d/Vessel3DDocks.cpp" line="+11"/>
        <source>3D vessel</source>
        <translation>3D-Gefäß</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselDock</name>
    <message>
        <location filename="../ui/vessel3d/VesselDock.cpp" line="+69"/>
        <source> µm</source>
        <translation> µm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance between consecutive sections</source>
        <translation>Abstand zwischen benachbarten Schnitten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export mesh…</source>
        <translation>Netz exportieren…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Segment lumen</source>
        <translation>Lumen segmentieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Find the lumen in every registered section (semi-automatic)</source>
        <translation>Das Lumen in jedem registrierten Schnitt finden (halbautomatisch)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Section thickness</source>
        <translation>Schnittdicke</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Segmenting the lumen…</source>
        <translation>Lumen wird segmentiert…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The lumen could not be segmented: %1</source>
        <translation>Das Lumen konnte nicht segmentiert werden: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>Lumen segmented in %n ROI(s).</source>
        <translation>
            <numerusform>Lumen in %n ROI segmentiert.</numerusform>
            <numerusform>Lumen in %n ROIs segmentiert.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Building the 3D surface…</source>
        <translation>3D-Oberfläche wird erstellt…</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Building the 3D surface of %1…</source>
        <translation>3D-Oberfläche von %1 wird erstellt…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rendering the section images of %1…</source>
        <translation>Schnittbilder von %1 werden gerendert…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Segmenting the lumen… %1</source>
        <translation>Lumen wird segmentiert… %1</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>%1: no lumen in the masks</source>
        <translation>%1: kein Lumen in den Masken</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%1: volume %2 µm³, length %3 µm, %n triangles</source>
        <translation>
            <numerusform>%1: Volumen %2 µm³, Länge %3 µm, %n Dreieck</numerusform>
            <numerusform>%1: Volumen %2 µm³, Länge %3 µm, %n Dreiecke</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The 3D surface could not be built: %1</source>
        <translation>Die 3D-Oberfläche konnte nicht erstellt werden: %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>No lumen masks yet: segment or import them to see the vessel in 3D.</source>
        <translation>Noch keine Lumenmasken: für die 3D-Ansicht segmentieren oder importieren.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Register the stack and add lumen masks to see the vessel in 3D.</source>
        <translation>Für die 3D-Ansicht den Stapel registrieren und Lumenmasken hinzufügen.</translation>
    </message>
    <message>
        <location line="+23"/>
        <location line="+11"/>
        <source>Export mesh</source>
        <translation>Netz exportieren</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>STL (*.stl);;PLY (*.ply);;VTK XML polydata (*.vtp);;Wavefront OBJ (*.obj)</source>
        <translation>STL (*.stl);;PLY (*.ply);;VTK-XML-PolyData (*.vtp);;Wavefront OBJ (*.obj)</translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>Exported %n mesh file(s): %1</source>
        <translation>
            <numerusform>%n Netzdatei exportiert: %1</numerusform>
            <numerusform>%n Netzdateien exportiert: %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The mesh could not be written: %1</source>
        <translation>Das Netz konnte nicht geschrieben werden: %1</translation>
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
        <location line="+53"/>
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
