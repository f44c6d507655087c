<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>CommandLine</name>
    <message>
        <source>agrimap workbench: maps from robot recordings</source>
        <translation>agrimap-Werkbank: Karten aus Roboteraufzeichnungen</translation>
    </message>
    <message>
        <source>Open FILE.</source>
        <translation>DATEI öffnen.</translation>
    </message>
    <message>
        <source>Select pipeline ID.</source>
        <translation>Pipeline ID wählen.</translation>
    </message>
    <message>
        <source>Set a parameter (repeatable).</source>
        <translation>Einen Parameter setzen (mehrfach möglich).</translation>
    </message>
    <message>
        <source>Run the pipeline to the end.</source>
        <translation>Die Pipeline bis zum Ende ausführen.</translation>
    </message>
    <message>
        <source>Save a screenshot of the window and exit.</source>
        <translation>Bildschirmfoto des Fensters speichern und beenden.</translation>
    </message>
    <message>
        <source>Language: en, zh_CN or de.</source>
        <translation>Sprache: en, zh_CN oder de.</translation>
    </message>
    <message>
        <source>Open a project: its input, pipeline and parameters.</source>
        <translation>Ein Projekt öffnen: seine Eingabe, Pipeline und Parameter.</translation>
    </message>
    <message>
        <source>Apply the pipeline&apos;s preset NAME before --set.</source>
        <translation>Das Preset NAME der Pipeline vor --set anwenden.</translation>
    </message>
    <message>
        <source>Before the screenshot, put the timeline cursor on frame N (from 1).</source>
        <translation>Vor dem Screenshot den Zeitleisten-Cursor auf Frame N setzen (ab 1).</translation>
    </message>
    <message>
        <source>The view the screenshot shows: 3d (default) or map.</source>
        <translation>Die Ansicht im Bildschirmfoto: 3d (Standard) oder map.</translation>
    </message>
</context>
<context>
    <name>EditCommand</name>
    <message>
        <source>Brush stroke on %1</source>
        <translation>Pinselstrich auf %1</translation>
    </message>
    <message>
        <source>Line on %1</source>
        <translation>Linie auf %1</translation>
    </message>
    <message>
        <source>Close row gaps on %1</source>
        <translation>Reihenlücken schließen auf %1</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::DatasetDock</name>
    <message>
        <source>Dataset</source>
        <translation>Datensatz</translation>
    </message>
    <message>
        <source>No file open. Use File &gt; Open or drop a file on the window.</source>
        <translation>Keine Datei geöffnet. Datei &gt; Öffnen wählen oder eine Datei auf das Fenster ziehen.</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>Strom</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>Anzahl</translation>
    </message>
    <message>
        <source>No file open.</source>
        <translation>Keine Datei geöffnet.</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 messages, %2 s to %3 s</source>
        <translation>%1 Nachrichten, %2 s bis %3 s</translation>
    </message>
    <message>
        <source>Listed only: agrimap has no decoder for this type.</source>
        <translation>Nur aufgelistet: agrimap kann diesen Typ nicht dekodieren.</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ExportDialog</name>
    <message>
        <source>Point cloud (PCD)</source>
        <translation>Punktwolke (PCD)</translation>
    </message>
    <message>
        <source>ROS 1 bag</source>
        <translation>ROS-1-Bag</translation>
    </message>
    <message>
        <source>Nav2 map (PGM + YAML)</source>
        <translation>Nav2-Karte (PGM + YAML)</translation>
    </message>
    <message>
        <source>GeoTIFF</source>
        <translation>GeoTIFF</translation>
    </message>
    <message>
        <source>TUM trajectory</source>
        <translation>TUM-Trajektorie</translation>
    </message>
    <message>
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <source>The plugin&apos;s files</source>
        <translation>Die Dateien des Plugins</translation>
    </message>
    <message>
        <source>%1: cannot create the folder</source>
        <translation>%1: Ordner kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>%1: cannot write in the folder</source>
        <translation>%1: In den Ordner kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>%1: cannot move into place (%2)</source>
        <translation>%1: kann nicht an seinen Platz verschoben werden (%2)</translation>
    </message>
    <message>
        <source>Export products</source>
        <translation>Produkte exportieren</translation>
    </message>
    <message>
        <source>Products and formats (map edits applied):</source>
        <translation>Produkte und Formate (mit Kartenbearbeitungen):</translation>
    </message>
    <message>
        <source>Product</source>
        <translation>Produkt</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation>Ordner:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>The files written are listed here.</source>
        <translation>Hier stehen die geschriebenen Dateien.</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Export into</source>
        <translation>Exportieren nach</translation>
    </message>
    <message>
        <source>Nothing to export: tick a product&apos;s formats first.</source>
        <translation>Nichts zu exportieren: zuerst die Formate eines Produkts ankreuzen.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) written to %1</source>
        <translation>
            <numerusform>%n Datei nach %1 geschrieben</numerusform>
            <numerusform>%n Dateien nach %1 geschrieben</numerusform>
        </translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message>
        <source>Cancelled before the last products.</source>
        <translation>Vor den letzten Produkten abgebrochen.</translation>
    </message>
    <message>
        <source>Point cloud (PLY)</source>
        <translation>Punktwolke (PLY)</translation>
    </message>
    <message>
        <source>Point cloud (LAS)</source>
        <translation>Punktwolke (LAS)</translation>
    </message>
    <message>
        <source>GeoJSON line</source>
        <translation>GeoJSON-Linie</translation>
    </message>
    <message>
        <source>Nav2 route graph (GeoJSON)</source>
        <translation>Nav2-Routengraph (GeoJSON)</translation>
    </message>
    <message>
        <source>Nodes and edges (CSV)</source>
        <translation>Knoten und Kanten (CSV)</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::InspectorDock</name>
    <message>
        <source>Inspector</source>
        <translation>Inspektor</translation>
    </message>
    <message>
        <source>Submaps</source>
        <translation>Submaps</translation>
    </message>
    <message>
        <source>The submaps the scans were matched against, in creation order</source>
        <translation>Die Submaps, gegen die die Scans abgeglichen wurden, in Entstehungsreihenfolge</translation>
    </message>
    <message>
        <source>Only this submap</source>
        <translation>Nur diese Submap</translation>
    </message>
    <message>
        <source>Hide the map cloud and show the selected submap alone</source>
        <translation>Die Kartenwolke ausblenden und nur die gewählte Submap zeigen</translation>
    </message>
    <message>
        <source>Ghosting</source>
        <translation>Geisterbilder</translation>
    </message>
    <message>
        <source>Overlay the scan at the cursor on the map</source>
        <translation>Den Scan am Cursor über die Karte legen</translation>
    </message>
    <message>
        <source>A/B comparison</source>
        <translation>A/B-Vergleich</translation>
    </message>
    <message>
        <source>Keep as A</source>
        <translation>Als A behalten</translation>
    </message>
    <message>
        <source>Keep as B</source>
        <translation>Als B behalten</translation>
    </message>
    <message>
        <source>Keep the current run&apos;s trajectory and map as run A</source>
        <translation>Trajektorie und Karte des aktuellen Laufs als Lauf A behalten</translation>
    </message>
    <message>
        <source>Keep the current run&apos;s trajectory and map as run B</source>
        <translation>Trajektorie und Karte des aktuellen Laufs als Lauf B behalten</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Zeigen</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>Reference trajectory (TUM)</source>
        <translation>Referenztrajektorie (TUM)</translation>
    </message>
    <message>
        <source>Ground truth for the pose errors, e.g. ground_truth.tum</source>
        <translation>Ground Truth für die Posenfehler, z. B. ground_truth.tum</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Reference trajectory</source>
        <translation>Referenztrajektorie</translation>
    </message>
    <message>
        <source>TUM trajectories (*.tum *.txt)</source>
        <translation>TUM-Trajektorien (*.tum *.txt)</translation>
    </message>
    <message>
        <source>Submap %1 · frames %2–%3 · %4 occupied cells</source>
        <translation>Submap %1 · Frames %2–%3 · %4 belegte Zellen</translation>
    </message>
    <message>
        <source>No submaps: the pipeline outputs no grid per frame.</source>
        <translation>Keine Submaps: die Pipeline gibt kein Gitter pro Frame aus.</translation>
    </message>
    <message>
        <source>Pipeline</source>
        <translation>Pipeline</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Frames</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Posen</translation>
    </message>
    <message>
        <source>Path length [m]</source>
        <translation>Weglänge [m]</translation>
    </message>
    <message>
        <source>APE RMSE [m]</source>
        <translation>APE-RMSE [m]</translation>
    </message>
    <message>
        <source>APE max [m]</source>
        <translation>APE max. [m]</translation>
    </message>
    <message>
        <source>RPE RMSE [m/frame]</source>
        <translation>RPE-RMSE [m/Frame]</translation>
    </message>
    <message>
        <source>RPE rotation [deg/frame]</source>
        <translation>RPE-Rotation [°/Frame]</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>(not kept)</source>
        <translation>(nicht behalten)</translation>
    </message>
    <message>
        <source>Images of this frame</source>
        <translation>Bilder dieses Frames</translation>
    </message>
    <message>
        <source>The pipeline made no images for this frame.</source>
        <translation>Die Pipeline hat für diesen Frame keine Bilder erzeugt.</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::LayersDock</name>
    <message>
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Intensity</source>
        <translation>Intensität</translation>
    </message>
    <message>
        <source>Solid</source>
        <translation>Einfarbig</translation>
    </message>
    <message>
        <source>Colour by</source>
        <translation>Färben nach</translation>
    </message>
    <message>
        <source>Reset camera</source>
        <translation>Kamera zurücksetzen</translation>
    </message>
    <message>
        <source>Scan time</source>
        <translation>Scanzeit</translation>
    </message>
    <message>
        <source>Submap</source>
        <translation>Submap</translation>
    </message>
    <message>
        <source>Per-point time; in the map cloud, the time of the point&apos;s scan</source>
        <translation>Zeit pro Punkt; in der Kartenwolke die Zeit des Scans des Punktes</translation>
    </message>
    <message>
        <source>In the map cloud, the submap of the point&apos;s scan; else the ring</source>
        <translation>In der Kartenwolke die Submap des Scans des Punktes; sonst der Ring</translation>
    </message>
    <message>
        <source>Drag the ROI box faces</source>
        <translation>ROI-Quaderflächen ziehen</translation>
    </message>
    <message>
        <source>Show handles on the ROI box; dragging a face changes the ROI parameter and re-runs</source>
        <translation>Griffe am ROI-Quader zeigen; das Ziehen einer Fläche ändert den ROI-Parameter und startet neu</translation>
    </message>
    <message>
        <source>RGB</source>
        <translation>RGB</translation>
    </message>
    <message>
        <source>The colour each point was recorded with (LAS, PCD or PLY colours)</source>
        <translation>Die Farbe, mit der jeder Punkt aufgenommen wurde (Farben aus LAS, PCD oder PLY)</translation>
    </message>
    <message>
        <source>Colour %1 by</source>
        <translation>%1 färben nach</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>The point&apos;s class (LAS classification in ASPRS colours: ground brown, vegetation green, ...; a recording&apos;s label field)</source>
        <translation>Die Klasse des Punkts (LAS-Klassifikation in ASPRS-Farben: Boden braun, Vegetation grün, ...; das Label-Feld einer Aufzeichnung)</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::LogDock</name>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Log (warnings %1, errors %2)</source>
        <translation>Protokoll (Warnungen %1, Fehler %2)</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::MainWindow</name>
    <message>
        <source>agrimap workbench</source>
        <translation>agrimap-Werkbank</translation>
    </message>
    <message>
        <source>%1 of %2 points, %3 ms</source>
        <translation>%1 von %2 Punkten, %3 ms</translation>
    </message>
    <message>
        <source>plugin %1 not loaded: %2</source>
        <translation>Plugin %1 nicht geladen: %2</translation>
    </message>
    <message>
        <source>no pipeline plugins in %1</source>
        <translation>keine Pipeline-Plugins in %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation>Kamera &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation>Aufzeichnung öffnen</translation>
    </message>
    <message>
        <source>Point clouds (*.pcd *.ply *.bin);;All files (*)</source>
        <translation>Punktwolken (*.pcd *.ply *.bin);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <source>opened %1 (%2 streams)</source>
        <translation>%1 geöffnet (%2 Ströme)</translation>
    </message>
    <message>
        <source>3D</source>
        <translation>3D</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>Karte</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <source>Se&amp;ttings…</source>
        <translation>Ein&amp;stellungen…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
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
        <source>&amp;Run</source>
        <translation>&amp;Ausführen</translation>
    </message>
    <message>
        <source>&amp;Step</source>
        <translation>&amp;Schritt</translation>
    </message>
    <message>
        <source>&amp;Run to the end</source>
        <translation>Bis zum &amp;Ende ausführen</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>Re&amp;set</source>
        <translation>&amp;Zurücksetzen</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>unbenannt</translation>
    </message>
    <message>
        <source>%1%2 — agrimap workbench</source>
        <translation>%1%2 — agrimap-Werkbank</translation>
    </message>
    <message>
        <source>&amp;Simulate</source>
        <translation>&amp;Simulieren</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::MapEditor</name>
    <message>
        <source>Grid:</source>
        <translation>Gitter:</translation>
    </message>
    <message>
        <source>The occupancy grid product that is shown and edited</source>
        <translation>Das Belegungsgitter-Produkt, das gezeigt und bearbeitet wird</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Verschieben</translation>
    </message>
    <message>
        <source>Drag to move the map; the wheel zooms</source>
        <translation>Ziehen verschiebt die Karte; das Mausrad zoomt</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Pinsel</translation>
    </message>
    <message>
        <source>Paint cells along the mouse path</source>
        <translation>Zellen entlang des Mauswegs malen</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>Linie</translation>
    </message>
    <message>
        <source>Press at one end, release at the other</source>
        <translation>An einem Ende drücken, am anderen loslassen</translation>
    </message>
    <message>
        <source>Row gaps</source>
        <translation>Reihenlücken</translation>
    </message>
    <message>
        <source>Click the corners of a crop row; double-click or Enter fills its gaps up to the maximum length</source>
        <translation>Die Ecken einer Pflanzenreihe anklicken; Doppelklick oder Enter füllt ihre Lücken bis zur Maximallänge</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <source>Show the whole grid</source>
        <translation>Das ganze Gitter zeigen</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>Belegt</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>Frei</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unbekannt</translation>
    </message>
    <message>
        <source>What the brush and the line mark the cells as</source>
        <translation>Als was Pinsel und Linie die Zellen markieren</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <source>Brush and line radius [m]</source>
        <translation>Radius von Pinsel und Linie [m]</translation>
    </message>
    <message>
        <source>Max gap</source>
        <translation>Max. Lücke</translation>
    </message>
    <message>
        <source>Longest gap along a row that is closed [m]</source>
        <translation>Längste Lücke entlang einer Reihe, die geschlossen wird [m]</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>%1 rückgängig machen</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>%1 wiederholen</translation>
    </message>
    <message>
        <source>no occupancy grid to edit: run a pipeline that makes one</source>
        <translation>kein Belegungsgitter zum Bearbeiten: eine Pipeline ausführen, die eines erzeugt</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ParamPanel</name>
    <message>
        <source>Unit: %1</source>
        <translation>Einheit: %1</translation>
    </message>
    <message>
        <source>Range: %1 … %2</source>
        <translation>Bereich: %1 … %2</translation>
    </message>
    <message>
        <source>Steps: %1</source>
        <translation>Schritte: %1</translation>
    </message>
    <message>
        <source>Set by the preset %1</source>
        <translation>Vom Preset %1 gesetzt</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::PipelineDock</name>
    <message>
        <source>Pipeline</source>
        <translation>Pipeline</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Run one frame, or one batch step after the frames</source>
        <translation>Einen Frame ausführen, nach den Frames einen Stapelschritt</translation>
    </message>
    <message>
        <source>Run to the end in the background</source>
        <translation>Im Hintergrund bis zum Ende ausführen</translation>
    </message>
    <message>
        <source>Stop after the current frame</source>
        <translation>Nach dem aktuellen Frame anhalten</translation>
    </message>
    <message>
        <source>Back to the first frame; cached results are kept</source>
        <translation>Zurück zum ersten Frame; zwischengespeicherte Ergebnisse bleiben</translation>
    </message>
    <message>
        <source>no pipeline is selected</source>
        <translation>keine Pipeline gewählt</translation>
    </message>
    <message>
        <source>No pipeline plugins were found.</source>
        <translation>Keine Pipeline-Plugins gefunden.</translation>
    </message>
    <message>
        <source>Preparing the session…</source>
        <translation>Sitzung wird vorbereitet…</translation>
    </message>
    <message>
        <source>Open a file to run a pipeline.</source>
        <translation>Eine Datei öffnen, um eine Pipeline auszuführen.</translation>
    </message>
    <message>
        <source>Ready.</source>
        <translation>Bereit.</translation>
    </message>
    <message>
        <source>Cannot run on this file: %1</source>
        <translation>Auf dieser Datei nicht ausführbar: %1</translation>
    </message>
    <message>
        <source>frames %1/%2, batch steps %3/%4</source>
        <translation>Frames %1/%2, Stapelschritte %3/%4</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Paused at %1.</source>
        <translation>Angehalten bei %1.</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>Done: %1.</source>
        <translation>Fertig: %1.</translation>
    </message>
    <message>
        <source>Ready: %1.</source>
        <translation>Bereit: %1.</translation>
    </message>
    <message>
        <source>Run to cursor</source>
        <translation>Bis zum Cursor ausführen</translation>
    </message>
    <message>
        <source>Run the frames up to the timeline cursor</source>
        <translation>Die Frames bis zum Zeitleisten-Cursor ausführen</translation>
    </message>
    <message>
        <source>A named parameter set for this pipeline; the fields it sets are bold</source>
        <translation>Ein benannter Parametersatz für diese Pipeline; die von ihm gesetzten Felder sind fett</translation>
    </message>
    <message>
        <source>No preset</source>
        <translation>Kein Preset</translation>
    </message>
    <message>
        <source>%1 (yours)</source>
        <translation>%1 (eigenes)</translation>
    </message>
    <message>
        <source>%1 (simulator)</source>
        <translation>%1 (Simulator)</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ProjectController</name>
    <message>
        <source>&amp;New project</source>
        <translation>&amp;Neues Projekt</translation>
    </message>
    <message>
        <source>Open &amp;project…</source>
        <translation>&amp;Projekt öffnen…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <source>Save project &amp;as…</source>
        <translation>Projekt speichern &amp;unter…</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>Cannot open the project</source>
        <translation>Das Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation>Ein Projekt öffnen</translation>
    </message>
    <message>
        <source>agrimap projects (*.agrimap.json *.json);;All files (*)</source>
        <translation>agrimap-Projekte (*.agrimap.json *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>Das Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Das Projekt speichern</translation>
    </message>
    <message>
        <source>agrimap projects (*.agrimap.json *.json)</source>
        <translation>agrimap-Projekte (*.agrimap.json *.json)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them first?</source>
        <translation>Das Projekt hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::RoiEditor</name>
    <message>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <source>%1 %2 [m]</source>
        <translation>%1 %2 [m]</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::SessionWorker</name>
    <message>
        <source>parameter &apos;%1&apos;: %2</source>
        <translation>Parameter „%1“: %2</translation>
    </message>
    <message>
        <source>no session</source>
        <translation>keine Sitzung</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Sprache:</translation>
    </message>
    <message>
        <source>The language changes the next time agrimap starts.</source>
        <translation>Die Sprache ändert sich beim nächsten Start von agrimap.</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::StartupScript</name>
    <message>
        <source>timed out waiting for the pipeline or the view</source>
        <translation>Zeitüberschreitung beim Warten auf Pipeline oder Ansicht</translation>
    </message>
    <message>
        <source>unknown pipeline &apos;%1&apos;</source>
        <translation>unbekannte Pipeline „%1“</translation>
    </message>
    <message>
        <source>--run: no pipeline plugin is available</source>
        <translation>--run: kein Pipeline-Plugin verfügbar</translation>
    </message>
    <message>
        <source>run stopped (%1): %2</source>
        <translation>Lauf beendet (%1): %2</translation>
    </message>
    <message>
        <source>the 3D view rendered black</source>
        <translation>die 3D-Ansicht blieb schwarz</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>--preset: pipeline &apos;%1&apos; has no preset &apos;%2&apos;</source>
        <translation>--preset: Pipeline „%1“ hat kein Preset „%2“</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::StatusPanel</name>
    <message>
        <source>frame %1/%2</source>
        <translation>Frame %1/%2</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>x %1 m, y %2 m</source>
        <translation>x %1 m, y %2 m</translation>
    </message>
    <message>
        <source>x –, y –</source>
        <translation>x –, y –</translation>
    </message>
    <message>
        <source>frame –</source>
        <translation>Frame –</translation>
    </message>
    <message>
        <source>t = –</source>
        <translation>t = –</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::StepList</name>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Läufe</translation>
    </message>
    <message>
        <source>Cache hits</source>
        <translation>Cache-Treffer</translation>
    </message>
    <message>
        <source>Last [ms]</source>
        <translation>Zuletzt [ms]</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::SweepDock</name>
    <message>
        <source>Sweep</source>
        <translation>Parameter-Sweep</translation>
    </message>
    <message>
        <source>Select a cell to see its map</source>
        <translation>Eine Zelle wählen, um ihre Karte zu sehen</translation>
    </message>
    <message>
        <source>Open s&amp;weep table...</source>
        <translation>S&amp;weep-Tabelle öffnen...</translation>
    </message>
    <message>
        <source>Open sweep table</source>
        <translation>Sweep-Tabelle öffnen</translation>
    </message>
    <message>
        <source>Sweep tables (sweep.csv *.csv)</source>
        <translation>Sweep-Tabellen (sweep.csv *.csv)</translation>
    </message>
    <message>
        <source>No map in %1</source>
        <translation>Keine Karte in %1</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::TextEditor</name>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Choose a file</source>
        <translation>Datei wählen</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::Timeline</name>
    <message>
        <source>Drag to show the frame at that time</source>
        <translation>Ziehen zeigt den Frame zu dieser Zeit</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Folgen</translation>
    </message>
    <message>
        <source>Move the cursor to each frame as the pipeline runs</source>
        <translation>Den Cursor während des Laufs zu jedem Frame bewegen</translation>
    </message>
    <message>
        <source>No time span: open a recording.</source>
        <translation>Keine Zeitspanne: eine Aufzeichnung öffnen.</translation>
    </message>
    <message>
        <source>%1 s of %2 s · frame %3 of %4</source>
        <translation>%1 s von %2 s · Frame %3 von %4</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ViewController</name>
    <message>
        <source>No frame at the cursor has run yet.</source>
        <translation>Am Cursor ist noch kein Frame gelaufen.</translation>
    </message>
    <message>
        <source>The pipeline outputs no poses: nothing to overlay.</source>
        <translation>Die Pipeline gibt keine Posen aus: nichts zu überlagern.</translation>
    </message>
    <message>
        <source>Frame %1 at %2 s: matched at x %3 m, y %4 m, yaw %5°; %6 points in magenta over the map.</source>
        <translation>Frame %1 bei %2 s: abgeglichen bei x %3 m, y %4 m, Gier %5°; %6 Punkte in Magenta über der Karte.</translation>
    </message>
</context>
</TS>
