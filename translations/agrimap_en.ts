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
    <message>
        <source>Lane edit %1 on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop closure added on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop closure rejected on %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QCoreApplication</name>
    <message>
        <source>class</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::render::VtkView</name>
    <message>
        <source>never classified</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unclassified</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ground</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>low vegetation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>medium vegetation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>high vegetation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>building</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>low point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reserved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>water</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>overlap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wire guard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wire conductor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>transmission tower</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wire connector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bridge deck</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>high noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>intensity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>submap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>grid %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>... more values</source>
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
    <message>
        <source>Tick a stream (or click it) to show it in the 3D view</source>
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
    <name>agrimap::workbench::ImuPlot</name>
    <message>
        <source> yaw rate [deg/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> |acc| [m/s²]</source>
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
    <message>
        <source>Show or hide the points of each class of the selected layer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The per-point field &apos;%1&apos; of the source (a LAS record field or extra bytes, a plant id or label)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all %1 shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 (%3 points)</source>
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
    <name>agrimap::workbench::LoopTool</name>
    <message>
        <source>scan at %1 s picked: drag it where it belongs, Q / E turn it, M matches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no match: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>matched onto the submap of %1 s, score %2: Enter accepts, Esc drops</source>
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
    <message>
        <source>no lane graph to edit: run a pipeline that makes one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; %1 lanes re-planned in %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lanes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the lane graph; the lanes are re-planned after every edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Block edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edge cost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start / goal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag a node (it snaps to the lane centre unless Shift is held); click to add or delete a node; click two nodes for an edge; click an edge to delete, split, block or slow it; click a start and a goal for a lane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>× </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The factor an edge&apos;s length is weighed with (a slow lane)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Snap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A moved node snaps to the lane centre within this radius [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop closures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correct the pose graph: click a loop-closure line to reject it; click a pose to pick its scan, drag it (Q / E turn it) over where it belongs, Match, then Accept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refine the placed scan with the pipeline&apos;s scan matcher (M)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add the match as a loop closure and optimise the graph again (Enter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>loop closures: %1</source>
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
    <name>agrimap::workbench::StreamLayers</name>
    <message>
        <source>no stream %1 in the open file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2) cannot be shown: agrimap has no decoder for it or it is empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no IMU message could be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no transforms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a path needs a map, odom or world frame and a base_link or base_footprint frame; the transforms name %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 -&gt; %3 could not be looked up over the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is a %2 stream: clouds, laser scans, odometry and TF paths and IMU plots are shown</source>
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
        <source>Frame %1 at %2 s: matched at x %3 m, y %4 m, yaw %5°; %6 points in cyan over the map.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ViewPanel</name>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole scene, looking obliquely from the south</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Look straight down, x to the right and y up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A ground grid under the scene; its spacing is written bottom left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click two points to measure the distance between them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure: click the first point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a point in the view to see its coordinates and attributes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1  y %2  z %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CRS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 E %2  N %3  H %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>intensity %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ring %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>class %1%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>instance %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rgb %1 %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no point under the cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure: no point under the cursor, click on a point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure: click the second point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance %1 m   horizontal %2 m   height difference %3 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>plugins</name>
    <message>
        <source>AF-PCP SLAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AF-PCP SLAM (height-band projection of a 16-ring LiDAR, odometry deskew) and its Cartographer 2D control group.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The afpcp greenhouse paper&apos;s SLAM: height-band ROI, odometry deskew and adaptive vertical projection of a multi-ring cloud, then Cartographer-style local and global SLAM.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The multi-ring LiDAR sweeps (x y z intensity ring time).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel odometry (odom -&gt; base_link): the motion prior, and the deskew poses.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ROI filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion deskew</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertical projection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local SLAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Global SLAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR origin above base_link (the floor); heights are measured from there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep only points between min_height and max_height (AF-PCP); the control group keeps every height.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lowest point kept, above the floor (paper: 0.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Highest point kept, above the floor (paper: 1.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closer points (horizontal range from the sensor) are dropped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farther points (horizontal range from the sensor) are dropped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;all&apos; rings (AF-PCP) or only the ring nearest 0 deg elevation, what a 2D laser at sensor height sees (control group).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move every point into the base frame at the sweep start with linearly interpolated wheel odometry (formulas 5-6b).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration of one sweep (paper: 0.1); odometry must cover it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angular bins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bins of the vertical projection over 360 deg (formula 4, paper: 1800).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Submap resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size of the local submaps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan voxel size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan points are merged per voxel before matching and insertion; 0 keeps all.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hit probability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell (odds multiply on later hits).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Miss probability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell (odds multiply on later misses).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scans per submap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Insertions into a submap before the next one starts; two are active.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Missing-data ray</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Free-space ray inserted for a beam without a return; 0 inserts none.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry prior</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predict each pose with the odometry motion since the previous frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Real-time correlative matching</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search a window around the prediction before the Ceres refinement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Branch-and-bound window search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search the correlative window exactly by branch and bound on precomputed max grids (for wide windows, e.g. scan-only logs); the match, not the prediction, then anchors the Ceres translation term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the scan matchers score a point by: the cell&apos;s &apos;probability&apos; (Cartographer), or a &apos;likelihood&apos; field of the distance to the nearest occupied cell (Olson), for logs that keep only a scan every 0.5-1 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Likelihood sigma</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard deviation of the likelihood field around occupied cells. About the gap between neighbouring beams 9 m away (0.15 m for 1 deg beams, 0.075 m for 0.5 deg): a wall seen at a glancing angle is a row of isolated hits, and a narrower field leaves the gaps scoring nothing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Likelihood unknown score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Score of a point in space the submap has not seen as free (free space scores 0): keeps scans from being pulled back into the mapped area.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Beam conflict share</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With branch and bound: when more than this share of a matched scan&apos;s beams would pass through walls of the submap, search for other poses and keep the one with the best score times free share; 1 turns it off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conflict alternatives</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many other poses that search tries (each outside 0.3 m / 10 deg of the ones before).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSM linear window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Half size of the correlative search in x and y.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSM angular window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Half size of the correlative search in yaw.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSM translation cost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Score penalty per metre away from the prediction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSM rotation cost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Score penalty per radian away from the prediction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupied-space weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight of the occupied-space cost (bicubic grid).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Translation weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight pulling x, y towards the odometry prediction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotation weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight pulling yaw towards the correlative result.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ceres iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum iterations of the Ceres scan matcher.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion filter distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A scan is inserted when the robot moved farther since the last insertion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion filter angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A scan is inserted when the robot turned more since the last insertion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion filter time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A scan is inserted when this long has passed since the last insertion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop closure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search loop closures by branch and bound; off only assembles local SLAM.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop minimum score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean probability of the matched points a loop closure needs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop linear window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Half size of the loop-closure search in x and y.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop angular window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Half size of the loop-closure search in yaw.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop search distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Submaps whose origin is farther from the node are not searched.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Branch-and-bound depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Levels of the precomputed max grids.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop node stride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only every n-th node is matched against finished submaps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop search rounds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search, optimise, and search again from the optimised poses, until a round finds nothing new or this many rounds ran.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constraint translation weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Square root information of constraint translations.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constraint rotation weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Square root information of constraint rotations.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Huber scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale of the Huber loss on loop-closure residuals.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimisation iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ceres iterations of the sparse pose adjustment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size of the final occupancy grid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map hit probability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell of the final map (one hit makes it occupied under Nav2&apos;s 0.65).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map miss probability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell of the final map (four misses make it free under Nav2&apos;s 0.196).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cartographer 2D (control group)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s control group: the same SLAM on the single horizontal ring of the cloud, no height band, no deskew.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cartographer 2D (laser scans)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local and global SLAM of AF-PCP / Cartographer 2D on a planar LaserScan stream; odometry is used when the recording has it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The planar laser scans.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>agrisim scene simulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ray-cast agricultural scenes (Embree) written as real recordings with ground truth.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated greenhouse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The afpcp paper&apos;s greenhouse: three suspended-crop rows, a 16-ring LiDAR on a differential-drive robot driving every aisle; writes a ROS 1 bag, the true trajectory and the scene.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crop rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of suspended-crop rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First to last leaf of a row.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top of the canopy.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row centre to row centre.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plant pitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal plant-set spacing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empty gap between plant sets.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Canopy width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Canopy across the row.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leaf area density</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leaf area per canopy volume; the afpcp paper uses 2.945 to 5.301.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leaf area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean area of one leaf.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR rings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rings over -15..+15 deg.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Azimuth steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Firings per turn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turns per second.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Std of the range error.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR above the floor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constant driving speed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Driving time; 0 drives every aisle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left wheel error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relative radius error of the left wheel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right wheel error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relative radius error of the right wheel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel slip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relative speed noise per wheel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same seed, same bytes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bag compression</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chunk compression.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated orchard row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apple or vineyard rows either side of a lane, a planar laser at 0.4 or 1.2 m, optional noisy odometry; writes a ROS 1 bag and the true trajectory.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apple orchard or vineyard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper drives 16 or 32 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lane width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plant spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Along the row.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Missing plants</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of gaps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Laser height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.4 m sees trunks, 1.2 m the canopy (the paper&apos;s two mountings).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field of view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SICK TiM310: 270 deg.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angular step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Between beams.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scans per second.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TiM310: 4 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also record noisy wheel odometry on /odom.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated maize field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The semantic-LOAM paper&apos;s maize field: rows at 20-95 days of growth on uneven ground, a tilted 32-ring LiDAR at 1.2 m driving the lanes at 0.5 m/s, leaves swaying in the wind; writes a ROS 1 bag whose points carry their true class and plant id, the GNSS-like true trajectory and the scene.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Growth stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Days after sowing: mean plant height 0.40 / 0.73 / 0.82 / 2.12 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maize rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Along the rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bare ground beyond the row ends and the outer rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slope along rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dz/dx of the ground.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slope across rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dz/dy of the ground.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bumps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bumps and hollows per 100 m2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bump height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean bump amplitude.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wind sway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leaf-tip sway amplitude.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR tilt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mounting pitch; down is negative.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR above the ground.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Firings per turn (RS-LiDAR-32: 1800 at 10 Hz).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lanes driven (the middle ones).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Driving time; 0 drives every pass.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GNSS rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground-truth pose rate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GNSS noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Std of the ground-truth position.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated UAV orchard survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The UAV lane-mapping paper&apos;s berry field or apple orchard as a photogrammetry-like coloured cloud (LAS 1.4 in a projected CRS) with missing plants, grass, overarching branches and trellis poles, plus its references: pole positions, a label raster and the centre lanes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mixed berries or apple trees.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Area of the rows (1.6 ha berry field).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0: 2.0 m berry, 4.5 m apple.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0: 0.6 m berry, 1.0 m apple.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point density</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points per square metre (703 berry field, 1618 apple orchard).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Std of the reconstruction error per axis.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of empty slots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grass cover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grass tufts per lane area.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overarching branches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of plants with a branch reaching into the lane.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pole spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trellis poles along a row.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row bend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sideways bend of the rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row bearing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clockwise from grid north.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Easting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field corner in the CRS.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Northing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground height at the corner.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EPSG code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Projected CRS (25833: UTM 33N).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raster cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label raster cell size.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cloud preprocessing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ROI crop, voxel downsampling and statistical outlier removal (PCL).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cloud to clean.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ROI crop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voxel downsampling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outlier removal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crop to ROI</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep only the points inside the region of interest (off by default: keeps all).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Region of interest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Box (min/max x, y, z) and horizontal range band, in the cloud&apos;s frame: metres from the LAS min corner for a LAS file (feet are converted at open).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voxel size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edge of the voxels whose points are merged into their centroid; 0 (the default) disables. A centroid takes the majority class, the mean colour and the other LAS fields of its voxel&apos;s first point.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove outliers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply statistical outlier removal (off by default: keeps all).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neighbours whose mean distance characterises a point.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Std-dev ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A point is an outlier when its mean neighbour distance exceeds the cloud mean by this many standard deviations.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hector SLAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hector mapping&apos;s 2D SLAM without odometry, the baseline of the phase-correlation orchard paper.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hector SLAM (baseline)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hector mapping (Kohlbrecher et al. 2011) on a planar LaserScan stream, no odometry: Gauss-Newton scan-to-map matching on a multi-resolution log-odds grid, no loop closure. The phase-correlation orchard paper&apos;s baseline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Returns at or below this range from the laser are dropped (hector_mapping: 0.4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Returns at or beyond this range from the laser are dropped (hector_mapping: 30).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size of the finest map level; each coarser level doubles it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map levels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Levels of the multi-resolution map, matched coarse to fine.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Free update</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Probability one pass of a beam gives a cell (its log-odds are added).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupied update</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Probability one beam ending in a cell gives it (its log-odds are added).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iterations (finest level)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gauss-Newton iterations on the finest level after the first step (hector: 5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iterations (coarser levels)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gauss-Newton iterations on each coarser level after the first step (hector: 3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum turn per step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A Gauss-Newton step turns the pose by at most this much (hector: 0.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map update distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The map is updated when the robot moved farther since the last update.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map update angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The map is updated when the robot turned more since the last update (hector_mapping&apos;s default 0.9; its mapping_default.launch sets 0.06).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A SICK TiM310 (270 deg, 1 deg beams, 15 Hz, 0.05-4 m) between crop rows, as in the phase-correlation orchard paper: the sensor&apos;s own range band instead of hector_mapping&apos;s 0.4-30 m. Hector&apos;s 0.4 m minimum does not cut the row hits (the rows stand about 1.5 m either side of the lane centre; only leaves reaching within 0.4 m of the laser are lost); its 30 m maximum lets the TiM&apos;s own 4 m limit decide. The paper names no Hector settings, so its runs most likely used hector_mapping&apos;s defaults, which this pipeline&apos;s defaults are; this preset only keeps the close returns a 0.05 m sensor gives.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR odometry baselines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame-to-frame GICP odometry and A-LOAM-style feature odometry with mapping: the baselines of the maize semantic-LOAM paper.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GICP odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame-to-frame Generalized ICP (Segal et al. 2009) with a constant-velocity prior: the maize paper&apos;s GICP baseline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The LiDAR sweeps (x y z, LOAM also needs ring), LiDAR frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Downsample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GICP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map cloud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closer points (the robot, the mount, leaves brushing the sensor) are dropped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farther points are dropped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR origin above base_link (agrisim maize: 1.2); turns LiDAR poses into base poses.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mounting pitch of the LiDAR, down &lt; 0 (agrisim maize: -10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map voxel size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The map cloud keeps one centroid per voxel of this edge; 0 keeps every point.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweeps are merged per voxel (centroid) before GICP; 0 keeps every point.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GICP solver</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;pcl&apos;: PCL&apos;s GeneralizedIterativeClosestPoint, the reference; &apos;own&apos;: the same cost with covariances kept per sweep, TBB-parallel and Gauss-Newton on SE(3), faster.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max correspondence distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point pairs farther apart after the current estimate are ignored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GICP iterations (correspondences renewed each time).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transformation epsilon</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GICP stops when an update is smaller.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Covariance neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nearest points per point covariance (Segal et al.: 20).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A sweep with fewer usable points (or correspondences) keeps the motion prior.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LOAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A-LOAM-style LiDAR odometry and mapping (Zhang &amp; Singh 2014): curvature edge and planar features per ring, scan-to-scan odometry, scan-to-map refinement: the maize paper&apos;s LOAM baseline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Features</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan-to-scan odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan-to-map mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points on each side along the ring for the smoothness (LOAM eq. 1; A-LOAM: 5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sectors per ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each sector of a ring picks its own edges and planes (A-LOAM: 6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edges per sector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sharpest points per sector matched by the odometry (A-LOAM: 2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Less-sharp per sector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edge points per sector kept for the next sweep and the map (A-LOAM: 20).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planes per sector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smoothest points per sector matched by the odometry (A-LOAM: 4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edge curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smoothness above which a point can be an edge (A-LOAM: 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plane curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smoothness below which a point can be planar (A-LOAM: 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Less-flat voxel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voxel of the less-flat points kept for the next sweep and the map (A-LOAM: 0.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ceres iterations per correspondence round of scan-to-scan matching (A-LOAM: 4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correspondence distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farthest of the 5 neighbours that make a line or plane correspondence (A-LOAM: 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale of the Huber loss of both registrations (A-LOAM: 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mapping interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan-to-map refinement every n-th sweep; between them the odometry is corrected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local map sweeps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mapped sweeps whose features make the local map.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mapping iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ceres iterations per correspondence round of scan-to-map matching (A-LOAM: 10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local map edge voxel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voxel of the local map&apos;s edge points (A-LOAM: 0.4; 0.2 for thin stalks).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local map plane voxel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voxel of the local map&apos;s planar points (A-LOAM: 0.8).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maize-stalk semantic LOAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Piecewise ground filter, stalk lines as landmarks, point-to-line odometry and mapping.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The maize paper&apos;s LiDAR odometry and mapping: piecewise ground filter, stalk seeds by DBSCAN, region growing and a RANSAC line per stalk, point-to-line odometry and mapping every 4 sweeps against a map of stalk lines.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The LiDAR sweeps (x y z; agrisim&apos;s label and plant_id are used for the Table 3 and 5 figures only).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel odometry: the motion prior (else constant velocity).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Piecewise ground filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stalk segmentation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stalk odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stalk-line mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plant map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;piecewise&apos; (the paper) or one plane over the ROI by Table 3&apos;s baselines: plain RANSAC, IQR gate + RANSAC, IQR gate + least squares.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ROI ahead</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Far end of the pass-through ROI ahead of the LiDAR (paper: 10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ROI half width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Half width of the ROI across (paper: 5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LiDAR above the ground under the robot, h of formulas 1-2 (paper: 1.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mount pitch alpha_L, down &lt; 0 (paper: 0 to -15; agrisim&apos;s default -10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lowest beam</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elevation alpha_b of the lowest ring (RS-LiDAR-32: -25).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertical resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delta alpha between rings (40 deg over 31 gaps for the 32 rings).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rings per slice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>eta of formula 2; not in the paper. 3 gives 7-8 slices within 10 m at 1.2 m and -10 deg, each with &gt;1000 ground points: fewer rings let a slice under dense maize hold too few ground points for a plane.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>IQR coefficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gate [Q1 - k IQR, Q3 + k IQR] of z per slice (paper: 0.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plane RANSAC threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inlier distance of the plane RANSAC; not in the paper: 2 sigma of the LiDAR&apos;s 2 cm range noise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plane RANSAC iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples per plane; not in the paper: 60 find a plane holding &gt;= 40 % of the gated points with probability &gt; 0.98.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validation angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest normal change between neighbouring slices (paper: 15).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validation offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest height step between neighbouring slices where they meet (paper: 0.05).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points lower than this over their slice plane are ground; not in the paper: 2.5 sigma of the range noise, so few ground points stay while a stalk loses 5 cm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed slice height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre of the seed slice above the local ground (paper: 0.27).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed slice thickness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thickness of the seed slice (paper: 0.05). 0.15 here: the paper&apos;s RS-LiDAR-32 packs its rings near the horizon, agrisim&apos;s spreads 32 rings evenly 1.29 deg apart, so 5 cm holds 0-1 ring of a stalk 3 m away (7 cm between rings) and no cluster.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DBSCAN eps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DBSCAN neighbourhood radius R_eps (paper: 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DBSCAN MinPts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DBSCAN core-point count R_MinPts, the point itself included (paper: 5). 3 here: a 2 cm stalk 3 m away returns 2-3 points per ring at 0.2 deg azimuth steps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed width limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A seed cluster wider than this is leaves or several plants; not in the paper: twice a stalk&apos;s diameter plus the 2 cm noise on both sides.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planting-line check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep only seed clusters near planting lines at the row spacing (paper).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance between planting lines, known from sowing (agrisim: 0.6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row tolerance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance of a stalk from its planting line; not in the paper: four times agrisim&apos;s 3 cm plant jitter.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Region growing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s box method (fast) or Jin et al.&apos;s median direction (more accurate).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Growing box size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Footprint of the box method&apos;s slice (paper: 0.10 x 0.10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Growing box height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thickness of the box method&apos;s slice (paper: 0.05).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Growth radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R_d of the median-direction method (paper: 0.05).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Growth height limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Growing upwards stops this high over the ground; not in the paper: above 1 m leaves of 60-95 day maize hide the stalk.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Growth gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empty growing steps crossed before growing stops; not in the paper, whose 5 cm steps assume rings closer than 5 cm: agrisim&apos;s are 7 cm apart at 3 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stalk points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fewest line inliers of a stalk; not in the paper: two rings of two returns each plus the seeds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line RANSAC threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inlier distance of the stalk line; not in the paper: stalk radius (~1 cm) plus the 2 cm range noise, so leaf points 5 cm out are outliers.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertical stalk lines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The RANSAC line selects the stalk&apos;s points; the landmark is then the vertical line through their mean. Not in the paper: from 2-3 rings 7 cm apart with 2 cm noise the fitted direction is off by up to 15 deg, and a tilted reference line drags the pose&apos;s pitch and roll; maize stalks stand within a few degrees of vertical.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stalk tilt limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lines farther than this from vertical are no stalk (a leaf blade); not in the paper.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Association gate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A stalk point votes for the nearest line within this distance; not in the paper: less than half the 0.25 m plant spacing, so a neighbour is never nearer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vote share</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of a stalk&apos;s points that must vote for one line to associate them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Huber loss scale of the residuals; not in the paper: past 5 cm a point is a leaf or a wrong match more often than noise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LM iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Levenberg-Marquardt iterations per registration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight of the ground point-to-plane term; not in the paper, which leaves z, roll and pitch to vertical stalk lines that cannot fix them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tilt prior weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight of the roll and pitch change from the motion prior; not in the paper. Between tall rows the ground is seen only along the lane, which leaves the roll to the stalks; at 60 days it drifted 40 deg in 6 s without this. 50: 1 deg costs about as much as 10 stalk points 3 cm off their lines.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Matched stalks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fewer associated stalks (headland turns) keep the motion prior: two lines fix x, y and yaw, a third guards against one wrong match.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correction limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A registration moving the pose farther than this from the prior is refused: the robot moves 5 cm per sweep at 0.5 m/s and 10 Hz.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweeps a stalk stays matchable for odometry after it was last segmented; not in the paper (previous sweep only): with 1.29 deg rings a stalk is segmented in about one sweep of four, 5 sweeps are 25 cm of travel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweeps between registrations against the stalk-line map (paper: 4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map stalks nearer than this to the LiDAR are matched; a little beyond the ROI.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map voxel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voxel size of the map cloud.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stalk grid resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size of the stalk occupancy grid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stalk confirmations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map registrations a stalk needs to be exported (a candidate seen once is not).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phase-correlation SLAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry-free 2D laser SLAM for orchard and vineyard rows by FFT phase correlation of rasterised scans.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lepej &amp; Rakun&apos;s orchard and vineyard SLAM: consecutive laser scans rasterised and registered by FFT phase correlation, no odometry.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neighbour-row filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phase correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose integration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closer readings are dropped (SICK TiM310: 0.05).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farther readings are dropped; the rotation image spans 0 to this range (TiM310: 4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Readings within half of this either side of straight ahead are kept (paper: 180).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per side, drop the readings far from the median lateral distance (Sec. 3.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row filter share</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of each side&apos;s readings kept around the median (1st to 5th sextile: 0.667).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Translation image size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side of the square Cartesian image (paper: 1024).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Translation image resolution; 0.01 m keeps a 4 m scan inside 1024 px less the crop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotation image size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side of the angle x range image; its rows span 270 deg (paper: 270).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotation from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;angle_range&apos;: one correlation of the angle x range images (the paper); &apos;sides&apos;: their left and right halves each, averaged, so that a forward step (which turns the two sides&apos; readings in opposite directions) is not taken for a rotation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dilation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Radius of the square dilation of both images, so near readings overlap (0 = none).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hanning window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight the images by a Hanning window before the FFT.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Template crop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Border of the current translation image zeroed before correlating (paper: 100).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A correlation peak below this is reported and the previous motion used instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derotate before translating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate the current scan by the found rotation before its translation image is made.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 = the paper: rotation, then translation. Each further pass re-measures the rotation on the current scan moved back by the translation found (a sideways move also turns the angle x range image), then the translation again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum shift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The peak is searched within this of the previous frame&apos;s pose; below half the plant spacing a row moved by one plant cannot be mistaken for no motion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rotation peak is searched within this of the predicted rotation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyframe distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Register against the last keyframe until this far from it; 0 = every previous scan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyframe angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>... or until this much rotation from it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Integration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;paper&apos; sums the shifts as measured (Eqs. 10-12); &apos;world_frame&apos; rotates each by the heading first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size of the occupancy grid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lepej &amp; Rakun 2016 as published: 1024 px translation images at 0.01 m (the paper&apos;s 0.07 m cannot hold a 4 m scan) with a 100 px crop, every scan registered against the previous one, the translation image not derotated, the shifts summed unrotated (Eqs. 10-12). Use it to reproduce Table 1; the defaults (derotated, world-frame integration) are ours.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UAV lane mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSF ground filter, grid and structure maps, Voronoi lane graph and Dijkstra lanes from a UAV cloud of an orchard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lanes for a ground robot from a UAV photogrammetry cloud of an orchard: CSF ground, grid map, structure map, Voronoi lane graph, Dijkstra lanes (uav-orchard-lane-mapping).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The orchard&apos;s cloud.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground (CSF)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Structure map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lane graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lanes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cloth resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spacing of CSF&apos;s cloth particles; coarser bridges larger objects.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rigidness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSF&apos;s constraint passes: 1 steep slopes, 2 relief, 3 flat terrain.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSF&apos;s simulation time step (0.65 in the CSF paper).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At most this many cloth simulation steps (it stops earlier once settled).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classification threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points within this distance of the cloth are ground (LAS class 2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slope smoothing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSF&apos;s post-processing: put hanging particles beside settled ones onto steep terrain.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points higher than this above the cloth are dropped (paper: 2.0 m, the tallest platform).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid cell size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell edge of the grid map (0.1 m: the label rasters&apos; cell, ~7 points per cell at 700 points/m2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A point higher than this above the cloth counts as non-ground in the grid map.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crop width min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Narrowest crop row of the correlation kernels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crop width max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Widest crop row of the correlation kernels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lane width min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Narrowest lane of the kernels (berry 1.0 m, apple 4.0 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lane width max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Widest lane of the kernels (berry 1.5 m, apple 4.5 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kernel step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One kernel per this much of the width ranges (paper: 10 cm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kernel combination</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every crop width with every lane width (crossed) or the i-th with the i-th (paired).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kernel length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Breadth of the kernels along the rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moving average</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moving average along the rows after the correlation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closing size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Square element of the closing after Otsu&apos;s threshold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum end segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dead-end edges of the lane graph shorter than this are pruned (paper: 2.0 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edges narrower than this in the structure map are pruned (paper: 0.5 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start / goal points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point features in the CRS taken in pairs (start, goal); empty: the lanes between detected rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit of a cloud without CRS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Metres per coordinate unit of a cloud whose unit is unknown (no CRS; 0.3048 for feet), so that metre parameters mean metres; 1 for metres or a cloud whose CRS names its unit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points per tile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A cloud of more points is ground-filtered in overlapping tiles of about this many points (CSF&apos;s memory is one tile&apos;s); 0: never tiled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tile overlap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each tile is grown by this on every side: wider than what the cloth must bridge.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Full ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of a cell&apos;s points above the height threshold at which it is fully occupied (the ratios are normalised by it); 1: the plain ratio.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apple orchard on trunks (spindle trees up to ~3.5 m, rows ~4.5 m apart): the height cut above the crowns (4 m), grass below 0.5 m is ground, a cell half covered by canopy points is occupied, canopies 0.8-1.5 m wide, free lanes 3.0-3.7 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Berry field: the paper&apos;s crop rows 0.2-0.7 m and lanes 1.0-1.5 m; lane grass below 0.35 m is ground, a cell half covered by canopy points is occupied.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drops points of chosen classes, crops a point cloud to a region of interest, downsamples it on a voxel grid and removes statistical outliers.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Class filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop classes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classes whose points are removed, as comma-separated codes and ranges: 7,18 drops LAS noise, 3-5 the vegetation classes. The cloud&apos;s own classes (LAS classification, a recording&apos;s label field). Empty (the default) keeps every point.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Doubtful margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A node is doubtful when its match scores less than this above the best pose outside 0.3 m / 10 deg of it (branch-and-bound matches only).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Doubtful beam conflicts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A node is doubtful when more than this share of its beams cross submap walls.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold after a doubtful match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Without odometry: after a doubtful match, predict the next scan at its pose instead of repeating its motion (constant velocity spins a wrong turn on).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-match doubtful nodes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After the loop rounds, match each doubtful node again against its neighbours&apos; scans at their optimised poses (without its own) and keep a confident result.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-match neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nodes before and after a doubtful node whose scans it is matched against.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop closure on the likelihood field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Score loop closures on each finished submap&apos;s likelihood field (likelihood_sigma) instead of its probabilities; loop_min_score is then a mean likelihood. For large halls seen by sparse beams, whose young submaps never reach a mean probability of 0.55.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planted failure scan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test hook: the match of this frame is moved by plant_failure_distance forward and plant_failure_angle, and local SLAM goes on from there. -1: none.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planted failure distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far forward the planted failure moves its match.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planted failure angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far the planted failure turns its match.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove ground</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop points lower than ground_height above base_link before registration. The ground rings of a tilted LiDAR lie at the same place in every sweep and pull GICP towards zero motion (agrisim maize: 72 % of the true motion with them, 96 % without).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With remove_ground: points below this height above base_link (flat ground) go.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Manual closure linear window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Half size in x and y of the search around an operator&apos;s placement of a scan over a submap (a manual loop closure): how far off the placement may be.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Manual closure angular window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Half size in yaw of the search around an operator&apos;s placement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion of a rejected frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A frame below min_response repeats the previous motion (&apos;repeat&apos;), or its translation without its rotation (&apos;straight&apos;: an empty scan past a row&apos;s end would otherwise keep turning by the last noisy rotation).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not in the paper: each pose refined against a local map of the previous scans by afpcp&apos;s Ceres matcher (&apos;ceres&apos;), or its correlative search then Ceres (&apos;correlative_ceres&apos;); &apos;none&apos; = the paper.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous scans drawn into the local map.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement scan spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only scans at least this far apart are drawn into the local map (0 = every scan).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement map resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell size of the local map.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement translation weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ceres weight holding x, y at the phase-correlation pose.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement rotation weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ceres weight holding the yaw at its start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement linear window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlative search +- in x and y (&apos;correlative_ceres&apos;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement angular window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlative search +- in yaw (&apos;correlative_ceres&apos;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not the paper: each phase-correlation pose refined against a local map of the last 100 scans (afpcp&apos;s correlative search within 0.1 m / 15 deg, then Ceres with translation weight 1 and rotation weight 0.5), 512 px images at 0.02 m (crop 50), and a rejected frame (an empty scan past a row&apos;s end) repeating the translation without the rotation. Chosen on two rows (vineyard 16 m at 1.2 m, apple 16 m at 0.4 m); docs/benchmarks/phasecorr.md reports the other six and the 60 m row.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow the runner-up of a doubtful match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After a doubtful match, also run local SLAM on from its runner-up pose (the best pose outside 0.3 m / 10 deg of it) for this many frames, and take the runner-up when its matches of those frames score higher on average by more than doubt_min_margin. 0: off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ROI behind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Near end of the ROI behind the LiDAR (paper: 0, the ROI starts at the LiDAR). 10 here, the whole ring: past the row end the paper&apos;s ROI holds no stalk, odometry kept the wheel prior through the turn and the heading error it took stayed (48 days, seed 2, with max_row_angle and max_turn: end-point error 5.82 -&gt; 1.62 % over 34 m, docs/benchmarks/maize.md). The RS-LiDAR-32 sees 360 deg; behind, the tilted beams meet the seed slice from 3.5 m on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row direction search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The planting-line check searches the rows&apos; direction within this angle of the LiDAR&apos;s x axis (paper: 0, rows straight ahead). 90 here: in a headland turn the rows run at any angle through the LiDAR frame, and the check along x alone rejects most stalks in view (a field turned by 37 deg: under 60 of 100 kept).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A sweep turning more than this (by the motion prior) keeps the prior in odometry and mapping; 0 never; not in the paper. 3 here: in agrisim&apos;s 0.3 m headland turn the robot turns 9.5 deg per 0.1 s sweep, which skews a stalk 5 m away by up to 0.8 m (no deskew); registering those sweeps left -5.7 deg of heading error after the turn (48 days, seed 1), the wheels&apos; yaw over the 2 s of the turn -0.4 deg. Along a lane the robot turns &lt; 0.5 deg per sweep.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deskew</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move each point to where it would have been seen at the sweep&apos;s stamp, by its time field and the wheel odometry&apos;s last motion (constant velocity; off without odometry or time). A turning sweep (9.5 deg per 0.1 s in a headland turn) smears a stalk 5 m away by ~0.8 m otherwise. Off: on agrisim maize (seed 2) it made the end-point error worse at 48 and 95 days (1.62 -&gt; 2.14 %, 8.20 -&gt; 14.16 %) and did not let the turn&apos;s sweeps be registered (docs/benchmarks/maize.md).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep a misfit scan out of the submaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A doubtful match scoring under this share of the median score of the last 20 nodes keeps its scan out of the submaps (its node and pose stay; never two in a row): a scan that fits nowhere would put what it sees into the submap at a wrong angle for the next scans to inherit. 0: off. The CARMEN presets use 0.6 (edmonton 1.67 -&gt; 0.42 m, no shared log worse; docs/benchmarks/afpcp.md).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan-only 2D laser logs with 1 deg beams that keep a scan every 0.7-1 m and 20-90 deg (the CARMEN benchmark logs, e.g. Intel): no odometry, a 1.5 m / 45 deg real-time window searched by branch and bound on the likelihood field (sigma 0.15 m, about the gap between 1 deg beams 9 m away) with the beam-conflict check, 20 scans per submap, loop closure in five rounds (4 m / 30 deg, 15 m, Huber scale 3). Set range_max to the log&apos;s useful range (30 m for Intel) and csm_angular_window=90 where keyframes turn by more than 45 deg. Loop closures are scored on the submaps&apos; likelihood fields (min score 0.7), after a doubtful match its runner-up pose is followed for 10 frames and taken when it matches them better, and a doubtful match scoring under 0.6 of the recent median keeps its scan out of the submaps; all chosen leave-one-out on six CARMEN logs (docs/benchmarks/afpcp.md, 2D robustness).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan-only 2D laser logs with 0.5 deg beams that keep a scan every 0.7-1 m (CARMEN benchmark logs such as MIT CSAIL): the carmen-keyframes settings with the likelihood field&apos;s sigma halved to 0.075 m (the gap between 0.5 deg beams 9 m away) and a 90 deg real-time window for keyframes that turn by more than 45 deg. Set range_max to the log&apos;s useful range (30 m for CSAIL, 50 m for the Freiburg campus, with csm_angular_window=45 there). Loop closures are scored on the submaps&apos; likelihood fields (min score 0.7), after a doubtful match its runner-up pose is followed for 10 frames and taken when it matches them better, and a doubtful match scoring under 0.6 of the recent median keeps its scan out of the submaps; all chosen leave-one-out on six CARMEN logs (docs/benchmarks/afpcp.md, 2D robustness).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
