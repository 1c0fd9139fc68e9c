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
    <name>bimesh.edit</name>
    <message>
        <source>Delete faces</source>
        <translation>Flächen löschen</translation>
    </message>
    <message>
        <source>Surface</source>
        <translation>Oberfläche</translation>
    </message>
    <message>
        <source>Deletes a face selection, or faces chosen by rules: facing towards (or away from) a direction, outside a box, or in parts smaller than a number of faces or a share of the area (applied last, so debris left by the other rules goes too). Vertices left without faces are removed and a vertex where the remaining faces meet only at a point is split, so a manifold stays one.</source>
        <translation>Löscht eine Flächenauswahl oder nach Regeln gewählte Flächen: einer Richtung zugewandt (oder abgewandt), außerhalb eines Quaders oder in Teilen mit weniger Flächen als eine Anzahl oder kleiner als ein Anteil der Fläche (zuletzt angewandt, sodass auch Reste der anderen Regeln verschwinden). Knoten ohne Flächen werden entfernt, und ein Knoten, an dem sich die verbleibenden Flächen nur in einem Punkt berühren, wird aufgetrennt, sodass eine Mannigfaltigkeit eine bleibt.</translation>
    </message>
    <message>
        <source>The surface to delete faces from</source>
        <translation>Die Oberfläche, aus der Flächen gelöscht werden</translation>
    </message>
    <message>
        <source>Faces to delete</source>
        <translation>Zu löschende Flächen</translation>
    </message>
    <message>
        <source>Delete by facing</source>
        <translation>Nach Ausrichtung löschen</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <source>Facing the direction</source>
        <translation>Der Richtung zugewandt</translation>
    </message>
    <message>
        <source>Faces whose normal is within the angle of it</source>
        <translation>Flächen, deren Normale innerhalb des Winkels zu ihr liegt</translation>
    </message>
    <message>
        <source>Not facing the direction</source>
        <translation>Der Richtung nicht zugewandt</translation>
    </message>
    <message>
        <source>Faces whose normal deviates by more</source>
        <translation>Flächen, deren Normale stärker abweicht</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Richtung</translation>
    </message>
    <message>
        <source>x,y,z of the direction faces are compared with</source>
        <translation>x,y,z der Richtung, mit der die Flächen verglichen werden</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>Box minimum</source>
        <translation>Quader-Minimum</translation>
    </message>
    <message>
        <source>x,y,z of the lowest corner of the box to keep; faces whose centre is outside are deleted</source>
        <translation>x,y,z der unteren Ecke des zu behaltenden Quaders; Flächen, deren Mittelpunkt außerhalb liegt, werden gelöscht</translation>
    </message>
    <message>
        <source>Box maximum</source>
        <translation>Quader-Maximum</translation>
    </message>
    <message>
        <source>x,y,z of the highest corner of the box to keep</source>
        <translation>x,y,z der oberen Ecke des zu behaltenden Quaders</translation>
    </message>
    <message>
        <source>Smallest part</source>
        <translation>Kleinster Teil</translation>
    </message>
    <message>
        <source>faces</source>
        <translation>Flächen</translation>
    </message>
    <message>
        <source>Parts (connected through vertices) with fewer faces are deleted; 0: off</source>
        <translation>Teile (über Knoten verbunden) mit weniger Flächen werden gelöscht; 0: aus</translation>
    </message>
    <message>
        <source>Smallest part area</source>
        <translation>Kleinste Teilfläche</translation>
    </message>
    <message>
        <source>Parts with less than this share of the total area are deleted; 0: off</source>
        <translation>Teile mit weniger als diesem Anteil an der Gesamtfläche werden gelöscht; 0: aus</translation>
    </message>
    <message>
        <source>Fill holes</source>
        <translation>Löcher füllen</translation>
    </message>
    <message>
        <source>Closes border loops up to a size: a minimum-weight triangulation of each loop (smallest largest dihedral angle, then area, after Liepa), refined to the edge length around the hole, faired so that the patch continues the surface&apos;s curvature (minimum variation; a flat membrane where the surface meets the hole at a crease), remeshed and angle-repaired. A patch never repeats an edge of the surface, and one that would cross the surface is tried flatter and otherwise left out. Each hole is reported with what was done.</source>
        <translation>Schließt Randschleifen bis zu einer Größe: eine Triangulierung minimalen Gewichts jeder Schleife (kleinster größter Diederwinkel, dann Fläche, nach Liepa), verfeinert auf die Kantenlänge um das Loch, geglättet (Fairing), sodass der Patch die Krümmung der Oberfläche fortsetzt (minimale Variation; eine flache Membran, wo die Oberfläche mit einem Knick auf das Loch trifft), neu vernetzt und mit reparierten Winkeln. Ein Patch wiederholt nie eine Kante der Oberfläche, und einer, der die Oberfläche schneiden würde, wird flacher versucht und sonst ausgelassen. Jedes Loch wird mit dem Ergebnis gemeldet.</translation>
    </message>
    <message>
        <source>The surface with holes</source>
        <translation>Die Oberfläche mit Löchern</translation>
    </message>
    <message>
        <source>Largest hole</source>
        <translation>Größtes Loch</translation>
    </message>
    <message>
        <source>edges</source>
        <translation>Kanten</translation>
    </message>
    <message>
        <source>Loops with more border edges stay open (the triangulation takes the cube of this in time)</source>
        <translation>Schleifen mit mehr Randkanten bleiben offen (die Triangulierung braucht die dritte Potenz davon an Zeit)</translation>
    </message>
    <message>
        <source>Widest hole</source>
        <translation>Weitestes Loch</translation>
    </message>
    <message>
        <source>Loops whose bounding box diagonal is longer stay open; 0: any (write 10% for a tenth of the surface&apos;s diagonal)</source>
        <translation>Schleifen mit längerer Diagonale des Begrenzungsquaders bleiben offen; 0: alle (10% für ein Zehntel der Diagonale der Oberfläche schreiben)</translation>
    </message>
    <message>
        <source>Fairing</source>
        <translation>Fairing</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <source>Minimum variation, or membrane where the surface meets the hole at a crease</source>
        <translation>Minimale Variation, oder Membran, wo die Oberfläche mit einem Knick auf das Loch trifft</translation>
    </message>
    <message>
        <source>Minimum variation</source>
        <translation>Minimale Variation</translation>
    </message>
    <message>
        <source>Continues the surface&apos;s curvature (tri-Laplacian)</source>
        <translation>Setzt die Krümmung der Oberfläche fort (Tri-Laplace)</translation>
    </message>
    <message>
        <source>Thin plate</source>
        <translation>Dünne Platte</translation>
    </message>
    <message>
        <source>Continues the surface&apos;s tangents (bi-Laplacian)</source>
        <translation>Setzt die Tangenten der Oberfläche fort (Bi-Laplace)</translation>
    </message>
    <message>
        <source>Membrane</source>
        <translation>Membran</translation>
    </message>
    <message>
        <source>The least-area patch on the border (Laplacian)</source>
        <translation>Der Patch kleinster Fläche auf dem Rand (Laplace)</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Keines</translation>
    </message>
    <message>
        <source>The refined triangulation, flat</source>
        <translation>Die verfeinerte Triangulierung, flach</translation>
    </message>
    <message>
        <source>Refine</source>
        <translation>Verfeinern</translation>
    </message>
    <message>
        <source>Refine the patch to the edge length around the hole; off: the triangulation of the loop only</source>
        <translation>Den Patch auf die Kantenlänge um das Loch verfeinern; aus: nur die Triangulierung der Schleife</translation>
    </message>
    <message>
        <source>Smallest angle wanted</source>
        <translation>Gewünschter kleinster Winkel</translation>
    </message>
    <message>
        <source>Largest angle wanted</source>
        <translation>Gewünschter größter Winkel</translation>
    </message>
    <message>
        <source>Crease angle</source>
        <translation>Knickwinkel</translation>
    </message>
    <message>
        <source>Automatic fairing: where the surface&apos;s faces along the hole stand steeper than this against the patch, the patch stays flat</source>
        <translation>Automatisches Fairing: wo die Flächen der Oberfläche entlang des Lochs steiler als dieser Winkel zum Patch stehen, bleibt der Patch flach</translation>
    </message>
    <message>
        <source>Avoid intersections</source>
        <translation>Durchdringungen vermeiden</translation>
    </message>
    <message>
        <source>Leave a hole open rather than fill it with a patch that crosses the surface</source>
        <translation>Ein Loch lieber offen lassen, als es mit einem Patch zu füllen, der die Oberfläche schneidet</translation>
    </message>
    <message>
        <source>Measure surface</source>
        <translation>Oberfläche vermessen</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Qualität</translation>
    </message>
    <message>
        <source>The surface at a glance: area, enclosed volume, parts, genus, border loops, bounding box and the angle histograms, with the largest parts listed. For a tetrahedral mesh, its boundary surface. mesh.quality gives the element quality of tet meshes.</source>
        <translation>Die Oberfläche auf einen Blick: Fläche, eingeschlossenes Volumen, Teile, Geschlecht, Randschleifen, Begrenzungsquader und die Winkelhistogramme, mit einer Liste der größten Teile. Bei einem Tetraedernetz seine Randoberfläche. mesh.quality liefert die Elementqualität von Tetraedernetzen.</translation>
    </message>
    <message>
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>The surface (or tet mesh) to measure</source>
        <translation>Die zu vermessende Oberfläche (oder das Tetraedernetz)</translation>
    </message>
    <message>
        <source>Parts listed</source>
        <translation>Aufgeführte Teile</translation>
    </message>
    <message>
        <source>How many of the largest parts to describe one by one</source>
        <translation>Wie viele der größten Teile einzeln beschrieben werden</translation>
    </message>
    <message>
        <source>Orient normals</source>
        <translation>Normalen ausrichten</translation>
    </message>
    <message>
        <source>Orients every part of the surface consistently (faces that run against their neighbours are turned) and turns each part so that its normals point out of it: by its signed volume when it is closed, by its generalized winding number just in front of and behind its faces when it has holes. Copies the reader made at non-manifold spots stay separate vertices.</source>
        <translation>Richtet jeden Teil der Oberfläche einheitlich aus (Flächen, die gegen ihre Nachbarn laufen, werden umgedreht) und dreht jeden Teil so, dass seine Normalen nach außen zeigen: nach seinem vorzeichenbehafteten Volumen, wenn er geschlossen ist, nach seiner verallgemeinerten Umlaufzahl knapp vor und hinter seinen Flächen, wenn er Löcher hat. Kopien, die der Leser an nicht-mannigfaltigen Stellen angelegt hat, bleiben getrennte Knoten.</translation>
    </message>
    <message>
        <source>The surface to orient</source>
        <translation>Die auszurichtende Oberfläche</translation>
    </message>
    <message>
        <source>Inside test</source>
        <translation>Innen-Test</translation>
    </message>
    <message>
        <source>Signed volume for closed parts, winding number for open ones</source>
        <translation>Vorzeichenbehaftetes Volumen für geschlossene Teile, Umlaufzahl für offene</translation>
    </message>
    <message>
        <source>Signed volume</source>
        <translation>Vorzeichenbehaftetes Volumen</translation>
    </message>
    <message>
        <source>Exact for closed parts</source>
        <translation>Exakt für geschlossene Teile</translation>
    </message>
    <message>
        <source>Winding number</source>
        <translation>Umlaufzahl</translation>
    </message>
    <message>
        <source>Robust to holes</source>
        <translation>Robust gegen Löcher</translation>
    </message>
    <message>
        <source>Normals</source>
        <translation>Normalen</translation>
    </message>
    <message>
        <source>Outward</source>
        <translation>Nach außen</translation>
    </message>
    <message>
        <source>Inward</source>
        <translation>Nach innen</translation>
    </message>
    <message>
        <source>Repair surface</source>
        <translation>Oberfläche reparieren</translation>
    </message>
    <message>
        <source>The surface to repair</source>
        <translation>Die zu reparierende Oberfläche</translation>
    </message>
    <message>
        <source>Merge distance</source>
        <translation>Verschmelzungsabstand</translation>
    </message>
    <message>
        <source>Vertices closer than this become one (0: only equal coordinates); the default is a millionth of the diagonal, 1e-4%</source>
        <translation>Knoten, die näher beieinander liegen, werden zu einem (0: nur gleiche Koordinaten); Standard ist ein Millionstel der Diagonale, 1e-4%</translation>
    </message>
    <message>
        <source>Non-manifold edges</source>
        <translation>Nicht-mannigfaltige Kanten</translation>
    </message>
    <message>
        <source>Split into sheets</source>
        <translation>In Schichten auftrennen</translation>
    </message>
    <message>
        <source>Faces around the edge are paired; the sheets are kept apart</source>
        <translation>Die Flächen um die Kante werden gepaart; die Schichten bleiben getrennt</translation>
    </message>
    <message>
        <source>Remove faces</source>
        <translation>Flächen entfernen</translation>
    </message>
    <message>
        <source>The smallest faces go until two are left</source>
        <translation>Die kleinsten Flächen werden entfernt, bis zwei übrig sind</translation>
    </message>
    <message>
        <source>Self-intersections</source>
        <translation>Selbstdurchdringungen</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Melden</translation>
    </message>
    <message>
        <source>Count them; surface.remesh rebuilds such surfaces robustly</source>
        <translation>Sie zählen; surface.remesh baut solche Oberflächen robust neu auf</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Delete the faces involved; surface.fill_holes closes the holes</source>
        <translation>Die beteiligten Flächen löschen; surface.fill_holes schließt die Löcher</translation>
    </message>
    <message>
        <source>Ignore</source>
        <translation>Ignorieren</translation>
    </message>
    <message>
        <source>Do not look for them (faster)</source>
        <translation>Nicht nach ihnen suchen (schneller)</translation>
    </message>
    <message>
        <source>Orient outward</source>
        <translation>Nach außen ausrichten</translation>
    </message>
    <message>
        <source>Turn every part to face outward (otherwise only consistently)</source>
        <translation>Jeden Teil nach außen drehen (sonst nur einheitlich ausrichten)</translation>
    </message>
    <message>
        <source>Refine surface</source>
        <translation>Oberfläche verfeinern</translation>
    </message>
    <message>
        <source>The surface to refine</source>
        <translation>Die zu verfeinernde Oberfläche</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <source>Isotropic remeshing</source>
        <translation>Isotrope Neuvernetzung</translation>
    </message>
    <message>
        <source>To the target edge length, on the input&apos;s surface</source>
        <translation>Auf die Ziel-Kantenlänge, auf der Oberfläche der Eingabe</translation>
    </message>
    <message>
        <source>Loop subdivision</source>
        <translation>Loop-Unterteilung</translation>
    </message>
    <message>
        <source>Each level splits every triangle in four and smooths</source>
        <translation>Jede Stufe teilt jedes Dreieck in vier und glättet</translation>
    </message>
    <message>
        <source>Target edge length</source>
        <translation>Ziel-Kantenlänge</translation>
    </message>
    <message>
        <source>Isotropic: the edge length wanted (1% of the diagonal by default)</source>
        <translation>Isotrop: die gewünschte Kantenlänge (standardmäßig 1% der Diagonale)</translation>
    </message>
    <message>
        <source>Subdivision levels</source>
        <translation>Unterteilungsstufen</translation>
    </message>
    <message>
        <source>Loop: how many times to subdivide</source>
        <translation>Loop: wie oft unterteilt wird</translation>
    </message>
    <message>
        <source>Feature angle</source>
        <translation>Merkmalswinkel</translation>
    </message>
    <message>
        <source>Edges where the surface turns more than this are kept as creases; 180: none</source>
        <translation>Kanten, an denen die Oberfläche stärker abknickt, bleiben als Knickkanten erhalten; 180: keine</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <source>Coarsen surface</source>
        <translation>Oberfläche vergröbern</translation>
    </message>
    <message>
        <source>The surface to coarsen</source>
        <translation>Die zu vergröbernde Oberfläche</translation>
    </message>
    <message>
        <source>Decimation</source>
        <translation>Dezimierung</translation>
    </message>
    <message>
        <source>Edge collapses in quadric error order, within the bounds</source>
        <translation>Kantenkollapse in der Reihenfolge des Quadrikfehlers, innerhalb der Schranken</translation>
    </message>
    <message>
        <source>To a longer edge, on the input&apos;s surface</source>
        <translation>Auf eine längere Kante, auf der Oberfläche der Eingabe</translation>
    </message>
    <message>
        <source>Target faces</source>
        <translation>Ziel-Flächenanzahl</translation>
    </message>
    <message>
        <source>Isotropic without a face count: the edge length wanted</source>
        <translation>Isotrop ohne Flächenanzahl: die gewünschte Kantenlänge</translation>
    </message>
    <message>
        <source>Largest error</source>
        <translation>Größter Fehler</translation>
    </message>
    <message>
        <source>Smallest angle</source>
        <translation>Kleinster Winkel</translation>
    </message>
    <message>
        <source>No collapse makes an angle smaller than this (or than what is there), and angles still below are repaired afterwards; 0: off</source>
        <translation>Kein Kollaps macht einen Winkel kleiner als diesen (oder als den vorhandenen), und Winkel, die noch darunter liegen, werden danach repariert; 0: aus</translation>
    </message>
    <message>
        <source>Largest normal deviation</source>
        <translation>Größte Normalenabweichung</translation>
    </message>
    <message>
        <source>Largest aspect ratio</source>
        <translation>Größtes Seitenverhältnis</translation>
    </message>
    <message>
        <source>Longest edge over its height that no collapse may exceed (unless it improves a face)</source>
        <translation>Längste Kante durch ihre Höhe, die kein Kollaps überschreiten darf (außer er verbessert eine Fläche)</translation>
    </message>
    <message>
        <source>Measure the error</source>
        <translation>Den Fehler messen</translation>
    </message>
    <message>
        <source>Report the Hausdorff distance between the result and the input</source>
        <translation>Den Hausdorff-Abstand zwischen Ergebnis und Eingabe melden</translation>
    </message>
    <message>
        <source>Face selection</source>
        <translation>Flächenauswahl</translation>
    </message>
    <message>
        <source>Face ids</source>
        <translation>Flächen-Ids</translation>
    </message>
    <message>
        <source>Faces to work on by id, e.g. &quot;3 4 17 20-40&quot; or a JSON array; added to the selection input</source>
        <translation>Zu bearbeitende Flächen nach Id, z. B. &quot;3 4 17 20-40&quot; oder ein JSON-Array; zur Auswahl-Eingabe hinzugefügt</translation>
    </message>
    <message>
        <source>Face list file</source>
        <translation>Flächenlisten-Datei</translation>
    </message>
    <message>
        <source>A text file of face ids (numbers and ranges, &apos;#&apos; comments) or a JSON array or {&quot;faces&quot;: [...]}; added to the selection input</source>
        <translation>Eine Textdatei mit Flächen-Ids (Zahlen und Bereiche, &apos;#&apos;-Kommentare) oder ein JSON-Array oder {&quot;faces&quot;: [...]}; zur Auswahl-Eingabe hinzugefügt</translation>
    </message>
    <message>
        <source>Smooth surface</source>
        <translation>Oberfläche glätten</translation>
    </message>
    <message>
        <source>Feature-preserving smoothing: bilateral normal filtering (normals are averaged with neighbours that face alike, so sharp edges stay) with vertices moved to fit the filtered normals, or the angle-safe normal-based smoothing of the BIMoS paper. No move turns a triangle over; border vertices stay. Optionally restores the enclosed volume. With a face selection only its inner vertices move.</source>
        <translation>Merkmalerhaltende Glättung: bilaterale Normalenfilterung (Normalen werden mit ähnlich ausgerichteten Nachbarn gemittelt, sodass scharfe Kanten bleiben), wobei die Knoten den gefilterten Normalen angepasst werden, oder die winkelsichere normalenbasierte Glättung aus dem BIMoS-Artikel. Keine Verschiebung klappt ein Dreieck um; Randknoten bleiben. Stellt auf Wunsch das eingeschlossene Volumen wieder her. Mit einer Flächenauswahl bewegen sich nur deren innere Knoten.</translation>
    </message>
    <message>
        <source>The surface to smooth</source>
        <translation>Die zu glättende Oberfläche</translation>
    </message>
    <message>
        <source>The region to smooth; none: the whole surface</source>
        <translation>Der zu glättende Bereich; keiner: die ganze Oberfläche</translation>
    </message>
    <message>
        <source>Bilateral normal filtering</source>
        <translation>Bilaterale Normalenfilterung</translation>
    </message>
    <message>
        <source>Keeps sharp features</source>
        <translation>Erhält scharfe Merkmale</translation>
    </message>
    <message>
        <source>Normal-based (BIMoS)</source>
        <translation>Normalenbasiert (BIMoS)</translation>
    </message>
    <message>
        <source>Never lowers the smallest angle of a fan</source>
        <translation>Verkleinert nie den kleinsten Winkel eines Fächers</translation>
    </message>
    <message>
        <source>Normal range</source>
        <translation>Normalenbereich</translation>
    </message>
    <message>
        <source>Bilateral: how different two normals may be and still be averaged (|n1 - n2|); smaller keeps more features</source>
        <translation>Bilateral: wie verschieden zwei Normalen sein dürfen, um noch gemittelt zu werden (|n1 - n2|); kleiner erhält mehr Merkmale</translation>
    </message>
    <message>
        <source>Normal-based: normals of neighbouring faces further apart are not averaged</source>
        <translation>Normalenbasiert: Normalen benachbarter Flächen, die weiter auseinander liegen, werden nicht gemittelt</translation>
    </message>
    <message>
        <source>Keep angles</source>
        <translation>Winkel erhalten</translation>
    </message>
    <message>
        <source>Normal-based: refuse moves that lower the smallest angle of a fan</source>
        <translation>Normalenbasiert: Verschiebungen ablehnen, die den kleinsten Winkel eines Fächers verkleinern</translation>
    </message>
    <message>
        <source>Preserve volume</source>
        <translation>Volumen erhalten</translation>
    </message>
    <message>
        <source>Move the smoothed vertices along their normals afterwards until the enclosed volume is what it was</source>
        <translation>Die geglätteten Knoten danach entlang ihrer Normalen verschieben, bis das eingeschlossene Volumen wieder das alte ist</translation>
    </message>
    <message>
        <source>Makes the triangles smaller: isotropic remeshing to a target edge length (split, collapse, flip, tangential relaxation, projection onto the input; then angle repair), or Loop subdivision. On the whole surface or on a face selection: then only the selected faces change, their border stays so they fit the faces around, and the triangles grade from the border&apos;s size into the new one.</source>
        <translation>Verkleinert die Dreiecke: isotrope Neuvernetzung auf eine Ziel-Kantenlänge (Teilen, Kollabieren, Flippen, tangentiale Relaxation, Projektion auf die Eingabe; danach Winkelreparatur) oder Loop-Unterteilung. Auf der ganzen Oberfläche oder auf einer Flächenauswahl: dann ändern sich nur die ausgewählten Flächen, ihr Rand bleibt, sodass sie zu den Flächen ringsum passen, und die Dreiecke gehen allmählich von der Größe des Randes in die neue über.</translation>
    </message>
    <message>
        <source>The region to refine; none: the whole surface</source>
        <translation>Der zu verfeinernde Bereich; keiner: die ganze Oberfläche</translation>
    </message>
    <message>
        <source>Isotropic, and Loop on a selection: the angle repair after remeshing aims at this; 0: no repair</source>
        <translation>Isotrop, und Loop auf einer Auswahl: die Winkelreparatur nach der Neuvernetzung zielt darauf; 0: keine Reparatur</translation>
    </message>
    <message>
        <source>Makes the triangles larger: quality-constrained decimation (OpenMesh&apos;s Decimater: quadric error order, bounds on the normal deviation, the aspect ratio, the distance to the input and the smallest angle, then angle repair on the input&apos;s surface), or isotropic remeshing to a longer edge. Down to a face count, or as far as the bounds allow. On the whole surface or on a face selection: then only the selected faces change, their border stays so they fit the faces around, and the triangles grow gradually from the border&apos;s size.</source>
        <translation>Vergrößert die Dreiecke: qualitätsbeschränkte Dezimierung (der Decimater von OpenMesh: Reihenfolge nach Quadrikfehler, Schranken für die Normalenabweichung, das Seitenverhältnis, den Abstand zur Eingabe und den kleinsten Winkel, danach Winkelreparatur auf der Oberfläche der Eingabe) oder isotrope Neuvernetzung auf eine längere Kante. Bis zu einer Flächenanzahl oder so weit die Schranken es zulassen. Auf der ganzen Oberfläche oder auf einer Flächenauswahl: dann ändern sich nur die ausgewählten Flächen, ihr Rand bleibt, sodass sie zu den Flächen ringsum passen, und die Dreiecke wachsen allmählich von der Größe des Randes an.</translation>
    </message>
    <message>
        <source>The region to coarsen; none: the whole surface</source>
        <translation>Der zu vergröbernde Bereich; keiner: die ganze Oberfläche</translation>
    </message>
    <message>
        <source>Faces wanted in the result (the whole surface, with a selection too); 0: decimate as far as the bounds allow, or remesh to the target edge length. Decimation stops above the count where going further would break the bounds: they win over the count</source>
        <translation>Gewünschte Flächen im Ergebnis (die ganze Oberfläche, auch mit einer Auswahl); 0: so weit dezimieren, wie die Schranken es zulassen, oder auf die Ziel-Kantenlänge neu vernetzen. Die Dezimierung hört oberhalb der Anzahl auf, wo ein Weitergehen die Schranken verletzen würde: sie gehen der Anzahl vor</translation>
    </message>
    <message>
        <source>No point of the input may end farther than this from the result, nor any point of the result from the input (0.5% of the diagonal by default; 0: no bound). Decimation measures it at the end, tries again tighter when it does not hold, and warns when it still does not</source>
        <translation>Kein Punkt der Eingabe darf weiter als dies vom Ergebnis entfernt liegen, noch ein Punkt des Ergebnisses von der Eingabe (standardmäßig 0.5% der Diagonale; 0: keine Schranke). Die Dezimierung misst das am Ende, versucht es enger noch einmal, wenn es nicht eingehalten ist, und warnt, wenn es dann noch immer nicht eingehalten ist</translation>
    </message>
    <message>
        <source>Cavities face inward</source>
        <translation>Hohlräume zeigen nach innen</translation>
    </message>
    <message>
        <source>A closed part inside another closed part is a cavity of the solid around it: its normals point into the cavity, so that the surface bounds a volume (as the inner surfaces of a molecule&apos;s solvent-excluded surface). Off: every part faces out of itself, as separate structures do</source>
        <translation>Ein geschlossener Teil innerhalb eines anderen geschlossenen Teils ist ein Hohlraum des Körpers um ihn: seine Normalen zeigen in den Hohlraum, sodass die Oberfläche ein Volumen begrenzt (wie die inneren Flächen der lösungsmittelausgeschlossenen Oberfläche eines Moleküls). Aus: jeder Teil zeigt aus sich heraus, wie getrennte Strukturen</translation>
    </message>
    <message>
        <source>Cleans up a broken surface as the file holds it: merges near-duplicate vertices, drops faces that repeat another&apos;s vertices, pairs the faces around edges held by three or more into separate sheets (or removes the smallest), splits non-manifold vertices, collapses or flips zero-area faces away, removes vertices no face uses, orients every part outward (a closed part inside another, a cavity, inward) and finds self-intersections. Faces a reader dropped because they referred to missing vertices are in the reader&apos;s warnings; the holes they left are reported here as border loops, for surface.fill_holes. Self-intersecting surfaces are best rebuilt with surface.remesh.</source>
        <translation>Bereinigt eine defekte Oberfläche, wie die Datei sie enthält: verschmilzt nahezu doppelte Knoten, verwirft Flächen, die die Knoten einer anderen wiederholen, ordnet die Flächen um Kanten mit drei oder mehr Flächen paarweise getrennten Schichten zu (oder entfernt die kleinsten), trennt nicht-mannigfaltige Knoten auf, beseitigt Flächen ohne Flächeninhalt durch Kollaps oder Flip, entfernt Knoten ohne Flächen, richtet jeden Teil nach außen aus (einen geschlossenen Teil innerhalb eines anderen, einen Hohlraum, nach innen) und findet Selbstdurchdringungen. Flächen, die ein Leser verworfen hat, weil sie auf fehlende Knoten verwiesen, stehen in den Warnungen des Lesers; die Löcher, die sie hinterlassen, werden hier als Randschleifen gemeldet, für surface.fill_holes. Sich selbst durchdringende Oberflächen baut man am besten mit surface.remesh neu auf.</translation>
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
    <message numerus="yes">
        <source>closed, manifold, %n part(s)</source>
        <translation>
            <numerusform>geschlossen, mannigfaltig, %n Komponente</numerusform>
            <numerusform>geschlossen, mannigfaltig, %n Komponenten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n border edge(s)</source>
        <translation>
            <numerusform>%n Randkante</numerusform>
            <numerusform>%n Randkanten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n non-manifold edge(s)</source>
        <translation>
            <numerusform>%n nicht mannigfaltige Kante</numerusform>
            <numerusform>%n nicht mannigfaltige Kanten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n non-manifold vertex(es)</source>
        <translation>
            <numerusform>%n nicht mannigfaltiger Knoten</numerusform>
            <numerusform>%n nicht mannigfaltige Knoten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n part(s)</source>
        <translation>
            <numerusform>%n Komponente</numerusform>
            <numerusform>%n Komponenten</numerusform>
        </translation>
    </message>
    <message>
        <source>NOT watertight: %1</source>
        <translation>NICHT dicht: %1</translation>
    </message>
    <message>
        <source>Boundary</source>
        <translation>Rand</translation>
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
    <message>
        <source>Look at the cut face</source>
        <translation>Auf die Schnittfläche blicken</translation>
    </message>
    <message>
        <source>Turn the camera to look straight along the plane&apos;s normal at the cut (and cut, if not yet)</source>
        <translation>Die Kamera entlang der Normalen der Ebene gerade auf den Schnitt richten (und schneiden, falls noch nicht geschehen)</translation>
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
    <name>bimesh::studio::ImageSlicesBox</name>
    <message>
        <source>Slices</source>
        <translation>Schnitte</translation>
    </message>
    <message>
        <source>Three orthogonal slices through the image, in grey levels from its 1st percentile (black) to the header&apos;s contour level or its 99th percentile (white)</source>
        <translation>Drei orthogonale Schnitte durch das Bild, in Grauwerten von seinem 1. Perzentil (schwarz) bis zur Konturstufe aus dem Header oder seinem 99. Perzentil (weiß)</translation>
    </message>
    <message>
        <source>Where the slice across the %1 axis cuts (voxel index)</source>
        <translation>Wo der Schnitt quer zur %1-Achse liegt (Voxelindex)</translation>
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
    <name>bimesh::studio::LanguageMenu</name>
    <message>
        <source>La&amp;nguage</source>
        <translation>Sp&amp;rache</translation>
    </message>
    <message>
        <source>System default (%1)</source>
        <translation>Systemstandard (%1)</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>bimesh studio will use %1 from its next start.</source>
        <translation>bimesh studio verwendet ab dem nächsten Start %1.</translation>
    </message>
    <message>
        <source>the system&apos;s language</source>
        <translation>die Sprache des Systems</translation>
    </message>
</context>
<context>
    <name>bimesh::studio::LengthEditor</name>
    <message>
        <source>% of diagonal</source>
        <translation type="vanished">% der Diagonale</translation>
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
    <message>
        <source>% diag.</source>
        <translation>% Diag.</translation>
    </message>
    <message>
        <source>Percent of the bounding-box diagonal of the first input</source>
        <translation>Prozent der Diagonale des Begrenzungsquaders der ersten Eingabe</translation>
    </message>
    <message>
        <source>Absolute, in the units of the input&apos;s coordinates</source>
        <translation>Absolut, in den Einheiten der Koordinaten der Eingabe</translation>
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
    <name>image.isosurface</name>
    <message>
        <source>Iso-surface of an image</source>
        <translation>Isofläche eines Bildes</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Extracts a closed, manifold, outward-oriented surface from a 3D image, in the image&apos;s physical coordinates (Å for maps, mm for medical images): the level set of a density map or scan, or the boundary of one or more labels of a segmentation. The image is padded, so surfaces that reach its border are closed there. Optional crop, downsampling, Gaussian smoothing, and region clean-up.</source>
        <translation>Extrahiert eine geschlossene, mannigfaltige, nach außen orientierte Oberfläche aus einem 3D-Bild, in den physikalischen Koordinaten des Bildes (Å für Dichtekarten, mm für medizinische Bilder): die Niveaufläche einer Dichtekarte oder eines Scans oder den Rand eines oder mehrerer Labels einer Segmentierung. Das Bild wird aufgefüllt, sodass Oberflächen, die seinen Rand erreichen, dort geschlossen werden. Optional Zuschneiden, Unterabtastung, Gauß-Glättung und Bereinigung der Regionen.</translation>
    </message>
    <message>
        <source>A density map, scan or label image</source>
        <translation>Eine Dichtekarte, ein Scan oder ein Labelbild</translation>
    </message>
    <message>
        <source>Iso-surface</source>
        <translation>Isofläche</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Isowert</translation>
    </message>
    <message>
        <source>The iso-value: a number, &apos;auto&apos; (the map header&apos;s recommended contour, 1.5 RMS above the mean for MRC maps, else Otsu&apos;s threshold; after smoothing or downsampling always Otsu&apos;s threshold of the changed map) or &apos;otsu&apos;. Inside is at or above the level. Ignored for label images unless given</source>
        <translation>Der Isowert: eine Zahl, &apos;auto&apos; (die im Kopf der Karte empfohlene Kontur, bei MRC-Karten 1,5 RMS über dem Mittelwert, sonst der Otsu-Schwellenwert; nach Glättung oder Verkleinerung stets der Otsu-Schwellenwert der veränderten Karte) oder &apos;otsu&apos;. Innen liegt bei oder über dem Wert. Bei Labelbildern ignoriert, außer er wird angegeben</translation>
    </message>
    <message>
        <source>Labels</source>
        <translation>Labels</translation>
    </message>
    <message>
        <source>Labels whose union is the inside, e.g. 3 or 3,5-7. Empty: every non-zero label of a label image</source>
        <translation>Labels, deren Vereinigung das Innere ist, z. B. 3 oder 3,5-7. Leer: jedes von null verschiedene Label eines Labelbildes</translation>
    </message>
    <message>
        <source>Smoothing</source>
        <translation>Glättung</translation>
    </message>
    <message>
        <source>Standard deviation of a Gaussian smoothing before extraction; 0 for none. For labels, the 0/1 indicator is smoothed, which rounds off the voxel steps</source>
        <translation>Standardabweichung einer Gauß-Glättung vor der Extraktion; 0 für keine. Bei Labels wird der 0/1-Indikator geglättet, was die Voxelstufen abrundet</translation>
    </message>
    <message>
        <source>Smoothing unit</source>
        <translation>Einheit der Glättung</translation>
    </message>
    <message>
        <source>Voxels</source>
        <translation>Voxel</translation>
    </message>
    <message>
        <source>Physical units</source>
        <translation>Physikalische Einheiten</translation>
    </message>
    <message>
        <source>Å, mm: the image&apos;s unit</source>
        <translation>Å, mm: die Einheit des Bildes</translation>
    </message>
    <message>
        <source>Crop box</source>
        <translation>Zuschnittquader</translation>
    </message>
    <message>
        <source>Only this box of the image: xmin,ymin,zmin,xmax,ymax,zmax (inclusive); empty for all of it</source>
        <translation>Nur dieser Quader des Bildes: xmin,ymin,zmin,xmax,ymax,zmax (einschließlich); leer für das ganze Bild</translation>
    </message>
    <message>
        <source>Crop unit</source>
        <translation>Einheit des Zuschnitts</translation>
    </message>
    <message>
        <source>Voxel indices</source>
        <translation>Voxelindizes</translation>
    </message>
    <message>
        <source>Physical coordinates</source>
        <translation>Physikalische Koordinaten</translation>
    </message>
    <message>
        <source>Downsample</source>
        <translation>Unterabtastung</translation>
    </message>
    <message>
        <source>voxels per voxel</source>
        <translation>Voxel pro Voxel</translation>
    </message>
    <message>
        <source>Averages blocks of this many voxels along each axis first: fewer, larger triangles</source>
        <translation>Mittelt zuerst Blöcke aus so vielen Voxeln entlang jeder Achse: weniger, größere Dreiecke</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>Komponenten</translation>
    </message>
    <message>
        <source>Keep all</source>
        <translation>Alle behalten</translation>
    </message>
    <message>
        <source>Keep only the largest</source>
        <translation>Nur die größte behalten</translation>
    </message>
    <message>
        <source>The largest face-connected region inside</source>
        <translation>Die größte über Flächen zusammenhängende Region innen</translation>
    </message>
    <message>
        <source>Fill cavities</source>
        <translation>Hohlräume füllen</translation>
    </message>
    <message>
        <source>Closed pockets of outside within the structure become inside, so no inner surfaces remain</source>
        <translation>Abgeschlossene Taschen von Außenraum innerhalb der Struktur werden zu Innenraum, sodass keine inneren Oberflächen bleiben</translation>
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
<context>
    <name>molecule.surface</name>
    <message>
        <source>Molecular surface</source>
        <translation>Moleküloberfläche</translation>
    </message>
    <message>
        <source>Molecule</source>
        <translation>Molekül</translation>
    </message>
    <message>
        <source>Makes a closed quality surface mesh of a molecule, in Å: the solvent excluded surface (where a rolling probe cannot reach: the usual molecular surface), the solvent accessible surface (traced by the probe&apos;s centre) or a smooth Gaussian (blobby) surface. The surface is extracted from a field on a grid, remeshed for good angles, and its vertices placed on the exact surface. Radii: the file&apos;s (PQR) when present, else Bondi&apos;s van der Waals radii.</source>
        <translation>Erzeugt ein geschlossenes, hochwertiges Oberflächennetz eines Moleküls, in Å: die lösungsmittelausgeschlossene Oberfläche (wohin eine rollende Sonde nicht gelangt: die übliche Moleküloberfläche), die lösungsmittelzugängliche Oberfläche (vom Mittelpunkt der Sonde beschrieben) oder eine glatte Gauß-Oberfläche (Blobby-Oberfläche). Die Oberfläche wird aus einem Feld auf einem Gitter extrahiert, für gute Winkel neu vernetzt, und ihre Knoten werden auf die exakte Oberfläche gesetzt. Radien: die der Datei (PQR), falls vorhanden, sonst die Van-der-Waals-Radien nach Bondi.</translation>
    </message>
    <message>
        <source>A structure read from PDB, PQR or mmCIF</source>
        <translation>Eine aus PDB, PQR oder mmCIF gelesene Struktur</translation>
    </message>
    <message>
        <source>Surface</source>
        <translation>Oberflächenart</translation>
    </message>
    <message>
        <source>Solvent excluded (SES)</source>
        <translation>Lösungsmittelausgeschlossen (SES)</translation>
    </message>
    <message>
        <source>The molecular surface of Connolly and Richards</source>
        <translation>Die Moleküloberfläche nach Connolly und Richards</translation>
    </message>
    <message>
        <source>Solvent accessible (SAS)</source>
        <translation>Lösungsmittelzugänglich (SAS)</translation>
    </message>
    <message>
        <source>The atoms grown by the probe radius</source>
        <translation>Die um den Sondenradius vergrößerten Atome</translation>
    </message>
    <message>
        <source>Gaussian</source>
        <translation>Gauß</translation>
    </message>
    <message>
        <source>A smooth blobby surface through the atoms</source>
        <translation>Eine glatte, blobartige Oberfläche durch die Atome</translation>
    </message>
    <message>
        <source>Probe radius</source>
        <translation>Sondenradius</translation>
    </message>
    <message>
        <source>Radius of the solvent probe (1.4 Å: water); not used by the Gaussian surface</source>
        <translation>Radius der Lösungsmittelsonde (1,4 Å: Wasser); von der Gauß-Oberfläche nicht verwendet</translation>
    </message>
    <message>
        <source>Grid spacing</source>
        <translation>Gitterabstand</translation>
    </message>
    <message>
        <source>Spacing of the grid the surface is extracted on, and the edge length of the mesh: smaller follows finer detail and gives more triangles</source>
        <translation>Abstand des Gitters, auf dem die Oberfläche extrahiert wird, und die Kantenlänge des Netzes: kleiner folgt feineren Details und ergibt mehr Dreiecke</translation>
    </message>
    <message>
        <source>Blobbiness</source>
        <translation>Blobbiness</translation>
    </message>
    <message>
        <source>Decay of the Gaussian surface&apos;s atom terms: larger stays closer to the atoms, smaller is smoother</source>
        <translation>Abklingrate der Atomterme der Gauß-Oberfläche: größer bleibt näher an den Atomen, kleiner ist glatter</translation>
    </message>
    <message>
        <source>Radii</source>
        <translation>Radien</translation>
    </message>
    <message>
        <source>From the file, else Bondi</source>
        <translation>Aus der Datei, sonst Bondi</translation>
    </message>
    <message>
        <source>PQR files give a radius per atom</source>
        <translation>PQR-Dateien geben einen Radius pro Atom an</translation>
    </message>
    <message>
        <source>Bondi</source>
        <translation>Bondi</translation>
    </message>
    <message>
        <source>Bondi&apos;s van der Waals radii by element for every atom</source>
        <translation>Van-der-Waals-Radien nach Bondi je Element für jedes Atom</translation>
    </message>
    <message>
        <source>Hetero groups</source>
        <translation>Heterogruppen</translation>
    </message>
    <message>
        <source>Include ligands, ions and other HETATM groups (water excepted)</source>
        <translation>Liganden, Ionen und andere HETATM-Gruppen einbeziehen (außer Wasser)</translation>
    </message>
    <message>
        <source>Waters</source>
        <translation>Wasser</translation>
    </message>
    <message>
        <source>Include water molecules</source>
        <translation>Wassermoleküle einbeziehen</translation>
    </message>
    <message>
        <source>Hydrogens</source>
        <translation>Wasserstoffatome</translation>
    </message>
    <message>
        <source>Include hydrogen atoms when the file has them</source>
        <translation>Wasserstoffatome einbeziehen, wenn die Datei welche enthält</translation>
    </message>
    <message>
        <source>Chains</source>
        <translation>Ketten</translation>
    </message>
    <message>
        <source>Only these chains, e.g. A,B; empty for all</source>
        <translation>Nur diese Ketten, z. B. A,B; leer für alle</translation>
    </message>
    <message>
        <source>Residues</source>
        <translation>Reste</translation>
    </message>
    <message>
        <source>Only these residue numbers, e.g. 1-120,130; empty for all</source>
        <translation>Nur diese Restnummern, z. B. 1-120,130; leer für alle</translation>
    </message>
    <message>
        <source>Inner cavities</source>
        <translation>Innere Hohlräume</translation>
    </message>
    <message>
        <source>Keep the surfaces of voids inside the molecule (off: only the outer surface)</source>
        <translation>Die Oberflächen von Hohlräumen im Molekül behalten (aus: nur die äußere Oberfläche)</translation>
    </message>
    <message>
        <source>Improve angles</source>
        <translation>Winkel verbessern</translation>
    </message>
    <message>
        <source>Smooth, remesh isotropically and repair angles after extraction</source>
        <translation>Nach der Extraktion glätten, isotrop neu vernetzen und Winkel reparieren</translation>
    </message>
    <message>
        <source>Smallest angle wanted</source>
        <translation>Gewünschter kleinster Winkel</translation>
    </message>
    <message>
        <source>Largest angle wanted</source>
        <translation>Gewünschter größter Winkel</translation>
    </message>
</context>
<context>
    <name>surface.remesh</name>
    <message>
        <source>Remesh surface</source>
        <translation>Oberfläche neu vernetzen</translation>
    </message>
    <message>
        <source>Surface</source>
        <translation>Oberfläche</translation>
    </message>
    <message>
        <source>Regenerates a surface as a closed, manifold, outward-oriented quality mesh: signed distance on a cubic grid (inside from the generalized winding number, so self-intersections, small holes and flipped triangles do no harm), marching cubes with snapping of cut points near grid nodes, angle-safe normal-based smoothing, then isotropic remeshing and an angle repair pass on the smoothed surface.</source>
        <translation>Erzeugt eine Oberfläche neu als geschlossenes, mannigfaltiges, nach außen orientiertes Qualitätsnetz: vorzeichenbehafteter Abstand auf einem kubischen Gitter (innen nach der verallgemeinerten Umlaufzahl, sodass Selbstdurchdringungen, kleine Löcher und umgedrehte Dreiecke nicht schaden), Marching Cubes mit Einrasten von Schnittpunkten nahe an Gitterknoten, winkelsichere normalenbasierte Glättung, danach isotrope Neuvernetzung und ein Durchgang zur Winkelreparatur auf der geglätteten Oberfläche.</translation>
    </message>
    <message>
        <source>The surface to regenerate, however noisy</source>
        <translation>Die neu zu erzeugende Oberfläche, wie verrauscht auch immer</translation>
    </message>
    <message>
        <source>Remeshed surface</source>
        <translation>Neu vernetzte Oberfläche</translation>
    </message>
    <message>
        <source>Resolution</source>
        <translation>Auflösung</translation>
    </message>
    <message>
        <source>cells</source>
        <translation>Zellen</translation>
    </message>
    <message>
        <source>Cell size</source>
        <translation>Zellgröße</translation>
    </message>
    <message>
        <source>Grid cell size; overrides the resolution when above 0 (write 0.5% for half a percent of the diagonal)</source>
        <translation>Größe der Gitterzellen; ersetzt die Auflösung, wenn größer als 0 (0.5% für ein halbes Prozent der Diagonale schreiben)</translation>
    </message>
    <message>
        <source>Snapping distance</source>
        <translation>Einrastabstand</translation>
    </message>
    <message>
        <source>of a cell</source>
        <translation>einer Zelle</translation>
    </message>
    <message>
        <source>Cut points closer than this share of a cell edge to a grid node move onto the node: larger removes more skinny triangles but makes the surface bumpier before smoothing</source>
        <translation>Schnittpunkte, die näher als dieser Anteil einer Zellkante an einem Gitterknoten liegen, rücken auf den Knoten: größer entfernt mehr spitze Dreiecke, macht die Oberfläche vor der Glättung aber unebener</translation>
    </message>
    <message>
        <source>Smoothing iterations</source>
        <translation>Glättungsschritte</translation>
    </message>
    <message>
        <source>Normal-based smoothing steps; a move is taken only if it keeps the fan valid and does not lower its smallest angle</source>
        <translation>Schritte der normalenbasierten Glättung; eine Verschiebung wird nur übernommen, wenn der Fächer gültig bleibt und sein kleinster Winkel nicht sinkt</translation>
    </message>
    <message>
        <source>Improve angles</source>
        <translation>Winkel verbessern</translation>
    </message>
    <message>
        <source>After the paper&apos;s pipeline: isotropic remeshing and an angle repair pass that keep the surface on the smoothed shape</source>
        <translation>Nach der Pipeline des Artikels: isotrope Neuvernetzung und ein Durchgang zur Winkelreparatur, die die Oberfläche auf der geglätteten Form halten</translation>
    </message>
    <message>
        <source>Smallest angle wanted</source>
        <translation>Gewünschter kleinster Winkel</translation>
    </message>
    <message>
        <source>Largest angle wanted</source>
        <translation>Gewünschter größter Winkel</translation>
    </message>
    <message>
        <source>Target edge length</source>
        <translation>Ziel-Kantenlänge</translation>
    </message>
    <message>
        <source>Edge length of the isotropic remeshing; 0 uses the cell size</source>
        <translation>Kantenlänge der isotropen Neuvernetzung; 0 verwendet die Zellgröße</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>Komponenten</translation>
    </message>
    <message>
        <source>Keep all</source>
        <translation>Alle behalten</translation>
    </message>
    <message>
        <source>Keep only the largest</source>
        <translation>Nur die größte behalten</translation>
    </message>
    <message>
        <source>Keep every closed part of the result, or only the largest one</source>
        <translation>Jeden geschlossenen Teil des Ergebnisses behalten oder nur den größten</translation>
    </message>
    <message>
        <source>Measure accuracy</source>
        <translation>Genauigkeit messen</translation>
    </message>
    <message>
        <source>Report the Hausdorff distance to the input and the volume ratio</source>
        <translation>Den Hausdorff-Abstand zur Eingabe und das Volumenverhältnis melden</translation>
    </message>
    <message>
        <source>Grid cells along the longest side of the bounding box: finer captures thinner features and gives more triangles. 0 chooses it from the input&apos;s thinnest walls and gaps between facing sheets, so that the grid neither perforates nor joins them (128 to 512)</source>
        <translation>Gitterzellen entlang der längsten Seite des Begrenzungsquaders: feiner erfasst dünnere Strukturen und ergibt mehr Dreiecke. 0 wählt sie nach den dünnsten Wänden und Spalten zwischen einander zugewandten Flächen der Eingabe, sodass das Gitter sie weder durchlöchert noch verbindet (128 bis 512)</translation>
    </message>
</context>
<context>
    <name>tet.generate</name>
    <message>
        <source>Generate tetrahedra</source>
        <translation>Tetraeder erzeugen</translation>
    </message>
    <message>
        <source>Volume mesh</source>
        <translation>Volumennetz</translation>
    </message>
    <message>
        <source>Builds a tetrahedral mesh with bounded dihedral angles: an adaptive octree (finer where the surface bends, coarser away from it, neighbouring cells at most one level apart), the body-centred cubic lattice on it, signed distances at the lattice nodes, marching tetrahedra with snapping, and a restricted smoothing of the surface vertices. Inside the surface, outside it up to a box or sphere, or both with a conforming interface.</source>
        <translation>Baut ein Tetraedernetz mit beschränkten Diederwinkeln: ein adaptiver Octree (feiner, wo sich die Oberfläche krümmt, gröber fern von ihr, benachbarte Zellen höchstens eine Stufe auseinander), das kubisch-raumzentrierte Gitter darauf, vorzeichenbehaftete Abstände an den Gitterknoten, Marching Tetrahedra mit Einrasten und eine eingeschränkte Glättung der Oberflächenknoten. Innerhalb der Oberfläche, außerhalb bis zu einem Würfel oder einer Kugel, oder beides mit konformer Grenzfläche.</translation>
    </message>
    <message>
        <source>Surface</source>
        <translation>Oberfläche</translation>
    </message>
    <message>
        <source>A closed (or nearly closed) surface</source>
        <translation>Eine geschlossene (oder fast geschlossene) Oberfläche</translation>
    </message>
    <message>
        <source>Tetrahedral mesh</source>
        <translation>Tetraedernetz</translation>
    </message>
    <message>
        <source>Domain</source>
        <translation>Gebiet</translation>
    </message>
    <message>
        <source>Inside the surface</source>
        <translation>Innerhalb der Oberfläche</translation>
    </message>
    <message>
        <source>Outside, up to the outer boundary</source>
        <translation>Außerhalb, bis zum äußeren Rand</translation>
    </message>
    <message>
        <source>Both, conforming at the surface</source>
        <translation>Beides, konform an der Oberfläche</translation>
    </message>
    <message>
        <source>Which side of the surface to fill with tetrahedra</source>
        <translation>Welche Seite der Oberfläche mit Tetraedern gefüllt wird</translation>
    </message>
    <message>
        <source>Octree depth</source>
        <translation>Octree-Tiefe</translation>
    </message>
    <message>
        <source>Levels of the octree: the finest cells are the bounding cube over 2^depth. More levels capture finer detail and give many more tets; 0 picks 5 to 8 from the surface&apos;s edge length</source>
        <translation>Stufen des Octrees: die feinsten Zellen sind der umschließende Würfel durch 2^Tiefe. Mehr Stufen erfassen feinere Details und ergeben viel mehr Tetraeder; 0 wählt 5 bis 8 nach der Kantenlänge der Oberfläche</translation>
    </message>
    <message>
        <source>Curvature angle</source>
        <translation>Krümmungswinkel</translation>
    </message>
    <message>
        <source>A cell with surface is split while the normals of its triangles spread by more than this: smaller gives finer cells where the surface bends</source>
        <translation>Eine Zelle mit Oberfläche wird geteilt, solange die Normalen ihrer Dreiecke stärker als dieser Winkel streuen: kleiner ergibt feinere Zellen, wo sich die Oberfläche krümmt</translation>
    </message>
    <message>
        <source>Snapping distance</source>
        <translation>Einrastabstand</translation>
    </message>
    <message>
        <source>of an edge</source>
        <translation>einer Kante</translation>
    </message>
    <message>
        <source>Cut points closer than this share of a lattice edge to a node move onto the node, which removes the flattest tets</source>
        <translation>Schnittpunkte, die näher als dieser Anteil einer Gitterkante an einem Knoten liegen, rücken auf den Knoten, was die flachsten Tetraeder beseitigt</translation>
    </message>
    <message>
        <source>Outer boundary</source>
        <translation>Äußerer Rand</translation>
    </message>
    <message>
        <source>A cube</source>
        <translation>Ein Würfel</translation>
    </message>
    <message>
        <source>A sphere</source>
        <translation>Eine Kugel</translation>
    </message>
    <message>
        <source>The outer boundary of an outside or two-sided domain</source>
        <translation>Der äußere Rand eines äußeren oder zweiseitigen Gebiets</translation>
    </message>
    <message>
        <source>Outer size</source>
        <translation>Äußere Größe</translation>
    </message>
    <message>
        <source>times the structure</source>
        <translation>mal die Struktur</translation>
    </message>
    <message>
        <source>Size of the outer cube (against the structure&apos;s largest side) or sphere (against its bounding sphere)</source>
        <translation>Größe des äußeren Würfels (gegenüber der längsten Seite der Struktur) oder der Kugel (gegenüber ihrer umschließenden Kugel)</translation>
    </message>
    <message>
        <source>Surface smoothing iterations</source>
        <translation>Glättungsschritte der Oberfläche</translation>
    </message>
    <message>
        <source>Steps of normal-based smoothing of the surface vertices; a move is taken only if no tet turns over and the smallest dihedral angle around the vertex does not drop</source>
        <translation>Schritte der normalenbasierten Glättung der Oberflächenknoten; eine Verschiebung wird nur übernommen, wenn kein Tetraeder umklappt und der kleinste Diederwinkel um den Knoten nicht sinkt</translation>
    </message>
    <message>
        <source>Measure accuracy</source>
        <translation>Genauigkeit messen</translation>
    </message>
    <message>
        <source>Report the Hausdorff distance of the boundary to the input and the volume ratio</source>
        <translation>Den Hausdorff-Abstand des Randes zur Eingabe und das Volumenverhältnis melden</translation>
    </message>
</context>
<context>
    <name>tet.smooth</name>
    <message>
        <source>Smooth tetrahedra</source>
        <translation>Tetraeder glätten</translation>
    </message>
    <message>
        <source>Volume mesh</source>
        <translation>Volumennetz</translation>
    </message>
    <message>
        <source>Improves a valid tetrahedral mesh: inner vertices move by the optimal Delaunay triangulation (ODT) formula, boundary vertices by ODT on their tangent plane (which keeps the volume) and back onto the boundary; vertices on creases slide along them. A move is taken only if no tet turns over and the worst angles around the vertex do not get worse. With improvement on, the worst tets are then worked on with flips, edge removal and a max-min optimisation.</source>
        <translation>Verbessert ein gültiges Tetraedernetz: innere Knoten bewegen sich nach der Formel der optimalen Delaunay-Triangulierung (ODT), Randknoten nach ODT in ihrer Tangentialebene (was das Volumen erhält) und zurück auf den Rand; Knoten auf Knickkanten gleiten an ihnen entlang. Eine Verschiebung wird nur übernommen, wenn kein Tetraeder umklappt und die schlechtesten Winkel um den Knoten nicht schlechter werden. Mit eingeschalteter Verbesserung werden danach die schlechtesten Tetraeder mit Flips, Kantenentfernung und einer Max-Min-Optimierung bearbeitet.</translation>
    </message>
    <message>
        <source>Tetrahedral mesh</source>
        <translation>Tetraedernetz</translation>
    </message>
    <message>
        <source>Any valid tet mesh</source>
        <translation>Ein beliebiges gültiges Tetraedernetz</translation>
    </message>
    <message>
        <source>Smoothed mesh</source>
        <translation>Geglättetes Netz</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <source>ODT sweeps over all vertices</source>
        <translation>ODT-Durchläufe über alle Knoten</translation>
    </message>
    <message>
        <source>Vertices to move</source>
        <translation>Zu bewegende Knoten</translation>
    </message>
    <message>
        <source>Inner and boundary</source>
        <translation>Innere und Rand</translation>
    </message>
    <message>
        <source>Inner only</source>
        <translation>Nur innere</translation>
    </message>
    <message>
        <source>Boundary only</source>
        <translation>Nur Rand</translation>
    </message>
    <message>
        <source>Move boundary vertices</source>
        <translation>Randknoten bewegen</translation>
    </message>
    <message>
        <source>Shorthand: false keeps the boundary fixed (same as vertices=inner)</source>
        <translation>Kurzform: false hält den Rand fest (wie vertices=inner)</translation>
    </message>
    <message>
        <source>Improve the worst tets</source>
        <translation>Die schlechtesten Tetraeder verbessern</translation>
    </message>
    <message>
        <source>After the sweeps: 2-3 and 3-2 flips, edge removal, removal of boundary edges between nearly flat boundary faces, and max-min vertex optimisation</source>
        <translation>Nach den Durchläufen: 2-3- und 3-2-Flips, Kantenentfernung, Entfernung von Randkanten zwischen fast ebenen Randflächen und Max-Min-Optimierung der Knoten</translation>
    </message>
    <message>
        <source>Smallest dihedral wanted</source>
        <translation>Gewünschter kleinster Diederwinkel</translation>
    </message>
    <message>
        <source>Largest dihedral wanted</source>
        <translation>Gewünschter größter Diederwinkel</translation>
    </message>
    <message>
        <source>Crease angle</source>
        <translation>Knickwinkel</translation>
    </message>
    <message>
        <source>Boundary edges sharper than this are creases: their vertices slide along them</source>
        <translation>Randkanten, die schärfer sind, gelten als Knickkanten: ihre Knoten gleiten an ihnen entlang</translation>
    </message>
    <message>
        <source>Never worsen the worst angles</source>
        <translation>Die schlechtesten Winkel nie verschlechtern</translation>
    </message>
    <message>
        <source>Refuse a move that lowers the smallest dihedral around the vertex or raises the largest</source>
        <translation>Eine Verschiebung ablehnen, die den kleinsten Diederwinkel um den Knoten verkleinert oder den größten vergrößert</translation>
    </message>
    <message>
        <source>Smallest dihedral for the bulk</source>
        <translation>Kleinster Diederwinkel für die Masse</translation>
    </message>
    <message>
        <source>With improvement, once the targets are met, tets are still raised towards this smallest dihedral (the 1st percentile reaches 30°), never at the targets&apos; cost; 0: only the targets (about half the time)</source>
        <translation>Mit Verbesserung werden Tetraeder, sobald die Ziele erreicht sind, weiter auf diesen kleinsten Diederwinkel angehoben (das 1. Perzentil erreicht 30°), nie auf Kosten der Ziele; 0: nur die Ziele (etwa die halbe Zeit)</translation>
    </message>
    <message>
        <source>Insert inner vertices</source>
        <translation>Innere Knoten einfügen</translation>
    </message>
    <message>
        <source>With improvement, a bad tet with three or four vertices on the boundary (such as a flat cap) may get a new vertex inside; off: the vertices stay those of the input</source>
        <translation>Mit Verbesserung darf ein schlechter Tetraeder mit drei oder vier Knoten auf dem Rand (etwa eine flache Kappe) einen neuen Knoten im Inneren bekommen; aus: die Knoten bleiben die der Eingabe</translation>
    </message>
</context>
</TS>
