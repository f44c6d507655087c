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
    <message>
        <source>Open a project: its input, pipeline and parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply the pipeline&apos;s preset NAME before --set.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before the screenshot, put the timeline cursor on frame N (from 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The view the screenshot shows: 3d (default) or map.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>EditCommand</name>
    <message>
        <source>Brush stroke on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close row gaps on %1</source>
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
    <name>agrimap::workbench::ExportDialog</name>
    <message>
        <source>Point cloud (PCD)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ROS 1 bag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nav2 map (PGM + YAML)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GeoTIFF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TUM trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plugin&apos;s files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot create the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write in the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot move into place (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export products</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Products and formats (map edits applied):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Product</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The files written are listed here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export into</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to export: tick a product&apos;s formats first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) written to %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled before the last products.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point cloud (PLY)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point cloud (LAS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GeoJSON line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nav2 route graph (GeoJSON)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nodes and edges (CSV)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::InspectorDock</name>
    <message>
        <source>Inspector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Submaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The submaps the scans were matched against, in creation order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only this submap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hide the map cloud and show the selected submap alone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ghosting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overlay the scan at the cursor on the map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A/B comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep as A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep as B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the current run&apos;s trajectory and map as run A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the current run&apos;s trajectory and map as run B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference trajectory (TUM)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground truth for the pose errors, e.g. ground_truth.tum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TUM trajectories (*.tum *.txt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Submap %1 · frames %2–%3 · %4 occupied cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No submaps: the pipeline outputs no grid per frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pipeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Path length [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>APE RMSE [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>APE max [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RPE RMSE [m/frame]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RPE rotation [deg/frame]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(not kept)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images of this frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pipeline made no images for this frame.</source>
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
    <message>
        <source>Scan time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Submap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per-point time; in the map cloud, the time of the point&apos;s scan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In the map cloud, the submap of the point&apos;s scan; else the ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag the ROI box faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show handles on the ROI box; dragging a face changes the ROI parameter and re-runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RGB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The colour each point was recorded with (LAS, PCD or PLY colours)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour %1 by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The point&apos;s class (LAS classification in ASPRS colours: ground brown, vegetation green, ...; a recording&apos;s label field)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::LogDock</name>
    <message>
        <source>Log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log (warnings %1, errors %2)</source>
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
        <source>opened %1 (%2 streams)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Se&amp;ttings…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run to the end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1%2 — agrimap workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Simulate</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::MapEditor</name>
    <message>
        <source>Grid:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The occupancy grid product that is shown and edited</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to move the map; the wheel zooms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brush</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paint cells along the mouse path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press at one end, release at the other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the corners of a crop row; double-click or Enter fills its gaps up to the maximum length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Free</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the brush and the line mark the cells as</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brush and line radius [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Longest gap along a row that is closed [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no occupancy grid to edit: run a pipeline that makes one</source>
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
    <message>
        <source>Set by the preset %1</source>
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
    <message>
        <source>Run to cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the frames up to the timeline cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A named parameter set for this pipeline; the fields it sets are bold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (yours)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (simulator)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ProjectController</name>
    <message>
        <source>&amp;New project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;project…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save project &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>agrimap projects (*.agrimap.json *.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>agrimap projects (*.agrimap.json *.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them first?</source>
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
    <name>agrimap::workbench::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>System language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes the next time agrimap starts.</source>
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
    <message>
        <source>--preset: pipeline &apos;%1&apos; has no preset &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::StatusPanel</name>
    <message>
        <source>frame %1/%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1 m, y %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x –, y –</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame –</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t = –</source>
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
    <name>agrimap::workbench::SweepDock</name>
    <message>
        <source>Sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a cell to see its map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open s&amp;weep table...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open sweep table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweep tables (sweep.csv *.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No map in %1</source>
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
<context>
    <name>agrimap::workbench::Timeline</name>
    <message>
        <source>Drag to show the frame at that time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the cursor to each frame as the pipeline runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No time span: open a recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s of %2 s · frame %3 of %4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ViewController</name>
    <message>
        <source>No frame at the cursor has run yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pipeline outputs no poses: nothing to overlay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame %1 at %2 s: matched at x %3 m, y %4 m, yaw %5°; %6 points in magenta over the map.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
