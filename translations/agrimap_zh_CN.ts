<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>CommandLine</name>
    <message>
        <source>agrimap workbench: maps from robot recordings</source>
        <translation>agrimap 工作台：由机器人记录生成地图</translation>
    </message>
    <message>
        <source>Open FILE.</source>
        <translation>打开文件 FILE。</translation>
    </message>
    <message>
        <source>Select pipeline ID.</source>
        <translation>选择流程 ID。</translation>
    </message>
    <message>
        <source>Set a parameter (repeatable).</source>
        <translation>设置参数（可重复）。</translation>
    </message>
    <message>
        <source>Run the pipeline to the end.</source>
        <translation>将流程运行到结束。</translation>
    </message>
    <message>
        <source>Save a screenshot of the window and exit.</source>
        <translation>保存窗口截图并退出。</translation>
    </message>
    <message>
        <source>Language: en, zh_CN or de.</source>
        <translation>语言：en、zh_CN 或 de。</translation>
    </message>
    <message>
        <source>Open a project: its input, pipeline and parameters.</source>
        <translation>打开项目：其输入、流水线和参数。</translation>
    </message>
    <message>
        <source>Apply the pipeline&apos;s preset NAME before --set.</source>
        <translation>在 --set 之前应用流程的预设 NAME。</translation>
    </message>
    <message>
        <source>Before the screenshot, put the timeline cursor on frame N (from 1).</source>
        <translation>截图前将时间轴光标移到第 N 帧（从 1 开始）。</translation>
    </message>
    <message>
        <source>The view the screenshot shows: 3d (default) or map.</source>
        <translation>截图显示的视图：3d（默认）或 map。</translation>
    </message>
</context>
<context>
    <name>EditCommand</name>
    <message>
        <source>Brush stroke on %1</source>
        <translation>在 %1 上画笔描绘</translation>
    </message>
    <message>
        <source>Line on %1</source>
        <translation>在 %1 上画线</translation>
    </message>
    <message>
        <source>Close row gaps on %1</source>
        <translation>在 %1 上闭合作物行空隙</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::DatasetDock</name>
    <message>
        <source>Dataset</source>
        <translation>数据集</translation>
    </message>
    <message>
        <source>No file open. Use File &gt; Open or drop a file on the window.</source>
        <translation>未打开文件。请使用 文件 &gt; 打开，或将文件拖到窗口上。</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>数据流</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>数量</translation>
    </message>
    <message>
        <source>No file open.</source>
        <translation>未打开文件。</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>%1 messages, %2 s to %3 s</source>
        <translation>%1 条消息，%2 s 至 %3 s</translation>
    </message>
    <message>
        <source>Listed only: agrimap has no decoder for this type.</source>
        <translation>仅列出：agrimap 无法解码此类型。</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ExportDialog</name>
    <message>
        <source>Point cloud (PCD)</source>
        <translation>点云 (PCD)</translation>
    </message>
    <message>
        <source>ROS 1 bag</source>
        <translation>ROS 1 bag</translation>
    </message>
    <message>
        <source>Nav2 map (PGM + YAML)</source>
        <translation>Nav2 地图 (PGM + YAML)</translation>
    </message>
    <message>
        <source>GeoTIFF</source>
        <translation>GeoTIFF</translation>
    </message>
    <message>
        <source>TUM trajectory</source>
        <translation>TUM 轨迹</translation>
    </message>
    <message>
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <source>The plugin&apos;s files</source>
        <translation>插件的文件</translation>
    </message>
    <message>
        <source>%1: cannot create the folder</source>
        <translation>%1：无法创建文件夹</translation>
    </message>
    <message>
        <source>%1: cannot write in the folder</source>
        <translation>%1：无法写入文件夹</translation>
    </message>
    <message>
        <source>%1: cannot move into place (%2)</source>
        <translation>%1：无法移动到目标位置 (%2)</translation>
    </message>
    <message>
        <source>Export products</source>
        <translation>导出产品</translation>
    </message>
    <message>
        <source>Products and formats (map edits applied):</source>
        <translation>产品和格式（已应用地图编辑）：</translation>
    </message>
    <message>
        <source>Product</source>
        <translation>产品</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation>文件夹：</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>The files written are listed here.</source>
        <translation>写入的文件列在这里。</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Export into</source>
        <translation>导出到</translation>
    </message>
    <message>
        <source>Nothing to export: tick a product&apos;s formats first.</source>
        <translation>没有可导出的内容：请先勾选产品的格式。</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) written to %1</source>
        <translation>
            <numerusform>已写入 %n 个文件到 %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>错误：%1</translation>
    </message>
    <message>
        <source>Cancelled before the last products.</source>
        <translation>在最后几个产品之前已取消。</translation>
    </message>
    <message>
        <source>Point cloud (PLY)</source>
        <translation>点云 (PLY)</translation>
    </message>
    <message>
        <source>Point cloud (LAS)</source>
        <translation>点云 (LAS)</translation>
    </message>
    <message>
        <source>GeoJSON line</source>
        <translation>GeoJSON 线</translation>
    </message>
    <message>
        <source>Nav2 route graph (GeoJSON)</source>
        <translation>Nav2 路径图 (GeoJSON)</translation>
    </message>
    <message>
        <source>Nodes and edges (CSV)</source>
        <translation>节点和边 (CSV)</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::InspectorDock</name>
    <message>
        <source>Inspector</source>
        <translation>检查器</translation>
    </message>
    <message>
        <source>Submaps</source>
        <translation>子图</translation>
    </message>
    <message>
        <source>The submaps the scans were matched against, in creation order</source>
        <translation>扫描所匹配的子图，按创建顺序</translation>
    </message>
    <message>
        <source>Only this submap</source>
        <translation>仅此子图</translation>
    </message>
    <message>
        <source>Hide the map cloud and show the selected submap alone</source>
        <translation>隐藏地图点云，只显示所选子图</translation>
    </message>
    <message>
        <source>Ghosting</source>
        <translation>重影</translation>
    </message>
    <message>
        <source>Overlay the scan at the cursor on the map</source>
        <translation>将光标处的扫描叠加到地图上</translation>
    </message>
    <message>
        <source>A/B comparison</source>
        <translation>A/B 对比</translation>
    </message>
    <message>
        <source>Keep as A</source>
        <translation>保留为 A</translation>
    </message>
    <message>
        <source>Keep as B</source>
        <translation>保留为 B</translation>
    </message>
    <message>
        <source>Keep the current run&apos;s trajectory and map as run A</source>
        <translation>将当前运行的轨迹和地图保留为运行 A</translation>
    </message>
    <message>
        <source>Keep the current run&apos;s trajectory and map as run B</source>
        <translation>将当前运行的轨迹和地图保留为运行 B</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>显示</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>实时</translation>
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
        <translation>参考轨迹 (TUM)</translation>
    </message>
    <message>
        <source>Ground truth for the pose errors, e.g. ground_truth.tum</source>
        <translation>用于位姿误差的真值，例如 ground_truth.tum</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Reference trajectory</source>
        <translation>参考轨迹</translation>
    </message>
    <message>
        <source>TUM trajectories (*.tum *.txt)</source>
        <translation>TUM 轨迹 (*.tum *.txt)</translation>
    </message>
    <message>
        <source>Submap %1 · frames %2–%3 · %4 occupied cells</source>
        <translation>子图 %1 · 帧 %2–%3 · %4 个占用栅格</translation>
    </message>
    <message>
        <source>No submaps: the pipeline outputs no grid per frame.</source>
        <translation>没有子图：流水线没有逐帧输出栅格。</translation>
    </message>
    <message>
        <source>Pipeline</source>
        <translation>流水线</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>帧数</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>位姿数</translation>
    </message>
    <message>
        <source>Path length [m]</source>
        <translation>路径长度 [m]</translation>
    </message>
    <message>
        <source>APE RMSE [m]</source>
        <translation>APE RMSE [m]</translation>
    </message>
    <message>
        <source>APE max [m]</source>
        <translation>APE 最大值 [m]</translation>
    </message>
    <message>
        <source>RPE RMSE [m/frame]</source>
        <translation>RPE RMSE [m/帧]</translation>
    </message>
    <message>
        <source>RPE rotation [deg/frame]</source>
        <translation>RPE 旋转 [°/帧]</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>(not kept)</source>
        <translation>（未保留）</translation>
    </message>
    <message>
        <source>Images of this frame</source>
        <translation>本帧图像</translation>
    </message>
    <message>
        <source>The pipeline made no images for this frame.</source>
        <translation>流程没有为本帧生成图像。</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::LayersDock</name>
    <message>
        <source>Layers</source>
        <translation>图层</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <source>Intensity</source>
        <translation>强度</translation>
    </message>
    <message>
        <source>Solid</source>
        <translation>单色</translation>
    </message>
    <message>
        <source>Colour by</source>
        <translation>着色依据</translation>
    </message>
    <message>
        <source>Reset camera</source>
        <translation>重置相机</translation>
    </message>
    <message>
        <source>Scan time</source>
        <translation>扫描时间</translation>
    </message>
    <message>
        <source>Submap</source>
        <translation>子图</translation>
    </message>
    <message>
        <source>Per-point time; in the map cloud, the time of the point&apos;s scan</source>
        <translation>每点时间；在地图点云中为该点所属扫描的时间</translation>
    </message>
    <message>
        <source>In the map cloud, the submap of the point&apos;s scan; else the ring</source>
        <translation>在地图点云中为该点所属扫描的子图；否则为线束</translation>
    </message>
    <message>
        <source>Drag the ROI box faces</source>
        <translation>拖动 ROI 框的面</translation>
    </message>
    <message>
        <source>Show handles on the ROI box; dragging a face changes the ROI parameter and re-runs</source>
        <translation>在 ROI 框上显示手柄；拖动某个面会修改 ROI 参数并重新运行</translation>
    </message>
    <message>
        <source>RGB</source>
        <translation>RGB</translation>
    </message>
    <message>
        <source>The colour each point was recorded with (LAS, PCD or PLY colours)</source>
        <translation>每个点记录时的颜色（LAS、PCD 或 PLY 颜色）</translation>
    </message>
    <message>
        <source>Colour %1 by</source>
        <translation>%1 着色依据</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>类别</translation>
    </message>
    <message>
        <source>The point&apos;s class (LAS classification in ASPRS colours: ground brown, vegetation green, ...; a recording&apos;s label field)</source>
        <translation>点的类别（LAS 分类，ASPRS 配色：地面棕色、植被绿色……；或录制数据的 label 字段）</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::LogDock</name>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>Log (warnings %1, errors %2)</source>
        <translation>日志（警告 %1，错误 %2）</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::MainWindow</name>
    <message>
        <source>agrimap workbench</source>
        <translation>agrimap 工作台</translation>
    </message>
    <message>
        <source>%1 of %2 points, %3 ms</source>
        <translation>%1 / %2 个点，%3 ms</translation>
    </message>
    <message>
        <source>plugin %1 not loaded: %2</source>
        <translation>插件 %1 未加载：%2</translation>
    </message>
    <message>
        <source>no pipeline plugins in %1</source>
        <translation>%1 中没有流程插件</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation>重置相机(&amp;R)</translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation>打开记录</translation>
    </message>
    <message>
        <source>Point clouds (*.pcd *.ply *.bin);;All files (*)</source>
        <translation>点云 (*.pcd *.ply *.bin);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>无法打开</translation>
    </message>
    <message>
        <source>opened %1 (%2 streams)</source>
        <translation>已打开 %1（%2 个数据流）</translation>
    </message>
    <message>
        <source>3D</source>
        <translation>3D</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>地图</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>导出(&amp;E)…</translation>
    </message>
    <message>
        <source>Se&amp;ttings…</source>
        <translation>设置(&amp;T)…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Step</source>
        <translation>单步(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Run to the end</source>
        <translation>运行到结束(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
    <message>
        <source>Re&amp;set</source>
        <translation>重置(&amp;S)</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1%2 — agrimap workbench</source>
        <translation>%1%2 — agrimap 工作台</translation>
    </message>
    <message>
        <source>&amp;Simulate</source>
        <translation>模拟(&amp;S)</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::MapEditor</name>
    <message>
        <source>Grid:</source>
        <translation>栅格：</translation>
    </message>
    <message>
        <source>The occupancy grid product that is shown and edited</source>
        <translation>显示和编辑的占用栅格产品</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>平移</translation>
    </message>
    <message>
        <source>Drag to move the map; the wheel zooms</source>
        <translation>拖动以移动地图；滚轮缩放</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>画笔</translation>
    </message>
    <message>
        <source>Paint cells along the mouse path</source>
        <translation>沿鼠标路径绘制栅格</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>直线</translation>
    </message>
    <message>
        <source>Press at one end, release at the other</source>
        <translation>在一端按下，在另一端松开</translation>
    </message>
    <message>
        <source>Row gaps</source>
        <translation>行空隙</translation>
    </message>
    <message>
        <source>Click the corners of a crop row; double-click or Enter fills its gaps up to the maximum length</source>
        <translation>点击作物行的各个角点；双击或按 Enter 填补不超过最大长度的空隙</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>适应窗口</translation>
    </message>
    <message>
        <source>Show the whole grid</source>
        <translation>显示整个栅格</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>占用</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>What the brush and the line mark the cells as</source>
        <translation>画笔和直线将栅格标记为何种状态</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>半径</translation>
    </message>
    <message>
        <source>Brush and line radius [m]</source>
        <translation>画笔和直线的半径 [m]</translation>
    </message>
    <message>
        <source>Max gap</source>
        <translation>最大空隙</translation>
    </message>
    <message>
        <source>Longest gap along a row that is closed [m]</source>
        <translation>沿作物行闭合的最长空隙 [m]</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>撤销 %1</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>重做 %1</translation>
    </message>
    <message>
        <source>no occupancy grid to edit: run a pipeline that makes one</source>
        <translation>没有可编辑的占用栅格：请运行一个生成栅格的流水线</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ParamPanel</name>
    <message>
        <source>Unit: %1</source>
        <translation>单位：%1</translation>
    </message>
    <message>
        <source>Range: %1 … %2</source>
        <translation>范围：%1 … %2</translation>
    </message>
    <message>
        <source>Steps: %1</source>
        <translation>步骤：%1</translation>
    </message>
    <message>
        <source>Set by the preset %1</source>
        <translation>由预设 %1 设置</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::PipelineDock</name>
    <message>
        <source>Pipeline</source>
        <translation>流程</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>单步</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>重置</translation>
    </message>
    <message>
        <source>Run one frame, or one batch step after the frames</source>
        <translation>运行一帧；所有帧之后运行一个批处理步骤</translation>
    </message>
    <message>
        <source>Run to the end in the background</source>
        <translation>在后台运行到结束</translation>
    </message>
    <message>
        <source>Stop after the current frame</source>
        <translation>在当前帧之后停止</translation>
    </message>
    <message>
        <source>Back to the first frame; cached results are kept</source>
        <translation>回到第一帧；保留缓存结果</translation>
    </message>
    <message>
        <source>no pipeline is selected</source>
        <translation>未选择流程</translation>
    </message>
    <message>
        <source>No pipeline plugins were found.</source>
        <translation>未找到流程插件。</translation>
    </message>
    <message>
        <source>Preparing the session…</source>
        <translation>正在准备会话…</translation>
    </message>
    <message>
        <source>Open a file to run a pipeline.</source>
        <translation>打开文件以运行流程。</translation>
    </message>
    <message>
        <source>Ready.</source>
        <translation>就绪。</translation>
    </message>
    <message>
        <source>Cannot run on this file: %1</source>
        <translation>无法在此文件上运行：%1</translation>
    </message>
    <message>
        <source>frames %1/%2, batch steps %3/%4</source>
        <translation>帧 %1/%2，批处理步骤 %3/%4</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <source>Paused at %1.</source>
        <translation>已暂停于 %1。</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>Done: %1.</source>
        <translation>完成：%1。</translation>
    </message>
    <message>
        <source>Ready: %1.</source>
        <translation>就绪：%1。</translation>
    </message>
    <message>
        <source>Run to cursor</source>
        <translation>运行到光标</translation>
    </message>
    <message>
        <source>Run the frames up to the timeline cursor</source>
        <translation>运行到时间轴光标处的帧</translation>
    </message>
    <message>
        <source>A named parameter set for this pipeline; the fields it sets are bold</source>
        <translation>此流程的命名参数集；它设置的字段以粗体显示</translation>
    </message>
    <message>
        <source>No preset</source>
        <translation>无预设</translation>
    </message>
    <message>
        <source>%1 (yours)</source>
        <translation>%1（您的）</translation>
    </message>
    <message>
        <source>%1 (simulator)</source>
        <translation>%1（模拟器）</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ProjectController</name>
    <message>
        <source>&amp;New project</source>
        <translation>新建项目(&amp;N)</translation>
    </message>
    <message>
        <source>Open &amp;project…</source>
        <translation>打开项目(&amp;P)…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <source>Save project &amp;as…</source>
        <translation>项目另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>Cannot open the project</source>
        <translation>无法打开项目</translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <source>agrimap projects (*.agrimap.json *.json);;All files (*)</source>
        <translation>agrimap 项目 (*.agrimap.json *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>无法保存项目</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <source>agrimap projects (*.agrimap.json *.json)</source>
        <translation>agrimap 项目 (*.agrimap.json *.json)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them first?</source>
        <translation>项目有未保存的更改。是否先保存？</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::RoiEditor</name>
    <message>
        <source>min</source>
        <translation>最小</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大</translation>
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
        <translation>参数“%1”：%2</translation>
    </message>
    <message>
        <source>no session</source>
        <translation>没有会话</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>系统语言</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>语言：</translation>
    </message>
    <message>
        <source>The language changes the next time agrimap starts.</source>
        <translation>语言将在下次启动 agrimap 时更改。</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::StartupScript</name>
    <message>
        <source>timed out waiting for the pipeline or the view</source>
        <translation>等待流程或视图超时</translation>
    </message>
    <message>
        <source>unknown pipeline &apos;%1&apos;</source>
        <translation>未知流程“%1”</translation>
    </message>
    <message>
        <source>--run: no pipeline plugin is available</source>
        <translation>--run：没有可用的流程插件</translation>
    </message>
    <message>
        <source>run stopped (%1): %2</source>
        <translation>运行已停止（%1）：%2</translation>
    </message>
    <message>
        <source>the 3D view rendered black</source>
        <translation>三维视图渲染为黑色</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>无法写入 %1</translation>
    </message>
    <message>
        <source>--preset: pipeline &apos;%1&apos; has no preset &apos;%2&apos;</source>
        <translation>--preset：流程“%1”没有预设“%2”</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::StatusPanel</name>
    <message>
        <source>frame %1/%2</source>
        <translation>帧 %1/%2</translation>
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
        <translation>帧 –</translation>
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
        <translation>步骤</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>运行次数</translation>
    </message>
    <message>
        <source>Cache hits</source>
        <translation>缓存命中</translation>
    </message>
    <message>
        <source>Last [ms]</source>
        <translation>上次 [ms]</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::SweepDock</name>
    <message>
        <source>Sweep</source>
        <translation>参数扫描</translation>
    </message>
    <message>
        <source>Select a cell to see its map</source>
        <translation>选择一个单元以查看其地图</translation>
    </message>
    <message>
        <source>Open s&amp;weep table...</source>
        <translation>打开扫描表(&amp;W)...</translation>
    </message>
    <message>
        <source>Open sweep table</source>
        <translation>打开扫描表</translation>
    </message>
    <message>
        <source>Sweep tables (sweep.csv *.csv)</source>
        <translation>扫描表 (sweep.csv *.csv)</translation>
    </message>
    <message>
        <source>No map in %1</source>
        <translation>%1 中没有地图</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::TextEditor</name>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Choose a file</source>
        <translation>选择文件</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::Timeline</name>
    <message>
        <source>Drag to show the frame at that time</source>
        <translation>拖动以显示该时刻的帧</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>跟随</translation>
    </message>
    <message>
        <source>Move the cursor to each frame as the pipeline runs</source>
        <translation>运行时将光标移动到每一帧</translation>
    </message>
    <message>
        <source>No time span: open a recording.</source>
        <translation>没有时间范围：请打开一个记录。</translation>
    </message>
    <message>
        <source>%1 s of %2 s · frame %3 of %4</source>
        <translation>%1 s / %2 s · 第 %3 帧，共 %4 帧</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ViewController</name>
    <message>
        <source>No frame at the cursor has run yet.</source>
        <translation>光标处的帧尚未运行。</translation>
    </message>
    <message>
        <source>The pipeline outputs no poses: nothing to overlay.</source>
        <translation>流水线没有输出位姿：无可叠加的内容。</translation>
    </message>
    <message>
        <source>Frame %1 at %2 s: matched at x %3 m, y %4 m, yaw %5°; %6 points in magenta over the map.</source>
        <translation>第 %1 帧，%2 s：匹配位置 x %3 m, y %4 m, 偏航 %5°；%6 个点以品红色叠加在地图上。</translation>
    </message>
</context>
</TS>
