<?xml version='1.0' encoding='utf-8'?>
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
        <source>Apply the pipeline's preset NAME before --set.</source>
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
    <message>
        <source>Lane edit %1 on %2</source>
        <translation>Spurgraph-Änderung %1 an %2</translation>
    </message>
    <message>
        <source>Loop closure added on %1</source>
        <translation>Schleifenschluss hinzugefügt auf %1</translation>
    </message>
    <message>
        <source>Loop closure rejected on %1</source>
        <translation>Schleifenschluss verworfen auf %1</translation>
    </message>
</context>
<context>
    <name>QCoreApplication</name>
    <message>
        <source>class</source>
        <translation>Klasse</translation>
    </message>
</context>
<context>
    <name>agrimap::render::VtkView</name>
    <message>
        <source>never classified</source>
        <translation>nie klassifiziert</translation>
    </message>
    <message>
        <source>unclassified</source>
        <translation>nicht klassifiziert</translation>
    </message>
    <message>
        <source>ground</source>
        <translation>Boden</translation>
    </message>
    <message>
        <source>low vegetation</source>
        <translation>niedrige Vegetation</translation>
    </message>
    <message>
        <source>medium vegetation</source>
        <translation>mittlere Vegetation</translation>
    </message>
    <message>
        <source>high vegetation</source>
        <translation>hohe Vegetation</translation>
    </message>
    <message>
        <source>building</source>
        <translation>Gebäude</translation>
    </message>
    <message>
        <source>low point</source>
        <translation>Tiefpunkt (Rauschen)</translation>
    </message>
    <message>
        <source>reserved</source>
        <translation>reserviert</translation>
    </message>
    <message>
        <source>water</source>
        <translation>Wasser</translation>
    </message>
    <message>
        <source>rail</source>
        <translation>Schiene</translation>
    </message>
    <message>
        <source>road surface</source>
        <translation>Straßenoberfläche</translation>
    </message>
    <message>
        <source>overlap</source>
        <translation>Überlappung</translation>
    </message>
    <message>
        <source>wire guard</source>
        <translation>Leitungsschutz</translation>
    </message>
    <message>
        <source>wire conductor</source>
        <translation>Leiterseil</translation>
    </message>
    <message>
        <source>transmission tower</source>
        <translation>Strommast</translation>
    </message>
    <message>
        <source>wire connector</source>
        <translation>Leitungsverbinder</translation>
    </message>
    <message>
        <source>bridge deck</source>
        <translation>Brückendeck</translation>
    </message>
    <message>
        <source>high noise</source>
        <translation>hohes Rauschen</translation>
    </message>
    <message>
        <source>intensity</source>
        <translation>Intensität</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <source>submap</source>
        <translation>Teilkarte</translation>
    </message>
    <message>
        <source>height [m]</source>
        <translation>Höhe [m]</translation>
    </message>
    <message>
        <source>grid %1</source>
        <translation>Gitter %1</translation>
    </message>
    <message>
        <source>class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>... more values</source>
        <translation>... weitere Werte</translation>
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
    <message>
        <source>Tick a stream (or click it) to show it in the 3D view</source>
        <translation>Einen Stream ankreuzen (oder anklicken), um ihn in der 3D-Ansicht zu zeigen</translation>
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
        <source>The plugin's files</source>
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
        <source>Nothing to export: tick a product's formats first.</source>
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
    <name>agrimap::workbench::ImuPlot</name>
    <message>
        <source> yaw rate [deg/s]</source>
        <translation> Gierrate [°/s]</translation>
    </message>
    <message>
        <source> |acc| [m/s²]</source>
        <translation> |Beschl.| [m/s²]</translation>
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
        <source>Keep the current run's trajectory and map as run A</source>
        <translation>Trajektorie und Karte des aktuellen Laufs als Lauf A behalten</translation>
    </message>
    <message>
        <source>Keep the current run's trajectory and map as run B</source>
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
        <translation>Keine Submaps: kein Gitter pro Frame.</translation>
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
        <translation>(kein Lauf)</translation>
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
        <source>Per-point time; in the map cloud, the time of the point's scan</source>
        <translation>Zeit pro Punkt; in der Kartenwolke die Zeit des Scans des Punktes</translation>
    </message>
    <message>
        <source>In the map cloud, the submap of the point's scan; else the ring</source>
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
        <source>The point's class (LAS classification in ASPRS colours: ground brown, vegetation green, ...; a recording's label field)</source>
        <translation>Die Klasse des Punkts (LAS-Klassifikation in ASPRS-Farben: Boden braun, Vegetation grün, ...; das Label-Feld einer Aufzeichnung)</translation>
    </message>
    <message>
        <source>Show or hide the points of each class of the selected layer</source>
        <translation>Die Punkte jeder Klasse der gewählten Ebene zeigen oder ausblenden</translation>
    </message>
    <message>
        <source>Classes</source>
        <translation>Klassen</translation>
    </message>
    <message>
        <source>The per-point field '%1' of the source (a LAS record field or extra bytes, a plant id or label)</source>
        <translation>Das Punktfeld „%1“ der Quelle (ein LAS-Datensatzfeld oder Extra-Bytes, eine Pflanzen-ID oder ein Label)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>all %1 shown</source>
        <translation>alle %1 gezeigt</translation>
    </message>
    <message>
        <source>%1 of %2 shown</source>
        <translation>%1 von %2 gezeigt</translation>
    </message>
    <message>
        <source>Show all</source>
        <translation>Alle zeigen</translation>
    </message>
    <message>
        <source>%1 %2 (%3 points)</source>
        <translation>%1 %2 (%3 Punkte)</translation>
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
    <name>agrimap::workbench::LoopTool</name>
    <message>
        <source>scan at %1 s picked: drag it where it belongs, Q / E turn it, M matches</source>
        <translation>Scan bei %1 s gewählt: an seinen Platz ziehen, Q / E dreht ihn, M gleicht ab</translation>
    </message>
    <message>
        <source>no match: %1</source>
        <translation>kein Abgleich: %1</translation>
    </message>
    <message>
        <source>matched onto the submap of %1 s, score %2: Enter accepts, Esc drops</source>
        <translation>auf die Submap von %1 s abgeglichen, Bewertung %2: Enter übernimmt, Esc verwirft</translation>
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
    <message>
        <source>no lane graph to edit: run a pipeline that makes one</source>
        <translation>kein Spurgraph zum Bearbeiten: eine Pipeline ausführen, die einen erzeugt</translation>
    </message>
    <message>
        <source>; %1 lanes re-planned in %2 ms</source>
        <translation>; %1 Spuren in %2 ms neu geplant</translation>
    </message>
    <message>
        <source>Lanes</source>
        <translation>Spuren</translation>
    </message>
    <message>
        <source>Edit the lane graph; the lanes are re-planned after every edit</source>
        <translation>Den Spurgraphen bearbeiten; die Spuren werden nach jeder Änderung neu geplant</translation>
    </message>
    <message>
        <source>Move node</source>
        <translation>Knoten verschieben</translation>
    </message>
    <message>
        <source>Add node</source>
        <translation>Knoten hinzufügen</translation>
    </message>
    <message>
        <source>Delete node</source>
        <translation>Knoten löschen</translation>
    </message>
    <message>
        <source>Add edge</source>
        <translation>Kante hinzufügen</translation>
    </message>
    <message>
        <source>Delete edge</source>
        <translation>Kante löschen</translation>
    </message>
    <message>
        <source>Split edge</source>
        <translation>Kante teilen</translation>
    </message>
    <message>
        <source>Block edge</source>
        <translation>Kante sperren</translation>
    </message>
    <message>
        <source>Edge cost</source>
        <translation>Kantenkosten</translation>
    </message>
    <message>
        <source>Start / goal</source>
        <translation>Start / Ziel</translation>
    </message>
    <message>
        <source>Drag a node (it snaps to the lane centre unless Shift is held); click to add or delete a node; click two nodes for an edge; click an edge to delete, split, block or slow it; click a start and a goal for a lane</source>
        <translation>Einen Knoten ziehen (er rastet auf der Spurmitte ein, außer bei gedrückter Umschalttaste); klicken, um einen Knoten hinzuzufügen oder zu löschen; zwei Knoten klicken für eine Kante; eine Kante klicken, um sie zu löschen, zu teilen, zu sperren oder zu verlangsamen; Start und Ziel klicken für eine Spur</translation>
    </message>
    <message>
        <source>Cost</source>
        <translation>Kosten</translation>
    </message>
    <message>
        <source>× </source>
        <translation>× </translation>
    </message>
    <message>
        <source>The factor an edge's length is weighed with (a slow lane)</source>
        <translation>Der Faktor, mit dem die Länge einer Kante gewichtet wird (eine langsame Spur)</translation>
    </message>
    <message>
        <source>Snap</source>
        <translation>Einrasten</translation>
    </message>
    <message>
        <source>A moved node snaps to the lane centre within this radius [m]</source>
        <translation>Ein verschobener Knoten rastet innerhalb dieses Radius [m] auf der Spurmitte ein</translation>
    </message>
    <message>
        <source>Loop closures</source>
        <translation>Schleifenschlüsse</translation>
    </message>
    <message>
        <source>Correct the pose graph: click a loop-closure line to reject it; click a pose to pick its scan, drag it (Q / E turn it) over where it belongs, Match, then Accept</source>
        <translation>Posengraph korrigieren: eine Schleifenschluss-Linie anklicken verwirft sie; eine Pose anklicken wählt ihren Scan, ihn an seinen Platz ziehen (Q / E dreht ihn), Abgleichen, dann Übernehmen</translation>
    </message>
    <message>
        <source>Match</source>
        <translation>Abgleichen</translation>
    </message>
    <message>
        <source>Refine the placed scan with the pipeline's scan matcher (M)</source>
        <translation>Den platzierten Scan mit dem Scan-Matcher der Pipeline verfeinern (M)</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Add the match as a loop closure and optimise the graph again (Enter)</source>
        <translation>Den Abgleich als Schleifenschluss hinzufügen und den Graphen neu optimieren (Enter)</translation>
    </message>
    <message>
        <source>loop closures: %1</source>
        <translation>Schleifenschlüsse: %1</translation>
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
        <source>parameter '%1': %2</source>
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
        <source>unknown pipeline '%1'</source>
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
        <source>--preset: pipeline '%1' has no preset '%2'</source>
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
    <name>agrimap::workbench::StreamLayers</name>
    <message>
        <source>no stream %1 in the open file</source>
        <translation>kein Stream %1 in der geöffneten Datei</translation>
    </message>
    <message>
        <source>%1 (%2) cannot be shown: agrimap has no decoder for it or it is empty</source>
        <translation>%1 (%2) kann nicht gezeigt werden: agrimap hat keinen Decoder dafür oder er ist leer</translation>
    </message>
    <message>
        <source>%1: no IMU message could be read</source>
        <translation>%1: keine IMU-Nachricht lesbar</translation>
    </message>
    <message>
        <source>%1: no transforms</source>
        <translation>%1: keine Transformationen</translation>
    </message>
    <message>
        <source>%1: a path needs a map, odom or world frame and a base_link or base_footprint frame; the transforms name %2</source>
        <translation>%1: ein Pfad braucht einen Rahmen map, odom oder world und einen Rahmen base_link oder base_footprint; die Transformationen nennen %2</translation>
    </message>
    <message>
        <source>%1: %2 -&gt; %3 could not be looked up over the recording</source>
        <translation>%1: %2 -&gt; %3 ließ sich über die Aufnahme nicht nachschlagen</translation>
    </message>
    <message>
        <source>%1 is a %2 stream: clouds, laser scans, odometry and TF paths and IMU plots are shown</source>
        <translation>%1 ist ein %2-Stream: gezeigt werden Punktwolken, Laserscans, Odometrie- und TF-Pfade sowie IMU-Diagramme</translation>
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
        <source>Frame %1 at %2 s: matched at x %3 m, y %4 m, yaw %5°; %6 points in cyan over the map.</source>
        <translation>Frame %1 bei %2 s: eingepasst bei x %3 m, y %4 m, Gier %5°; %6 Punkte in Cyan über der Karte.</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ViewPanel</name>
    <message>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <source>Show the whole scene, looking obliquely from the south</source>
        <translation>Die ganze Szene zeigen, schräg von Süden gesehen</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Oben</translation>
    </message>
    <message>
        <source>Look straight down, x to the right and y up</source>
        <translation>Senkrecht nach unten blicken, x nach rechts und y nach oben</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Gitter</translation>
    </message>
    <message>
        <source>A ground grid under the scene; its spacing is written bottom left</source>
        <translation>Ein Bodengitter unter der Szene; sein Abstand steht unten links</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Messen</translation>
    </message>
    <message>
        <source>Click two points to measure the distance between them</source>
        <translation>Zwei Punkte anklicken, um ihren Abstand zu messen</translation>
    </message>
    <message>
        <source>Measure: click the first point</source>
        <translation>Messen: ersten Punkt anklicken</translation>
    </message>
    <message>
        <source>Click a point in the view to see its coordinates and attributes</source>
        <translation>Einen Punkt in der Ansicht anklicken, um seine Koordinaten und Attribute zu sehen</translation>
    </message>
    <message>
        <source>x %1  y %2  z %3 m</source>
        <translation>x %1  y %2  z %3 m</translation>
    </message>
    <message>
        <source>CRS</source>
        <translation>KBS</translation>
    </message>
    <message>
        <source>%1 E %2  N %3  H %4</source>
        <translation>%1 O %2  N %3  H %4</translation>
    </message>
    <message>
        <source>intensity %1</source>
        <translation>Intensität %1</translation>
    </message>
    <message>
        <source>ring %1</source>
        <translation>Ring %1</translation>
    </message>
    <message>
        <source>time %1 s</source>
        <translation>Zeit %1 s</translation>
    </message>
    <message>
        <source>class %1%2</source>
        <translation>Klasse %1%2</translation>
    </message>
    <message>
        <source>instance %1</source>
        <translation>Instanz %1</translation>
    </message>
    <message>
        <source>rgb %1 %2 %3</source>
        <translation>RGB %1 %2 %3</translation>
    </message>
    <message>
        <source>no point under the cursor</source>
        <translation>kein Punkt unter dem Zeiger</translation>
    </message>
    <message>
        <source>Measure: no point under the cursor, click on a point</source>
        <translation>Messen: kein Punkt unter dem Zeiger, auf einen Punkt klicken</translation>
    </message>
    <message>
        <source>Measure: click the second point</source>
        <translation>Messen: zweiten Punkt anklicken</translation>
    </message>
    <message>
        <source>distance %1 m   horizontal %2 m   height difference %3 m</source>
        <translation>Abstand %1 m   horizontal %2 m   Höhenunterschied %3 m</translation>
    </message>
</context>
<context>
    <name>plugins</name>
    <message>
        <source>AF-PCP SLAM</source>
        <translation>AF-PCP SLAM</translation>
    </message>
    <message>
        <source>AF-PCP SLAM (height-band projection of a 16-ring LiDAR, odometry deskew) and its Cartographer 2D control group.</source>
        <translation>AF-PCP SLAM (Höhenband-Projektion eines 16-Ring-LiDAR, Entzerrung per Odometrie) und seine Cartographer-2D-Kontrollgruppe.</translation>
    </message>
    <message>
        <source>The afpcp greenhouse paper's SLAM: height-band ROI, odometry deskew and adaptive vertical projection of a multi-ring cloud, then Cartographer-style local and global SLAM.</source>
        <translation>Das SLAM aus dem afpcp-Gewächshaus-Paper: Höhenband-ROI, Entzerrung per Odometrie und adaptive vertikale Projektion einer Mehrring-Punktwolke, danach lokales und globales SLAM im Stil von Cartographer.</translation>
    </message>
    <message>
        <source>The multi-ring LiDAR sweeps (x y z intensity ring time).</source>
        <translation>Die Umläufe des Mehrring-LiDAR (x y z intensity ring time).</translation>
    </message>
    <message>
        <source>Wheel odometry (odom -&gt; base_link): the motion prior, and the deskew poses.</source>
        <translation>Rad-Odometrie (odom -&gt; base_link): der Bewegungsprior und die Posen für die Entzerrung.</translation>
    </message>
    <message>
        <source>ROI filter</source>
        <translation>ROI-Filter</translation>
    </message>
    <message>
        <source>Motion deskew</source>
        <translation>Bewegungsentzerrung</translation>
    </message>
    <message>
        <source>Vertical projection</source>
        <translation>Vertikale Projektion</translation>
    </message>
    <message>
        <source>Local SLAM</source>
        <translation>Lokales SLAM</translation>
    </message>
    <message>
        <source>Global SLAM</source>
        <translation>Globales SLAM</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>Karte</translation>
    </message>
    <message>
        <source>Sensor height</source>
        <translation>Sensorhöhe</translation>
    </message>
    <message>
        <source>LiDAR origin above base_link (the floor); heights are measured from there.</source>
        <translation>LiDAR-Ursprung über base_link (dem Boden); Höhen werden von dort gemessen.</translation>
    </message>
    <message>
        <source>Height band</source>
        <translation>Höhenband</translation>
    </message>
    <message>
        <source>Keep only points between min_height and max_height (AF-PCP); the control group keeps every height.</source>
        <translation>Nur Punkte zwischen min_height und max_height behalten (AF-PCP); die Kontrollgruppe behält alle Höhen.</translation>
    </message>
    <message>
        <source>Minimum height</source>
        <translation>Min. Höhe</translation>
    </message>
    <message>
        <source>Lowest point kept, above the floor (paper: 0.5).</source>
        <translation>Niedrigster behaltener Punkt über dem Boden (Paper: 0.5).</translation>
    </message>
    <message>
        <source>Maximum height</source>
        <translation>Max. Höhe</translation>
    </message>
    <message>
        <source>Highest point kept, above the floor (paper: 1.5).</source>
        <translation>Höchster behaltener Punkt über dem Boden (Paper: 1.5).</translation>
    </message>
    <message>
        <source>Minimum range</source>
        <translation>Min. Reichweite</translation>
    </message>
    <message>
        <source>Closer points (horizontal range from the sensor) are dropped.</source>
        <translation>Nähere Punkte (horizontale Entfernung vom Sensor) werden verworfen.</translation>
    </message>
    <message>
        <source>Maximum range</source>
        <translation>Max. Reichweite</translation>
    </message>
    <message>
        <source>Farther points (horizontal range from the sensor) are dropped.</source>
        <translation>Fernere Punkte (horizontale Entfernung vom Sensor) werden verworfen.</translation>
    </message>
    <message>
        <source>Rings</source>
        <translation>Ringe</translation>
    </message>
    <message>
        <source>'all' rings (AF-PCP) or only the ring nearest 0 deg elevation, what a 2D laser at sensor height sees (control group).</source>
        <translation>'all' Ringe (AF-PCP) oder nur der Ring nächst 0 deg Elevation – das, was ein 2D-Laser in Sensorhöhe sieht (Kontrollgruppe).</translation>
    </message>
    <message>
        <source>Move every point into the base frame at the sweep start with linearly interpolated wheel odometry (formulas 5-6b).</source>
        <translation>Jeden Punkt mit linear interpolierter Rad-Odometrie in den Basis-Frame zum Umlaufbeginn verschieben (Formeln 5-6b).</translation>
    </message>
    <message>
        <source>Scan time</source>
        <translation>Scan-Dauer</translation>
    </message>
    <message>
        <source>Duration of one sweep (paper: 0.1); odometry must cover it.</source>
        <translation>Dauer eines Umlaufs (Paper: 0.1); die Odometrie muss ihn abdecken.</translation>
    </message>
    <message>
        <source>Angular bins</source>
        <translation>Winkel-Bins</translation>
    </message>
    <message>
        <source>Bins of the vertical projection over 360 deg (formula 4, paper: 1800).</source>
        <translation>Bins der vertikalen Projektion über 360 deg (Formel 4, Paper: 1800).</translation>
    </message>
    <message>
        <source>Submap resolution</source>
        <translation>Teilkarten-Auflösung</translation>
    </message>
    <message>
        <source>Cell size of the local submaps.</source>
        <translation>Zellgröße der lokalen Teilkarten.</translation>
    </message>
    <message>
        <source>Scan voxel size</source>
        <translation>Scan-Voxelgröße</translation>
    </message>
    <message>
        <source>Scan points are merged per voxel before matching and insertion; 0 keeps all.</source>
        <translation>Scanpunkte werden vor Matching und Einfügen je Voxel zusammengefasst; 0 behält alle.</translation>
    </message>
    <message>
        <source>Hit probability</source>
        <translation>Treffer-Wahrsch.</translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell (odds multiply on later hits).</source>
        <translation>Belegung, die ein Treffer einer unbekannten Zelle gibt (Odds multiplizieren sich bei weiteren Treffern).</translation>
    </message>
    <message>
        <source>Miss probability</source>
        <translation>Fehl-Wahrsch.</translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell (odds multiply on later misses).</source>
        <translation>Belegung, die ein Fehlschlag einer unbekannten Zelle gibt (Odds multiplizieren sich bei weiteren Fehlschlägen).</translation>
    </message>
    <message>
        <source>Scans per submap</source>
        <translation>Scans je Teilkarte</translation>
    </message>
    <message>
        <source>Insertions into a submap before the next one starts; two are active.</source>
        <translation>Einfügungen in eine Teilkarte, bevor die nächste beginnt; zwei sind aktiv.</translation>
    </message>
    <message>
        <source>Missing-data ray</source>
        <translation>Strahl ohne Echo</translation>
    </message>
    <message>
        <source>Free-space ray inserted for a beam without a return; 0 inserts none.</source>
        <translation>Freiraum-Strahl, der für einen Strahl ohne Echo eingefügt wird; 0 fügt keinen ein.</translation>
    </message>
    <message>
        <source>Odometry prior</source>
        <translation>Odometrie-Prior</translation>
    </message>
    <message>
        <source>Predict each pose with the odometry motion since the previous frame.</source>
        <translation>Jede Pose mit der Odometrie-Bewegung seit dem vorigen Frame vorhersagen.</translation>
    </message>
    <message>
        <source>Real-time correlative matching</source>
        <translation>Echtzeit-CSM</translation>
    </message>
    <message>
        <source>Search a window around the prediction before the Ceres refinement.</source>
        <translation>Ein Fenster um die Vorhersage vor der Ceres-Verfeinerung durchsuchen.</translation>
    </message>
    <message>
        <source>Branch-and-bound window search</source>
        <translation>Branch-and-Bound-Suche</translation>
    </message>
    <message>
        <source>Search the correlative window exactly by branch and bound on precomputed max grids (for wide windows, e.g. scan-only logs); the match, not the prediction, then anchors the Ceres translation term.</source>
        <translation>Das Korrelationsfenster exakt per Branch and Bound auf vorberechneten Max-Gittern durchsuchen (für große Fenster, z. B. reine Scan-Logs); dann verankert das Matching-Ergebnis, nicht die Vorhersage, den Ceres-Translationsterm.</translation>
    </message>
    <message>
        <source>Match score</source>
        <translation>Matching-Score</translation>
    </message>
    <message>
        <source>What the scan matchers score a point by: the cell's 'probability' (Cartographer), or a 'likelihood' field of the distance to the nearest occupied cell (Olson), for logs that keep only a scan every 0.5-1 m.</source>
        <translation>Wonach die Scan-Matcher einen Punkt bewerten: die 'probability' der Zelle (Cartographer) oder ein 'likelihood'-Feld über den Abstand zur nächsten belegten Zelle (Olson), für Logs, die nur alle 0.5-1 m einen Scan behalten.</translation>
    </message>
    <message>
        <source>Likelihood sigma</source>
        <translation>Likelihood-Sigma</translation>
    </message>
    <message>
        <source>Standard deviation of the likelihood field around occupied cells. About the gap between neighbouring beams 9 m away (0.15 m for 1 deg beams, 0.075 m for 0.5 deg): a wall seen at a glancing angle is a row of isolated hits, and a narrower field leaves the gaps scoring nothing.</source>
        <translation>Standardabweichung des Likelihood-Felds um belegte Zellen. Etwa der Abstand benachbarter Strahlen in 9 m Entfernung (0.15 m bei 1-deg-Strahlen, 0.075 m bei 0.5 deg): Eine streifend gesehene Wand ist eine Reihe einzelner Treffer, und ein schmaleres Feld lässt die Lücken ohne Score.</translation>
    </message>
    <message>
        <source>Likelihood unknown score</source>
        <translation>Likelihood-Score unbek.</translation>
    </message>
    <message>
        <source>Score of a point in space the submap has not seen as free (free space scores 0): keeps scans from being pulled back into the mapped area.</source>
        <translation>Score eines Punkts in einem Bereich, den die Teilkarte nicht als frei gesehen hat (Freiraum zählt 0): verhindert, dass Scans in den kartierten Bereich zurückgezogen werden.</translation>
    </message>
    <message>
        <source>Beam conflict share</source>
        <translation>Strahlkonflikt-Anteil</translation>
    </message>
    <message>
        <source>With branch and bound: when more than this share of a matched scan's beams would pass through walls of the submap, search for other poses and keep the one with the best score times free share; 1 turns it off.</source>
        <translation>Mit Branch and Bound: Wenn mehr als dieser Anteil der Strahlen eines gematchten Scans durch Wände der Teilkarte ginge, nach anderen Posen suchen und die mit dem besten Produkt aus Score und Freianteil behalten; 1 schaltet dies ab.</translation>
    </message>
    <message>
        <source>Conflict alternatives</source>
        <translation>Konflikt-Alternativen</translation>
    </message>
    <message>
        <source>How many other poses that search tries (each outside 0.3 m / 10 deg of the ones before).</source>
        <translation>Wie viele andere Posen diese Suche probiert (jede außerhalb von 0.3 m / 10 deg der vorherigen).</translation>
    </message>
    <message>
        <source>CSM linear window</source>
        <translation>CSM-Linearfenster</translation>
    </message>
    <message>
        <source>Half size of the correlative search in x and y.</source>
        <translation>Halbe Größe der Korrelationssuche in x und y.</translation>
    </message>
    <message>
        <source>CSM angular window</source>
        <translation>CSM-Winkelfenster</translation>
    </message>
    <message>
        <source>Half size of the correlative search in yaw.</source>
        <translation>Halbe Größe der Korrelationssuche im Gierwinkel.</translation>
    </message>
    <message>
        <source>CSM translation cost</source>
        <translation>CSM-Translationskosten</translation>
    </message>
    <message>
        <source>Score penalty per metre away from the prediction.</source>
        <translation>Score-Abzug pro Meter Abstand von der Vorhersage.</translation>
    </message>
    <message>
        <source>CSM rotation cost</source>
        <translation>CSM-Rotationskosten</translation>
    </message>
    <message>
        <source>Score penalty per radian away from the prediction.</source>
        <translation>Score-Abzug pro Radiant Abstand von der Vorhersage.</translation>
    </message>
    <message>
        <source>Occupied-space weight</source>
        <translation>Gewicht belegter Raum</translation>
    </message>
    <message>
        <source>Weight of the occupied-space cost (bicubic grid).</source>
        <translation>Gewicht der Kosten für belegten Raum (bikubisches Gitter).</translation>
    </message>
    <message>
        <source>Translation weight</source>
        <translation>Translationsgewicht</translation>
    </message>
    <message>
        <source>Weight pulling x, y towards the odometry prediction.</source>
        <translation>Gewicht, das x, y zur Odometrie-Vorhersage zieht.</translation>
    </message>
    <message>
        <source>Rotation weight</source>
        <translation>Rotationsgewicht</translation>
    </message>
    <message>
        <source>Weight pulling yaw towards the correlative result.</source>
        <translation>Gewicht, das den Gierwinkel zum Korrelationsergebnis zieht.</translation>
    </message>
    <message>
        <source>Ceres iterations</source>
        <translation>Ceres-Iterationen</translation>
    </message>
    <message>
        <source>Maximum iterations of the Ceres scan matcher.</source>
        <translation>Maximale Iterationen des Ceres-Scan-Matchers.</translation>
    </message>
    <message>
        <source>Motion filter distance</source>
        <translation>Bewegungsfilter Distanz</translation>
    </message>
    <message>
        <source>A scan is inserted when the robot moved farther since the last insertion.</source>
        <translation>Ein Scan wird eingefügt, wenn der Roboter sich seit dem letzten Einfügen weiter bewegt hat.</translation>
    </message>
    <message>
        <source>Motion filter angle</source>
        <translation>Bewegungsfilter Winkel</translation>
    </message>
    <message>
        <source>A scan is inserted when the robot turned more since the last insertion.</source>
        <translation>Ein Scan wird eingefügt, wenn der Roboter sich seit dem letzten Einfügen stärker gedreht hat.</translation>
    </message>
    <message>
        <source>Motion filter time</source>
        <translation>Bewegungsfilter Zeit</translation>
    </message>
    <message>
        <source>A scan is inserted when this long has passed since the last insertion.</source>
        <translation>Ein Scan wird eingefügt, wenn seit dem letzten Einfügen so viel Zeit vergangen ist.</translation>
    </message>
    <message>
        <source>Loop closure</source>
        <translation>Schleifenschluss</translation>
    </message>
    <message>
        <source>Search loop closures by branch and bound; off only assembles local SLAM.</source>
        <translation>Schleifenschlüsse per Branch and Bound suchen; aus setzt nur das lokale SLAM zusammen.</translation>
    </message>
    <message>
        <source>Loop minimum score</source>
        <translation>Min. Schleifen-Score</translation>
    </message>
    <message>
        <source>Mean probability of the matched points a loop closure needs.</source>
        <translation>Mittlere Wahrscheinlichkeit der gematchten Punkte, die ein Schleifenschluss braucht.</translation>
    </message>
    <message>
        <source>Loop linear window</source>
        <translation>Schleife Linearfenster</translation>
    </message>
    <message>
        <source>Half size of the loop-closure search in x and y.</source>
        <translation>Halbe Größe der Schleifenschluss-Suche in x und y.</translation>
    </message>
    <message>
        <source>Loop angular window</source>
        <translation>Schleife Winkelfenster</translation>
    </message>
    <message>
        <source>Half size of the loop-closure search in yaw.</source>
        <translation>Halbe Größe der Schleifenschluss-Suche im Gierwinkel.</translation>
    </message>
    <message>
        <source>Loop search distance</source>
        <translation>Schleife Suchdistanz</translation>
    </message>
    <message>
        <source>Submaps whose origin is farther from the node are not searched.</source>
        <translation>Teilkarten, deren Ursprung weiter vom Knoten entfernt ist, werden nicht durchsucht.</translation>
    </message>
    <message>
        <source>Branch-and-bound depth</source>
        <translation>Branch-and-Bound-Tiefe</translation>
    </message>
    <message>
        <source>Levels of the precomputed max grids.</source>
        <translation>Ebenen der vorberechneten Max-Gitter.</translation>
    </message>
    <message>
        <source>Loop node stride</source>
        <translation>Schleife Knotenschritt</translation>
    </message>
    <message>
        <source>Only every n-th node is matched against finished submaps.</source>
        <translation>Nur jeder n-te Knoten wird gegen fertige Teilkarten gematcht.</translation>
    </message>
    <message>
        <source>Loop search rounds</source>
        <translation>Schleife Suchrunden</translation>
    </message>
    <message>
        <source>Search, optimise, and search again from the optimised poses, until a round finds nothing new or this many rounds ran.</source>
        <translation>Suchen, optimieren und von den optimierten Posen erneut suchen, bis eine Runde nichts Neues findet oder so viele Runden gelaufen sind.</translation>
    </message>
    <message>
        <source>Constraint translation weight</source>
        <translation>Constr.-Transl.-Gewicht</translation>
    </message>
    <message>
        <source>Square root information of constraint translations.</source>
        <translation>Quadratwurzel-Information der Constraint-Translationen.</translation>
    </message>
    <message>
        <source>Constraint rotation weight</source>
        <translation>Constr.-Rot.-Gewicht</translation>
    </message>
    <message>
        <source>Square root information of constraint rotations.</source>
        <translation>Quadratwurzel-Information der Constraint-Rotationen.</translation>
    </message>
    <message>
        <source>Huber scale</source>
        <translation>Huber-Skala</translation>
    </message>
    <message>
        <source>Scale of the Huber loss on loop-closure residuals.</source>
        <translation>Skala des Huber-Loss auf Schleifenschluss-Residuen.</translation>
    </message>
    <message>
        <source>Optimisation iterations</source>
        <translation>Optim.-Iterationen</translation>
    </message>
    <message>
        <source>Ceres iterations of the sparse pose adjustment.</source>
        <translation>Ceres-Iterationen der Sparse Pose Adjustment.</translation>
    </message>
    <message>
        <source>Map resolution</source>
        <translation>Kartenauflösung</translation>
    </message>
    <message>
        <source>Cell size of the final occupancy grid.</source>
        <translation>Zellgröße des endgültigen Belegungsgitters.</translation>
    </message>
    <message>
        <source>Map hit probability</source>
        <translation>Karte Treffer-Wahrsch.</translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell of the final map (one hit makes it occupied under Nav2's 0.65).</source>
        <translation>Belegung, die ein Treffer einer unbekannten Zelle der endgültigen Karte gibt (ein Treffer macht sie unter Nav2s 0.65 belegt).</translation>
    </message>
    <message>
        <source>Map miss probability</source>
        <translation>Karte Fehl-Wahrsch.</translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell of the final map (four misses make it free under Nav2's 0.196).</source>
        <translation>Belegung, die ein Fehlschlag einer unbekannten Zelle der endgültigen Karte gibt (vier Fehlschläge machen sie unter Nav2s 0.196 frei).</translation>
    </message>
    <message>
        <source>Cartographer 2D (control group)</source>
        <translation>Cartographer 2D (Kontrollgruppe)</translation>
    </message>
    <message>
        <source>The paper's control group: the same SLAM on the single horizontal ring of the cloud, no height band, no deskew.</source>
        <translation>Die Kontrollgruppe des Papers: dasselbe SLAM auf dem einzelnen horizontalen Ring der Punktwolke, ohne Höhenband, ohne Entzerrung.</translation>
    </message>
    <message>
        <source>Cartographer 2D (laser scans)</source>
        <translation>Cartographer 2D (Laserscans)</translation>
    </message>
    <message>
        <source>Local and global SLAM of AF-PCP / Cartographer 2D on a planar LaserScan stream; odometry is used when the recording has it.</source>
        <translation>Lokales und globales SLAM von AF-PCP / Cartographer 2D auf einem planaren LaserScan-Strom; Odometrie wird genutzt, wenn die Aufzeichnung sie enthält.</translation>
    </message>
    <message>
        <source>The planar laser scans.</source>
        <translation>Die planaren Laserscans.</translation>
    </message>
    <message>
        <source>agrisim scene simulator</source>
        <translation>agrisim Szenensimulator</translation>
    </message>
    <message>
        <source>Ray-cast agricultural scenes (Embree) written as real recordings with ground truth.</source>
        <translation>Per Raycasting (Embree) simulierte Agrarszenen, geschrieben als echte Aufzeichnungen mit Ground Truth.</translation>
    </message>
    <message>
        <source>Simulated greenhouse</source>
        <translation>Simuliertes Gewächshaus</translation>
    </message>
    <message>
        <source>The afpcp paper's greenhouse: three suspended-crop rows, a 16-ring LiDAR on a differential-drive robot driving every aisle; writes a ROS 1 bag, the true trajectory and the scene.</source>
        <translation>Das Gewächshaus aus dem afpcp-Paper: drei Reihen hängender Kulturen, ein 16-Ring-LiDAR auf einem Roboter mit Differentialantrieb, der jeden Gang abfährt; schreibt ein ROS-1-Bag, die wahre Trajektorie und die Szene.</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simulieren</translation>
    </message>
    <message>
        <source>Crop rows</source>
        <translation>Pflanzenreihen</translation>
    </message>
    <message>
        <source>Number of suspended-crop rows.</source>
        <translation>Anzahl der Reihen hängender Kulturen.</translation>
    </message>
    <message>
        <source>Row length</source>
        <translation>Reihenlänge</translation>
    </message>
    <message>
        <source>First to last leaf of a row.</source>
        <translation>Erstes bis letztes Blatt einer Reihe.</translation>
    </message>
    <message>
        <source>Row height</source>
        <translation>Reihenhöhe</translation>
    </message>
    <message>
        <source>Top of the canopy.</source>
        <translation>Oberkante des Bestands.</translation>
    </message>
    <message>
        <source>Row spacing</source>
        <translation>Reihenabstand</translation>
    </message>
    <message>
        <source>Row centre to row centre.</source>
        <translation>Reihenmitte zu Reihenmitte.</translation>
    </message>
    <message>
        <source>Plant pitch</source>
        <translation>Pflanzabstand</translation>
    </message>
    <message>
        <source>Nominal plant-set spacing.</source>
        <translation>Nomineller Abstand der Pflanzgruppen.</translation>
    </message>
    <message>
        <source>Row gap</source>
        <translation>Reihenlücke</translation>
    </message>
    <message>
        <source>Empty gap between plant sets.</source>
        <translation>Leere Lücke zwischen Pflanzgruppen.</translation>
    </message>
    <message>
        <source>Canopy width</source>
        <translation>Bestandsbreite</translation>
    </message>
    <message>
        <source>Canopy across the row.</source>
        <translation>Bestand quer zur Reihe.</translation>
    </message>
    <message>
        <source>Leaf area density</source>
        <translation>Blattflächendichte</translation>
    </message>
    <message>
        <source>Leaf area per canopy volume; the afpcp paper uses 2.945 to 5.301.</source>
        <translation>Blattfläche pro Bestandsvolumen; das afpcp-Paper nutzt 2.945 bis 5.301.</translation>
    </message>
    <message>
        <source>Leaf area</source>
        <translation>Blattfläche</translation>
    </message>
    <message>
        <source>Mean area of one leaf.</source>
        <translation>Mittlere Fläche eines Blatts.</translation>
    </message>
    <message>
        <source>LiDAR rings</source>
        <translation>LiDAR-Ringe</translation>
    </message>
    <message>
        <source>Rings over -15..+15 deg.</source>
        <translation>Ringe über -15..+15 deg.</translation>
    </message>
    <message>
        <source>Azimuth steps</source>
        <translation>Azimutschritte</translation>
    </message>
    <message>
        <source>Firings per turn.</source>
        <translation>Messungen pro Umdrehung.</translation>
    </message>
    <message>
        <source>LiDAR rate</source>
        <translation>LiDAR-Rate</translation>
    </message>
    <message>
        <source>Turns per second.</source>
        <translation>Umdrehungen pro Sekunde.</translation>
    </message>
    <message>
        <source>Range noise</source>
        <translation>Entfernungsrauschen</translation>
    </message>
    <message>
        <source>Std of the range error.</source>
        <translation>Std.-Abw. des Entfernungsfehlers.</translation>
    </message>
    <message>
        <source>LiDAR above the floor.</source>
        <translation>LiDAR über dem Boden.</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Constant driving speed.</source>
        <translation>Konstante Fahrgeschwindigkeit.</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Driving time; 0 drives every aisle.</source>
        <translation>Fahrzeit; 0 fährt jeden Gang ab.</translation>
    </message>
    <message>
        <source>Left wheel error</source>
        <translation>Fehler linkes Rad</translation>
    </message>
    <message>
        <source>Relative radius error of the left wheel.</source>
        <translation>Relativer Radiusfehler des linken Rads.</translation>
    </message>
    <message>
        <source>Right wheel error</source>
        <translation>Fehler rechtes Rad</translation>
    </message>
    <message>
        <source>Relative radius error of the right wheel.</source>
        <translation>Relativer Radiusfehler des rechten Rads.</translation>
    </message>
    <message>
        <source>Wheel slip</source>
        <translation>Radschlupf</translation>
    </message>
    <message>
        <source>Relative speed noise per wheel.</source>
        <translation>Relatives Geschwindigkeitsrauschen je Rad.</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <source>Same seed, same bytes.</source>
        <translation>Gleicher Seed, gleiche Bytes.</translation>
    </message>
    <message>
        <source>Bag compression</source>
        <translation>Bag-Kompression</translation>
    </message>
    <message>
        <source>Chunk compression.</source>
        <translation>Chunk-Kompression.</translation>
    </message>
    <message>
        <source>Simulated orchard row</source>
        <translation>Simulierte Obstbaumreihe</translation>
    </message>
    <message>
        <source>Apple or vineyard rows either side of a lane, a planar laser at 0.4 or 1.2 m, optional noisy odometry; writes a ROS 1 bag and the true trajectory.</source>
        <translation>Apfel- oder Rebreihen beiderseits einer Fahrgasse, ein planarer Laser auf 0.4 oder 1.2 m, optional verrauschte Odometrie; schreibt ein ROS-1-Bag und die wahre Trajektorie.</translation>
    </message>
    <message>
        <source>Crop</source>
        <translation>Kultur</translation>
    </message>
    <message>
        <source>Apple orchard or vineyard.</source>
        <translation>Apfelplantage oder Weinberg.</translation>
    </message>
    <message>
        <source>The paper drives 16 or 32 m.</source>
        <translation>Das Paper fährt 16 oder 32 m.</translation>
    </message>
    <message>
        <source>Lane width</source>
        <translation>Fahrgassenbreite</translation>
    </message>
    <message>
        <source>Plant spacing</source>
        <translation>Pflanzabstand</translation>
    </message>
    <message>
        <source>Along the row.</source>
        <translation>Entlang der Reihe.</translation>
    </message>
    <message>
        <source>Missing plants</source>
        <translation>Fehlpflanzen</translation>
    </message>
    <message>
        <source>Share of gaps.</source>
        <translation>Anteil der Lücken.</translation>
    </message>
    <message>
        <source>Laser height</source>
        <translation>Laserhöhe</translation>
    </message>
    <message>
        <source>0.4 m sees trunks, 1.2 m the canopy (the paper's two mountings).</source>
        <translation>0.4 m sieht Stämme, 1.2 m den Bestand (die zwei Montagehöhen des Papers).</translation>
    </message>
    <message>
        <source>Field of view</source>
        <translation>Sichtfeld</translation>
    </message>
    <message>
        <source>SICK TiM310: 270 deg.</source>
        <translation>SICK TiM310: 270 deg.</translation>
    </message>
    <message>
        <source>Angular step</source>
        <translation>Winkelschritt</translation>
    </message>
    <message>
        <source>Between beams.</source>
        <translation>Zwischen den Strahlen.</translation>
    </message>
    <message>
        <source>Scan rate</source>
        <translation>Scanrate</translation>
    </message>
    <message>
        <source>Scans per second.</source>
        <translation>Scans pro Sekunde.</translation>
    </message>
    <message>
        <source>TiM310: 4 m.</source>
        <translation>TiM310: 4 m.</translation>
    </message>
    <message>
        <source>Record odometry</source>
        <translation>Odometrie aufzeichnen</translation>
    </message>
    <message>
        <source>Also record noisy wheel odometry on /odom.</source>
        <translation>Zusätzlich verrauschte Rad-Odometrie auf /odom aufzeichnen.</translation>
    </message>
    <message>
        <source>Simulated maize field</source>
        <translation>Simuliertes Maisfeld</translation>
    </message>
    <message>
        <source>The semantic-LOAM paper's maize field: rows at 20-95 days of growth on uneven ground, a tilted 32-ring LiDAR at 1.2 m driving the lanes at 0.5 m/s, leaves swaying in the wind; writes a ROS 1 bag whose points carry their true class and plant id, the GNSS-like true trajectory and the scene.</source>
        <translation>Das Maisfeld aus dem Semantic-LOAM-Paper: Reihen mit 20-95 Tagen Wachstum auf unebenem Boden, ein geneigtes 32-Ring-LiDAR auf 1.2 m, das die Fahrgassen mit 0.5 m/s abfährt, Blätter, die im Wind schwanken; schreibt ein ROS-1-Bag, dessen Punkte ihre wahre Klasse und Pflanzen-ID tragen, die GNSS-artige wahre Trajektorie und die Szene.</translation>
    </message>
    <message>
        <source>Growth stage</source>
        <translation>Wachstumsstadium</translation>
    </message>
    <message>
        <source>Days after sowing: mean plant height 0.40 / 0.73 / 0.82 / 2.12 m.</source>
        <translation>Tage nach der Aussaat: mittlere Pflanzenhöhe 0.40 / 0.73 / 0.82 / 2.12 m.</translation>
    </message>
    <message>
        <source>Maize rows</source>
        <translation>Maisreihen</translation>
    </message>
    <message>
        <source>Number of rows.</source>
        <translation>Anzahl der Reihen.</translation>
    </message>
    <message>
        <source>Along the rows.</source>
        <translation>Entlang der Reihen.</translation>
    </message>
    <message>
        <source>Headland</source>
        <translation>Vorgewende</translation>
    </message>
    <message>
        <source>Bare ground beyond the row ends and the outer rows.</source>
        <translation>Kahler Boden jenseits der Reihenenden und der äußeren Reihen.</translation>
    </message>
    <message>
        <source>Slope along rows</source>
        <translation>Gefälle längs</translation>
    </message>
    <message>
        <source>dz/dx of the ground.</source>
        <translation>dz/dx des Bodens.</translation>
    </message>
    <message>
        <source>Slope across rows</source>
        <translation>Gefälle quer</translation>
    </message>
    <message>
        <source>dz/dy of the ground.</source>
        <translation>dz/dy des Bodens.</translation>
    </message>
    <message>
        <source>Bumps</source>
        <translation>Unebenheiten</translation>
    </message>
    <message>
        <source>Bumps and hollows per 100 m2.</source>
        <translation>Buckel und Mulden pro 100 m2.</translation>
    </message>
    <message>
        <source>Bump height</source>
        <translation>Buckelhöhe</translation>
    </message>
    <message>
        <source>Mean bump amplitude.</source>
        <translation>Mittlere Buckelamplitude.</translation>
    </message>
    <message>
        <source>Wind sway</source>
        <translation>Windbewegung</translation>
    </message>
    <message>
        <source>Leaf-tip sway amplitude.</source>
        <translation>Schwingungsamplitude der Blattspitzen.</translation>
    </message>
    <message>
        <source>LiDAR tilt</source>
        <translation>LiDAR-Neigung</translation>
    </message>
    <message>
        <source>Mounting pitch; down is negative.</source>
        <translation>Montage-Nickwinkel; nach unten ist negativ.</translation>
    </message>
    <message>
        <source>LiDAR above the ground.</source>
        <translation>LiDAR über dem Boden.</translation>
    </message>
    <message>
        <source>Firings per turn (RS-LiDAR-32: 1800 at 10 Hz).</source>
        <translation>Messungen pro Umdrehung (RS-LiDAR-32: 1800 bei 10 Hz).</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>Durchfahrten</translation>
    </message>
    <message>
        <source>Lanes driven (the middle ones).</source>
        <translation>Befahrene Fahrgassen (die mittleren).</translation>
    </message>
    <message>
        <source>Driving time; 0 drives every pass.</source>
        <translation>Fahrzeit; 0 fährt jede Durchfahrt ab.</translation>
    </message>
    <message>
        <source>GNSS rate</source>
        <translation>GNSS-Rate</translation>
    </message>
    <message>
        <source>Ground-truth pose rate.</source>
        <translation>Rate der Ground-Truth-Posen.</translation>
    </message>
    <message>
        <source>GNSS noise</source>
        <translation>GNSS-Rauschen</translation>
    </message>
    <message>
        <source>Std of the ground-truth position.</source>
        <translation>Std.-Abw. der Ground-Truth-Position.</translation>
    </message>
    <message>
        <source>Simulated UAV orchard survey</source>
        <translation>Simulierte UAV-Obstanlagen-Befliegung</translation>
    </message>
    <message>
        <source>The UAV lane-mapping paper's berry field or apple orchard as a photogrammetry-like coloured cloud (LAS 1.4 in a projected CRS) with missing plants, grass, overarching branches and trellis poles, plus its references: pole positions, a label raster and the centre lanes.</source>
        <translation>Das Beerenfeld oder die Apfelplantage aus dem UAV-Fahrgassen-Paper als photogrammetrieartige farbige Punktwolke (LAS 1.4 in einem projizierten CRS) mit Fehlpflanzen, Gras, überhängenden Ästen und Spaliersäulen, dazu ihre Referenzen: Säulenpositionen, ein Label-Raster und die Fahrgassenmitten.</translation>
    </message>
    <message>
        <source>Mixed berries or apple trees.</source>
        <translation>Gemischte Beeren oder Apfelbäume.</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>Area of the rows (1.6 ha berry field).</source>
        <translation>Fläche der Reihen (1.6 ha Beerenfeld).</translation>
    </message>
    <message>
        <source>0: 2.0 m berry, 4.5 m apple.</source>
        <translation>0: 2.0 m Beeren, 4.5 m Apfel.</translation>
    </message>
    <message>
        <source>0: 0.6 m berry, 1.0 m apple.</source>
        <translation>0: 0.6 m Beeren, 1.0 m Apfel.</translation>
    </message>
    <message>
        <source>Point density</source>
        <translation>Punktdichte</translation>
    </message>
    <message>
        <source>Points per square metre (703 berry field, 1618 apple orchard).</source>
        <translation>Punkte pro Quadratmeter (703 Beerenfeld, 1618 Apfelplantage).</translation>
    </message>
    <message>
        <source>Noise</source>
        <translation>Rauschen</translation>
    </message>
    <message>
        <source>Std of the reconstruction error per axis.</source>
        <translation>Std.-Abw. des Rekonstruktionsfehlers je Achse.</translation>
    </message>
    <message>
        <source>Share of empty slots.</source>
        <translation>Anteil leerer Pflanzplätze.</translation>
    </message>
    <message>
        <source>Grass cover</source>
        <translation>Grasbedeckung</translation>
    </message>
    <message>
        <source>Grass tufts per lane area.</source>
        <translation>Grasbüschel pro Fahrgassenfläche.</translation>
    </message>
    <message>
        <source>Overarching branches</source>
        <translation>Überhängende Äste</translation>
    </message>
    <message>
        <source>Share of plants with a branch reaching into the lane.</source>
        <translation>Anteil der Pflanzen mit einem Ast, der in die Fahrgasse ragt.</translation>
    </message>
    <message>
        <source>Pole spacing</source>
        <translation>Säulenabstand</translation>
    </message>
    <message>
        <source>Trellis poles along a row.</source>
        <translation>Spaliersäulen entlang einer Reihe.</translation>
    </message>
    <message>
        <source>Row bend</source>
        <translation>Reihenkrümmung</translation>
    </message>
    <message>
        <source>Sideways bend of the rows.</source>
        <translation>Seitliche Krümmung der Reihen.</translation>
    </message>
    <message>
        <source>Row bearing</source>
        <translation>Reihenausrichtung</translation>
    </message>
    <message>
        <source>Clockwise from grid north.</source>
        <translation>Im Uhrzeigersinn ab Gitternord.</translation>
    </message>
    <message>
        <source>Easting</source>
        <translation>Rechtswert</translation>
    </message>
    <message>
        <source>Field corner in the CRS.</source>
        <translation>Feldecke im CRS.</translation>
    </message>
    <message>
        <source>Northing</source>
        <translation>Hochwert</translation>
    </message>
    <message>
        <source>Elevation</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Ground height at the corner.</source>
        <translation>Bodenhöhe an der Ecke.</translation>
    </message>
    <message>
        <source>EPSG code</source>
        <translation>EPSG-Code</translation>
    </message>
    <message>
        <source>Projected CRS (25833: UTM 33N).</source>
        <translation>Projiziertes CRS (25833: UTM 33N).</translation>
    </message>
    <message>
        <source>Raster cell</source>
        <translation>Rasterzelle</translation>
    </message>
    <message>
        <source>Label raster cell size.</source>
        <translation>Zellgröße des Label-Rasters.</translation>
    </message>
    <message>
        <source>Cloud preprocessing</source>
        <translation>Punktwolken-Vorverarbeitung</translation>
    </message>
    <message>
        <source>ROI crop, voxel downsampling and statistical outlier removal (PCL).</source>
        <translation>ROI-Zuschnitt, Voxel-Downsampling und statistische Ausreißerentfernung (PCL).</translation>
    </message>
    <message>
        <source>The cloud to clean.</source>
        <translation>Die zu bereinigende Punktwolke.</translation>
    </message>
    <message>
        <source>ROI crop</source>
        <translation>ROI-Zuschnitt</translation>
    </message>
    <message>
        <source>Voxel downsampling</source>
        <translation>Voxel-Downsampling</translation>
    </message>
    <message>
        <source>Outlier removal</source>
        <translation>Ausreißerentfernung</translation>
    </message>
    <message>
        <source>Crop to ROI</source>
        <translation>Auf ROI zuschneiden</translation>
    </message>
    <message>
        <source>Keep only the points inside the region of interest (off by default: keeps all).</source>
        <translation>Nur die Punkte innerhalb der Region of Interest behalten (standardmäßig aus: behält alle).</translation>
    </message>
    <message>
        <source>Region of interest</source>
        <translation>Region of Interest</translation>
    </message>
    <message>
        <source>Box (min/max x, y, z) and horizontal range band, in the cloud's frame: metres from the LAS min corner for a LAS file (feet are converted at open).</source>
        <translation>Quader (min/max x, y, z) und horizontales Entfernungsband im Frame der Punktwolke: bei einer LAS-Datei Meter ab der LAS-Min.-Ecke (Fuß werden beim Öffnen umgerechnet).</translation>
    </message>
    <message>
        <source>Voxel size</source>
        <translation>Voxelgröße</translation>
    </message>
    <message>
        <source>Edge of the voxels whose points are merged into their centroid; 0 (the default) disables. A centroid takes the majority class, the mean colour and the other LAS fields of its voxel's first point.</source>
        <translation>Kantenlänge der Voxel, deren Punkte zu ihrem Schwerpunkt zusammengefasst werden; 0 (Standard) deaktiviert. Ein Schwerpunkt übernimmt die Mehrheitsklasse, die mittlere Farbe und die übrigen LAS-Felder des ersten Punkts seines Voxels.</translation>
    </message>
    <message>
        <source>Remove outliers</source>
        <translation>Ausreißer entfernen</translation>
    </message>
    <message>
        <source>Apply statistical outlier removal (off by default: keeps all).</source>
        <translation>Statistische Ausreißerentfernung anwenden (standardmäßig aus: behält alle).</translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation>Nachbarn</translation>
    </message>
    <message>
        <source>Neighbours whose mean distance characterises a point.</source>
        <translation>Nachbarn, deren mittlerer Abstand einen Punkt charakterisiert.</translation>
    </message>
    <message>
        <source>Std-dev ratio</source>
        <translation>Std.-Abw.-Faktor</translation>
    </message>
    <message>
        <source>A point is an outlier when its mean neighbour distance exceeds the cloud mean by this many standard deviations.</source>
        <translation>Ein Punkt ist ein Ausreißer, wenn sein mittlerer Nachbarabstand den Mittelwert der Punktwolke um so viele Standardabweichungen übersteigt.</translation>
    </message>
    <message>
        <source>Hector SLAM</source>
        <translation>Hector SLAM</translation>
    </message>
    <message>
        <source>Hector mapping's 2D SLAM without odometry, the baseline of the phase-correlation orchard paper.</source>
        <translation>2D-SLAM von Hector Mapping ohne Odometrie, die Baseline des Phasenkorrelations-Obstbau-Papers.</translation>
    </message>
    <message>
        <source>Hector SLAM (baseline)</source>
        <translation>Hector SLAM (Baseline)</translation>
    </message>
    <message>
        <source>Hector mapping (Kohlbrecher et al. 2011) on a planar LaserScan stream, no odometry: Gauss-Newton scan-to-map matching on a multi-resolution log-odds grid, no loop closure. The phase-correlation orchard paper's baseline.</source>
        <translation>Hector Mapping (Kohlbrecher et al. 2011) auf einem planaren LaserScan-Strom, ohne Odometrie: Gauss-Newton-Scan-to-Map-Matching auf einem mehrstufigen Log-Odds-Gitter, kein Schleifenschluss. Die Baseline des Phasenkorrelations-Obstbau-Papers.</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>Returns at or below this range from the laser are dropped (hector_mapping: 0.4).</source>
        <translation>Echos bei oder unter dieser Entfernung vom Laser werden verworfen (hector_mapping: 0.4).</translation>
    </message>
    <message>
        <source>Returns at or beyond this range from the laser are dropped (hector_mapping: 30).</source>
        <translation>Echos bei oder über dieser Entfernung vom Laser werden verworfen (hector_mapping: 30).</translation>
    </message>
    <message>
        <source>Cell size of the finest map level; each coarser level doubles it.</source>
        <translation>Zellgröße der feinsten Kartenebene; jede gröbere Ebene verdoppelt sie.</translation>
    </message>
    <message>
        <source>Map levels</source>
        <translation>Kartenebenen</translation>
    </message>
    <message>
        <source>Levels of the multi-resolution map, matched coarse to fine.</source>
        <translation>Ebenen der mehrstufigen Karte, von grob nach fein gematcht.</translation>
    </message>
    <message>
        <source>Free update</source>
        <translation>Frei-Update</translation>
    </message>
    <message>
        <source>Probability one pass of a beam gives a cell (its log-odds are added).</source>
        <translation>Wahrscheinlichkeit, die ein Strahldurchgang einer Zelle gibt (ihre Log-Odds werden addiert).</translation>
    </message>
    <message>
        <source>Occupied update</source>
        <translation>Belegt-Update</translation>
    </message>
    <message>
        <source>Probability one beam ending in a cell gives it (its log-odds are added).</source>
        <translation>Wahrscheinlichkeit, die ein in einer Zelle endender Strahl ihr gibt (ihre Log-Odds werden addiert).</translation>
    </message>
    <message>
        <source>Iterations (finest level)</source>
        <translation>Iterationen (feinste Ebene)</translation>
    </message>
    <message>
        <source>Gauss-Newton iterations on the finest level after the first step (hector: 5).</source>
        <translation>Gauss-Newton-Iterationen auf der feinsten Ebene nach dem ersten Schritt (hector: 5).</translation>
    </message>
    <message>
        <source>Iterations (coarser levels)</source>
        <translation>Iterationen (gröbere Ebenen)</translation>
    </message>
    <message>
        <source>Gauss-Newton iterations on each coarser level after the first step (hector: 3).</source>
        <translation>Gauss-Newton-Iterationen auf jeder gröberen Ebene nach dem ersten Schritt (hector: 3).</translation>
    </message>
    <message>
        <source>Maximum turn per step</source>
        <translation>Max. Drehung je Schritt</translation>
    </message>
    <message>
        <source>A Gauss-Newton step turns the pose by at most this much (hector: 0.2).</source>
        <translation>Ein Gauss-Newton-Schritt dreht die Pose höchstens um diesen Betrag (hector: 0.2).</translation>
    </message>
    <message>
        <source>Map update distance</source>
        <translation>Karten-Update Distanz</translation>
    </message>
    <message>
        <source>The map is updated when the robot moved farther since the last update.</source>
        <translation>Die Karte wird aktualisiert, wenn der Roboter sich seit dem letzten Update weiter bewegt hat.</translation>
    </message>
    <message>
        <source>Map update angle</source>
        <translation>Karten-Update Winkel</translation>
    </message>
    <message>
        <source>The map is updated when the robot turned more since the last update (hector_mapping's default 0.9; its mapping_default.launch sets 0.06).</source>
        <translation>Die Karte wird aktualisiert, wenn der Roboter sich seit dem letzten Update stärker gedreht hat (Standard von hector_mapping 0.9; dessen mapping_default.launch setzt 0.06).</translation>
    </message>
    <message>
        <source>A SICK TiM310 (270 deg, 1 deg beams, 15 Hz, 0.05-4 m) between crop rows, as in the phase-correlation orchard paper: the sensor's own range band instead of hector_mapping's 0.4-30 m. Hector's 0.4 m minimum does not cut the row hits (the rows stand about 1.5 m either side of the lane centre; only leaves reaching within 0.4 m of the laser are lost); its 30 m maximum lets the TiM's own 4 m limit decide. The paper names no Hector settings, so its runs most likely used hector_mapping's defaults, which this pipeline's defaults are; this preset only keeps the close returns a 0.05 m sensor gives.</source>
        <translation>Ein SICK TiM310 (270 deg, 1-deg-Strahlen, 15 Hz, 0.05-4 m) zwischen Pflanzenreihen wie im Phasenkorrelations-Obstbau-Paper: das eigene Entfernungsband des Sensors statt der 0.4-30 m von hector_mapping. Hectors 0.4-m-Minimum schneidet die Reihentreffer nicht ab (die Reihen stehen etwa 1.5 m beiderseits der Fahrgassenmitte; nur Blätter, die näher als 0.4 m an den Laser reichen, gehen verloren); sein 30-m-Maximum lässt die eigene 4-m-Grenze des TiM entscheiden. Das Paper nennt keine Hector-Einstellungen, seine Läufe nutzten also höchstwahrscheinlich die Standardwerte von hector_mapping, die auch die Standardwerte dieser Pipeline sind; diese Voreinstellung behält nur die nahen Echos, die ein 0.05-m-Sensor liefert.</translation>
    </message>
    <message>
        <source>LiDAR odometry baselines</source>
        <translation>LiDAR-Odometrie-Baselines</translation>
    </message>
    <message>
        <source>Frame-to-frame GICP odometry and A-LOAM-style feature odometry with mapping: the baselines of the maize semantic-LOAM paper.</source>
        <translation>Frame-zu-Frame-GICP-Odometrie und merkmalsbasierte Odometrie mit Kartierung im Stil von A-LOAM: die Baselines des Mais-Semantic-LOAM-Papers.</translation>
    </message>
    <message>
        <source>GICP odometry</source>
        <translation>GICP-Odometrie</translation>
    </message>
    <message>
        <source>Frame-to-frame Generalized ICP (Segal et al. 2009) with a constant-velocity prior: the maize paper's GICP baseline.</source>
        <translation>Frame-zu-Frame Generalized ICP (Segal et al. 2009) mit Konstantgeschwindigkeits-Prior: die GICP-Baseline des Mais-Papers.</translation>
    </message>
    <message>
        <source>The LiDAR sweeps (x y z, LOAM also needs ring), LiDAR frame.</source>
        <translation>Die LiDAR-Umläufe (x y z, LOAM braucht zusätzlich ring), LiDAR-Frame.</translation>
    </message>
    <message>
        <source>Downsample</source>
        <translation>Downsampling</translation>
    </message>
    <message>
        <source>GICP</source>
        <translation>GICP</translation>
    </message>
    <message>
        <source>Map cloud</source>
        <translation>Kartenpunktwolke</translation>
    </message>
    <message>
        <source>Closer points (the robot, the mount, leaves brushing the sensor) are dropped.</source>
        <translation>Nähere Punkte (der Roboter, die Halterung, den Sensor streifende Blätter) werden verworfen.</translation>
    </message>
    <message>
        <source>Farther points are dropped.</source>
        <translation>Fernere Punkte werden verworfen.</translation>
    </message>
    <message>
        <source>LiDAR height</source>
        <translation>LiDAR-Höhe</translation>
    </message>
    <message>
        <source>LiDAR origin above base_link (agrisim maize: 1.2); turns LiDAR poses into base poses.</source>
        <translation>LiDAR-Ursprung über base_link (agrisim Mais: 1.2); macht aus LiDAR-Posen Basis-Posen.</translation>
    </message>
    <message>
        <source>Mounting pitch of the LiDAR, down &lt; 0 (agrisim maize: -10).</source>
        <translation>Montage-Nickwinkel des LiDAR, nach unten &lt; 0 (agrisim Mais: -10).</translation>
    </message>
    <message>
        <source>Map voxel size</source>
        <translation>Karten-Voxelgröße</translation>
    </message>
    <message>
        <source>The map cloud keeps one centroid per voxel of this edge; 0 keeps every point.</source>
        <translation>Die Kartenpunktwolke behält einen Schwerpunkt je Voxel dieser Kantenlänge; 0 behält jeden Punkt.</translation>
    </message>
    <message>
        <source>Sweeps are merged per voxel (centroid) before GICP; 0 keeps every point.</source>
        <translation>Umläufe werden vor GICP je Voxel zusammengefasst (Schwerpunkt); 0 behält jeden Punkt.</translation>
    </message>
    <message>
        <source>GICP solver</source>
        <translation>GICP-Solver</translation>
    </message>
    <message>
        <source>'pcl': PCL's GeneralizedIterativeClosestPoint, the reference; 'own': the same cost with covariances kept per sweep, TBB-parallel and Gauss-Newton on SE(3), faster.</source>
        <translation>'pcl': GeneralizedIterativeClosestPoint von PCL, die Referenz; 'own': dieselben Kosten mit je Umlauf vorgehaltenen Kovarianzen, TBB-parallel und Gauss-Newton auf SE(3), schneller.</translation>
    </message>
    <message>
        <source>Max correspondence distance</source>
        <translation>Max. Korresp.-Abstand</translation>
    </message>
    <message>
        <source>Point pairs farther apart after the current estimate are ignored.</source>
        <translation>Punktpaare, die nach der aktuellen Schätzung weiter auseinander liegen, werden ignoriert.</translation>
    </message>
    <message>
        <source>Max iterations</source>
        <translation>Max. Iterationen</translation>
    </message>
    <message>
        <source>GICP iterations (correspondences renewed each time).</source>
        <translation>GICP-Iterationen (Korrespondenzen jedes Mal erneuert).</translation>
    </message>
    <message>
        <source>Transformation epsilon</source>
        <translation>Transformations-Epsilon</translation>
    </message>
    <message>
        <source>GICP stops when an update is smaller.</source>
        <translation>GICP stoppt, wenn ein Update kleiner ist.</translation>
    </message>
    <message>
        <source>Covariance neighbours</source>
        <translation>Kovarianz-Nachbarn</translation>
    </message>
    <message>
        <source>Nearest points per point covariance (Segal et al.: 20).</source>
        <translation>Nächste Punkte je Punktkovarianz (Segal et al.: 20).</translation>
    </message>
    <message>
        <source>Minimum points</source>
        <translation>Min. Punkte</translation>
    </message>
    <message>
        <source>A sweep with fewer usable points (or correspondences) keeps the motion prior.</source>
        <translation>Ein Umlauf mit weniger nutzbaren Punkten (oder Korrespondenzen) behält den Bewegungsprior.</translation>
    </message>
    <message>
        <source>LOAM</source>
        <translation>LOAM</translation>
    </message>
    <message>
        <source>A-LOAM-style LiDAR odometry and mapping (Zhang &amp; Singh 2014): curvature edge and planar features per ring, scan-to-scan odometry, scan-to-map refinement: the maize paper's LOAM baseline.</source>
        <translation>LiDAR-Odometrie und -Kartierung im Stil von A-LOAM (Zhang &amp; Singh 2014): Kanten- und Flächenmerkmale nach Krümmung je Ring, Scan-to-Scan-Odometrie, Scan-to-Map-Verfeinerung: die LOAM-Baseline des Mais-Papers.</translation>
    </message>
    <message>
        <source>Features</source>
        <translation>Merkmale</translation>
    </message>
    <message>
        <source>Scan-to-scan odometry</source>
        <translation>Scan-to-Scan-Odometrie</translation>
    </message>
    <message>
        <source>Scan-to-map mapping</source>
        <translation>Scan-to-Map-Kartierung</translation>
    </message>
    <message>
        <source>Curvature neighbours</source>
        <translation>Krümmungs-Nachbarn</translation>
    </message>
    <message>
        <source>Points on each side along the ring for the smoothness (LOAM eq. 1; A-LOAM: 5).</source>
        <translation>Punkte auf jeder Seite entlang des Rings für die Glattheit (LOAM Gl. 1; A-LOAM: 5).</translation>
    </message>
    <message>
        <source>Sectors per ring</source>
        <translation>Sektoren je Ring</translation>
    </message>
    <message>
        <source>Each sector of a ring picks its own edges and planes (A-LOAM: 6).</source>
        <translation>Jeder Sektor eines Rings wählt eigene Kanten und Flächen (A-LOAM: 6).</translation>
    </message>
    <message>
        <source>Edges per sector</source>
        <translation>Kanten je Sektor</translation>
    </message>
    <message>
        <source>Sharpest points per sector matched by the odometry (A-LOAM: 2).</source>
        <translation>Schärfste Punkte je Sektor, die die Odometrie matcht (A-LOAM: 2).</translation>
    </message>
    <message>
        <source>Less-sharp per sector</source>
        <translation>Weniger scharfe je Sektor</translation>
    </message>
    <message>
        <source>Edge points per sector kept for the next sweep and the map (A-LOAM: 20).</source>
        <translation>Kantenpunkte je Sektor, die für den nächsten Umlauf und die Karte behalten werden (A-LOAM: 20).</translation>
    </message>
    <message>
        <source>Planes per sector</source>
        <translation>Flächen je Sektor</translation>
    </message>
    <message>
        <source>Smoothest points per sector matched by the odometry (A-LOAM: 4).</source>
        <translation>Glatteste Punkte je Sektor, die die Odometrie matcht (A-LOAM: 4).</translation>
    </message>
    <message>
        <source>Edge curvature</source>
        <translation>Kantenkrümmung</translation>
    </message>
    <message>
        <source>Smoothness above which a point can be an edge (A-LOAM: 0.1).</source>
        <translation>Glattheit, oberhalb der ein Punkt eine Kante sein kann (A-LOAM: 0.1).</translation>
    </message>
    <message>
        <source>Plane curvature</source>
        <translation>Flächenkrümmung</translation>
    </message>
    <message>
        <source>Smoothness below which a point can be planar (A-LOAM: 0.1).</source>
        <translation>Glattheit, unterhalb der ein Punkt planar sein kann (A-LOAM: 0.1).</translation>
    </message>
    <message>
        <source>Less-flat voxel</source>
        <translation>Voxel weniger flach</translation>
    </message>
    <message>
        <source>Voxel of the less-flat points kept for the next sweep and the map (A-LOAM: 0.2).</source>
        <translation>Voxel der weniger flachen Punkte, die für den nächsten Umlauf und die Karte behalten werden (A-LOAM: 0.2).</translation>
    </message>
    <message>
        <source>Odometry iterations</source>
        <translation>Odometrie-Iterationen</translation>
    </message>
    <message>
        <source>Ceres iterations per correspondence round of scan-to-scan matching (A-LOAM: 4).</source>
        <translation>Ceres-Iterationen je Korrespondenzrunde des Scan-to-Scan-Matchings (A-LOAM: 4).</translation>
    </message>
    <message>
        <source>Correspondence distance</source>
        <translation>Korrespondenzabstand</translation>
    </message>
    <message>
        <source>Farthest of the 5 neighbours that make a line or plane correspondence (A-LOAM: 1).</source>
        <translation>Entferntester der 5 Nachbarn, die eine Linien- oder Flächenkorrespondenz bilden (A-LOAM: 1).</translation>
    </message>
    <message>
        <source>Scale of the Huber loss of both registrations (A-LOAM: 0.1).</source>
        <translation>Skala des Huber-Loss beider Registrierungen (A-LOAM: 0.1).</translation>
    </message>
    <message>
        <source>Mapping interval</source>
        <translation>Kartierungsintervall</translation>
    </message>
    <message>
        <source>Scan-to-map refinement every n-th sweep; between them the odometry is corrected.</source>
        <translation>Scan-to-Map-Verfeinerung jeden n-ten Umlauf; dazwischen wird die Odometrie korrigiert.</translation>
    </message>
    <message>
        <source>Local map sweeps</source>
        <translation>Umläufe lokale Karte</translation>
    </message>
    <message>
        <source>Mapped sweeps whose features make the local map.</source>
        <translation>Kartierte Umläufe, deren Merkmale die lokale Karte bilden.</translation>
    </message>
    <message>
        <source>Mapping iterations</source>
        <translation>Kartier.-Iterationen</translation>
    </message>
    <message>
        <source>Ceres iterations per correspondence round of scan-to-map matching (A-LOAM: 10).</source>
        <translation>Ceres-Iterationen je Korrespondenzrunde des Scan-to-Map-Matchings (A-LOAM: 10).</translation>
    </message>
    <message>
        <source>Local map edge voxel</source>
        <translation>Lok. Karte Kantenvoxel</translation>
    </message>
    <message>
        <source>Voxel of the local map's edge points (A-LOAM: 0.4; 0.2 for thin stalks).</source>
        <translation>Voxel der Kantenpunkte der lokalen Karte (A-LOAM: 0.4; 0.2 für dünne Stängel).</translation>
    </message>
    <message>
        <source>Local map plane voxel</source>
        <translation>Lok. Karte Flächenvoxel</translation>
    </message>
    <message>
        <source>Voxel of the local map's planar points (A-LOAM: 0.8).</source>
        <translation>Voxel der planaren Punkte der lokalen Karte (A-LOAM: 0.8).</translation>
    </message>
    <message>
        <source>Maize-stalk semantic LOAM</source>
        <translation>Maisstängel-Semantic-LOAM</translation>
    </message>
    <message>
        <source>Piecewise ground filter, stalk lines as landmarks, point-to-line odometry and mapping.</source>
        <translation>Stückweiser Bodenfilter, Stängellinien als Landmarken, Punkt-zu-Linie-Odometrie und -Kartierung.</translation>
    </message>
    <message>
        <source>The maize paper's LiDAR odometry and mapping: piecewise ground filter, stalk seeds by DBSCAN, region growing and a RANSAC line per stalk, point-to-line odometry and mapping every 4 sweeps against a map of stalk lines.</source>
        <translation>LiDAR-Odometrie und -Kartierung des Mais-Papers: stückweiser Bodenfilter, Stängel-Seeds per DBSCAN, Region Growing und eine RANSAC-Linie je Stängel, Punkt-zu-Linie-Odometrie und Kartierung alle 4 Umläufe gegen eine Karte von Stängellinien.</translation>
    </message>
    <message>
        <source>The LiDAR sweeps (x y z; agrisim's label and plant_id are used for the Table 3 and 5 figures only).</source>
        <translation>Die LiDAR-Umläufe (x y z; label und plant_id von agrisim werden nur für die Abbildungen zu Tabelle 3 und 5 genutzt).</translation>
    </message>
    <message>
        <source>Wheel odometry: the motion prior (else constant velocity).</source>
        <translation>Rad-Odometrie: der Bewegungsprior (sonst konstante Geschwindigkeit).</translation>
    </message>
    <message>
        <source>Piecewise ground filter</source>
        <translation>Stückweiser Bodenfilter</translation>
    </message>
    <message>
        <source>Stalk segmentation</source>
        <translation>Stängelsegmentierung</translation>
    </message>
    <message>
        <source>Stalk odometry</source>
        <translation>Stängel-Odometrie</translation>
    </message>
    <message>
        <source>Stalk-line mapping</source>
        <translation>Stängellinien-Kartierung</translation>
    </message>
    <message>
        <source>Plant map</source>
        <translation>Pflanzenkarte</translation>
    </message>
    <message>
        <source>Ground filter</source>
        <translation>Bodenfilter</translation>
    </message>
    <message>
        <source>'piecewise' (the paper) or one plane over the ROI by Table 3's baselines: plain RANSAC, IQR gate + RANSAC, IQR gate + least squares.</source>
        <translation>'piecewise' (das Paper) oder eine Ebene über die ROI nach den Baselines aus Tabelle 3: reines RANSAC, IQR-Gate + RANSAC, IQR-Gate + kleinste Quadrate.</translation>
    </message>
    <message>
        <source>ROI ahead</source>
        <translation>ROI voraus</translation>
    </message>
    <message>
        <source>Far end of the pass-through ROI ahead of the LiDAR (paper: 10).</source>
        <translation>Fernes Ende der Durchgangs-ROI vor dem LiDAR (Paper: 10).</translation>
    </message>
    <message>
        <source>ROI half width</source>
        <translation>ROI halbe Breite</translation>
    </message>
    <message>
        <source>Half width of the ROI across (paper: 5).</source>
        <translation>Halbe Breite der ROI quer (Paper: 5).</translation>
    </message>
    <message>
        <source>LiDAR above the ground under the robot, h of formulas 1-2 (paper: 1.2).</source>
        <translation>LiDAR über dem Boden unter dem Roboter, h der Formeln 1-2 (Paper: 1.2).</translation>
    </message>
    <message>
        <source>Mount pitch alpha_L, down &lt; 0 (paper: 0 to -15; agrisim's default -10).</source>
        <translation>Montage-Nickwinkel alpha_L, nach unten &lt; 0 (Paper: 0 bis -15; Standard von agrisim -10).</translation>
    </message>
    <message>
        <source>Lowest beam</source>
        <translation>Unterster Strahl</translation>
    </message>
    <message>
        <source>Elevation alpha_b of the lowest ring (RS-LiDAR-32: -25).</source>
        <translation>Elevation alpha_b des untersten Rings (RS-LiDAR-32: -25).</translation>
    </message>
    <message>
        <source>Vertical resolution</source>
        <translation>Vertikale Auflösung</translation>
    </message>
    <message>
        <source>Delta alpha between rings (40 deg over 31 gaps for the 32 rings).</source>
        <translation>Delta alpha zwischen Ringen (40 deg über 31 Lücken bei 32 Ringen).</translation>
    </message>
    <message>
        <source>Rings per slice</source>
        <translation>Ringe je Scheibe</translation>
    </message>
    <message>
        <source>eta of formula 2; not in the paper. 3 gives 7-8 slices within 10 m at 1.2 m and -10 deg, each with &gt;1000 ground points: fewer rings let a slice under dense maize hold too few ground points for a plane.</source>
        <translation>eta aus Formel 2; nicht im Paper. 3 ergibt 7-8 Scheiben innerhalb von 10 m bei 1.2 m und -10 deg, jede mit &gt;1000 Bodenpunkten: Mit weniger Ringen hält eine Scheibe unter dichtem Mais zu wenige Bodenpunkte für eine Ebene.</translation>
    </message>
    <message>
        <source>IQR coefficient</source>
        <translation>IQR-Koeffizient</translation>
    </message>
    <message>
        <source>Gate [Q1 - k IQR, Q3 + k IQR] of z per slice (paper: 0.5).</source>
        <translation>Gate [Q1 - k IQR, Q3 + k IQR] von z je Scheibe (Paper: 0.5).</translation>
    </message>
    <message>
        <source>Plane RANSAC threshold</source>
        <translation>Ebenen-RANSAC-Schwelle</translation>
    </message>
    <message>
        <source>Inlier distance of the plane RANSAC; not in the paper: 2 sigma of the LiDAR's 2 cm range noise.</source>
        <translation>Inlier-Abstand des Ebenen-RANSAC; nicht im Paper: 2 Sigma des 2-cm-Entfernungsrauschens des LiDAR.</translation>
    </message>
    <message>
        <source>Plane RANSAC iterations</source>
        <translation>Ebenen-RANSAC-Iter.</translation>
    </message>
    <message>
        <source>Samples per plane; not in the paper: 60 find a plane holding &gt;= 40 % of the gated points with probability &gt; 0.98.</source>
        <translation>Stichproben je Ebene; nicht im Paper: 60 finden eine Ebene mit &gt;= 40 % der gegateten Punkte mit Wahrscheinlichkeit &gt; 0.98.</translation>
    </message>
    <message>
        <source>Validation angle</source>
        <translation>Validierungswinkel</translation>
    </message>
    <message>
        <source>Largest normal change between neighbouring slices (paper: 15).</source>
        <translation>Größte Normalenänderung zwischen benachbarten Scheiben (Paper: 15).</translation>
    </message>
    <message>
        <source>Validation offset</source>
        <translation>Validierungsversatz</translation>
    </message>
    <message>
        <source>Largest height step between neighbouring slices where they meet (paper: 0.05).</source>
        <translation>Größte Höhenstufe zwischen benachbarten Scheiben an ihrer Grenze (Paper: 0.05).</translation>
    </message>
    <message>
        <source>Ground distance</source>
        <translation>Bodenabstand</translation>
    </message>
    <message>
        <source>Points lower than this over their slice plane are ground; not in the paper: 2.5 sigma of the range noise, so few ground points stay while a stalk loses 5 cm.</source>
        <translation>Punkte, die weniger als dies über ihrer Scheibenebene liegen, sind Boden; nicht im Paper: 2.5 Sigma des Entfernungsrauschens, sodass wenige Bodenpunkte bleiben, während ein Stängel 5 cm verliert.</translation>
    </message>
    <message>
        <source>Seed slice height</source>
        <translation>Seed-Scheibe Höhe</translation>
    </message>
    <message>
        <source>Centre of the seed slice above the local ground (paper: 0.27).</source>
        <translation>Mitte der Seed-Scheibe über dem lokalen Boden (Paper: 0.27).</translation>
    </message>
    <message>
        <source>Seed slice thickness</source>
        <translation>Seed-Scheibe Dicke</translation>
    </message>
    <message>
        <source>Thickness of the seed slice (paper: 0.05). 0.15 here: the paper's RS-LiDAR-32 packs its rings near the horizon, agrisim's spreads 32 rings evenly 1.29 deg apart, so 5 cm holds 0-1 ring of a stalk 3 m away (7 cm between rings) and no cluster.</source>
        <translation>Dicke der Seed-Scheibe (Paper: 0.05). Hier 0.15: Der RS-LiDAR-32 des Papers bündelt seine Ringe nahe dem Horizont, der von agrisim verteilt 32 Ringe gleichmäßig im Abstand von 1.29 deg, sodass 5 cm nur 0-1 Ring eines 3 m entfernten Stängels enthalten (7 cm zwischen Ringen) und keinen Cluster.</translation>
    </message>
    <message>
        <source>DBSCAN eps</source>
        <translation>DBSCAN eps</translation>
    </message>
    <message>
        <source>DBSCAN neighbourhood radius R_eps (paper: 0.1).</source>
        <translation>DBSCAN-Nachbarschaftsradius R_eps (Paper: 0.1).</translation>
    </message>
    <message>
        <source>DBSCAN MinPts</source>
        <translation>DBSCAN MinPts</translation>
    </message>
    <message>
        <source>DBSCAN core-point count R_MinPts, the point itself included (paper: 5). 3 here: a 2 cm stalk 3 m away returns 2-3 points per ring at 0.2 deg azimuth steps.</source>
        <translation>DBSCAN-Kernpunktanzahl R_MinPts, der Punkt selbst eingeschlossen (Paper: 5). Hier 3: Ein 2-cm-Stängel in 3 m Entfernung liefert 2-3 Punkte je Ring bei 0.2-deg-Azimutschritten.</translation>
    </message>
    <message>
        <source>Seed width limit</source>
        <translation>Seed-Breitengrenze</translation>
    </message>
    <message>
        <source>A seed cluster wider than this is leaves or several plants; not in the paper: twice a stalk's diameter plus the 2 cm noise on both sides.</source>
        <translation>Ein Seed-Cluster, der breiter ist, besteht aus Blättern oder mehreren Pflanzen; nicht im Paper: doppelter Stängeldurchmesser plus die 2 cm Rauschen auf beiden Seiten.</translation>
    </message>
    <message>
        <source>Planting-line check</source>
        <translation>Pflanzlinien-Prüfung</translation>
    </message>
    <message>
        <source>Keep only seed clusters near planting lines at the row spacing (paper).</source>
        <translation>Nur Seed-Cluster nahe Pflanzlinien im Reihenabstand behalten (Paper).</translation>
    </message>
    <message>
        <source>Distance between planting lines, known from sowing (agrisim: 0.6).</source>
        <translation>Abstand zwischen Pflanzlinien, bekannt aus der Aussaat (agrisim: 0.6).</translation>
    </message>
    <message>
        <source>Row tolerance</source>
        <translation>Reihentoleranz</translation>
    </message>
    <message>
        <source>Largest distance of a stalk from its planting line; not in the paper: four times agrisim's 3 cm plant jitter.</source>
        <translation>Größter Abstand eines Stängels von seiner Pflanzlinie; nicht im Paper: das Vierfache des 3-cm-Pflanzenversatzes von agrisim.</translation>
    </message>
    <message>
        <source>Region growing</source>
        <translation>Region Growing</translation>
    </message>
    <message>
        <source>The paper's box method (fast) or Jin et al.'s median direction (more accurate).</source>
        <translation>Die Box-Methode des Papers (schnell) oder die Medianrichtung nach Jin et al. (genauer).</translation>
    </message>
    <message>
        <source>Growing box size</source>
        <translation>Wachstumsbox Größe</translation>
    </message>
    <message>
        <source>Footprint of the box method's slice (paper: 0.10 x 0.10).</source>
        <translation>Grundfläche der Scheibe der Box-Methode (Paper: 0.10 x 0.10).</translation>
    </message>
    <message>
        <source>Growing box height</source>
        <translation>Wachstumsbox Höhe</translation>
    </message>
    <message>
        <source>Thickness of the box method's slice (paper: 0.05).</source>
        <translation>Dicke der Scheibe der Box-Methode (Paper: 0.05).</translation>
    </message>
    <message>
        <source>Growth radius</source>
        <translation>Wachstumsradius</translation>
    </message>
    <message>
        <source>R_d of the median-direction method (paper: 0.05).</source>
        <translation>R_d der Medianrichtungs-Methode (Paper: 0.05).</translation>
    </message>
    <message>
        <source>Growth height limit</source>
        <translation>Wachstum Höhengrenze</translation>
    </message>
    <message>
        <source>Growing upwards stops this high over the ground; not in the paper: above 1 m leaves of 60-95 day maize hide the stalk.</source>
        <translation>Das Aufwärtswachsen endet so hoch über dem Boden; nicht im Paper: über 1 m verdecken Blätter von 60-95 Tage altem Mais den Stängel.</translation>
    </message>
    <message>
        <source>Growth gap</source>
        <translation>Wachstumslücke</translation>
    </message>
    <message>
        <source>Empty growing steps crossed before growing stops; not in the paper, whose 5 cm steps assume rings closer than 5 cm: agrisim's are 7 cm apart at 3 m.</source>
        <translation>Leere Wachstumsschritte, die überbrückt werden, bevor das Wachstum endet; nicht im Paper, dessen 5-cm-Schritte Ringe enger als 5 cm voraussetzen: die von agrisim liegen in 3 m 7 cm auseinander.</translation>
    </message>
    <message>
        <source>Stalk points</source>
        <translation>Stängelpunkte</translation>
    </message>
    <message>
        <source>Fewest line inliers of a stalk; not in the paper: two rings of two returns each plus the seeds.</source>
        <translation>Mindestanzahl Linien-Inlier eines Stängels; nicht im Paper: zwei Ringe mit je zwei Echos plus die Seeds.</translation>
    </message>
    <message>
        <source>Line RANSAC threshold</source>
        <translation>Linien-RANSAC-Schwelle</translation>
    </message>
    <message>
        <source>Inlier distance of the stalk line; not in the paper: stalk radius (~1 cm) plus the 2 cm range noise, so leaf points 5 cm out are outliers.</source>
        <translation>Inlier-Abstand der Stängellinie; nicht im Paper: Stängelradius (~1 cm) plus die 2 cm Entfernungsrauschen, sodass Blattpunkte 5 cm daneben Ausreißer sind.</translation>
    </message>
    <message>
        <source>Vertical stalk lines</source>
        <translation>Vertikale Stängellinien</translation>
    </message>
    <message>
        <source>The RANSAC line selects the stalk's points; the landmark is then the vertical line through their mean. Not in the paper: from 2-3 rings 7 cm apart with 2 cm noise the fitted direction is off by up to 15 deg, and a tilted reference line drags the pose's pitch and roll; maize stalks stand within a few degrees of vertical.</source>
        <translation>Die RANSAC-Linie wählt die Punkte des Stängels aus; die Landmarke ist dann die vertikale Linie durch ihren Mittelwert. Nicht im Paper: Aus 2-3 Ringen im Abstand von 7 cm mit 2 cm Rauschen weicht die geschätzte Richtung um bis zu 15 deg ab, und eine geneigte Referenzlinie zieht Nick- und Rollwinkel der Pose mit; Maisstängel stehen bis auf wenige Grad senkrecht.</translation>
    </message>
    <message>
        <source>Stalk tilt limit</source>
        <translation>Stängel-Neigungsgrenze</translation>
    </message>
    <message>
        <source>Lines farther than this from vertical are no stalk (a leaf blade); not in the paper.</source>
        <translation>Linien, die stärker von der Vertikalen abweichen, sind kein Stängel (eine Blattspreite); nicht im Paper.</translation>
    </message>
    <message>
        <source>Association gate</source>
        <translation>Zuordnungs-Gate</translation>
    </message>
    <message>
        <source>A stalk point votes for the nearest line within this distance; not in the paper: less than half the 0.25 m plant spacing, so a neighbour is never nearer.</source>
        <translation>Ein Stängelpunkt stimmt für die nächste Linie innerhalb dieses Abstands; nicht im Paper: weniger als der halbe Pflanzabstand von 0.25 m, sodass ein Nachbar nie näher ist.</translation>
    </message>
    <message>
        <source>Vote share</source>
        <translation>Stimmenanteil</translation>
    </message>
    <message>
        <source>Share of a stalk's points that must vote for one line to associate them.</source>
        <translation>Anteil der Punkte eines Stängels, die für eine Linie stimmen müssen, um sie zuzuordnen.</translation>
    </message>
    <message>
        <source>Huber loss scale of the residuals; not in the paper: past 5 cm a point is a leaf or a wrong match more often than noise.</source>
        <translation>Huber-Loss-Skala der Residuen; nicht im Paper: jenseits von 5 cm ist ein Punkt häufiger ein Blatt oder eine Fehlzuordnung als Rauschen.</translation>
    </message>
    <message>
        <source>LM iterations</source>
        <translation>LM-Iterationen</translation>
    </message>
    <message>
        <source>Levenberg-Marquardt iterations per registration.</source>
        <translation>Levenberg-Marquardt-Iterationen je Registrierung.</translation>
    </message>
    <message>
        <source>Ground weight</source>
        <translation>Bodengewicht</translation>
    </message>
    <message>
        <source>Weight of the ground point-to-plane term; not in the paper, which leaves z, roll and pitch to vertical stalk lines that cannot fix them.</source>
        <translation>Gewicht des Boden-Punkt-zu-Ebene-Terms; nicht im Paper, das z, Roll- und Nickwinkel den vertikalen Stängellinien überlässt, die sie nicht festlegen können.</translation>
    </message>
    <message>
        <source>Tilt prior weight</source>
        <translation>Neigungsprior-Gewicht</translation>
    </message>
    <message>
        <source>Weight of the roll and pitch change from the motion prior; not in the paper. Between tall rows the ground is seen only along the lane, which leaves the roll to the stalks; at 60 days it drifted 40 deg in 6 s without this. 50: 1 deg costs about as much as 10 stalk points 3 cm off their lines.</source>
        <translation>Gewicht der Roll- und Nickänderung gegenüber dem Bewegungsprior; nicht im Paper. Zwischen hohen Reihen ist der Boden nur entlang der Fahrgasse sichtbar, was den Rollwinkel den Stängeln überlässt; nach 60 Tagen driftete er ohne dies um 40 deg in 6 s. 50: 1 deg kostet etwa so viel wie 10 Stängelpunkte 3 cm neben ihren Linien.</translation>
    </message>
    <message>
        <source>Matched stalks</source>
        <translation>Gematchte Stängel</translation>
    </message>
    <message>
        <source>Fewer associated stalks (headland turns) keep the motion prior: two lines fix x, y and yaw, a third guards against one wrong match.</source>
        <translation>Bei weniger zugeordneten Stängeln (Wendemanöver im Vorgewende) bleibt der Bewegungsprior: zwei Linien legen x, y und Gierwinkel fest, eine dritte schützt vor einer Fehlzuordnung.</translation>
    </message>
    <message>
        <source>Correction limit</source>
        <translation>Korrekturgrenze</translation>
    </message>
    <message>
        <source>A registration moving the pose farther than this from the prior is refused: the robot moves 5 cm per sweep at 0.5 m/s and 10 Hz.</source>
        <translation>Eine Registrierung, die die Pose weiter als dies vom Prior wegbewegt, wird verworfen: Der Roboter fährt bei 0.5 m/s und 10 Hz 5 cm je Umlauf.</translation>
    </message>
    <message>
        <source>Odometry window</source>
        <translation>Odometrie-Fenster</translation>
    </message>
    <message>
        <source>Sweeps a stalk stays matchable for odometry after it was last segmented; not in the paper (previous sweep only): with 1.29 deg rings a stalk is segmented in about one sweep of four, 5 sweeps are 25 cm of travel.</source>
        <translation>Umläufe, die ein Stängel nach seiner letzten Segmentierung für die Odometrie matchbar bleibt; nicht im Paper (nur vorheriger Umlauf): Bei 1.29-deg-Ringen wird ein Stängel in etwa einem von vier Umläufen segmentiert, 5 Umläufe sind 25 cm Fahrt.</translation>
    </message>
    <message>
        <source>Sweeps between registrations against the stalk-line map (paper: 4).</source>
        <translation>Umläufe zwischen Registrierungen gegen die Stängellinien-Karte (Paper: 4).</translation>
    </message>
    <message>
        <source>Map radius</source>
        <translation>Kartenradius</translation>
    </message>
    <message>
        <source>Map stalks nearer than this to the LiDAR are matched; a little beyond the ROI.</source>
        <translation>Kartenstängel näher als dies am LiDAR werden gematcht; etwas über die ROI hinaus.</translation>
    </message>
    <message>
        <source>Map voxel</source>
        <translation>Karten-Voxel</translation>
    </message>
    <message>
        <source>Voxel size of the map cloud.</source>
        <translation>Voxelgröße der Kartenpunktwolke.</translation>
    </message>
    <message>
        <source>Stalk grid resolution</source>
        <translation>Stängelgitter-Auflösung</translation>
    </message>
    <message>
        <source>Cell size of the stalk occupancy grid.</source>
        <translation>Zellgröße des Stängel-Belegungsgitters.</translation>
    </message>
    <message>
        <source>Stalk confirmations</source>
        <translation>Stängel-Bestätigungen</translation>
    </message>
    <message>
        <source>Map registrations a stalk needs to be exported (a candidate seen once is not).</source>
        <translation>Kartenregistrierungen, die ein Stängel zum Export braucht (ein einmal gesehener Kandidat nicht).</translation>
    </message>
    <message>
        <source>Phase-correlation SLAM</source>
        <translation>Phasenkorrelations-SLAM</translation>
    </message>
    <message>
        <source>Odometry-free 2D laser SLAM for orchard and vineyard rows by FFT phase correlation of rasterised scans.</source>
        <translation>Odometriefreies 2D-Laser-SLAM für Obst- und Rebreihen per FFT-Phasenkorrelation gerasterter Scans.</translation>
    </message>
    <message>
        <source>Lepej &amp; Rakun's orchard and vineyard SLAM: consecutive laser scans rasterised and registered by FFT phase correlation, no odometry.</source>
        <translation>Obst- und Weinbau-SLAM nach Lepej &amp; Rakun: aufeinanderfolgende Laserscans gerastert und per FFT-Phasenkorrelation registriert, ohne Odometrie.</translation>
    </message>
    <message>
        <source>Range filter</source>
        <translation>Entfernungsfilter</translation>
    </message>
    <message>
        <source>Neighbour-row filter</source>
        <translation>Nachbarreihen-Filter</translation>
    </message>
    <message>
        <source>Scan images</source>
        <translation>Scan-Bilder</translation>
    </message>
    <message>
        <source>Phase correlation</source>
        <translation>Phasenkorrelation</translation>
    </message>
    <message>
        <source>Pose integration</source>
        <translation>Posenintegration</translation>
    </message>
    <message>
        <source>Closer readings are dropped (SICK TiM310: 0.05).</source>
        <translation>Nähere Messwerte werden verworfen (SICK TiM310: 0.05).</translation>
    </message>
    <message>
        <source>Farther readings are dropped; the rotation image spans 0 to this range (TiM310: 4).</source>
        <translation>Fernere Messwerte werden verworfen; das Rotationsbild reicht von 0 bis zu dieser Entfernung (TiM310: 4).</translation>
    </message>
    <message>
        <source>Readings within half of this either side of straight ahead are kept (paper: 180).</source>
        <translation>Messwerte innerhalb der Hälfte davon beiderseits der Geradeausrichtung werden behalten (Paper: 180).</translation>
    </message>
    <message>
        <source>Per side, drop the readings far from the median lateral distance (Sec. 3.2).</source>
        <translation>Je Seite die Messwerte fern vom medianen seitlichen Abstand verwerfen (Abschn. 3.2).</translation>
    </message>
    <message>
        <source>Row filter share</source>
        <translation>Reihenfilter-Anteil</translation>
    </message>
    <message>
        <source>Share of each side's readings kept around the median (1st to 5th sextile: 0.667).</source>
        <translation>Anteil der Messwerte jeder Seite, der um den Median behalten wird (1. bis 5. Sextil: 0.667).</translation>
    </message>
    <message>
        <source>Translation image size</source>
        <translation>Translationsbild-Größe</translation>
    </message>
    <message>
        <source>Side of the square Cartesian image (paper: 1024).</source>
        <translation>Seitenlänge des quadratischen kartesischen Bilds (Paper: 1024).</translation>
    </message>
    <message>
        <source>Cell size</source>
        <translation>Zellgröße</translation>
    </message>
    <message>
        <source>Translation image resolution; 0.01 m keeps a 4 m scan inside 1024 px less the crop.</source>
        <translation>Auflösung des Translationsbilds; 0.01 m hält einen 4-m-Scan innerhalb von 1024 px abzüglich des Zuschnitts.</translation>
    </message>
    <message>
        <source>Rotation image size</source>
        <translation>Rotationsbild-Größe</translation>
    </message>
    <message>
        <source>Side of the angle x range image; its rows span 270 deg (paper: 270).</source>
        <translation>Seitenlänge des Winkel-x-Entfernung-Bilds; seine Zeilen überspannen 270 deg (Paper: 270).</translation>
    </message>
    <message>
        <source>Rotation from</source>
        <translation>Rotation aus</translation>
    </message>
    <message>
        <source>'angle_range': one correlation of the angle x range images (the paper); 'sides': their left and right halves each, averaged, so that a forward step (which turns the two sides' readings in opposite directions) is not taken for a rotation.</source>
        <translation>'angle_range': eine Korrelation der Winkel-x-Entfernung-Bilder (das Paper); 'sides': je ihre linke und rechte Hälfte, gemittelt, damit ein Vorwärtsschritt (der die Messwerte beider Seiten gegenläufig dreht) nicht als Rotation gilt.</translation>
    </message>
    <message>
        <source>Dilation</source>
        <translation>Dilatation</translation>
    </message>
    <message>
        <source>Radius of the square dilation of both images, so near readings overlap (0 = none).</source>
        <translation>Radius der quadratischen Dilatation beider Bilder, damit nahe Messwerte überlappen (0 = keine).</translation>
    </message>
    <message>
        <source>Hanning window</source>
        <translation>Hanning-Fenster</translation>
    </message>
    <message>
        <source>Weight the images by a Hanning window before the FFT.</source>
        <translation>Die Bilder vor der FFT mit einem Hanning-Fenster gewichten.</translation>
    </message>
    <message>
        <source>Template crop</source>
        <translation>Template-Zuschnitt</translation>
    </message>
    <message>
        <source>Border of the current translation image zeroed before correlating (paper: 100).</source>
        <translation>Rand des aktuellen Translationsbilds, der vor dem Korrelieren genullt wird (Paper: 100).</translation>
    </message>
    <message>
        <source>Minimum response</source>
        <translation>Min. Antwort</translation>
    </message>
    <message>
        <source>A correlation peak below this is reported and the previous motion used instead.</source>
        <translation>Ein Korrelationsmaximum darunter wird gemeldet und stattdessen die vorige Bewegung verwendet.</translation>
    </message>
    <message>
        <source>Derotate before translating</source>
        <translation>Vor Translation derotieren</translation>
    </message>
    <message>
        <source>Rotate the current scan by the found rotation before its translation image is made.</source>
        <translation>Den aktuellen Scan um die gefundene Rotation drehen, bevor sein Translationsbild erstellt wird.</translation>
    </message>
    <message>
        <source>1 = the paper: rotation, then translation. Each further pass re-measures the rotation on the current scan moved back by the translation found (a sideways move also turns the angle x range image), then the translation again.</source>
        <translation>1 = das Paper: Rotation, dann Translation. Jeder weitere Durchgang misst die Rotation am um die gefundene Translation zurückverschobenen aktuellen Scan neu (eine Seitwärtsbewegung dreht auch das Winkel-x-Entfernung-Bild), dann wieder die Translation.</translation>
    </message>
    <message>
        <source>Maximum shift</source>
        <translation>Max. Verschiebung</translation>
    </message>
    <message>
        <source>The peak is searched within this of the previous frame's pose; below half the plant spacing a row moved by one plant cannot be mistaken for no motion.</source>
        <translation>Das Maximum wird innerhalb dieses Abstands von der Pose des vorigen Frames gesucht; unter dem halben Pflanzabstand kann eine um eine Pflanze verschobene Reihe nicht mit Stillstand verwechselt werden.</translation>
    </message>
    <message>
        <source>Maximum rotation</source>
        <translation>Max. Rotation</translation>
    </message>
    <message>
        <source>The rotation peak is searched within this of the predicted rotation.</source>
        <translation>Das Rotationsmaximum wird innerhalb dieses Werts um die vorhergesagte Rotation gesucht.</translation>
    </message>
    <message>
        <source>Keyframe distance</source>
        <translation>Schlüsselbild-Distanz</translation>
    </message>
    <message>
        <source>Register against the last keyframe until this far from it; 0 = every previous scan.</source>
        <translation>Gegen das letzte Schlüsselbild registrieren, bis man so weit davon entfernt ist; 0 = jeder vorige Scan.</translation>
    </message>
    <message>
        <source>Keyframe angle</source>
        <translation>Schlüsselbild-Winkel</translation>
    </message>
    <message>
        <source>... or until this much rotation from it.</source>
        <translation>... oder bis zu so viel Rotation davon.</translation>
    </message>
    <message>
        <source>Integration</source>
        <translation>Integration</translation>
    </message>
    <message>
        <source>'paper' sums the shifts as measured (Eqs. 10-12); 'world_frame' rotates each by the heading first.</source>
        <translation>'paper' summiert die Verschiebungen wie gemessen (Gl. 10-12); 'world_frame' dreht jede zuvor um den Kurswinkel.</translation>
    </message>
    <message>
        <source>Cell size of the occupancy grid.</source>
        <translation>Zellgröße des Belegungsgitters.</translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell.</source>
        <translation>Belegung, die ein Treffer einer unbekannten Zelle gibt.</translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell.</source>
        <translation>Belegung, die ein Fehlschlag einer unbekannten Zelle gibt.</translation>
    </message>
    <message>
        <source>Lepej &amp; Rakun 2016 as published: 1024 px translation images at 0.01 m (the paper's 0.07 m cannot hold a 4 m scan) with a 100 px crop, every scan registered against the previous one, the translation image not derotated, the shifts summed unrotated (Eqs. 10-12). Use it to reproduce Table 1; the defaults (derotated, world-frame integration) are ours.</source>
        <translation>Lepej &amp; Rakun 2016 wie veröffentlicht: 1024-px-Translationsbilder bei 0.01 m (die 0.07 m des Papers können keinen 4-m-Scan fassen) mit 100 px Zuschnitt, jeder Scan gegen den vorigen registriert, das Translationsbild nicht derotiert, die Verschiebungen ungedreht summiert (Gl. 10-12). Damit Tabelle 1 reproduzieren; die Standardwerte (derotiert, Integration im Welt-Frame) sind unsere.</translation>
    </message>
    <message>
        <source>UAV lane mapping</source>
        <translation>UAV-Fahrgassenkartierung</translation>
    </message>
    <message>
        <source>CSF ground filter, grid and structure maps, Voronoi lane graph and Dijkstra lanes from a UAV cloud of an orchard.</source>
        <translation>CSF-Bodenfilter, Gitter- und Strukturkarten, Voronoi-Fahrgassengraph und Dijkstra-Fahrgassen aus einer UAV-Punktwolke einer Obstanlage.</translation>
    </message>
    <message>
        <source>Lanes for a ground robot from a UAV photogrammetry cloud of an orchard: CSF ground, grid map, structure map, Voronoi lane graph, Dijkstra lanes (uav-orchard-lane-mapping).</source>
        <translation>Fahrgassen für einen Bodenroboter aus einer UAV-Photogrammetrie-Punktwolke einer Obstanlage: CSF-Boden, Gitterkarte, Strukturkarte, Voronoi-Fahrgassengraph, Dijkstra-Fahrgassen (uav-orchard-lane-mapping).</translation>
    </message>
    <message>
        <source>The orchard's cloud.</source>
        <translation>Die Punktwolke der Obstanlage.</translation>
    </message>
    <message>
        <source>Ground (CSF)</source>
        <translation>Boden (CSF)</translation>
    </message>
    <message>
        <source>Grid map</source>
        <translation>Gitterkarte</translation>
    </message>
    <message>
        <source>Structure map</source>
        <translation>Strukturkarte</translation>
    </message>
    <message>
        <source>Lane graph</source>
        <translation>Fahrgassengraph</translation>
    </message>
    <message>
        <source>Lanes</source>
        <translation>Fahrgassen</translation>
    </message>
    <message>
        <source>Cloth resolution</source>
        <translation>Tuchauflösung</translation>
    </message>
    <message>
        <source>Spacing of CSF's cloth particles; coarser bridges larger objects.</source>
        <translation>Abstand der Tuchpartikel von CSF; gröber überbrückt größere Objekte.</translation>
    </message>
    <message>
        <source>Rigidness</source>
        <translation>Steifigkeit</translation>
    </message>
    <message>
        <source>CSF's constraint passes: 1 steep slopes, 2 relief, 3 flat terrain.</source>
        <translation>Constraint-Durchgänge von CSF: 1 steile Hänge, 2 Relief, 3 flaches Gelände.</translation>
    </message>
    <message>
        <source>Time step</source>
        <translation>Zeitschritt</translation>
    </message>
    <message>
        <source>CSF's simulation time step (0.65 in the CSF paper).</source>
        <translation>Simulationszeitschritt von CSF (0.65 im CSF-Paper).</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <source>At most this many cloth simulation steps (it stops earlier once settled).</source>
        <translation>Höchstens so viele Schritte der Tuchsimulation (sie stoppt früher, sobald sie sich gesetzt hat).</translation>
    </message>
    <message>
        <source>Classification threshold</source>
        <translation>Klassifikationsschwelle</translation>
    </message>
    <message>
        <source>Points within this distance of the cloth are ground (LAS class 2).</source>
        <translation>Punkte innerhalb dieses Abstands vom Tuch sind Boden (LAS-Klasse 2).</translation>
    </message>
    <message>
        <source>Slope smoothing</source>
        <translation>Hangglättung</translation>
    </message>
    <message>
        <source>CSF's post-processing: put hanging particles beside settled ones onto steep terrain.</source>
        <translation>Nachbearbeitung von CSF: hängende Partikel neben gesetzten auf steiles Gelände legen.</translation>
    </message>
    <message>
        <source>Points higher than this above the cloth are dropped (paper: 2.0 m, the tallest platform).</source>
        <translation>Punkte, die höher als dies über dem Tuch liegen, werden verworfen (Paper: 2.0 m, die höchste Plattform).</translation>
    </message>
    <message>
        <source>Grid cell size</source>
        <translation>Gitterzellgröße</translation>
    </message>
    <message>
        <source>Cell edge of the grid map (0.1 m: the label rasters' cell, ~7 points per cell at 700 points/m2).</source>
        <translation>Zellkante der Gitterkarte (0.1 m: die Zelle der Label-Raster, ~7 Punkte je Zelle bei 700 Punkten/m2).</translation>
    </message>
    <message>
        <source>Height threshold</source>
        <translation>Höhenschwelle</translation>
    </message>
    <message>
        <source>A point higher than this above the cloth counts as non-ground in the grid map.</source>
        <translation>Ein Punkt, der höher als dies über dem Tuch liegt, zählt in der Gitterkarte als Nicht-Boden.</translation>
    </message>
    <message>
        <source>Crop width min</source>
        <translation>Reihenbreite min.</translation>
    </message>
    <message>
        <source>Narrowest crop row of the correlation kernels.</source>
        <translation>Schmalste Pflanzenreihe der Korrelationskerne.</translation>
    </message>
    <message>
        <source>Crop width max</source>
        <translation>Reihenbreite max.</translation>
    </message>
    <message>
        <source>Widest crop row of the correlation kernels.</source>
        <translation>Breiteste Pflanzenreihe der Korrelationskerne.</translation>
    </message>
    <message>
        <source>Lane width min</source>
        <translation>Gassenbreite min.</translation>
    </message>
    <message>
        <source>Narrowest lane of the kernels (berry 1.0 m, apple 4.0 m).</source>
        <translation>Schmalste Fahrgasse der Kerne (Beeren 1.0 m, Apfel 4.0 m).</translation>
    </message>
    <message>
        <source>Lane width max</source>
        <translation>Gassenbreite max.</translation>
    </message>
    <message>
        <source>Widest lane of the kernels (berry 1.5 m, apple 4.5 m).</source>
        <translation>Breiteste Fahrgasse der Kerne (Beeren 1.5 m, Apfel 4.5 m).</translation>
    </message>
    <message>
        <source>Kernel step</source>
        <translation>Kernschritt</translation>
    </message>
    <message>
        <source>One kernel per this much of the width ranges (paper: 10 cm).</source>
        <translation>Ein Kern je so viel der Breitenbereiche (Paper: 10 cm).</translation>
    </message>
    <message>
        <source>Kernel combination</source>
        <translation>Kernkombination</translation>
    </message>
    <message>
        <source>Every crop width with every lane width (crossed) or the i-th with the i-th (paired).</source>
        <translation>Jede Reihenbreite mit jeder Gassenbreite (gekreuzt) oder die i-te mit der i-ten (gepaart).</translation>
    </message>
    <message>
        <source>Kernel length</source>
        <translation>Kernlänge</translation>
    </message>
    <message>
        <source>Breadth of the kernels along the rows.</source>
        <translation>Ausdehnung der Kerne entlang der Reihen.</translation>
    </message>
    <message>
        <source>Moving average</source>
        <translation>Gleitender Mittelwert</translation>
    </message>
    <message>
        <source>Moving average along the rows after the correlation.</source>
        <translation>Gleitender Mittelwert entlang der Reihen nach der Korrelation.</translation>
    </message>
    <message>
        <source>Closing size</source>
        <translation>Closing-Größe</translation>
    </message>
    <message>
        <source>Square element of the closing after Otsu's threshold.</source>
        <translation>Quadratisches Element des Closings nach dem Otsu-Schwellwert.</translation>
    </message>
    <message>
        <source>Minimum end segment</source>
        <translation>Min. Endsegment</translation>
    </message>
    <message>
        <source>Dead-end edges of the lane graph shorter than this are pruned (paper: 2.0 m).</source>
        <translation>Sackgassen-Kanten des Fahrgassengraphs, die kürzer sind, werden entfernt (Paper: 2.0 m).</translation>
    </message>
    <message>
        <source>Minimum width</source>
        <translation>Min. Breite</translation>
    </message>
    <message>
        <source>Edges narrower than this in the structure map are pruned (paper: 0.5 m).</source>
        <translation>Kanten, die in der Strukturkarte schmaler sind, werden entfernt (Paper: 0.5 m).</translation>
    </message>
    <message>
        <source>Start / goal points</source>
        <translation>Start-/Zielpunkte</translation>
    </message>
    <message>
        <source>Point features in the CRS taken in pairs (start, goal); empty: the lanes between detected rows.</source>
        <translation>Punktmerkmale im CRS, paarweise genommen (Start, Ziel); leer: die Fahrgassen zwischen erkannten Reihen.</translation>
    </message>
    <message>
        <source>Unit of a cloud without CRS</source>
        <translation>Einheit einer Wolke ohne KBS</translation>
    </message>
    <message>
        <source>Metres per coordinate unit of a cloud whose unit is unknown (no CRS; 0.3048 for feet), so that metre parameters mean metres; 1 for metres or a cloud whose CRS names its unit.</source>
        <translation>Meter je Koordinateneinheit einer Wolke mit unbekannter Einheit (kein KBS; 0.3048 für Fuß), damit Meter-Parameter Meter bedeuten; 1 für Meter oder eine Wolke, deren KBS die Einheit nennt.</translation>
    </message>
    <message>
        <source>Points per tile</source>
        <translation>Punkte je Kachel</translation>
    </message>
    <message>
        <source>A cloud of more points is ground-filtered in overlapping tiles of about this many points (CSF's memory is one tile's); 0: never tiled.</source>
        <translation>Eine Wolke mit mehr Punkten wird in überlappenden Kacheln mit etwa so vielen Punkten bodengefiltert (CSF braucht den Speicher einer Kachel); 0: nie gekachelt.</translation>
    </message>
    <message>
        <source>Tile overlap</source>
        <translation>Kachelüberlappung</translation>
    </message>
    <message>
        <source>Each tile is grown by this on every side: wider than what the cloth must bridge.</source>
        <translation>Jede Kachel wird auf jeder Seite um so viel vergrößert: breiter als das, was das Tuch überbrücken muss.</translation>
    </message>
    <message>
        <source>Full ratio</source>
        <translation>Vollanteil</translation>
    </message>
    <message>
        <source>Share of a cell's points above the height threshold at which it is fully occupied (the ratios are normalised by it); 1: the plain ratio.</source>
        <translation>Anteil der Punkte einer Zelle über der Höhenschwelle, ab dem sie voll belegt ist (die Anteile werden damit normiert); 1: der einfache Anteil.</translation>
    </message>
    <message>
        <source>Apple orchard on trunks (spindle trees up to ~3.5 m, rows ~4.5 m apart): the height cut above the crowns (4 m), grass below 0.5 m is ground, a cell half covered by canopy points is occupied, canopies 0.8-1.5 m wide, free lanes 3.0-3.7 m.</source>
        <translation>Apfelplantage auf Stämmen (Spindelbäume bis ~3.5 m, Reihen ~4.5 m auseinander): Höhenschnitt über den Kronen (4 m), Gras unter 0.5 m ist Boden, eine zur Hälfte von Kronenpunkten bedeckte Zelle ist belegt, Kronen 0.8-1.5 m breit, freie Fahrgassen 3.0-3.7 m.</translation>
    </message>
    <message>
        <source>Berry field: the paper's crop rows 0.2-0.7 m and lanes 1.0-1.5 m; lane grass below 0.35 m is ground, a cell half covered by canopy points is occupied.</source>
        <translation>Beerenfeld: die Pflanzenreihen 0.2-0.7 m und Fahrgassen 1.0-1.5 m des Papers; Gras in den Fahrgassen unter 0.35 m ist Boden, eine zur Hälfte von Pflanzenpunkten bedeckte Zelle ist belegt.</translation>
    </message>
    <message>
        <source>Drops points of chosen classes, crops a point cloud to a region of interest, downsamples it on a voxel grid and removes statistical outliers.</source>
        <translation>Verwirft Punkte gewählter Klassen, beschneidet eine Punktwolke auf einen interessierenden Bereich, dünnt sie auf einem Voxelgitter aus und entfernt statistische Ausreißer.</translation>
    </message>
    <message>
        <source>Class filter</source>
        <translation>Klassenfilter</translation>
    </message>
    <message>
        <source>Drop classes</source>
        <translation>Klassen verwerfen</translation>
    </message>
    <message>
        <source>Classes whose points are removed, as comma-separated codes and ranges: 7,18 drops LAS noise, 3-5 the vegetation classes. The cloud's own classes (LAS classification, a recording's label field). Empty (the default) keeps every point.</source>
        <translation>Klassen, deren Punkte entfernt werden, als kommagetrennte Codes und Bereiche: 7,18 verwirft LAS-Rauschen, 3-5 die Vegetationsklassen. Die eigenen Klassen der Wolke (LAS-Klassifikation, das Label-Feld einer Aufzeichnung). Leer (Standard) behält jeden Punkt.</translation>
    </message>
    <message>
        <source>Doubtful margin</source>
        <translation>Zweifelsgrenze (Abstand)</translation>
    </message>
    <message>
        <source>A node is doubtful when its match scores less than this above the best pose outside 0.3 m / 10 deg of it (branch-and-bound matches only).</source>
        <translation>Ein Knoten ist zweifelhaft, wenn sein Abgleich weniger als diesen Wert über der besten Pose außerhalb von 0.3 m / 10° liegt (nur Branch-and-Bound-Abgleiche).</translation>
    </message>
    <message>
        <source>Doubtful beam conflicts</source>
        <translation>Zweifelhafte Strahlkonflikte</translation>
    </message>
    <message>
        <source>A node is doubtful when more than this share of its beams cross submap walls.</source>
        <translation>Ein Knoten ist zweifelhaft, wenn mehr als dieser Anteil seiner Strahlen Wände der Submap durchquert.</translation>
    </message>
    <message>
        <source>Hold after a doubtful match</source>
        <translation>Nach zweifelhaftem Abgleich halten</translation>
    </message>
    <message>
        <source>Without odometry: after a doubtful match, predict the next scan at its pose instead of repeating its motion (constant velocity spins a wrong turn on).</source>
        <translation>Ohne Odometrie: nach einem zweifelhaften Abgleich den nächsten Scan an dessen Pose vorhersagen, statt seine Bewegung zu wiederholen (konstante Geschwindigkeit setzt eine falsche Drehung fort).</translation>
    </message>
    <message>
        <source>Re-match doubtful nodes</source>
        <translation>Zweifelhafte Knoten neu abgleichen</translation>
    </message>
    <message>
        <source>After the loop rounds, match each doubtful node again against its neighbours' scans at their optimised poses (without its own) and keep a confident result.</source>
        <translation>Nach den Schleifenrunden jeden zweifelhaften Knoten erneut gegen die Scans seiner Nachbarn an deren optimierten Posen abgleichen (ohne seinen eigenen) und ein sicheres Ergebnis übernehmen.</translation>
    </message>
    <message>
        <source>Re-match neighbours</source>
        <translation>Nachbarn für Neuabgleich</translation>
    </message>
    <message>
        <source>Nodes before and after a doubtful node whose scans it is matched against.</source>
        <translation>Knoten vor und nach einem zweifelhaften Knoten, gegen deren Scans er abgeglichen wird.</translation>
    </message>
    <message>
        <source>Loop closure on the likelihood field</source>
        <translation>Schleifenschluss auf dem Likelihood-Feld</translation>
    </message>
    <message>
        <source>Score loop closures on each finished submap's likelihood field (likelihood_sigma) instead of its probabilities; loop_min_score is then a mean likelihood. For large halls seen by sparse beams, whose young submaps never reach a mean probability of 0.55.</source>
        <translation>Schleifenschlüsse auf dem Likelihood-Feld jeder fertigen Submap (likelihood_sigma) statt auf ihren Wahrscheinlichkeiten bewerten; loop_min_score ist dann eine mittlere Likelihood. Für große Hallen mit spärlichen Strahlen, deren junge Submaps nie eine mittlere Wahrscheinlichkeit von 0.55 erreichen.</translation>
    </message>
    <message>
        <source>Planted failure scan</source>
        <translation>Gepflanzter Fehler: Scan</translation>
    </message>
    <message>
        <source>Test hook: the match of this frame is moved by plant_failure_distance forward and plant_failure_angle, and local SLAM goes on from there. -1: none.</source>
        <translation>Testhaken: der Abgleich dieses Frames wird um plant_failure_distance nach vorn und um plant_failure_angle verschoben, und das lokale SLAM macht von dort weiter. -1: keiner.</translation>
    </message>
    <message>
        <source>Planted failure distance</source>
        <translation>Gepflanzter Fehler: Abstand</translation>
    </message>
    <message>
        <source>How far forward the planted failure moves its match.</source>
        <translation>Wie weit der gepflanzte Fehler seinen Abgleich nach vorn verschiebt.</translation>
    </message>
    <message>
        <source>Planted failure angle</source>
        <translation>Gepflanzter Fehler: Winkel</translation>
    </message>
    <message>
        <source>How far the planted failure turns its match.</source>
        <translation>Wie weit der gepflanzte Fehler seinen Abgleich dreht.</translation>
    </message>
    <message>
        <source>Remove ground</source>
        <translation>Boden entfernen</translation>
    </message>
    <message>
        <source>Drop points lower than ground_height above base_link before registration. The ground rings of a tilted LiDAR lie at the same place in every sweep and pull GICP towards zero motion (agrisim maize: 72 % of the true motion with them, 96 % without).</source>
        <translation>Punkte unterhalb von ground_height über base_link vor der Registrierung verwerfen. Die Bodenringe eines geneigten LiDAR liegen in jedem Sweep an derselben Stelle und ziehen GICP zur Bewegung null (agrisim-Mais: mit ihnen 72 % der wahren Bewegung, ohne 96 %).</translation>
    </message>
    <message>
        <source>Ground height</source>
        <translation>Bodenhöhe</translation>
    </message>
    <message>
        <source>With remove_ground: points below this height above base_link (flat ground) go.</source>
        <translation>Mit remove_ground: Punkte unterhalb dieser Höhe über base_link (ebener Boden) werden verworfen.</translation>
    </message>
    <message>
        <source>Manual closure linear window</source>
        <translation>Manueller Schleifenschluss: lineares Fenster</translation>
    </message>
    <message>
        <source>Half size in x and y of the search around an operator's placement of a scan over a submap (a manual loop closure): how far off the placement may be.</source>
        <translation>Halbe Größe in x und y der Suche um die Platzierung eines Scans über einer Submap durch den Bediener (ein manueller Schleifenschluss): wie weit die Platzierung danebenliegen darf.</translation>
    </message>
    <message>
        <source>Manual closure angular window</source>
        <translation>Manueller Schleifenschluss: Winkelfenster</translation>
    </message>
    <message>
        <source>Half size in yaw of the search around an operator's placement.</source>
        <translation>Halbe Größe der Suche im Gierwinkel um die Platzierung des Bedieners.</translation>
    </message>
    <message>
        <source>Motion of a rejected frame</source>
        <translation>Bewegung eines verworfenen Frames</translation>
    </message>
    <message>
        <source>A frame below min_response repeats the previous motion ('repeat'), or its translation without its rotation ('straight': an empty scan past a row's end would otherwise keep turning by the last noisy rotation).</source>
        <translation>Ein Frame unter min_response wiederholt die vorige Bewegung ('repeat') oder deren Verschiebung ohne Drehung ('straight': ein leerer Scan hinter dem Reihenende würde sich sonst um die letzte verrauschte Drehung weiterdrehen).</translation>
    </message>
    <message>
        <source>Refinement</source>
        <translation>Verfeinerung</translation>
    </message>
    <message>
        <source>Not in the paper: each pose refined against a local map of the previous scans by afpcp's Ceres matcher ('ceres'), or its correlative search then Ceres ('correlative_ceres'); 'none' = the paper.</source>
        <translation>Nicht im Paper: jede Pose wird gegen eine lokale Karte der vorigen Scans mit dem Ceres-Matcher von afpcp verfeinert ('ceres') oder mit dessen Korrelationssuche und dann Ceres ('correlative_ceres'); 'none' = das Paper.</translation>
    </message>
    <message>
        <source>Refinement window</source>
        <translation>Verfeinerungsfenster</translation>
    </message>
    <message>
        <source>Previous scans drawn into the local map.</source>
        <translation>Vorige Scans, die in die lokale Karte eingetragen werden.</translation>
    </message>
    <message>
        <source>Refinement scan spacing</source>
        <translation>Scanabstand der Verfeinerung</translation>
    </message>
    <message>
        <source>Only scans at least this far apart are drawn into the local map (0 = every scan).</source>
        <translation>Nur Scans mit mindestens diesem Abstand werden in die lokale Karte eingetragen (0 = jeder Scan).</translation>
    </message>
    <message>
        <source>Refinement map resolution</source>
        <translation>Kartenauflösung der Verfeinerung</translation>
    </message>
    <message>
        <source>Cell size of the local map.</source>
        <translation>Zellgröße der lokalen Karte.</translation>
    </message>
    <message>
        <source>Refinement translation weight</source>
        <translation>Verschiebungsgewicht der Verfeinerung</translation>
    </message>
    <message>
        <source>Ceres weight holding x, y at the phase-correlation pose.</source>
        <translation>Ceres-Gewicht, das x, y an der Pose der Phasenkorrelation hält.</translation>
    </message>
    <message>
        <source>Refinement rotation weight</source>
        <translation>Drehgewicht der Verfeinerung</translation>
    </message>
    <message>
        <source>Ceres weight holding the yaw at its start.</source>
        <translation>Ceres-Gewicht, das den Gierwinkel am Startwert hält.</translation>
    </message>
    <message>
        <source>Refinement linear window</source>
        <translation>Lineares Fenster der Verfeinerung</translation>
    </message>
    <message>
        <source>Correlative search +- in x and y ('correlative_ceres').</source>
        <translation>Korrelationssuche +- in x und y ('correlative_ceres').</translation>
    </message>
    <message>
        <source>Refinement angular window</source>
        <translation>Winkelfenster der Verfeinerung</translation>
    </message>
    <message>
        <source>Correlative search +- in yaw ('correlative_ceres').</source>
        <translation>Korrelationssuche +- im Gierwinkel ('correlative_ceres').</translation>
    </message>
    <message>
        <source>Not the paper: each phase-correlation pose refined against a local map of the last 100 scans (afpcp's correlative search within 0.1 m / 15 deg, then Ceres with translation weight 1 and rotation weight 0.5), 512 px images at 0.02 m (crop 50), and a rejected frame (an empty scan past a row's end) repeating the translation without the rotation. Chosen on two rows (vineyard 16 m at 1.2 m, apple 16 m at 0.4 m); docs/benchmarks/phasecorr.md reports the other six and the 60 m row.</source>
        <translation>Nicht das Paper: jede Pose der Phasenkorrelation wird gegen eine lokale Karte der letzten 100 Scans verfeinert (Korrelationssuche von afpcp innerhalb 0,1 m / 15 Grad, dann Ceres mit Verschiebungsgewicht 1 und Drehgewicht 0,5), 512-px-Bilder mit 0,02 m (Beschnitt 50), und ein verworfener Frame (ein leerer Scan hinter dem Reihenende) wiederholt die Verschiebung ohne die Drehung. Gewählt an zwei Reihen (Weinberg 16 m auf 1,2 m, Apfel 16 m auf 0,4 m); docs/benchmarks/phasecorr.md berichtet die anderen sechs und die 60-m-Reihe.</translation>
    </message>
    <message>
        <source>Follow the runner-up of a doubtful match</source>
        <translation>Zweitbeste Pose eines unsicheren Abgleichs verfolgen</translation>
    </message>
    <message>
        <source>After a doubtful match, also run local SLAM on from its runner-up pose (the best pose outside 0.3 m / 10 deg of it) for this many frames, and take the runner-up when its matches of those frames score higher on average by more than doubt_min_margin. 0: off.</source>
        <translation>Nach einem unsicheren Abgleich lokales SLAM so viele Frames lang auch von seiner zweitbesten Pose aus (der besten Pose außerhalb von 0,3 m / 10° um ihn) weiterführen und die zweitbeste übernehmen, wenn ihre Abgleiche dieser Frames im Mittel um mehr als doubt_min_margin besser bewertet sind. 0: aus.</translation>
    </message>
    <message>
        <source>ROI behind</source>
        <translation>ROI hinten</translation>
    </message>
    <message>
        <source>Near end of the ROI behind the LiDAR (paper: 0, the ROI starts at the LiDAR). 10 here, the whole ring: past the row end the paper's ROI holds no stalk, odometry kept the wheel prior through the turn and the heading error it took stayed (48 days, seed 2, with max_row_angle and max_turn: end-point error 5.82 -&gt; 1.62 % over 34 m, docs/benchmarks/maize.md). The RS-LiDAR-32 sees 360 deg; behind, the tilted beams meet the seed slice from 3.5 m on.</source>
        <translation>Nahes Ende der ROI hinter dem LiDAR (Paper: 0, die ROI beginnt am LiDAR). Hier 10, der ganze Ring: hinter dem Reihenende enthält die ROI des Papers keinen Stängel, die Odometrie behielt durch die Wende den Radodometrie-Prior, und der dabei aufgenommene Kursfehler blieb (48 Tage, Seed 2, mit max_row_angle und max_turn: Endpunktfehler 5,82 -&gt; 1,62 % über 34 m, docs/benchmarks/maize.md). Der RS-LiDAR-32 sieht 360°; hinten treffen die geneigten Strahlen die Saatschicht ab 3,5 m.</translation>
    </message>
    <message>
        <source>Row direction search</source>
        <translation>Suche der Reihenrichtung</translation>
    </message>
    <message>
        <source>The planting-line check searches the rows' direction within this angle of the LiDAR's x axis (paper: 0, rows straight ahead). 90 here: in a headland turn the rows run at any angle through the LiDAR frame, and the check along x alone rejects most stalks in view (a field turned by 37 deg: under 60 of 100 kept).</source>
        <translation>Die Prüfung der Pflanzlinien sucht die Richtung der Reihen innerhalb dieses Winkels zur x-Achse des LiDAR (Paper: 0, Reihen geradeaus). Hier 90: in einer Vorgewendewende verlaufen die Reihen unter beliebigem Winkel durch den LiDAR-Rahmen, und die Prüfung nur entlang x verwirft die meisten sichtbaren Stängel (ein um 37° gedrehtes Feld: unter 60 von 100 behalten).</translation>
    </message>
    <message>
        <source>Turn limit</source>
        <translation>Drehgrenze</translation>
    </message>
    <message>
        <source>A sweep turning more than this (by the motion prior) keeps the prior in odometry and mapping; 0 never; not in the paper. 3 here: in agrisim's 0.3 m headland turn the robot turns 9.5 deg per 0.1 s sweep, which skews a stalk 5 m away by up to 0.8 m (no deskew); registering those sweeps left -5.7 deg of heading error after the turn (48 days, seed 1), the wheels' yaw over the 2 s of the turn -0.4 deg. Along a lane the robot turns &lt; 0.5 deg per sweep.</source>
        <translation>Ein Sweep, der sich (nach dem Bewegungs-Prior) stärker dreht, behält in Odometrie und Kartierung den Prior; 0: nie; nicht im Paper. Hier 3: in der 0,3-m-Vorgewendewende von agrisim dreht sich der Roboter um 9,5° pro Sweep von 0,1 s, was einen 5 m entfernten Stängel um bis zu 0,8 m verzerrt (keine Entzerrung); die Registrierung dieser Sweeps hinterließ nach der Wende -5,7° Kursfehler (48 Tage, Seed 1), der Gierwinkel der Räder über die 2 s der Wende -0,4°. Entlang einer Fahrgasse dreht sich der Roboter um &lt; 0,5° pro Sweep.</translation>
    </message>
    <message>
        <source>Deskew</source>
        <translation>Entzerrung</translation>
    </message>
    <message>
        <source>Move each point to where it would have been seen at the sweep's stamp, by its time field and the wheel odometry's last motion (constant velocity; off without odometry or time). A turning sweep (9.5 deg per 0.1 s in a headland turn) smears a stalk 5 m away by ~0.8 m otherwise. Off: on agrisim maize (seed 2) it made the end-point error worse at 48 and 95 days (1.62 -&gt; 2.14 %, 8.20 -&gt; 14.16 %) and did not let the turn's sweeps be registered (docs/benchmarks/maize.md).</source>
        <translation>Verschiebt jeden Punkt dorthin, wo er zum Zeitstempel des Sweeps gesehen worden wäre, anhand seines time-Felds und der letzten Bewegung der Radodometrie (konstante Geschwindigkeit; aus ohne Odometrie oder time). Ein drehender Sweep (9,5° pro 0,1 s in einer Vorgewendewende) verzerrt sonst einen 5 m entfernten Stängel um ca. 0,8 m. Aus: auf agrisim-Mais (Seed 2) verschlechterte es den Endpunktfehler bei 48 und 95 Tagen (1,62 -&gt; 2,14 %, 8,20 -&gt; 14,16 %) und ließ die Sweeps der Wende nicht registrieren (docs/benchmarks/maize.md).</translation>
    </message>
    <message>
        <source>Keep a misfit scan out of the submaps</source>
        <translation>Fehlpassenden Scan aus den Submaps heraushalten</translation>
    </message>
    <message>
        <source>A doubtful match scoring under this share of the median score of the last 20 nodes keeps its scan out of the submaps (its node and pose stay; never two in a row): a scan that fits nowhere would put what it sees into the submap at a wrong angle for the next scans to inherit. 0: off. The CARMEN presets use 0.6 (edmonton 1.67 -&gt; 0.42 m, no shared log worse; docs/benchmarks/afpcp.md).</source>
        <translation>Ein unsicherer Abgleich, dessen Wert unter diesem Anteil des Medians der letzten 20 Knoten liegt, hält seinen Scan aus den Submaps heraus (Knoten und Pose bleiben; nie zweimal hintereinander): ein Scan, der nirgends passt, würde sonst das Gesehene unter falschem Winkel in die Submap eintragen, und die folgenden Scans würden es übernehmen. 0: aus. Die CARMEN-Presets nutzen 0,6 (edmonton 1,67 -&gt; 0,42 m, kein geteiltes Log schlechter; docs/benchmarks/afpcp.md).</translation>
    </message>
    <message>
        <source>Scan-only 2D laser logs with 1 deg beams that keep a scan every 0.7-1 m and 20-90 deg (the CARMEN benchmark logs, e.g. Intel): no odometry, a 1.5 m / 45 deg real-time window searched by branch and bound on the likelihood field (sigma 0.15 m, about the gap between 1 deg beams 9 m away) with the beam-conflict check, 20 scans per submap, loop closure in five rounds (4 m / 30 deg, 15 m, Huber scale 3). Set range_max to the log's useful range (30 m for Intel) and csm_angular_window=90 where keyframes turn by more than 45 deg. Loop closures are scored on the submaps' likelihood fields (min score 0.7), after a doubtful match its runner-up pose is followed for 10 frames and taken when it matches them better, and a doubtful match scoring under 0.6 of the recent median keeps its scan out of the submaps; all chosen leave-one-out on six CARMEN logs (docs/benchmarks/afpcp.md, 2D robustness).</source>
        <translation>Reine Scan-Logs eines 2D-Lasers mit 1-deg-Strahlen, die alle 0.7-1 m und 20-90 deg einen Scan behalten (die CARMEN-Benchmark-Logs, z. B. Intel): keine Odometrie, ein Echtzeitfenster von 1.5 m / 45 deg, per Branch and Bound auf dem Likelihood-Feld durchsucht (Sigma 0.15 m, etwa der Abstand von 1-deg-Strahlen in 9 m Entfernung), mit Strahlkonflikt-Prüfung, 20 Scans je Teilkarte, Schleifenschluss in fünf Runden (4 m / 30 deg, 15 m, Huber-Skala 3). range_max auf die nutzbare Reichweite des Logs setzen (30 m für Intel) und csm_angular_window=90, wo sich Schlüsselbilder um mehr als 45 deg drehen. Loop-Closures werden auf den Likelihood-Feldern der Submaps bewertet (Mindestwert 0,7), nach einem unsicheren Abgleich wird seine zweitbeste Pose 10 Frames lang mitverfolgt und übernommen, wenn sie diese besser abgleicht, und ein unsicherer Abgleich mit weniger als 0,6 des jüngsten Medians hält seinen Scan aus den Submaps heraus; alles leave-one-out an sechs CARMEN-Logs gewählt (docs/benchmarks/afpcp.md, 2D-Robustheit).</translation>
    </message>
    <message>
        <source>Scan-only 2D laser logs with 0.5 deg beams that keep a scan every 0.7-1 m (CARMEN benchmark logs such as MIT CSAIL): the carmen-keyframes settings with the likelihood field's sigma halved to 0.075 m (the gap between 0.5 deg beams 9 m away) and a 90 deg real-time window for keyframes that turn by more than 45 deg. Set range_max to the log's useful range (30 m for CSAIL, 50 m for the Freiburg campus, with csm_angular_window=45 there). Loop closures are scored on the submaps' likelihood fields (min score 0.7), after a doubtful match its runner-up pose is followed for 10 frames and taken when it matches them better, and a doubtful match scoring under 0.6 of the recent median keeps its scan out of the submaps; all chosen leave-one-out on six CARMEN logs (docs/benchmarks/afpcp.md, 2D robustness).</source>
        <translation>Reine Scan-Logs eines 2D-Lasers mit 0.5-deg-Strahlen, die alle 0.7-1 m einen Scan behalten (CARMEN-Benchmark-Logs wie MIT CSAIL): die carmen-keyframes-Einstellungen mit auf 0.075 m halbiertem Sigma des Likelihood-Felds (der Abstand von 0.5-deg-Strahlen in 9 m Entfernung) und einem Echtzeitfenster von 90 deg für Schlüsselbilder, die sich um mehr als 45 deg drehen. range_max auf die nutzbare Reichweite des Logs setzen (30 m für CSAIL, 50 m für den Freiburger Campus, dort mit csm_angular_window=45). Loop-Closures werden auf den Likelihood-Feldern der Submaps bewertet (Mindestwert 0,7), nach einem unsicheren Abgleich wird seine zweitbeste Pose 10 Frames lang mitverfolgt und übernommen, wenn sie diese besser abgleicht, und ein unsicherer Abgleich mit weniger als 0,6 des jüngsten Medians hält seinen Scan aus den Submaps heraus; alles leave-one-out an sechs CARMEN-Logs gewählt (docs/benchmarks/afpcp.md, 2D-Robustheit).</translation>
    </message>
</context>
</TS>