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
</context>
<context>
    <name>agrimap::workbench::LogDock</name>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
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
        <source>%1 — agrimap workbench</source>
        <translation>%1 — agrimap-Werkbank</translation>
    </message>
    <message>
        <source>opened %1 (%2 streams)</source>
        <translation>%1 geöffnet (%2 Ströme)</translation>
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
</TS>
