<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>CommandLine</name>
    <message>
        <source>agrimap workbench: maps from robot recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open FILE.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select pipeline ID.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set a parameter (repeatable).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the pipeline to the end.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save a screenshot of the window and exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language: en, zh_CN or de.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::DatasetDock</name>
    <message>
        <source>Dataset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No file open. Use File &gt; Open or drop a file on the window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No file open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 messages, %2 s to %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Listed only: agrimap has no decoder for this type.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::LayersDock</name>
    <message>
        <source>Layers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Intensity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Solid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset camera</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::LogDock</name>
    <message>
        <source>Log</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::MainWindow</name>
    <message>
        <source>agrimap workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 points, %3 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plugin %1 not loaded: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no pipeline plugins in %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point clouds (*.pcd *.ply *.bin);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — agrimap workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>opened %1 (%2 streams)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ParamPanel</name>
    <message>
        <source>Unit: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range: %1 … %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steps: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::PipelineDock</name>
    <message>
        <source>Pipeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run one frame, or one batch step after the frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run to the end in the background</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop after the current frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the first frame; cached results are kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no pipeline is selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No pipeline plugins were found.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing the session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a file to run a pipeline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot run on this file: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frames %1/%2, batch steps %3/%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused at %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready: %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::RoiEditor</name>
    <message>
        <source>min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 [m]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::SessionWorker</name>
    <message>
        <source>parameter &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no session</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::StartupScript</name>
    <message>
        <source>timed out waiting for the pipeline or the view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown pipeline &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--run: no pipeline plugin is available</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>run stopped (%1): %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the 3D view rendered black</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::StepList</name>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cache hits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last [ms]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::TextEditor</name>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a file</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
