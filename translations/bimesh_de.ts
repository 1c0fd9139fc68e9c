<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>%1: unknown error while reading</source>
        <translation>%1: unbekannter Fehler beim Lesen</translation>
    </message>
    <message>
        <source>%1: the file holds no data</source>
        <translation>%1: die Datei enthält keine Daten</translation>
    </message>
    <message>
        <source>Range: %1 to %2%3</source>
        <translation>Bereich: %1 bis %2%3</translation>
    </message>
    <message>
        <source>At least %1%2</source>
        <translation>Mindestens %1%2</translation>
    </message>
    <message>
        <source>At most %1%2</source>
        <translation>Höchstens %1%2</translation>
    </message>
    <message>
        <source>A length in the input&apos;s units, or a percentage of its bounding-box diagonal</source>
        <translation>Eine Länge in den Einheiten der Eingabe oder ein Prozentsatz der Diagonale ihres Begrenzungsquaders</translation>
    </message>
    <message>
        <source>Default: %1</source>
        <translation>Standard: %1</translation>
    </message>
    <message>
        <source>%1 was made in the GUI (%2); the pipeline loads it from %3</source>
        <translation>%1 wurde in der Oberfläche erzeugt (%2); die Pipeline lädt es aus %3</translation>
    </message>
    <message>
        <source>The face selection %1 given to %2 is written as its faces parameter</source>
        <translation>Die Flächenauswahl %1 für %2 wird als dessen Parameter „faces“ geschrieben</translation>
    </message>
    <message>
        <source>stage %1 is not available (is its plugin loaded?)</source>
        <translation>Stufe %1 ist nicht verfügbar (ist ihr Plugin geladen?)</translation>
    </message>
    <message>
        <source>%1 was not run: an input is missing</source>
        <translation>%1 wurde nicht ausgeführt: eine Eingabe fehlt</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 ist fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>Meshes, images, molecules and sessions (%1)</source>
        <translation>Netze, Bilder, Moleküle und Sitzungen (%1)</translation>
    </message>
    <message>
        <source>bimesh sessions (*.%1)</source>
        <translation>bimesh-Sitzungen (*.%1)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1 binary (%2)</source>
        <translation>%1 binär (%2)</translation>
    </message>
    <message>
        <source>%1 text (%2)</source>
        <translation>%1 Text (%2)</translation>
    </message>
    <message>
        <source>%1 4.1 (%2)</source>
        <translation>%1 4.1 (%2)</translation>
    </message>
    <message>
        <source>%1 2.2 (%2)</source>
        <translation>%1 2.2 (%2)</translation>
    </message>
</context>
<context>
    <name>bimesh::studio</name>
    <message>
        <source>Minimum dihedral angle</source>
        <translation>Kleinster Diederwinkel</translation>
    </message>
    <message>
        <source>Minimum triangle angle</source>
        <translation>Kleinster Dreieckswinkel</translation>
    </message>
    <message>
        <source>Triangles</source>
        <translation>Dreiecke</translation>
    </message>
    <message>
        <source>Vertices</source>
        <translation>Knoten</translation>
    </message>
    <message>
        <source>Minimum angle</source>
        <translation>Kleinster Winkel</translation>
    </message>
    <message>
        <source>Maximum angle</source>
        <translation>Größter Winkel</translation>
    </message>
    <message>
        <source>Radius ratio (min / mean)</source>
        <translation>Radienverhältnis (Minimum / Mittel)</translation>
    </message>
    <message>
        <source>Degenerate triangles</source>
        <translation>Entartete Dreiecke</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>Enclosed volume</source>
        <translation>Eingeschlossenes Volumen</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>Geschlossen</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no (%1 border edges)</source>
        <translation>nein (%1 Randkanten)</translation>
    </message>
    <message>
        <source>Manifold</source>
        <translation>Mannigfaltig</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>Komponenten</translation>
    </message>
    <message>
        <source>Genus</source>
        <translation>Geschlecht</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Tetrahedra</source>
        <translation>Tetraeder</translation>
    </message>
    <message>
        <source>Minimum dihedral</source>
        <translation>Kleinster Diederwinkel</translation>
    </message>
    <message>
        <source>Maximum dihedral</source>
        <translation>Größter Diederwinkel</translation>
    </message>
    <message>
        <source>1st percentile of tet minimum</source>
        <translation>1. Perzentil der Tetraeder-Minima</translation>
    </message>
    <message>
        <source>Tets under 10°</source>
        <translation>Tetraeder unter 10°</translation>
    </message>
    <message>
        <source>Inverted / degenerate</source>
        <translation>Invertiert / entartet</translation>
    </message>
    <message>
        <source>Volume</source>
        <translation>Volumen</translation>
    </message>
    <message>
        <source>Boundary faces</source>
        <translation>Randflächen</translation>
    </message>
    <message>
        <source>Regions (id: tets)</source>
        <translation>Regionen (Id: Tetraeder)</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Sonstiges</translation>
    </message>
    <message numerus="yes">
        <source>[%n values]</source>
        <translation>
            <numerusform>[%n Wert]</numerusform>
            <numerusform>[%n Werte]</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bimesh::studio::CrossSectionDock</name>
    <message>
        <source>Cut the view</source>
        <translation>Ansicht schneiden</translation>
    </message>
    <message>
        <source>Hide everything in front of a plane</source>
        <translation>Alles vor einer Ebene ausblenden</translation>
    </message>
    <message>
        <source>Along X</source>
        <translation>Entlang X</translation>
    </message>
    <message>
        <source>Along Y</source>
        <translation>Entlang Y</translation>
    </message>
    <message>
        <source>Along Z</source>
        <translation>Entlang Z</translation>
    </message>
    <message>
        <source>Facing the view</source>
        <translation>Zur Ansicht gewandt</translation>
    </message>
    <message>
        <source>Custom direction</source>
        <translation>Eigene Richtung</translation>
    </message>
    <message>
        <source>Normal:</source>
        <translation>Normale:</translation>
    </message>
    <message>
        <source>Angle of the plane&apos;s normal about Z, from X</source>
        <translation>Winkel der Ebenennormalen um Z, von X aus</translation>
    </message>
    <message>
        <source>Angle of the plane&apos;s normal above the XY plane</source>
        <translation>Winkel der Ebenennormalen über der XY-Ebene</translation>
    </message>
    <message>
        <source>Azimuth:</source>
        <translation>Azimut:</translation>
    </message>
    <message>
        <source>Elevation:</source>
        <translation>Elevation:</translation>
    </message>
    <message>
        <source>Take the view direction</source>
        <translation>Blickrichtung übernehmen</translation>
    </message>
    <message>
        <source>Set the normal to where the camera looks now</source>
        <translation>Die Normale auf die aktuelle Blickrichtung der Kamera setzen</translation>
    </message>
    <message>
        <source>Depth:</source>
        <translation>Tiefe:</translation>
    </message>
    <message>
        <source>Keep the other side</source>
        <translation>Die andere Seite behalten</translation>
    </message>
    <message>
        <source>Show tetrahedra behind the plane as solid cells</source>
        <translation>Tetraeder hinter der Ebene als volle Zellen zeigen</translation>
    </message>
    <message>
        <source>Otherwise a tet mesh is cut like a hollow surface</source>
        <translation>Sonst wird ein Tetraedernetz wie eine hohle Oberfläche geschnitten</translation>
    </message>
    <message>
        <source>offset %1 along (%2, %3, %4)</source>
        <translation>Versatz %1 entlang (%2, %3, %4)</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::Document</name>
    <message>
        <source>Delete %1</source>
        <translation>%1 löschen</translation>
    </message>
    <message>
        <source>Rename %1 to %2</source>
        <translation>%1 in %2 umbenennen</translation>
    </message>
    <message>
        <source>Colour of %1</source>
        <translation>Farbe von %1</translation>
    </message>
    <message>
        <source>Show %1</source>
        <translation>%1 zeigen</translation>
    </message>
    <message>
        <source>Hide %1</source>
        <translation>%1 ausblenden</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n models</source>
        <translation>
            <numerusform>%n Modell löschen</numerusform>
            <numerusform>%n Modelle löschen</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (dropped: history memory budget)</source>
        <translation>%1 (verworfen: Speicherbudget des Verlaufs)</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::InfoDock</name>
    <message>
        <source>&lt;i&gt;No model selected. Open a file with File › Open or drop one on the window.&lt;/i&gt;</source>
        <translation>&lt;i&gt;Kein Modell ausgewählt. Öffnen Sie eine Datei mit Datei › Öffnen oder ziehen Sie eine auf das Fenster.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>read from %1</source>
        <translation>gelesen aus %1</translation>
    </message>
    <message>
        <source>edited in the studio (%1)</source>
        <translation>im Studio bearbeitet (%1)</translation>
    </message>
    <message>
        <source>made by %1 %2</source>
        <translation>erzeugt von %1 %2</translation>
    </message>
    <message>
        <source>&lt;br&gt;bounds: [%1, %2] × [%3, %4] × [%5, %6]&lt;br&gt;diagonal: %7</source>
        <translation>&lt;br&gt;Grenzen: [%1, %2] × [%3, %4] × [%5, %6]&lt;br&gt;Diagonale: %7</translation>
    </message>
    <message>
        <source>&lt;br&gt;file: %1</source>
        <translation>&lt;br&gt;Datei: %1</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::Job</name>
    <message>
        <source>cancelling…</source>
        <translation>wird abgebrochen…</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::JobsBar</name>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop %1; nothing of it is kept</source>
        <translation>%1 anhalten; nichts davon wird behalten</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::LengthEditor</name>
    <message>
        <source>% of diagonal</source>
        <translation>% der Diagonale</translation>
    </message>
    <message>
        <source>absolute</source>
        <translation>absolut</translation>
    </message>
    <message>
        <source>Relative lengths are a percentage of the bounding-box diagonal of the first input, resolved when the stage runs, so a recorded pipeline suits other inputs too.</source>
        <translation>Relative Längen sind ein Prozentsatz der Diagonale des Begrenzungsquaders der ersten Eingabe und werden beim Ausführen der Stufe aufgelöst; so passt eine aufgezeichnete Pipeline auch zu anderen Eingaben.</translation>
    </message>
    <message>
        <source>= %1 for the current input</source>
        <translation>= %1 für die aktuelle Eingabe</translation>
    </message>
    <message>
        <source>= %1% of its diagonal</source>
        <translation>= %1 % ihrer Diagonale</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::LoadJob</name>
    <message>
        <source>Open %1</source>
        <translation>%1 öffnen</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::MainWindow</name>
    <message numerus="yes">
        <source>History: %n oldest step(s) dropped to stay within the memory budget (%1 MB freed)</source>
        <translation>
            <numerusform>Verlauf: der älteste Schritt wurde verworfen, um im Speicherbudget zu bleiben (%1 MB frei)</numerusform>
            <numerusform>Verlauf: die %n ältesten Schritte wurden verworfen, um im Speicherbudget zu bleiben (%1 MB frei)</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>%1 kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 ist fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>%1 done in %2 s</source>
        <translation>%1 fertig in %2 s</translation>
    </message>
    <message>
        <source>Plugin %1 was not loaded: %2</source>
        <translation>Plugin %1 wurde nicht geladen: %2</translation>
    </message>
    <message numerus="yes">
        <source>%n plugin(s) could not be loaded; see Help › Plugins</source>
        <translation>
            <numerusform>%n Plugin konnte nicht geladen werden; siehe Hilfe › Plugins</numerusform>
            <numerusform>%n Plugins konnten nicht geladen werden; siehe Hilfe › Plugins</numerusform>
        </translation>
    </message>
    <message>
        <source>No stage plugins were found; set BIMESH_PLUGIN_PATH or see Help › Plugins</source>
        <translation>Keine Stufen-Plugins gefunden; setzen Sie BIMESH_PLUGIN_PATH oder siehe Hilfe › Plugins</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Öffnen…</translation>
    </message>
    <message>
        <source>Open surfaces, tet meshes, images, molecules or a session</source>
        <translation>Oberflächen, Tetraedernetze, Bilder, Moleküle oder eine Sitzung öffnen</translation>
    </message>
    <message>
        <source>Open the &amp;example</source>
        <translation>&amp;Beispiel öffnen</translation>
    </message>
    <message>
        <source>Example</source>
        <translation>Beispiel</translation>
    </message>
    <message>
        <source>The bundled example single-TT.off was not found.</source>
        <translation>Das mitgelieferte Beispiel single-TT.off wurde nicht gefunden.</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As / Export…</source>
        <translation>Speichern &amp;unter / Exportieren…</translation>
    </message>
    <message>
        <source>Open Se&amp;ssion…</source>
        <translation>Si&amp;tzung öffnen…</translation>
    </message>
    <message>
        <source>Save Sess&amp;ion…</source>
        <translation>Sitzung s&amp;peichern…</translation>
    </message>
    <message>
        <source>Ctrl+Alt+S</source>
        <translation>Ctrl+Alt+S</translation>
    </message>
    <message>
        <source>Export &amp;Pipeline…</source>
        <translation>&amp;Pipeline exportieren…</translation>
    </message>
    <message>
        <source>Write the STEPS.json that `bimesh pipeline` replays to make the current model again</source>
        <translation>Die STEPS.json schreiben, mit der `bimesh pipeline` das aktuelle Modell erneut erzeugt</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <source>Re&amp;name</source>
        <translation>Umbe&amp;nennen</translation>
    </message>
    <message>
        <source>&amp;Colour…</source>
        <translation>&amp;Farbe…</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <source>&amp;Transform…</source>
        <translation>&amp;Transformieren…</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>History &amp;Memory…</source>
        <translation>&amp;Speicher des Verlaufs…</translation>
    </message>
    <message>
        <source>History memory</source>
        <translation>Speicher des Verlaufs</translation>
    </message>
    <message>
        <source>Data kept only for undo may use up to (MB); it now uses %1 MB:</source>
        <translation>Nur für Rückgängig gehaltene Daten dürfen bis zu (MB) belegen; derzeit %1 MB:</translation>
    </message>
    <message>
        <source>&amp;Navigate</source>
        <translation>&amp;Navigieren</translation>
    </message>
    <message>
        <source>Left: rotate · Shift+left or middle: pan · right or wheel: zoom · Ctrl+left: zoom to a box · double-click: centre</source>
        <translation>Links: drehen · Umschalt+links oder Mitte: verschieben · rechts oder Rad: zoomen · Strg+links: auf einen Rahmen zoomen · Doppelklick: zentrieren</translation>
    </message>
    <message>
        <source>&amp;Pick Faces</source>
        <translation>Flächen &amp;wählen</translation>
    </message>
    <message>
        <source>Click a face of the current surface (Shift adds, Ctrl removes)</source>
        <translation>Eine Fläche der aktuellen Oberfläche anklicken (Umschalt fügt hinzu, Strg entfernt)</translation>
    </message>
    <message>
        <source>&amp;Rectangle Select</source>
        <translation>&amp;Rechteckauswahl</translation>
    </message>
    <message>
        <source>Drag a rectangle over the faces that face you (Shift adds, Ctrl removes); right-drag rotates</source>
        <translation>Ein Rechteck über die Ihnen zugewandten Flächen ziehen (Umschalt fügt hinzu, Strg entfernt); Ziehen mit rechts dreht</translation>
    </message>
    <message>
        <source>&amp;Brush Select</source>
        <translation>&amp;Pinselauswahl</translation>
    </message>
    <message>
        <source>Paint faces (Ctrl removes); right-drag rotates</source>
        <translation>Flächen malen (Strg entfernt); Ziehen mit rechts dreht</translation>
    </message>
    <message>
        <source>&amp;Zoom to Region</source>
        <translation>Auf Bereich &amp;zoomen</translation>
    </message>
    <message>
        <source>Drag a rectangle to zoom onto it</source>
        <translation>Ein Rechteck ziehen, um darauf zu zoomen</translation>
    </message>
    <message>
        <source>&amp;Grow Selection</source>
        <translation>Auswahl &amp;vergrößern</translation>
    </message>
    <message>
        <source>Ctrl++</source>
        <translation>Ctrl++</translation>
    </message>
    <message>
        <source>&amp;Shrink Selection</source>
        <translation>Auswahl ver&amp;kleinern</translation>
    </message>
    <message>
        <source>Ctrl+-</source>
        <translation>Ctrl+-</translation>
    </message>
    <message>
        <source>&amp;Invert Selection</source>
        <translation>Auswahl &amp;umkehren</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>&amp;Clear Selection</source>
        <translation>Auswahl &amp;aufheben</translation>
    </message>
    <message>
        <source>Ctrl+Shift+A</source>
        <translation>Ctrl+Shift+A</translation>
    </message>
    <message>
        <source>&amp;Points</source>
        <translation>&amp;Punkte</translation>
    </message>
    <message>
        <source>1</source>
        <translation>1</translation>
    </message>
    <message>
        <source>&amp;Edges</source>
        <translation>&amp;Kanten</translation>
    </message>
    <message>
        <source>2</source>
        <translation>2</translation>
    </message>
    <message>
        <source>&amp;Faces</source>
        <translation>&amp;Flächen</translation>
    </message>
    <message>
        <source>3</source>
        <translation>3</translation>
    </message>
    <message>
        <source>Faces &amp;and Edges</source>
        <translation>Flächen &amp;und Kanten</translation>
    </message>
    <message>
        <source>4</source>
        <translation>4</translation>
    </message>
    <message>
        <source>F&amp;lat Shading</source>
        <translation>F&amp;lache Schattierung</translation>
    </message>
    <message>
        <source>S&amp;mooth Shading</source>
        <translation>&amp;Glatte Schattierung</translation>
    </message>
    <message>
        <source>&amp;Bounding Box</source>
        <translation>&amp;Begrenzungsquader</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>Colour by &amp;Quality</source>
        <translation>Nach &amp;Qualität färben</translation>
    </message>
    <message>
        <source>Q</source>
        <translation>Q</translation>
    </message>
    <message>
        <source>Colour triangles by their smallest angle and tets by their smallest dihedral angle</source>
        <translation>Dreiecke nach ihrem kleinsten Winkel und Tetraeder nach ihrem kleinsten Diederwinkel färben</translation>
    </message>
    <message>
        <source>&amp;Cross-Section</source>
        <translation>&amp;Schnitt</translation>
    </message>
    <message>
        <source>C</source>
        <translation>C</translation>
    </message>
    <message>
        <source>&amp;Fit to View</source>
        <translation>&amp;Einpassen</translation>
    </message>
    <message>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <source>View from +X</source>
        <translation>Ansicht von +X</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>View from −X</source>
        <translation>Ansicht von −X</translation>
    </message>
    <message>
        <source>Shift+X</source>
        <translation>Shift+X</translation>
    </message>
    <message>
        <source>View from +Y</source>
        <translation>Ansicht von +Y</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>View from −Y</source>
        <translation>Ansicht von −Y</translation>
    </message>
    <message>
        <source>Shift+Y</source>
        <translation>Shift+Y</translation>
    </message>
    <message>
        <source>View from +Z</source>
        <translation>Ansicht von +Z</translation>
    </message>
    <message>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <source>View from −Z</source>
        <translation>Ansicht von −Z</translation>
    </message>
    <message>
        <source>Shift+Z</source>
        <translation>Shift+Z</translation>
    </message>
    <message>
        <source>&amp;Isometric View</source>
        <translation>&amp;Isometrische Ansicht</translation>
    </message>
    <message>
        <source>I</source>
        <translation>I</translation>
    </message>
    <message>
        <source>&amp;Plugins…</source>
        <translation>&amp;Plugins…</translation>
    </message>
    <message>
        <source>&amp;About bimesh studio</source>
        <translation>&amp;Über bimesh studio</translation>
    </message>
    <message>
        <source>About bimesh studio</source>
        <translation>Über bimesh studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;bimesh studio %1&lt;/b&gt; (stage API %2)&lt;p&gt;Quality surface and tetrahedral meshes from biomedical data, after the BIMoS toolkit (Yu et al.).&lt;/p&gt;&lt;p&gt;Every step can be undone, and File › Export Pipeline writes what &lt;tt&gt;bimesh pipeline&lt;/tt&gt; replays.&lt;/p&gt;</source>
        <translation>&lt;b&gt;bimesh studio %1&lt;/b&gt; (Stufen-API %2)&lt;p&gt;Hochwertige Oberflächen- und Tetraedernetze aus biomedizinischen Daten, nach dem BIMoS-Toolkit (Yu et al.).&lt;/p&gt;&lt;p&gt;Jeder Schritt lässt sich rückgängig machen, und Datei › Pipeline exportieren schreibt, was &lt;tt&gt;bimesh pipeline&lt;/tt&gt; erneut ausführt.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Models</source>
        <translation>Modelle</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geöffnet&gt;</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Qualität</translation>
    </message>
    <message>
        <source>Cross-Section</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <source>Information and Log</source>
        <translation>Information und Protokoll</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Selection</source>
        <translation>&amp;Auswahl</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Bereiche</translation>
    </message>
    <message>
        <source>&amp;Stages</source>
        <translation>St&amp;ufen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>Selection</source>
        <translation>Auswahl</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Brush radius</source>
        <translation>Pinselradius</translation>
    </message>
    <message>
        <source>Stages</source>
        <translation>Stufen</translation>
    </message>
    <message>
        <source>(no stage plugins loaded)</source>
        <translation>(keine Stufen-Plugins geladen)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Choose a model to save</source>
        <translation>Wählen Sie ein Modell zum Speichern</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>No file format can hold a %1 yet.</source>
        <translation>Noch kann kein Dateiformat ein(e) %1 aufnehmen.</translation>
    </message>
    <message>
        <source>Save %1</source>
        <translation>%1 speichern</translation>
    </message>
    <message>
        <source>%1: this format cannot hold a %2</source>
        <translation>%1: dieses Format kann kein(e) %2 aufnehmen</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <source>Opening a session replaces the models and history. Continue?</source>
        <translation>Das Öffnen einer Sitzung ersetzt die Modelle und den Verlauf. Fortfahren?</translation>
    </message>
    <message>
        <source>Cannot open session</source>
        <translation>Sitzung kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Opened session %1</source>
        <translation>Sitzung %1 geöffnet</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>bimesh sessions (*.%1);;All files (*)</source>
        <translation>bimesh-Sitzungen (*.%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <source>bimesh sessions (*.%1)</source>
        <translation>bimesh-Sitzungen (*.%1)</translation>
    </message>
    <message>
        <source>Cannot save the session</source>
        <translation>Die Sitzung kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Saved session %1</source>
        <translation>Sitzung %1 gespeichert</translation>
    </message>
    <message>
        <source>Choose the model the pipeline should make</source>
        <translation>Wählen Sie das Modell, das die Pipeline erzeugen soll</translation>
    </message>
    <message>
        <source>Export pipeline for %1</source>
        <translation>Pipeline für %1 exportieren</translation>
    </message>
    <message>
        <source>Pipelines (*.json)</source>
        <translation>Pipelines (*.json)</translation>
    </message>
    <message>
        <source>Cannot export the pipeline</source>
        <translation>Die Pipeline kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Export pipeline: %1</source>
        <translation>Pipeline exportieren: %1</translation>
    </message>
    <message>
        <source>Export pipeline</source>
        <translation>Pipeline exportieren</translation>
    </message>
    <message>
        <source>Wrote %1; replay it with: bimesh pipeline %2</source>
        <translation>%1 geschrieben; erneut ausführen mit: bimesh pipeline %2</translation>
    </message>
    <message>
        <source>Choose a surface or tet mesh to transform</source>
        <translation>Wählen Sie eine Oberfläche oder ein Tetraedernetz zum Transformieren</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>unbenannt</translation>
    </message>
    <message>
        <source>%1[*] — bimesh studio</source>
        <translation>%1[*] — bimesh studio</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>Save the session before quitting?</source>
        <translation>Die Sitzung vor dem Beenden speichern?</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::ModelTreeModel</name>
    <message numerus="yes">
        <source>%n triangles</source>
        <translation>
            <numerusform>%n Dreieck</numerusform>
            <numerusform>%n Dreiecke</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n tets</source>
        <translation>
            <numerusform>%n Tetraeder</numerusform>
            <numerusform>%n Tetraeder</numerusform>
        </translation>
    </message>
    <message>
        <source>%1×%2×%3 voxels</source>
        <translation>%1×%2×%3 Voxel</translation>
    </message>
    <message numerus="yes">
        <source>%n atoms</source>
        <translation>
            <numerusform>%n Atom</numerusform>
            <numerusform>%n Atome</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n faces</source>
        <translation>
            <numerusform>%n Fläche</numerusform>
            <numerusform>%n Flächen</numerusform>
        </translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::ModelsDock</name>
    <message>
        <source>Colour of the selected models…</source>
        <translation>Farbe der ausgewählten Modelle…</translation>
    </message>
    <message>
        <source>Delete the selected models (Del)</source>
        <translation>Die ausgewählten Modelle löschen (Entf)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
    <message>
        <source>Colour…</source>
        <translation>Farbe…</translation>
    </message>
    <message>
        <source>Hide</source>
        <translation>Ausblenden</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Zeigen</translation>
    </message>
    <message>
        <source>Model colour</source>
        <translation>Modellfarbe</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::PluginListModel</name>
    <message>
        <source>loaded</source>
        <translation>geladen</translation>
    </message>
    <message>
        <source>loaded, with problems</source>
        <translation>geladen, mit Problemen</translation>
    </message>
    <message>
        <source>not loaded</source>
        <translation>nicht geladen</translation>
    </message>
    <message>
        <source>Built for stage API %1; this bimesh provides API %2</source>
        <translation>Für Stufen-API %1 gebaut; dieses bimesh bietet API %2</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>API</source>
        <translation>API</translation>
    </message>
    <message>
        <source>Stages</source>
        <translation>Stufen</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Problem</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::PluginsDialog</name>
    <message>
        <source>Plugins</source>
        <translation>Plugins</translation>
    </message>
    <message numerus="yes">
        <source>%n plugin(s) loaded. This bimesh provides stage API %1.</source>
        <translation>
            <numerusform>%n Plugin geladen. Dieses bimesh bietet Stufen-API %1.</numerusform>
            <numerusform>%n Plugins geladen. Dieses bimesh bietet Stufen-API %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 of %2 plugin files could not be loaded; the reasons are listed below. This bimesh provides stage API %3.</source>
        <translation>%1 von %2 Plugin-Dateien konnten nicht geladen werden; die Gründe stehen unten. Dieses bimesh bietet Stufen-API %3.</translation>
    </message>
    <message>
        <source>Searched, in this order (set BIMESH_PLUGIN_PATH to add folders):&lt;br&gt;%1</source>
        <translation>Durchsucht, in dieser Reihenfolge (BIMESH_PLUGIN_PATH fügt Ordner hinzu):&lt;br&gt;%1</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::QualityDock</name>
    <message>
        <source>Bins:</source>
        <translation>Klassen:</translation>
    </message>
    <message>
        <source>Clear highlight</source>
        <translation>Hervorhebung aufheben</translation>
    </message>
    <message>
        <source>&lt;i&gt;Choose a surface or tet mesh in the models list to see its quality.&lt;/i&gt;</source>
        <translation>&lt;i&gt;Wählen Sie in der Modellliste eine Oberfläche oder ein Tetraedernetz, um seine Qualität zu sehen.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Measuring %1…</source>
        <translation>%1 wird vermessen…</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2 angles, min &lt;b style=&apos;color:#d32f2f&apos;&gt;%3°&lt;/b&gt;, max &lt;b style=&apos;color:#f57c00&apos;&gt;%4°&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;: %2 Winkel, min. &lt;b style=&apos;color:#d32f2f&apos;&gt;%3°&lt;/b&gt;, max. &lt;b style=&apos;color:#f57c00&apos;&gt;%4°&lt;/b&gt;</translation>
    </message>
    <message>
        <source>dihedral</source>
        <translation>Dieder</translation>
    </message>
    <message>
        <source>triangle</source>
        <translation>Dreieck</translation>
    </message>
    <message>
        <source>Dihedral angles</source>
        <translation>Diederwinkel</translation>
    </message>
    <message>
        <source>Triangle angles</source>
        <translation>Dreieckswinkel</translation>
    </message>
    <message>
        <source>%1° to %2°: %3 angles — click to highlight their elements</source>
        <translation>%1° bis %2°: %3 Winkel — klicken, um ihre Elemente hervorzuheben</translation>
    </message>
    <message>
        <source>Highlighted %1 %2 with an angle between %3° and %4° (drawn on top, in magenta).</source>
        <translation>%1 %2 mit einem Winkel zwischen %3° und %4° hervorgehoben (obenauf, in Magenta).</translation>
    </message>
    <message>
        <source>tets</source>
        <translation>Tetraeder</translation>
    </message>
    <message>
        <source>triangles</source>
        <translation>Dreiecke</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::SelectionController</name>
    <message>
        <source>Face selection</source>
        <translation>Flächenauswahl</translation>
    </message>
    <message>
        <source>Selection</source>
        <translation>Auswahl</translation>
    </message>
    <message numerus="yes">
        <source>Deselect %n faces</source>
        <translation>
            <numerusform>%n Fläche abwählen</numerusform>
            <numerusform>%n Flächen abwählen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Select %n faces</source>
        <translation>
            <numerusform>%n Fläche auswählen</numerusform>
            <numerusform>%n Flächen auswählen</numerusform>
        </translation>
    </message>
    <message>
        <source>Grow selection</source>
        <translation>Auswahl vergrößern</translation>
    </message>
    <message>
        <source>Shrink selection</source>
        <translation>Auswahl verkleinern</translation>
    </message>
    <message>
        <source>Invert selection</source>
        <translation>Auswahl umkehren</translation>
    </message>
    <message>
        <source>Clear selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::SessionJob</name>
    <message>
        <source>Open session %1</source>
        <translation>Sitzung %1 öffnen</translation>
    </message>
    <message>
        <source>Opening the session was cancelled; nothing was changed</source>
        <translation>Das Öffnen der Sitzung wurde abgebrochen; nichts wurde geändert</translation>
    </message>
    <message>
        <source>Face selection</source>
        <translation>Flächenauswahl</translation>
    </message>
    <message>
        <source>%1 was left out: its data could not be made</source>
        <translation>%1 wurde ausgelassen: seine Daten konnten nicht erzeugt werden</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::StagePanel</name>
    <message>
        <source>The stage to run; every stage the loaded plugins provide</source>
        <translation>Die auszuführende Stufe; jede Stufe der geladenen Plugins</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <source>Set every parameter to its declared default</source>
        <translation>Jeden Parameter auf seinen angegebenen Standardwert setzen</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>No stage plugins are loaded; see Help › Plugins.</source>
        <translation>Keine Stufen-Plugins geladen; siehe Hilfe › Plugins.</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>Eingaben</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>This stage has no parameters.</source>
        <translation>Diese Stufe hat keine Parameter.</translation>
    </message>
    <message numerus="yes">
        <source>Advanced (%n)</source>
        <translation>
            <numerusform>Erweitert (%n)</numerusform>
            <numerusform>Erweitert (%n)</numerusform>
        </translation>
    </message>
    <message>
        <source>Output</source>
        <translation>Ausgabe</translation>
    </message>
    <message>
        <source>New model under the input</source>
        <translation>Neues Modell unter der Eingabe</translation>
    </message>
    <message>
        <source>Replace the input&apos;s data</source>
        <translation>Die Daten der Eingabe ersetzen</translation>
    </message>
    <message>
        <source>Either way the step can be undone</source>
        <translation>So oder so lässt sich der Schritt rückgängig machen</translation>
    </message>
    <message>
        <source>Result:</source>
        <translation>Ergebnis:</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keines)</translation>
    </message>
    <message>
        <source>%1 (on %2)</source>
        <translation>%1 (auf %2)</translation>
    </message>
    <message>
        <source>(no %1 loaded)</source>
        <translation>(kein(e) %1 geladen)</translation>
    </message>
    <message>
        <source>Running %1…</source>
        <translation>%1 läuft…</translation>
    </message>
    <message>
        <source>%1: done in %2 s</source>
        <translation>%1: fertig in %2 s</translation>
    </message>
    <message>
        <source>%1: cancelled</source>
        <translation>%1: abgebrochen</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::StageRunner</name>
    <message>
        <source>There is no stage &apos;%1&apos; (is its plugin loaded?)</source>
        <translation>Es gibt keine Stufe „%1“ (ist ihr Plugin geladen?)</translation>
    </message>
    <message>
        <source>%1 has no input &apos;%2&apos;</source>
        <translation>%1 hat keine Eingabe „%2“</translation>
    </message>
    <message>
        <source>The input model of &apos;%1&apos; no longer exists</source>
        <translation>Das Eingabemodell von „%1“ existiert nicht mehr</translation>
    </message>
    <message>
        <source>%1 needs a %2 as &apos;%3&apos;, but %4 is a %5</source>
        <translation>%1 braucht als „%3“ ein(e) %2, aber %4 ist ein(e) %5</translation>
    </message>
    <message>
        <source>%1 needs an input for &apos;%2&apos; (%3)</source>
        <translation>%1 braucht eine Eingabe für „%2“ (%3)</translation>
    </message>
    <message>
        <source>%1: started%2</source>
        <translation>%1: gestartet%2</translation>
    </message>
    <message>
        <source>%1: cancelled; nothing was changed</source>
        <translation>%1: abgebrochen; nichts wurde geändert</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 ist fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>%1: done in %2 s</source>
        <translation>%1: fertig in %2 s</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation>%1 ausführen</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::Studio</name>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>%1 öffnen</translation>
    </message>
    <message>
        <source>Opened %1 (%2): %3</source>
        <translation>%1 geöffnet (%2): %3</translation>
    </message>
    <message>
        <source>Save %1</source>
        <translation>%1 speichern</translation>
    </message>
    <message>
        <source>Cannot save %1 to %2: %3</source>
        <translation>%1 kann nicht in %2 gespeichert werden: %3</translation>
    </message>
    <message>
        <source>Saved %1 to %2</source>
        <translation>%1 in %2 gespeichert</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::TransformDialog</name>
    <message>
        <source>Transform model</source>
        <translation>Modell transformieren</translation>
    </message>
    <message>
        <source>Translate:</source>
        <translation>Verschieben:</translation>
    </message>
    <message>
        <source>Rotate:</source>
        <translation>Drehen:</translation>
    </message>
    <message>
        <source>Scale:</source>
        <translation>Skalieren:</translation>
    </message>
    <message>
        <source>Same scale on every axis</source>
        <translation>Gleicher Maßstab auf allen Achsen</translation>
    </message>
    <message>
        <source>Rotation and scaling are about the centre of the model&apos;s bounding box. The model&apos;s data changes; Edit › Undo brings it back.</source>
        <translation>Drehen und Skalieren erfolgen um die Mitte des Begrenzungsquaders des Modells. Die Daten des Modells ändern sich; Bearbeiten › Rückgängig stellt sie wieder her.</translation>
    </message>
    <message>
        <source>translate %1, %2, %3</source>
        <translation>verschieben %1, %2, %3</translation>
    </message>
    <message>
        <source>rotate %1°, %2°, %3°</source>
        <translation>drehen %1°, %2°, %3°</translation>
    </message>
    <message>
        <source>scale %1, %2, %3</source>
        <translation>skalieren %1, %2, %3</translation>
    </message>
    <message>
        <source>Transform</source>
        <translation>Transformieren</translation>
    </message>
    <message>
        <source>Transform (%1)</source>
        <translation>Transformieren (%1)</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::Viewport</name>
    <message>
        <source>Choose a surface in the models list to select its faces</source>
        <translation>Wählen Sie in der Modellliste eine Oberfläche, um ihre Flächen auszuwählen</translation>
    </message>
    <message>
        <source>Rotating about the picked point</source>
        <translation>Drehung um den gewählten Punkt</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Meshes or sessions to open</source>
        <translation>Zu öffnende Netze oder Sitzungen</translation>
    </message>
</context>
<context>
    <name>mesh.convert</name>
    <message>
        <source>Convert mesh</source>
        <translation>Netz umwandeln</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Hands the mesh on unchanged, to be saved in the format of the output file, or extracts the surface of a tetrahedral mesh (all its marked faces, or those of one marker).</source>
        <translation>Gibt das Netz unverändert weiter, um es im Format der Ausgabedatei zu speichern, oder entnimmt die Oberfläche eines Tetraedernetzes (alle markierten Flächen oder die einer Markierung).</translation>
    </message>
    <message>
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>The mesh to convert</source>
        <translation>Das umzuwandelnde Netz</translation>
    </message>
    <message>
        <source>The converted mesh</source>
        <translation>Das umgewandelte Netz</translation>
    </message>
    <message>
        <source>Extract</source>
        <translation>Entnehmen</translation>
    </message>
    <message>
        <source>Nothing: keep the mesh</source>
        <translation>Nichts: das Netz behalten</translation>
    </message>
    <message>
        <source>The surface of a tet mesh</source>
        <translation>Die Oberfläche eines Tetraedernetzes</translation>
    </message>
    <message>
        <source>What to take from the input</source>
        <translation>Was aus der Eingabe entnommen wird</translation>
    </message>
    <message>
        <source>Face marker</source>
        <translation>Flächenmarkierung</translation>
    </message>
    <message>
        <source>With extract=surface: only faces with this marker (1 = structure surface, 2 = outer boundary); 0 takes all marked faces</source>
        <translation>Mit extract=surface: nur Flächen mit dieser Markierung (1 = Strukturoberfläche, 2 = äußerer Rand); 0 nimmt alle markierten Flächen</translation>
    </message>
</context>
<context>
    <name>mesh.quality</name>
    <message>
        <source>Mesh quality</source>
        <translation>Netzqualität</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Qualität</translation>
    </message>
    <message>
        <source>Measures a surface or tetrahedral mesh: triangle angles and dihedral angles (minimum, maximum, percentiles, histograms), radius ratios, inverted and degenerate elements, area, enclosed volume, closedness, manifoldness, components, Euler characteristic and genus. For a tet mesh the surface numbers describe its boundary.</source>
        <translation>Vermisst eine Oberfläche oder ein Tetraedernetz: Dreiecks- und Diederwinkel (Minimum, Maximum, Perzentile, Histogramme), Radienverhältnisse, invertierte und entartete Elemente, Fläche, eingeschlossenes Volumen, Geschlossenheit, Mannigfaltigkeit, Komponenten, Euler-Charakteristik und Geschlecht. Bei einem Tetraedernetz beschreiben die Oberflächenwerte seinen Rand.</translation>
    </message>
    <message>
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>The mesh to measure</source>
        <translation>Das zu vermessende Netz</translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation>Histogramme</translation>
    </message>
    <message>
        <source>Also report angle histograms (10° and 1° bins) in the metrics</source>
        <translation>Auch Winkelhistogramme (Klassen von 10° und 1°) in den Messwerten ausgeben</translation>
    </message>
</context>
</TS>
