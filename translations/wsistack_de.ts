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
    <name>wsi::ui::Language</name>
    <message>
        <location filename="../ui/main/Language.cpp" line="+66"/>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <location line="+27"/>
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
        <location line="+2"/>
        <source>Open F&amp;iles…</source>
        <translation>&amp;Dateien öffnen…</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+5"/>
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
        <location line="+114"/>
        <source>WSIStack</source>
        <translation>WSIStack</translation>
    </message>
    <message>
        <location line="-99"/>
        <source>Cannot read tiles: %1</source>
        <translation>Kacheln können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x %1, y %2 px</source>
        <translation>x %1, y %2 px</translation>
    </message>
    <message>
        <location line="+13"/>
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
        <location line="+51"/>
        <source>Cannot open the stack</source>
        <translation>Der Stapel kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>WSIStack — %1</source>
        <translation>WSIStack — %1</translation>
    </message>
    <message>
        <location line="+14"/>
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
        <location filename="../ui/main/RegistrationDocks.cpp" line="+18"/>
        <source>Register</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <location line="+43"/>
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
    <name>wsi::ui::RegistrationWorker</name>
    <message>
        <location filename="../ui/register/RegistrationWorker.cpp" line="+53"/>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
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
    <message>
        <location line="+23"/>
        <source>%1 slices registered onto slice %2 in %3 s</source>
        <translation>%1 Schnitte in %3 s auf Schnitt %2 registriert</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: Dice %2 ± %3 (%4 pairs)</source>
        <translation>%1: Dice %2 ± %3 (%4 Paare)</translation>
    </message>
    <message>
        <location line="+6"/>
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
        <location filename="../ui/view/SlideView.cpp" line="+275"/>
        <source>Open a folder of slides (Ctrl+O) or drop slides here</source>
        <translation>Öffnen Sie einen Ordner mit Schnitten (Ctrl+O) oder legen Sie Schnitte hier ab</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ThumbnailStrip</name>
    <message>
        <location filename="../ui/main/ThumbnailStrip.cpp" line="+174"/>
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
</TS>
