<?xml version='1.0' encoding='utf-8'?>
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
        <source>Apply the pipeline's preset NAME before --set.</source>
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
    <message>
        <source>Lane edit %1 on %2</source>
        <translation>车道图编辑 %1（%2）</translation>
    </message>
    <message>
        <source>Loop closure added on %1</source>
        <translation>在 %1 上添加闭环</translation>
    </message>
    <message>
        <source>Loop closure rejected on %1</source>
        <translation>在 %1 上拒绝闭环</translation>
    </message>
</context>
<context>
    <name>QCoreApplication</name>
    <message>
        <source>class</source>
        <translation>类别</translation>
    </message>
</context>
<context>
    <name>agrimap::render::VtkView</name>
    <message>
        <source>never classified</source>
        <translation>从未分类</translation>
    </message>
    <message>
        <source>unclassified</source>
        <translation>未分类</translation>
    </message>
    <message>
        <source>ground</source>
        <translation>地面</translation>
    </message>
    <message>
        <source>low vegetation</source>
        <translation>低植被</translation>
    </message>
    <message>
        <source>medium vegetation</source>
        <translation>中植被</translation>
    </message>
    <message>
        <source>high vegetation</source>
        <translation>高植被</translation>
    </message>
    <message>
        <source>building</source>
        <translation>建筑物</translation>
    </message>
    <message>
        <source>low point</source>
        <translation>低点（噪声）</translation>
    </message>
    <message>
        <source>reserved</source>
        <translation>保留</translation>
    </message>
    <message>
        <source>water</source>
        <translation>水体</translation>
    </message>
    <message>
        <source>rail</source>
        <translation>铁轨</translation>
    </message>
    <message>
        <source>road surface</source>
        <translation>路面</translation>
    </message>
    <message>
        <source>overlap</source>
        <translation>重叠</translation>
    </message>
    <message>
        <source>wire guard</source>
        <translation>护线</translation>
    </message>
    <message>
        <source>wire conductor</source>
        <translation>导线</translation>
    </message>
    <message>
        <source>transmission tower</source>
        <translation>输电塔</translation>
    </message>
    <message>
        <source>wire connector</source>
        <translation>导线连接器</translation>
    </message>
    <message>
        <source>bridge deck</source>
        <translation>桥面</translation>
    </message>
    <message>
        <source>high noise</source>
        <translation>高噪声</translation>
    </message>
    <message>
        <source>intensity</source>
        <translation>强度</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <source>submap</source>
        <translation>子图</translation>
    </message>
    <message>
        <source>height [m]</source>
        <translation>高度 [m]</translation>
    </message>
    <message>
        <source>grid %1</source>
        <translation>网格 %1</translation>
    </message>
    <message>
        <source>class</source>
        <translation>类别</translation>
    </message>
    <message>
        <source>... more values</source>
        <translation>……更多值</translation>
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
    <message>
        <source>Tick a stream (or click it) to show it in the 3D view</source>
        <translation>勾选（或点击）一个数据流以在 3D 视图中显示</translation>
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
        <source>The plugin's files</source>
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
        <source>Nothing to export: tick a product's formats first.</source>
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
    <name>agrimap::workbench::ImuPlot</name>
    <message>
        <source> yaw rate [deg/s]</source>
        <translation> 偏航角速度 [deg/s]</translation>
    </message>
    <message>
        <source> |acc| [m/s²]</source>
        <translation> |加速度| [m/s²]</translation>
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
        <source>Keep the current run's trajectory and map as run A</source>
        <translation>将当前运行的轨迹和地图保留为运行 A</translation>
    </message>
    <message>
        <source>Keep the current run's trajectory and map as run B</source>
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
        <source>Per-point time; in the map cloud, the time of the point's scan</source>
        <translation>每点时间；在地图点云中为该点所属扫描的时间</translation>
    </message>
    <message>
        <source>In the map cloud, the submap of the point's scan; else the ring</source>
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
        <source>The point's class (LAS classification in ASPRS colours: ground brown, vegetation green, ...; a recording's label field)</source>
        <translation>点的类别（LAS 分类，ASPRS 配色：地面棕色、植被绿色……；或录制数据的 label 字段）</translation>
    </message>
    <message>
        <source>Show or hide the points of each class of the selected layer</source>
        <translation>显示或隐藏所选图层中各类别的点</translation>
    </message>
    <message>
        <source>Classes</source>
        <translation>类别</translation>
    </message>
    <message>
        <source>The per-point field '%1' of the source (a LAS record field or extra bytes, a plant id or label)</source>
        <translation>来源的逐点字段“%1”（LAS 记录字段或额外字节、植株 ID 或标签）</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>all %1 shown</source>
        <translation>全部 %1 个已显示</translation>
    </message>
    <message>
        <source>%1 of %2 shown</source>
        <translation>已显示 %1 / %2</translation>
    </message>
    <message>
        <source>Show all</source>
        <translation>全部显示</translation>
    </message>
    <message>
        <source>%1 %2 (%3 points)</source>
        <translation>%1 %2（%3 个点）</translation>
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
    <name>agrimap::workbench::LoopTool</name>
    <message>
        <source>scan at %1 s picked: drag it where it belongs, Q / E turn it, M matches</source>
        <translation>已选中 %1 s 处的扫描：拖到它应在的位置，Q / E 旋转，M 匹配</translation>
    </message>
    <message>
        <source>no match: %1</source>
        <translation>未匹配：%1</translation>
    </message>
    <message>
        <source>matched onto the submap of %1 s, score %2: Enter accepts, Esc drops</source>
        <translation>已匹配到 %1 s 的子图，得分 %2：Enter 接受，Esc 放弃</translation>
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
    <message>
        <source>no lane graph to edit: run a pipeline that makes one</source>
        <translation>没有可编辑的车道图：请运行生成车道图的流程</translation>
    </message>
    <message>
        <source>; %1 lanes re-planned in %2 ms</source>
        <translation>；%1 条车道已在 %2 毫秒内重新规划</translation>
    </message>
    <message>
        <source>Lanes</source>
        <translation>车道</translation>
    </message>
    <message>
        <source>Edit the lane graph; the lanes are re-planned after every edit</source>
        <translation>编辑车道图；每次编辑后重新规划车道</translation>
    </message>
    <message>
        <source>Move node</source>
        <translation>移动节点</translation>
    </message>
    <message>
        <source>Add node</source>
        <translation>添加节点</translation>
    </message>
    <message>
        <source>Delete node</source>
        <translation>删除节点</translation>
    </message>
    <message>
        <source>Add edge</source>
        <translation>添加边</translation>
    </message>
    <message>
        <source>Delete edge</source>
        <translation>删除边</translation>
    </message>
    <message>
        <source>Split edge</source>
        <translation>拆分边</translation>
    </message>
    <message>
        <source>Block edge</source>
        <translation>封锁边</translation>
    </message>
    <message>
        <source>Edge cost</source>
        <translation>边代价</translation>
    </message>
    <message>
        <source>Start / goal</source>
        <translation>起点 / 终点</translation>
    </message>
    <message>
        <source>Drag a node (it snaps to the lane centre unless Shift is held); click to add or delete a node; click two nodes for an edge; click an edge to delete, split, block or slow it; click a start and a goal for a lane</source>
        <translation>拖动节点（除非按住 Shift，否则吸附到车道中心）；单击以添加或删除节点；单击两个节点以添加边；单击边以删除、拆分、封锁或减速；依次单击起点和终点以规划车道</translation>
    </message>
    <message>
        <source>Cost</source>
        <translation>代价</translation>
    </message>
    <message>
        <source>× </source>
        <translation>× </translation>
    </message>
    <message>
        <source>The factor an edge's length is weighed with (a slow lane)</source>
        <translation>边长度的加权系数（慢速车道）</translation>
    </message>
    <message>
        <source>Snap</source>
        <translation>吸附</translation>
    </message>
    <message>
        <source>A moved node snaps to the lane centre within this radius [m]</source>
        <translation>移动的节点在此半径 [m] 内吸附到车道中心</translation>
    </message>
    <message>
        <source>Loop closures</source>
        <translation>闭环</translation>
    </message>
    <message>
        <source>Correct the pose graph: click a loop-closure line to reject it; click a pose to pick its scan, drag it (Q / E turn it) over where it belongs, Match, then Accept</source>
        <translation>修正位姿图：点击闭环连线将其拒绝；点击一个位姿选中其扫描，拖到应在的位置（Q / E 旋转），匹配，然后接受</translation>
    </message>
    <message>
        <source>Match</source>
        <translation>匹配</translation>
    </message>
    <message>
        <source>Refine the placed scan with the pipeline's scan matcher (M)</source>
        <translation>用流程的扫描匹配器细化放置的扫描（M）</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>接受</translation>
    </message>
    <message>
        <source>Add the match as a loop closure and optimise the graph again (Enter)</source>
        <translation>将匹配添加为闭环并重新优化位姿图（Enter）</translation>
    </message>
    <message>
        <source>loop closures: %1</source>
        <translation>闭环：%1</translation>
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
        <source>parameter '%1': %2</source>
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
        <source>unknown pipeline '%1'</source>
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
        <source>--preset: pipeline '%1' has no preset '%2'</source>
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
    <name>agrimap::workbench::StreamLayers</name>
    <message>
        <source>no stream %1 in the open file</source>
        <translation>打开的文件中没有数据流 %1</translation>
    </message>
    <message>
        <source>%1 (%2) cannot be shown: agrimap has no decoder for it or it is empty</source>
        <translation>无法显示 %1 (%2)：agrimap 没有它的解码器，或它为空</translation>
    </message>
    <message>
        <source>%1: no IMU message could be read</source>
        <translation>%1：无法读取任何 IMU 消息</translation>
    </message>
    <message>
        <source>%1: no transforms</source>
        <translation>%1：没有坐标变换</translation>
    </message>
    <message>
        <source>%1: a path needs a map, odom or world frame and a base_link or base_footprint frame; the transforms name %2</source>
        <translation>%1：路径需要 map、odom 或 world 坐标系以及 base_link 或 base_footprint 坐标系；这些变换只包含 %2</translation>
    </message>
    <message>
        <source>%1: %2 -&gt; %3 could not be looked up over the recording</source>
        <translation>%1：在整个记录中无法查询 %2 -&gt; %3</translation>
    </message>
    <message>
        <source>%1 is a %2 stream: clouds, laser scans, odometry and TF paths and IMU plots are shown</source>
        <translation>%1 是 %2 数据流：只显示点云、激光扫描、里程计与 TF 路径以及 IMU 曲线</translation>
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
        <source>Frame %1 at %2 s: matched at x %3 m, y %4 m, yaw %5°; %6 points in cyan over the map.</source>
        <translation>第 %1 帧，%2 s：匹配位置 x %3 m、y %4 m、偏航 %5°；%6 个点以青色叠加在地图上。</translation>
    </message>
</context>
<context>
    <name>agrimap::workbench::ViewPanel</name>
    <message>
        <source>Fit</source>
        <translation>适应</translation>
    </message>
    <message>
        <source>Show the whole scene, looking obliquely from the south</source>
        <translation>显示整个场景，从南侧斜视</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>俯视</translation>
    </message>
    <message>
        <source>Look straight down, x to the right and y up</source>
        <translation>垂直向下看，x 向右、y 向上</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>网格</translation>
    </message>
    <message>
        <source>A ground grid under the scene; its spacing is written bottom left</source>
        <translation>场景下方的地面网格；间距显示在左下角</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>测量</translation>
    </message>
    <message>
        <source>Click two points to measure the distance between them</source>
        <translation>点击两个点以测量它们之间的距离</translation>
    </message>
    <message>
        <source>Measure: click the first point</source>
        <translation>测量：点击第一个点</translation>
    </message>
    <message>
        <source>Click a point in the view to see its coordinates and attributes</source>
        <translation>在视图中点击一个点以查看其坐标和属性</translation>
    </message>
    <message>
        <source>x %1  y %2  z %3 m</source>
        <translation>x %1  y %2  z %3 m</translation>
    </message>
    <message>
        <source>CRS</source>
        <translation>坐标系</translation>
    </message>
    <message>
        <source>%1 E %2  N %3  H %4</source>
        <translation>%1 东 %2  北 %3  高 %4</translation>
    </message>
    <message>
        <source>intensity %1</source>
        <translation>强度 %1</translation>
    </message>
    <message>
        <source>ring %1</source>
        <translation>线束 %1</translation>
    </message>
    <message>
        <source>time %1 s</source>
        <translation>时间 %1 s</translation>
    </message>
    <message>
        <source>class %1%2</source>
        <translation>类别 %1%2</translation>
    </message>
    <message>
        <source>instance %1</source>
        <translation>实例 %1</translation>
    </message>
    <message>
        <source>rgb %1 %2 %3</source>
        <translation>RGB %1 %2 %3</translation>
    </message>
    <message>
        <source>no point under the cursor</source>
        <translation>光标下没有点</translation>
    </message>
    <message>
        <source>Measure: no point under the cursor, click on a point</source>
        <translation>测量：光标下没有点，请点击一个点</translation>
    </message>
    <message>
        <source>Measure: click the second point</source>
        <translation>测量：点击第二个点</translation>
    </message>
    <message>
        <source>distance %1 m   horizontal %2 m   height difference %3 m</source>
        <translation>距离 %1 m   水平 %2 m   高差 %3 m</translation>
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
        <translation>AF-PCP SLAM（16 线 LiDAR 的高度带投影，基于里程计的去畸变）及其 Cartographer 2D 对照组。</translation>
    </message>
    <message>
        <source>The afpcp greenhouse paper's SLAM: height-band ROI, odometry deskew and adaptive vertical projection of a multi-ring cloud, then Cartographer-style local and global SLAM.</source>
        <translation>afpcp 温室论文中的 SLAM：高度带 ROI、基于里程计的去畸变以及多线点云的自适应垂直投影，随后进行 Cartographer 式的局部和全局 SLAM。</translation>
    </message>
    <message>
        <source>The multi-ring LiDAR sweeps (x y z intensity ring time).</source>
        <translation>多线 LiDAR 的扫描帧（x y z intensity ring time）。</translation>
    </message>
    <message>
        <source>Wheel odometry (odom -&gt; base_link): the motion prior, and the deskew poses.</source>
        <translation>轮式里程计（odom -&gt; base_link）：运动先验及去畸变所用的位姿。</translation>
    </message>
    <message>
        <source>ROI filter</source>
        <translation>ROI 滤波</translation>
    </message>
    <message>
        <source>Motion deskew</source>
        <translation>运动去畸变</translation>
    </message>
    <message>
        <source>Vertical projection</source>
        <translation>垂直投影</translation>
    </message>
    <message>
        <source>Local SLAM</source>
        <translation>局部 SLAM</translation>
    </message>
    <message>
        <source>Global SLAM</source>
        <translation>全局 SLAM</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>地图</translation>
    </message>
    <message>
        <source>Sensor height</source>
        <translation>传感器高度</translation>
    </message>
    <message>
        <source>LiDAR origin above base_link (the floor); heights are measured from there.</source>
        <translation>LiDAR 原点相对 base_link（地面）的高度；高度均以此为基准测量。</translation>
    </message>
    <message>
        <source>Height band</source>
        <translation>高度带</translation>
    </message>
    <message>
        <source>Keep only points between min_height and max_height (AF-PCP); the control group keeps every height.</source>
        <translation>仅保留 min_height 与 max_height 之间的点（AF-PCP）；对照组保留所有高度。</translation>
    </message>
    <message>
        <source>Minimum height</source>
        <translation>最小高度</translation>
    </message>
    <message>
        <source>Lowest point kept, above the floor (paper: 0.5).</source>
        <translation>保留的最低点距地面的高度（论文：0.5）。</translation>
    </message>
    <message>
        <source>Maximum height</source>
        <translation>最大高度</translation>
    </message>
    <message>
        <source>Highest point kept, above the floor (paper: 1.5).</source>
        <translation>保留的最高点距地面的高度（论文：1.5）。</translation>
    </message>
    <message>
        <source>Minimum range</source>
        <translation>最小距离</translation>
    </message>
    <message>
        <source>Closer points (horizontal range from the sensor) are dropped.</source>
        <translation>更近的点（距传感器的水平距离）将被丢弃。</translation>
    </message>
    <message>
        <source>Maximum range</source>
        <translation>最大距离</translation>
    </message>
    <message>
        <source>Farther points (horizontal range from the sensor) are dropped.</source>
        <translation>更远的点（距传感器的水平距离）将被丢弃。</translation>
    </message>
    <message>
        <source>Rings</source>
        <translation>线束</translation>
    </message>
    <message>
        <source>'all' rings (AF-PCP) or only the ring nearest 0 deg elevation, what a 2D laser at sensor height sees (control group).</source>
        <translation>'all' 全部线束（AF-PCP），或仅取最接近 0 deg 仰角的线束，即传感器高度处 2D 激光所见（对照组）。</translation>
    </message>
    <message>
        <source>Move every point into the base frame at the sweep start with linearly interpolated wheel odometry (formulas 5-6b).</source>
        <translation>利用线性插值的轮式里程计，将每个点变换到扫描起始时刻的基座坐标系中（公式 5-6b）。</translation>
    </message>
    <message>
        <source>Scan time</source>
        <translation>扫描时间</translation>
    </message>
    <message>
        <source>Duration of one sweep (paper: 0.1); odometry must cover it.</source>
        <translation>一帧扫描的持续时间（论文：0.1）；里程计须覆盖该时段。</translation>
    </message>
    <message>
        <source>Angular bins</source>
        <translation>角度分箱数</translation>
    </message>
    <message>
        <source>Bins of the vertical projection over 360 deg (formula 4, paper: 1800).</source>
        <translation>垂直投影在 360 deg 上的分箱数（公式 4，论文：1800）。</translation>
    </message>
    <message>
        <source>Submap resolution</source>
        <translation>子图分辨率</translation>
    </message>
    <message>
        <source>Cell size of the local submaps.</source>
        <translation>局部子图的栅格尺寸。</translation>
    </message>
    <message>
        <source>Scan voxel size</source>
        <translation>扫描体素尺寸</translation>
    </message>
    <message>
        <source>Scan points are merged per voxel before matching and insertion; 0 keeps all.</source>
        <translation>在匹配和插入之前按体素合并扫描点；0 表示保留全部。</translation>
    </message>
    <message>
        <source>Hit probability</source>
        <translation>命中概率</translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell (odds multiply on later hits).</source>
        <translation>一次命中赋予未知栅格的占据概率（后续命中时几率相乘）。</translation>
    </message>
    <message>
        <source>Miss probability</source>
        <translation>未命中概率</translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell (odds multiply on later misses).</source>
        <translation>一次未命中赋予未知栅格的占据概率（后续未命中时几率相乘）。</translation>
    </message>
    <message>
        <source>Scans per submap</source>
        <translation>每子图扫描数</translation>
    </message>
    <message>
        <source>Insertions into a submap before the next one starts; two are active.</source>
        <translation>开始下一个子图前插入当前子图的次数；同时有两个子图处于活动状态。</translation>
    </message>
    <message>
        <source>Missing-data ray</source>
        <translation>无回波射线</translation>
    </message>
    <message>
        <source>Free-space ray inserted for a beam without a return; 0 inserts none.</source>
        <translation>对无回波的光束插入的空闲射线长度；0 表示不插入。</translation>
    </message>
    <message>
        <source>Odometry prior</source>
        <translation>里程计先验</translation>
    </message>
    <message>
        <source>Predict each pose with the odometry motion since the previous frame.</source>
        <translation>用自上一帧以来的里程计运动预测每个位姿。</translation>
    </message>
    <message>
        <source>Real-time correlative matching</source>
        <translation>实时相关性匹配</translation>
    </message>
    <message>
        <source>Search a window around the prediction before the Ceres refinement.</source>
        <translation>在 Ceres 精化之前，在预测位姿周围的窗口内搜索。</translation>
    </message>
    <message>
        <source>Branch-and-bound window search</source>
        <translation>分支定界窗口搜索</translation>
    </message>
    <message>
        <source>Search the correlative window exactly by branch and bound on precomputed max grids (for wide windows, e.g. scan-only logs); the match, not the prediction, then anchors the Ceres translation term.</source>
        <translation>在预计算的最大值栅格上用分支定界精确搜索相关性窗口（适用于大窗口，例如仅含扫描的日志）；此时由匹配结果而非预测位姿来锚定 Ceres 平移项。</translation>
    </message>
    <message>
        <source>Match score</source>
        <translation>匹配评分</translation>
    </message>
    <message>
        <source>What the scan matchers score a point by: the cell's 'probability' (Cartographer), or a 'likelihood' field of the distance to the nearest occupied cell (Olson), for logs that keep only a scan every 0.5-1 m.</source>
        <translation>扫描匹配器对点的评分依据：栅格的 'probability'（Cartographer），或基于到最近占据栅格距离的 'likelihood' 场（Olson），适用于每 0.5-1 m 才保留一帧扫描的日志。</translation>
    </message>
    <message>
        <source>Likelihood sigma</source>
        <translation>似然 sigma</translation>
    </message>
    <message>
        <source>Standard deviation of the likelihood field around occupied cells. About the gap between neighbouring beams 9 m away (0.15 m for 1 deg beams, 0.075 m for 0.5 deg): a wall seen at a glancing angle is a row of isolated hits, and a narrower field leaves the gaps scoring nothing.</source>
        <translation>占据栅格周围似然场的标准差。约为 9 m 处相邻光束的间距（1 deg 光束为 0.15 m，0.5 deg 为 0.075 m）：以掠射角看到的墙面是一串孤立的命中点，更窄的场会使间隙处得分为零。</translation>
    </message>
    <message>
        <source>Likelihood unknown score</source>
        <translation>似然未知评分</translation>
    </message>
    <message>
        <source>Score of a point in space the submap has not seen as free (free space scores 0): keeps scans from being pulled back into the mapped area.</source>
        <translation>点落在子图未观测为空闲的区域时的评分（空闲区域得 0 分）：防止扫描被拉回已建图区域。</translation>
    </message>
    <message>
        <source>Beam conflict share</source>
        <translation>光束冲突比例</translation>
    </message>
    <message>
        <source>With branch and bound: when more than this share of a matched scan's beams would pass through walls of the submap, search for other poses and keep the one with the best score times free share; 1 turns it off.</source>
        <translation>启用分支定界时：若匹配扫描中穿过子图墙体的光束比例超过此值，则搜索其他位姿，并保留评分与空闲比例之积最高者；1 表示关闭。</translation>
    </message>
    <message>
        <source>Conflict alternatives</source>
        <translation>冲突备选数</translation>
    </message>
    <message>
        <source>How many other poses that search tries (each outside 0.3 m / 10 deg of the ones before).</source>
        <translation>该搜索尝试的其他位姿数量（每个都与之前的位姿相距 0.3 m / 10 deg 以上）。</translation>
    </message>
    <message>
        <source>CSM linear window</source>
        <translation>CSM 线性窗口</translation>
    </message>
    <message>
        <source>Half size of the correlative search in x and y.</source>
        <translation>相关性搜索在 x 和 y 方向的半宽。</translation>
    </message>
    <message>
        <source>CSM angular window</source>
        <translation>CSM 角度窗口</translation>
    </message>
    <message>
        <source>Half size of the correlative search in yaw.</source>
        <translation>相关性搜索在偏航角上的半宽。</translation>
    </message>
    <message>
        <source>CSM translation cost</source>
        <translation>CSM 平移代价</translation>
    </message>
    <message>
        <source>Score penalty per metre away from the prediction.</source>
        <translation>偏离预测位姿每米的评分惩罚。</translation>
    </message>
    <message>
        <source>CSM rotation cost</source>
        <translation>CSM 旋转代价</translation>
    </message>
    <message>
        <source>Score penalty per radian away from the prediction.</source>
        <translation>偏离预测位姿每弧度的评分惩罚。</translation>
    </message>
    <message>
        <source>Occupied-space weight</source>
        <translation>占据空间权重</translation>
    </message>
    <message>
        <source>Weight of the occupied-space cost (bicubic grid).</source>
        <translation>占据空间代价的权重（双三次插值栅格）。</translation>
    </message>
    <message>
        <source>Translation weight</source>
        <translation>平移权重</translation>
    </message>
    <message>
        <source>Weight pulling x, y towards the odometry prediction.</source>
        <translation>将 x、y 拉向里程计预测的权重。</translation>
    </message>
    <message>
        <source>Rotation weight</source>
        <translation>旋转权重</translation>
    </message>
    <message>
        <source>Weight pulling yaw towards the correlative result.</source>
        <translation>将偏航角拉向相关性匹配结果的权重。</translation>
    </message>
    <message>
        <source>Ceres iterations</source>
        <translation>Ceres 迭代次数</translation>
    </message>
    <message>
        <source>Maximum iterations of the Ceres scan matcher.</source>
        <translation>Ceres 扫描匹配器的最大迭代次数。</translation>
    </message>
    <message>
        <source>Motion filter distance</source>
        <translation>运动滤波距离</translation>
    </message>
    <message>
        <source>A scan is inserted when the robot moved farther since the last insertion.</source>
        <translation>当机器人自上次插入以来移动距离超过此值时插入一帧扫描。</translation>
    </message>
    <message>
        <source>Motion filter angle</source>
        <translation>运动滤波角度</translation>
    </message>
    <message>
        <source>A scan is inserted when the robot turned more since the last insertion.</source>
        <translation>当机器人自上次插入以来转动角度超过此值时插入一帧扫描。</translation>
    </message>
    <message>
        <source>Motion filter time</source>
        <translation>运动滤波时间</translation>
    </message>
    <message>
        <source>A scan is inserted when this long has passed since the last insertion.</source>
        <translation>当自上次插入以来经过此时长时插入一帧扫描。</translation>
    </message>
    <message>
        <source>Loop closure</source>
        <translation>回环检测</translation>
    </message>
    <message>
        <source>Search loop closures by branch and bound; off only assembles local SLAM.</source>
        <translation>用分支定界搜索回环；关闭时仅拼接局部 SLAM 结果。</translation>
    </message>
    <message>
        <source>Loop minimum score</source>
        <translation>回环最小评分</translation>
    </message>
    <message>
        <source>Mean probability of the matched points a loop closure needs.</source>
        <translation>回环检测所需的匹配点平均概率。</translation>
    </message>
    <message>
        <source>Loop linear window</source>
        <translation>回环线性窗口</translation>
    </message>
    <message>
        <source>Half size of the loop-closure search in x and y.</source>
        <translation>回环搜索在 x 和 y 方向的半宽。</translation>
    </message>
    <message>
        <source>Loop angular window</source>
        <translation>回环角度窗口</translation>
    </message>
    <message>
        <source>Half size of the loop-closure search in yaw.</source>
        <translation>回环搜索在偏航角上的半宽。</translation>
    </message>
    <message>
        <source>Loop search distance</source>
        <translation>回环搜索距离</translation>
    </message>
    <message>
        <source>Submaps whose origin is farther from the node are not searched.</source>
        <translation>原点距该节点更远的子图不参与搜索。</translation>
    </message>
    <message>
        <source>Branch-and-bound depth</source>
        <translation>分支定界深度</translation>
    </message>
    <message>
        <source>Levels of the precomputed max grids.</source>
        <translation>预计算最大值栅格的层数。</translation>
    </message>
    <message>
        <source>Loop node stride</source>
        <translation>回环节点步长</translation>
    </message>
    <message>
        <source>Only every n-th node is matched against finished submaps.</source>
        <translation>仅每第 n 个节点与已完成的子图进行匹配。</translation>
    </message>
    <message>
        <source>Loop search rounds</source>
        <translation>回环搜索轮数</translation>
    </message>
    <message>
        <source>Search, optimise, and search again from the optimised poses, until a round finds nothing new or this many rounds ran.</source>
        <translation>搜索、优化，再从优化后的位姿重新搜索，直到某一轮没有新发现或达到此轮数。</translation>
    </message>
    <message>
        <source>Constraint translation weight</source>
        <translation>约束平移权重</translation>
    </message>
    <message>
        <source>Square root information of constraint translations.</source>
        <translation>约束平移的平方根信息。</translation>
    </message>
    <message>
        <source>Constraint rotation weight</source>
        <translation>约束旋转权重</translation>
    </message>
    <message>
        <source>Square root information of constraint rotations.</source>
        <translation>约束旋转的平方根信息。</translation>
    </message>
    <message>
        <source>Huber scale</source>
        <translation>Huber 尺度</translation>
    </message>
    <message>
        <source>Scale of the Huber loss on loop-closure residuals.</source>
        <translation>回环残差上 Huber 损失的尺度。</translation>
    </message>
    <message>
        <source>Optimisation iterations</source>
        <translation>优化迭代次数</translation>
    </message>
    <message>
        <source>Ceres iterations of the sparse pose adjustment.</source>
        <translation>稀疏位姿调整（SPA）的 Ceres 迭代次数。</translation>
    </message>
    <message>
        <source>Map resolution</source>
        <translation>地图分辨率</translation>
    </message>
    <message>
        <source>Cell size of the final occupancy grid.</source>
        <translation>最终占据栅格的栅格尺寸。</translation>
    </message>
    <message>
        <source>Map hit probability</source>
        <translation>地图命中概率</translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell of the final map (one hit makes it occupied under Nav2's 0.65).</source>
        <translation>一次命中赋予最终地图中未知栅格的占据概率（按 Nav2 的 0.65 阈值，一次命中即为占据）。</translation>
    </message>
    <message>
        <source>Map miss probability</source>
        <translation>地图未命中概率</translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell of the final map (four misses make it free under Nav2's 0.196).</source>
        <translation>一次未命中赋予最终地图中未知栅格的占据概率（按 Nav2 的 0.196 阈值，四次未命中即为空闲）。</translation>
    </message>
    <message>
        <source>Cartographer 2D (control group)</source>
        <translation>Cartographer 2D（对照组）</translation>
    </message>
    <message>
        <source>The paper's control group: the same SLAM on the single horizontal ring of the cloud, no height band, no deskew.</source>
        <translation>论文的对照组：对点云中单一水平线束运行相同的 SLAM，无高度带，无去畸变。</translation>
    </message>
    <message>
        <source>Cartographer 2D (laser scans)</source>
        <translation>Cartographer 2D（激光扫描）</translation>
    </message>
    <message>
        <source>Local and global SLAM of AF-PCP / Cartographer 2D on a planar LaserScan stream; odometry is used when the recording has it.</source>
        <translation>在平面 LaserScan 数据流上运行 AF-PCP / Cartographer 2D 的局部和全局 SLAM；若记录中含里程计则加以使用。</translation>
    </message>
    <message>
        <source>The planar laser scans.</source>
        <translation>平面激光扫描。</translation>
    </message>
    <message>
        <source>agrisim scene simulator</source>
        <translation>agrisim 场景模拟器</translation>
    </message>
    <message>
        <source>Ray-cast agricultural scenes (Embree) written as real recordings with ground truth.</source>
        <translation>以光线投射（Embree）生成的农业场景，以带真值的真实记录格式写出。</translation>
    </message>
    <message>
        <source>Simulated greenhouse</source>
        <translation>模拟温室</translation>
    </message>
    <message>
        <source>The afpcp paper's greenhouse: three suspended-crop rows, a 16-ring LiDAR on a differential-drive robot driving every aisle; writes a ROS 1 bag, the true trajectory and the scene.</source>
        <translation>afpcp 论文中的温室：三行吊挂式作物，差速驱动机器人搭载 16 线 LiDAR 驶过每条通道；输出 ROS 1 bag、真实轨迹和场景。</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>模拟</translation>
    </message>
    <message>
        <source>Crop rows</source>
        <translation>作物行</translation>
    </message>
    <message>
        <source>Number of suspended-crop rows.</source>
        <translation>吊挂式作物的行数。</translation>
    </message>
    <message>
        <source>Row length</source>
        <translation>行长</translation>
    </message>
    <message>
        <source>First to last leaf of a row.</source>
        <translation>一行中第一片叶到最后一片叶的距离。</translation>
    </message>
    <message>
        <source>Row height</source>
        <translation>行高</translation>
    </message>
    <message>
        <source>Top of the canopy.</source>
        <translation>冠层顶部高度。</translation>
    </message>
    <message>
        <source>Row spacing</source>
        <translation>行距</translation>
    </message>
    <message>
        <source>Row centre to row centre.</source>
        <translation>行中心到行中心的距离。</translation>
    </message>
    <message>
        <source>Plant pitch</source>
        <translation>株距</translation>
    </message>
    <message>
        <source>Nominal plant-set spacing.</source>
        <translation>植株组的标称间距。</translation>
    </message>
    <message>
        <source>Row gap</source>
        <translation>行内间隙</translation>
    </message>
    <message>
        <source>Empty gap between plant sets.</source>
        <translation>植株组之间的空隙。</translation>
    </message>
    <message>
        <source>Canopy width</source>
        <translation>冠层宽度</translation>
    </message>
    <message>
        <source>Canopy across the row.</source>
        <translation>垂直于行方向的冠层宽度。</translation>
    </message>
    <message>
        <source>Leaf area density</source>
        <translation>叶面积密度</translation>
    </message>
    <message>
        <source>Leaf area per canopy volume; the afpcp paper uses 2.945 to 5.301.</source>
        <translation>单位冠层体积的叶面积；afpcp 论文采用 2.945 至 5.301。</translation>
    </message>
    <message>
        <source>Leaf area</source>
        <translation>叶面积</translation>
    </message>
    <message>
        <source>Mean area of one leaf.</source>
        <translation>单片叶的平均面积。</translation>
    </message>
    <message>
        <source>LiDAR rings</source>
        <translation>LiDAR 线数</translation>
    </message>
    <message>
        <source>Rings over -15..+15 deg.</source>
        <translation>分布于 -15..+15 deg 的线束。</translation>
    </message>
    <message>
        <source>Azimuth steps</source>
        <translation>方位角步数</translation>
    </message>
    <message>
        <source>Firings per turn.</source>
        <translation>每圈发射次数。</translation>
    </message>
    <message>
        <source>LiDAR rate</source>
        <translation>LiDAR 频率</translation>
    </message>
    <message>
        <source>Turns per second.</source>
        <translation>每秒转数。</translation>
    </message>
    <message>
        <source>Range noise</source>
        <translation>测距噪声</translation>
    </message>
    <message>
        <source>Std of the range error.</source>
        <translation>测距误差的标准差。</translation>
    </message>
    <message>
        <source>LiDAR above the floor.</source>
        <translation>LiDAR 距地面高度。</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Constant driving speed.</source>
        <translation>恒定行驶速度。</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>Driving time; 0 drives every aisle.</source>
        <translation>行驶时间；0 表示驶过所有通道。</translation>
    </message>
    <message>
        <source>Left wheel error</source>
        <translation>左轮误差</translation>
    </message>
    <message>
        <source>Relative radius error of the left wheel.</source>
        <translation>左轮半径的相对误差。</translation>
    </message>
    <message>
        <source>Right wheel error</source>
        <translation>右轮误差</translation>
    </message>
    <message>
        <source>Relative radius error of the right wheel.</source>
        <translation>右轮半径的相对误差。</translation>
    </message>
    <message>
        <source>Wheel slip</source>
        <translation>车轮打滑</translation>
    </message>
    <message>
        <source>Relative speed noise per wheel.</source>
        <translation>每个车轮的相对速度噪声。</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>Same seed, same bytes.</source>
        <translation>相同种子，输出字节相同。</translation>
    </message>
    <message>
        <source>Bag compression</source>
        <translation>Bag 压缩</translation>
    </message>
    <message>
        <source>Chunk compression.</source>
        <translation>块压缩。</translation>
    </message>
    <message>
        <source>Simulated orchard row</source>
        <translation>模拟果园行</translation>
    </message>
    <message>
        <source>Apple or vineyard rows either side of a lane, a planar laser at 0.4 or 1.2 m, optional noisy odometry; writes a ROS 1 bag and the true trajectory.</source>
        <translation>行间通道两侧为苹果树行或葡萄行，平面激光安装高度 0.4 或 1.2 m，可选带噪声的里程计；输出 ROS 1 bag 和真实轨迹。</translation>
    </message>
    <message>
        <source>Crop</source>
        <translation>作物</translation>
    </message>
    <message>
        <source>Apple orchard or vineyard.</source>
        <translation>苹果园或葡萄园。</translation>
    </message>
    <message>
        <source>The paper drives 16 or 32 m.</source>
        <translation>论文中行驶 16 或 32 m。</translation>
    </message>
    <message>
        <source>Lane width</source>
        <translation>通道宽度</translation>
    </message>
    <message>
        <source>Plant spacing</source>
        <translation>株距</translation>
    </message>
    <message>
        <source>Along the row.</source>
        <translation>沿行方向。</translation>
    </message>
    <message>
        <source>Missing plants</source>
        <translation>缺株</translation>
    </message>
    <message>
        <source>Share of gaps.</source>
        <translation>空缺比例。</translation>
    </message>
    <message>
        <source>Laser height</source>
        <translation>激光高度</translation>
    </message>
    <message>
        <source>0.4 m sees trunks, 1.2 m the canopy (the paper's two mountings).</source>
        <translation>0.4 m 可见树干，1.2 m 可见冠层（论文中的两种安装高度）。</translation>
    </message>
    <message>
        <source>Field of view</source>
        <translation>视场角</translation>
    </message>
    <message>
        <source>SICK TiM310: 270 deg.</source>
        <translation>SICK TiM310：270 deg。</translation>
    </message>
    <message>
        <source>Angular step</source>
        <translation>角度步长</translation>
    </message>
    <message>
        <source>Between beams.</source>
        <translation>光束之间的角度。</translation>
    </message>
    <message>
        <source>Scan rate</source>
        <translation>扫描频率</translation>
    </message>
    <message>
        <source>Scans per second.</source>
        <translation>每秒扫描帧数。</translation>
    </message>
    <message>
        <source>TiM310: 4 m.</source>
        <translation>TiM310：4 m。</translation>
    </message>
    <message>
        <source>Record odometry</source>
        <translation>记录里程计</translation>
    </message>
    <message>
        <source>Also record noisy wheel odometry on /odom.</source>
        <translation>同时在 /odom 上记录带噪声的轮式里程计。</translation>
    </message>
    <message>
        <source>Simulated maize field</source>
        <translation>模拟玉米田</translation>
    </message>
    <message>
        <source>The semantic-LOAM paper's maize field: rows at 20-95 days of growth on uneven ground, a tilted 32-ring LiDAR at 1.2 m driving the lanes at 0.5 m/s, leaves swaying in the wind; writes a ROS 1 bag whose points carry their true class and plant id, the GNSS-like true trajectory and the scene.</source>
        <translation>semantic-LOAM 论文中的玉米田：生长 20-95 天的作物行位于起伏地面上，倾斜安装于 1.2 m 的 32 线 LiDAR 以 0.5 m/s 驶过行间通道，叶片随风摆动；输出 ROS 1 bag（点带有真实类别和植株 ID）、类 GNSS 的真实轨迹以及场景。</translation>
    </message>
    <message>
        <source>Growth stage</source>
        <translation>生长阶段</translation>
    </message>
    <message>
        <source>Days after sowing: mean plant height 0.40 / 0.73 / 0.82 / 2.12 m.</source>
        <translation>播种后天数：平均株高 0.40 / 0.73 / 0.82 / 2.12 m。</translation>
    </message>
    <message>
        <source>Maize rows</source>
        <translation>玉米行数</translation>
    </message>
    <message>
        <source>Number of rows.</source>
        <translation>行数。</translation>
    </message>
    <message>
        <source>Along the rows.</source>
        <translation>沿行方向。</translation>
    </message>
    <message>
        <source>Headland</source>
        <translation>地头</translation>
    </message>
    <message>
        <source>Bare ground beyond the row ends and the outer rows.</source>
        <translation>行端之外及最外侧行以外的裸地。</translation>
    </message>
    <message>
        <source>Slope along rows</source>
        <translation>顺行坡度</translation>
    </message>
    <message>
        <source>dz/dx of the ground.</source>
        <translation>地面的 dz/dx。</translation>
    </message>
    <message>
        <source>Slope across rows</source>
        <translation>横行坡度</translation>
    </message>
    <message>
        <source>dz/dy of the ground.</source>
        <translation>地面的 dz/dy。</translation>
    </message>
    <message>
        <source>Bumps</source>
        <translation>凹凸</translation>
    </message>
    <message>
        <source>Bumps and hollows per 100 m2.</source>
        <translation>每 100 m2 的凸起和凹坑数。</translation>
    </message>
    <message>
        <source>Bump height</source>
        <translation>凸起高度</translation>
    </message>
    <message>
        <source>Mean bump amplitude.</source>
        <translation>凸起的平均幅度。</translation>
    </message>
    <message>
        <source>Wind sway</source>
        <translation>风致摆动</translation>
    </message>
    <message>
        <source>Leaf-tip sway amplitude.</source>
        <translation>叶尖摆动幅度。</translation>
    </message>
    <message>
        <source>LiDAR tilt</source>
        <translation>LiDAR 倾角</translation>
    </message>
    <message>
        <source>Mounting pitch; down is negative.</source>
        <translation>安装俯仰角；向下为负。</translation>
    </message>
    <message>
        <source>LiDAR above the ground.</source>
        <translation>LiDAR 距地面高度。</translation>
    </message>
    <message>
        <source>Firings per turn (RS-LiDAR-32: 1800 at 10 Hz).</source>
        <translation>每圈发射次数（RS-LiDAR-32：10 Hz 时 1800）。</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>趟数</translation>
    </message>
    <message>
        <source>Lanes driven (the middle ones).</source>
        <translation>行驶的通道（中间的几条）。</translation>
    </message>
    <message>
        <source>Driving time; 0 drives every pass.</source>
        <translation>行驶时间；0 表示完成所有趟次。</translation>
    </message>
    <message>
        <source>GNSS rate</source>
        <translation>GNSS 频率</translation>
    </message>
    <message>
        <source>Ground-truth pose rate.</source>
        <translation>真值位姿的频率。</translation>
    </message>
    <message>
        <source>GNSS noise</source>
        <translation>GNSS 噪声</translation>
    </message>
    <message>
        <source>Std of the ground-truth position.</source>
        <translation>真值位置的标准差。</translation>
    </message>
    <message>
        <source>Simulated UAV orchard survey</source>
        <translation>模拟无人机果园测绘</translation>
    </message>
    <message>
        <source>The UAV lane-mapping paper's berry field or apple orchard as a photogrammetry-like coloured cloud (LAS 1.4 in a projected CRS) with missing plants, grass, overarching branches and trellis poles, plus its references: pole positions, a label raster and the centre lanes.</source>
        <translation>无人机行间通道建图论文中的浆果田或苹果园，生成类摄影测量的彩色点云（投影 CRS 下的 LAS 1.4），含缺株、杂草、伸入通道的枝条和棚架立柱，并附参考数据：立柱位置、标签栅格和通道中心线。</translation>
    </message>
    <message>
        <source>Mixed berries or apple trees.</source>
        <translation>混合浆果或苹果树。</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>面积</translation>
    </message>
    <message>
        <source>Area of the rows (1.6 ha berry field).</source>
        <translation>作物行区域面积（浆果田 1.6 ha）。</translation>
    </message>
    <message>
        <source>0: 2.0 m berry, 4.5 m apple.</source>
        <translation>0：浆果 2.0 m，苹果 4.5 m。</translation>
    </message>
    <message>
        <source>0: 0.6 m berry, 1.0 m apple.</source>
        <translation>0：浆果 0.6 m，苹果 1.0 m。</translation>
    </message>
    <message>
        <source>Point density</source>
        <translation>点密度</translation>
    </message>
    <message>
        <source>Points per square metre (703 berry field, 1618 apple orchard).</source>
        <translation>每平方米点数（浆果田 703，苹果园 1618）。</translation>
    </message>
    <message>
        <source>Noise</source>
        <translation>噪声</translation>
    </message>
    <message>
        <source>Std of the reconstruction error per axis.</source>
        <translation>各轴重建误差的标准差。</translation>
    </message>
    <message>
        <source>Share of empty slots.</source>
        <translation>空缺株位的比例。</translation>
    </message>
    <message>
        <source>Grass cover</source>
        <translation>杂草覆盖</translation>
    </message>
    <message>
        <source>Grass tufts per lane area.</source>
        <translation>单位通道面积的草丛数。</translation>
    </message>
    <message>
        <source>Overarching branches</source>
        <translation>悬伸枝条</translation>
    </message>
    <message>
        <source>Share of plants with a branch reaching into the lane.</source>
        <translation>有枝条伸入通道的植株比例。</translation>
    </message>
    <message>
        <source>Pole spacing</source>
        <translation>立柱间距</translation>
    </message>
    <message>
        <source>Trellis poles along a row.</source>
        <translation>沿行的棚架立柱间距。</translation>
    </message>
    <message>
        <source>Row bend</source>
        <translation>行弯曲</translation>
    </message>
    <message>
        <source>Sideways bend of the rows.</source>
        <translation>作物行的侧向弯曲。</translation>
    </message>
    <message>
        <source>Row bearing</source>
        <translation>行方位</translation>
    </message>
    <message>
        <source>Clockwise from grid north.</source>
        <translation>自坐标北顺时针方向。</translation>
    </message>
    <message>
        <source>Easting</source>
        <translation>东坐标</translation>
    </message>
    <message>
        <source>Field corner in the CRS.</source>
        <translation>田块角点在 CRS 中的坐标。</translation>
    </message>
    <message>
        <source>Northing</source>
        <translation>北坐标</translation>
    </message>
    <message>
        <source>Elevation</source>
        <translation>高程</translation>
    </message>
    <message>
        <source>Ground height at the corner.</source>
        <translation>角点处的地面高程。</translation>
    </message>
    <message>
        <source>EPSG code</source>
        <translation>EPSG 代码</translation>
    </message>
    <message>
        <source>Projected CRS (25833: UTM 33N).</source>
        <translation>投影 CRS（25833：UTM 33N）。</translation>
    </message>
    <message>
        <source>Raster cell</source>
        <translation>栅格单元</translation>
    </message>
    <message>
        <source>Label raster cell size.</source>
        <translation>标签栅格的单元尺寸。</translation>
    </message>
    <message>
        <source>Cloud preprocessing</source>
        <translation>点云预处理</translation>
    </message>
    <message>
        <source>ROI crop, voxel downsampling and statistical outlier removal (PCL).</source>
        <translation>ROI 裁剪、体素降采样和统计离群点去除（PCL）。</translation>
    </message>
    <message>
        <source>The cloud to clean.</source>
        <translation>待清理的点云。</translation>
    </message>
    <message>
        <source>ROI crop</source>
        <translation>ROI 裁剪</translation>
    </message>
    <message>
        <source>Voxel downsampling</source>
        <translation>体素降采样</translation>
    </message>
    <message>
        <source>Outlier removal</source>
        <translation>离群点去除</translation>
    </message>
    <message>
        <source>Crop to ROI</source>
        <translation>裁剪到 ROI</translation>
    </message>
    <message>
        <source>Keep only the points inside the region of interest (off by default: keeps all).</source>
        <translation>仅保留感兴趣区域内的点（默认关闭：保留全部）。</translation>
    </message>
    <message>
        <source>Region of interest</source>
        <translation>感兴趣区域</translation>
    </message>
    <message>
        <source>Box (min/max x, y, z) and horizontal range band, in the cloud's frame: metres from the LAS min corner for a LAS file (feet are converted at open).</source>
        <translation>点云坐标系下的长方体（min/max x、y、z）及水平距离带：对于 LAS 文件，单位为距 LAS 最小角点的米数（英尺在打开时换算）。</translation>
    </message>
    <message>
        <source>Voxel size</source>
        <translation>体素尺寸</translation>
    </message>
    <message>
        <source>Edge of the voxels whose points are merged into their centroid; 0 (the default) disables. A centroid takes the majority class, the mean colour and the other LAS fields of its voxel's first point.</source>
        <translation>体素边长，体素内的点合并为其质心；0（默认）表示禁用。质心采用多数类别、平均颜色，其余 LAS 字段取自该体素的第一个点。</translation>
    </message>
    <message>
        <source>Remove outliers</source>
        <translation>去除离群点</translation>
    </message>
    <message>
        <source>Apply statistical outlier removal (off by default: keeps all).</source>
        <translation>应用统计离群点去除（默认关闭：保留全部）。</translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation>邻点数</translation>
    </message>
    <message>
        <source>Neighbours whose mean distance characterises a point.</source>
        <translation>用于刻画某点的邻点数，取其平均距离。</translation>
    </message>
    <message>
        <source>Std-dev ratio</source>
        <translation>标准差倍数</translation>
    </message>
    <message>
        <source>A point is an outlier when its mean neighbour distance exceeds the cloud mean by this many standard deviations.</source>
        <translation>若某点的平均邻点距离超过点云均值该倍数的标准差，则视为离群点。</translation>
    </message>
    <message>
        <source>Hector SLAM</source>
        <translation>Hector SLAM</translation>
    </message>
    <message>
        <source>Hector mapping's 2D SLAM without odometry, the baseline of the phase-correlation orchard paper.</source>
        <translation>Hector mapping 的无里程计 2D SLAM，即果园相位相关论文的基线方法。</translation>
    </message>
    <message>
        <source>Hector SLAM (baseline)</source>
        <translation>Hector SLAM（基线）</translation>
    </message>
    <message>
        <source>Hector mapping (Kohlbrecher et al. 2011) on a planar LaserScan stream, no odometry: Gauss-Newton scan-to-map matching on a multi-resolution log-odds grid, no loop closure. The phase-correlation orchard paper's baseline.</source>
        <translation>在平面 LaserScan 数据流上运行 Hector mapping（Kohlbrecher et al. 2011），无里程计：在多分辨率对数几率栅格上进行 Gauss-Newton 扫描到地图匹配，无回环检测。即果园相位相关论文的基线方法。</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>轨迹</translation>
    </message>
    <message>
        <source>Returns at or below this range from the laser are dropped (hector_mapping: 0.4).</source>
        <translation>距激光不超过此距离的回波将被丢弃（hector_mapping：0.4）。</translation>
    </message>
    <message>
        <source>Returns at or beyond this range from the laser are dropped (hector_mapping: 30).</source>
        <translation>距激光达到或超过此距离的回波将被丢弃（hector_mapping：30）。</translation>
    </message>
    <message>
        <source>Cell size of the finest map level; each coarser level doubles it.</source>
        <translation>最精细地图层的栅格尺寸；每个更粗的层级翻倍。</translation>
    </message>
    <message>
        <source>Map levels</source>
        <translation>地图层数</translation>
    </message>
    <message>
        <source>Levels of the multi-resolution map, matched coarse to fine.</source>
        <translation>多分辨率地图的层数，由粗到精进行匹配。</translation>
    </message>
    <message>
        <source>Free update</source>
        <translation>空闲更新</translation>
    </message>
    <message>
        <source>Probability one pass of a beam gives a cell (its log-odds are added).</source>
        <translation>光束穿过一次赋予栅格的概率（累加其对数几率）。</translation>
    </message>
    <message>
        <source>Occupied update</source>
        <translation>占据更新</translation>
    </message>
    <message>
        <source>Probability one beam ending in a cell gives it (its log-odds are added).</source>
        <translation>光束终止于某栅格时赋予该栅格的概率（累加其对数几率）。</translation>
    </message>
    <message>
        <source>Iterations (finest level)</source>
        <translation>迭代次数（最精细层）</translation>
    </message>
    <message>
        <source>Gauss-Newton iterations on the finest level after the first step (hector: 5).</source>
        <translation>第一步之后在最精细层上的 Gauss-Newton 迭代次数（hector：5）。</translation>
    </message>
    <message>
        <source>Iterations (coarser levels)</source>
        <translation>迭代次数（较粗层）</translation>
    </message>
    <message>
        <source>Gauss-Newton iterations on each coarser level after the first step (hector: 3).</source>
        <translation>第一步之后在每个较粗层上的 Gauss-Newton 迭代次数（hector：3）。</translation>
    </message>
    <message>
        <source>Maximum turn per step</source>
        <translation>每步最大转角</translation>
    </message>
    <message>
        <source>A Gauss-Newton step turns the pose by at most this much (hector: 0.2).</source>
        <translation>一个 Gauss-Newton 步骤最多将位姿旋转此值（hector：0.2）。</translation>
    </message>
    <message>
        <source>Map update distance</source>
        <translation>地图更新距离</translation>
    </message>
    <message>
        <source>The map is updated when the robot moved farther since the last update.</source>
        <translation>当机器人自上次更新以来移动距离超过此值时更新地图。</translation>
    </message>
    <message>
        <source>Map update angle</source>
        <translation>地图更新角度</translation>
    </message>
    <message>
        <source>The map is updated when the robot turned more since the last update (hector_mapping's default 0.9; its mapping_default.launch sets 0.06).</source>
        <translation>当机器人自上次更新以来转动角度超过此值时更新地图（hector_mapping 默认 0.9；其 mapping_default.launch 设为 0.06）。</translation>
    </message>
    <message>
        <source>A SICK TiM310 (270 deg, 1 deg beams, 15 Hz, 0.05-4 m) between crop rows, as in the phase-correlation orchard paper: the sensor's own range band instead of hector_mapping's 0.4-30 m. Hector's 0.4 m minimum does not cut the row hits (the rows stand about 1.5 m either side of the lane centre; only leaves reaching within 0.4 m of the laser are lost); its 30 m maximum lets the TiM's own 4 m limit decide. The paper names no Hector settings, so its runs most likely used hector_mapping's defaults, which this pipeline's defaults are; this preset only keeps the close returns a 0.05 m sensor gives.</source>
        <translation>作物行之间的 SICK TiM310（270 deg，1 deg 光束，15 Hz，0.05-4 m），与果园相位相关论文一致：使用传感器自身的距离范围，而非 hector_mapping 的 0.4-30 m。Hector 的 0.4 m 下限不会截掉作物行的命中点（作物行位于通道中心两侧约 1.5 m 处；只有伸入激光 0.4 m 以内的叶片会丢失）；其 30 m 上限则让 TiM 自身的 4 m 限值起作用。论文未给出 Hector 设置，因此其实验很可能使用了 hector_mapping 的默认值，而本流程的默认值正是这些值；此预设仅保留 0.05 m 传感器所给出的近距离回波。</translation>
    </message>
    <message>
        <source>LiDAR odometry baselines</source>
        <translation>LiDAR 里程计基线</translation>
    </message>
    <message>
        <source>Frame-to-frame GICP odometry and A-LOAM-style feature odometry with mapping: the baselines of the maize semantic-LOAM paper.</source>
        <translation>帧间 GICP 里程计和 A-LOAM 式带建图的特征里程计：玉米 semantic-LOAM 论文的基线方法。</translation>
    </message>
    <message>
        <source>GICP odometry</source>
        <translation>GICP 里程计</translation>
    </message>
    <message>
        <source>Frame-to-frame Generalized ICP (Segal et al. 2009) with a constant-velocity prior: the maize paper's GICP baseline.</source>
        <translation>带匀速先验的帧间 Generalized ICP（Segal et al. 2009）：玉米论文的 GICP 基线。</translation>
    </message>
    <message>
        <source>The LiDAR sweeps (x y z, LOAM also needs ring), LiDAR frame.</source>
        <translation>LiDAR 扫描帧（x y z，LOAM 还需要 ring），LiDAR 坐标系。</translation>
    </message>
    <message>
        <source>Downsample</source>
        <translation>降采样</translation>
    </message>
    <message>
        <source>GICP</source>
        <translation>GICP</translation>
    </message>
    <message>
        <source>Map cloud</source>
        <translation>地图点云</translation>
    </message>
    <message>
        <source>Closer points (the robot, the mount, leaves brushing the sensor) are dropped.</source>
        <translation>更近的点（机器人本体、支架、擦过传感器的叶片）将被丢弃。</translation>
    </message>
    <message>
        <source>Farther points are dropped.</source>
        <translation>更远的点将被丢弃。</translation>
    </message>
    <message>
        <source>LiDAR height</source>
        <translation>LiDAR 高度</translation>
    </message>
    <message>
        <source>LiDAR origin above base_link (agrisim maize: 1.2); turns LiDAR poses into base poses.</source>
        <translation>LiDAR 原点相对 base_link 的高度（agrisim 玉米：1.2）；用于将 LiDAR 位姿转换为基座位姿。</translation>
    </message>
    <message>
        <source>Mounting pitch of the LiDAR, down &lt; 0 (agrisim maize: -10).</source>
        <translation>LiDAR 的安装俯仰角，向下 &lt; 0（agrisim 玉米：-10）。</translation>
    </message>
    <message>
        <source>Map voxel size</source>
        <translation>地图体素尺寸</translation>
    </message>
    <message>
        <source>The map cloud keeps one centroid per voxel of this edge; 0 keeps every point.</source>
        <translation>地图点云在此边长的每个体素中保留一个质心；0 表示保留所有点。</translation>
    </message>
    <message>
        <source>Sweeps are merged per voxel (centroid) before GICP; 0 keeps every point.</source>
        <translation>在 GICP 之前按体素合并扫描帧中的点（取质心）；0 表示保留所有点。</translation>
    </message>
    <message>
        <source>GICP solver</source>
        <translation>GICP 求解器</translation>
    </message>
    <message>
        <source>'pcl': PCL's GeneralizedIterativeClosestPoint, the reference; 'own': the same cost with covariances kept per sweep, TBB-parallel and Gauss-Newton on SE(3), faster.</source>
        <translation>'pcl'：PCL 的 GeneralizedIterativeClosestPoint，作为参考实现；'own'：相同代价函数，按扫描帧缓存协方差，TBB 并行，在 SE(3) 上做 Gauss-Newton，更快。</translation>
    </message>
    <message>
        <source>Max correspondence distance</source>
        <translation>最大对应距离</translation>
    </message>
    <message>
        <source>Point pairs farther apart after the current estimate are ignored.</source>
        <translation>按当前估计相距更远的点对将被忽略。</translation>
    </message>
    <message>
        <source>Max iterations</source>
        <translation>最大迭代次数</translation>
    </message>
    <message>
        <source>GICP iterations (correspondences renewed each time).</source>
        <translation>GICP 迭代次数（每次更新对应关系）。</translation>
    </message>
    <message>
        <source>Transformation epsilon</source>
        <translation>变换 epsilon</translation>
    </message>
    <message>
        <source>GICP stops when an update is smaller.</source>
        <translation>当更新量小于此值时 GICP 停止。</translation>
    </message>
    <message>
        <source>Covariance neighbours</source>
        <translation>协方差邻点数</translation>
    </message>
    <message>
        <source>Nearest points per point covariance (Segal et al.: 20).</source>
        <translation>计算每个点协方差所用的最近点数（Segal et al.：20）。</translation>
    </message>
    <message>
        <source>Minimum points</source>
        <translation>最少点数</translation>
    </message>
    <message>
        <source>A sweep with fewer usable points (or correspondences) keeps the motion prior.</source>
        <translation>可用点（或对应关系）少于此值的扫描帧沿用运动先验。</translation>
    </message>
    <message>
        <source>LOAM</source>
        <translation>LOAM</translation>
    </message>
    <message>
        <source>A-LOAM-style LiDAR odometry and mapping (Zhang &amp; Singh 2014): curvature edge and planar features per ring, scan-to-scan odometry, scan-to-map refinement: the maize paper's LOAM baseline.</source>
        <translation>A-LOAM 式 LiDAR 里程计与建图（Zhang &amp; Singh 2014）：按线束基于曲率提取边缘和平面特征，扫描到扫描里程计，扫描到地图精化：玉米论文的 LOAM 基线。</translation>
    </message>
    <message>
        <source>Features</source>
        <translation>特征</translation>
    </message>
    <message>
        <source>Scan-to-scan odometry</source>
        <translation>扫描到扫描里程计</translation>
    </message>
    <message>
        <source>Scan-to-map mapping</source>
        <translation>扫描到地图建图</translation>
    </message>
    <message>
        <source>Curvature neighbours</source>
        <translation>曲率邻点数</translation>
    </message>
    <message>
        <source>Points on each side along the ring for the smoothness (LOAM eq. 1; A-LOAM: 5).</source>
        <translation>沿线束每侧用于计算平滑度的点数（LOAM 式 1；A-LOAM：5）。</translation>
    </message>
    <message>
        <source>Sectors per ring</source>
        <translation>每线束扇区数</translation>
    </message>
    <message>
        <source>Each sector of a ring picks its own edges and planes (A-LOAM: 6).</source>
        <translation>每条线束的每个扇区各自选取边缘点和平面点（A-LOAM：6）。</translation>
    </message>
    <message>
        <source>Edges per sector</source>
        <translation>每扇区边缘点数</translation>
    </message>
    <message>
        <source>Sharpest points per sector matched by the odometry (A-LOAM: 2).</source>
        <translation>每扇区中供里程计匹配的最尖锐点数（A-LOAM：2）。</translation>
    </message>
    <message>
        <source>Less-sharp per sector</source>
        <translation>每扇区次尖锐点数</translation>
    </message>
    <message>
        <source>Edge points per sector kept for the next sweep and the map (A-LOAM: 20).</source>
        <translation>每扇区为下一帧和地图保留的边缘点数（A-LOAM：20）。</translation>
    </message>
    <message>
        <source>Planes per sector</source>
        <translation>每扇区平面点数</translation>
    </message>
    <message>
        <source>Smoothest points per sector matched by the odometry (A-LOAM: 4).</source>
        <translation>每扇区中供里程计匹配的最平滑点数（A-LOAM：4）。</translation>
    </message>
    <message>
        <source>Edge curvature</source>
        <translation>边缘曲率</translation>
    </message>
    <message>
        <source>Smoothness above which a point can be an edge (A-LOAM: 0.1).</source>
        <translation>平滑度高于此值的点可作为边缘点（A-LOAM：0.1）。</translation>
    </message>
    <message>
        <source>Plane curvature</source>
        <translation>平面曲率</translation>
    </message>
    <message>
        <source>Smoothness below which a point can be planar (A-LOAM: 0.1).</source>
        <translation>平滑度低于此值的点可作为平面点（A-LOAM：0.1）。</translation>
    </message>
    <message>
        <source>Less-flat voxel</source>
        <translation>次平坦点体素</translation>
    </message>
    <message>
        <source>Voxel of the less-flat points kept for the next sweep and the map (A-LOAM: 0.2).</source>
        <translation>为下一帧和地图保留的次平坦点的体素尺寸（A-LOAM：0.2）。</translation>
    </message>
    <message>
        <source>Odometry iterations</source>
        <translation>里程计迭代次数</translation>
    </message>
    <message>
        <source>Ceres iterations per correspondence round of scan-to-scan matching (A-LOAM: 4).</source>
        <translation>扫描到扫描匹配中每轮对应关系的 Ceres 迭代次数（A-LOAM：4）。</translation>
    </message>
    <message>
        <source>Correspondence distance</source>
        <translation>对应距离</translation>
    </message>
    <message>
        <source>Farthest of the 5 neighbours that make a line or plane correspondence (A-LOAM: 1).</source>
        <translation>构成直线或平面对应的 5 个邻点中最远者的距离上限（A-LOAM：1）。</translation>
    </message>
    <message>
        <source>Scale of the Huber loss of both registrations (A-LOAM: 0.1).</source>
        <translation>两种配准的 Huber 损失尺度（A-LOAM：0.1）。</translation>
    </message>
    <message>
        <source>Mapping interval</source>
        <translation>建图间隔</translation>
    </message>
    <message>
        <source>Scan-to-map refinement every n-th sweep; between them the odometry is corrected.</source>
        <translation>每第 n 帧进行一次扫描到地图精化；其间对里程计进行校正。</translation>
    </message>
    <message>
        <source>Local map sweeps</source>
        <translation>局部地图帧数</translation>
    </message>
    <message>
        <source>Mapped sweeps whose features make the local map.</source>
        <translation>其特征构成局部地图的已建图扫描帧数。</translation>
    </message>
    <message>
        <source>Mapping iterations</source>
        <translation>建图迭代次数</translation>
    </message>
    <message>
        <source>Ceres iterations per correspondence round of scan-to-map matching (A-LOAM: 10).</source>
        <translation>扫描到地图匹配中每轮对应关系的 Ceres 迭代次数（A-LOAM：10）。</translation>
    </message>
    <message>
        <source>Local map edge voxel</source>
        <translation>局部地图边缘体素</translation>
    </message>
    <message>
        <source>Voxel of the local map's edge points (A-LOAM: 0.4; 0.2 for thin stalks).</source>
        <translation>局部地图边缘点的体素尺寸（A-LOAM：0.4；细茎秆用 0.2）。</translation>
    </message>
    <message>
        <source>Local map plane voxel</source>
        <translation>局部地图平面体素</translation>
    </message>
    <message>
        <source>Voxel of the local map's planar points (A-LOAM: 0.8).</source>
        <translation>局部地图平面点的体素尺寸（A-LOAM：0.8）。</translation>
    </message>
    <message>
        <source>Maize-stalk semantic LOAM</source>
        <translation>玉米茎秆语义 LOAM</translation>
    </message>
    <message>
        <source>Piecewise ground filter, stalk lines as landmarks, point-to-line odometry and mapping.</source>
        <translation>分段地面滤波，以茎秆直线为路标，点到线里程计与建图。</translation>
    </message>
    <message>
        <source>The maize paper's LiDAR odometry and mapping: piecewise ground filter, stalk seeds by DBSCAN, region growing and a RANSAC line per stalk, point-to-line odometry and mapping every 4 sweeps against a map of stalk lines.</source>
        <translation>玉米论文的 LiDAR 里程计与建图：分段地面滤波，用 DBSCAN 获取茎秆种子，区域生长并为每根茎秆拟合 RANSAC 直线，点到线里程计，并每 4 帧对照茎秆直线地图建图。</translation>
    </message>
    <message>
        <source>The LiDAR sweeps (x y z; agrisim's label and plant_id are used for the Table 3 and 5 figures only).</source>
        <translation>LiDAR 扫描帧（x y z；agrisim 的 label 和 plant_id 仅用于表 3 和表 5 的统计图）。</translation>
    </message>
    <message>
        <source>Wheel odometry: the motion prior (else constant velocity).</source>
        <translation>轮式里程计：运动先验（否则采用匀速模型）。</translation>
    </message>
    <message>
        <source>Piecewise ground filter</source>
        <translation>分段地面滤波</translation>
    </message>
    <message>
        <source>Stalk segmentation</source>
        <translation>茎秆分割</translation>
    </message>
    <message>
        <source>Stalk odometry</source>
        <translation>茎秆里程计</translation>
    </message>
    <message>
        <source>Stalk-line mapping</source>
        <translation>茎秆直线建图</translation>
    </message>
    <message>
        <source>Plant map</source>
        <translation>植株地图</translation>
    </message>
    <message>
        <source>Ground filter</source>
        <translation>地面滤波</translation>
    </message>
    <message>
        <source>'piecewise' (the paper) or one plane over the ROI by Table 3's baselines: plain RANSAC, IQR gate + RANSAC, IQR gate + least squares.</source>
        <translation>'piecewise'（论文方法），或按表 3 的基线方法在 ROI 上拟合单一平面：纯 RANSAC、IQR 门限 + RANSAC、IQR 门限 + 最小二乘。</translation>
    </message>
    <message>
        <source>ROI ahead</source>
        <translation>前方 ROI</translation>
    </message>
    <message>
        <source>Far end of the pass-through ROI ahead of the LiDAR (paper: 10).</source>
        <translation>LiDAR 前方直通 ROI 的远端距离（论文：10）。</translation>
    </message>
    <message>
        <source>ROI half width</source>
        <translation>ROI 半宽</translation>
    </message>
    <message>
        <source>Half width of the ROI across (paper: 5).</source>
        <translation>ROI 横向半宽（论文：5）。</translation>
    </message>
    <message>
        <source>LiDAR above the ground under the robot, h of formulas 1-2 (paper: 1.2).</source>
        <translation>LiDAR 距机器人下方地面的高度，即公式 1-2 中的 h（论文：1.2）。</translation>
    </message>
    <message>
        <source>Mount pitch alpha_L, down &lt; 0 (paper: 0 to -15; agrisim's default -10).</source>
        <translation>安装俯仰角 alpha_L，向下 &lt; 0（论文：0 至 -15；agrisim 默认 -10）。</translation>
    </message>
    <message>
        <source>Lowest beam</source>
        <translation>最低线束</translation>
    </message>
    <message>
        <source>Elevation alpha_b of the lowest ring (RS-LiDAR-32: -25).</source>
        <translation>最低线束的仰角 alpha_b（RS-LiDAR-32：-25）。</translation>
    </message>
    <message>
        <source>Vertical resolution</source>
        <translation>垂直分辨率</translation>
    </message>
    <message>
        <source>Delta alpha between rings (40 deg over 31 gaps for the 32 rings).</source>
        <translation>线束间的 Delta alpha（32 线共 31 个间隔，跨 40 deg）。</translation>
    </message>
    <message>
        <source>Rings per slice</source>
        <translation>每切片线束数</translation>
    </message>
    <message>
        <source>eta of formula 2; not in the paper. 3 gives 7-8 slices within 10 m at 1.2 m and -10 deg, each with &gt;1000 ground points: fewer rings let a slice under dense maize hold too few ground points for a plane.</source>
        <translation>公式 2 中的 eta；论文中未给出。在 1.2 m、-10 deg 时，3 可在 10 m 内得到 7-8 个切片，每个含 &gt;1000 个地面点：线束更少时，密集玉米下的切片所含地面点不足以拟合平面。</translation>
    </message>
    <message>
        <source>IQR coefficient</source>
        <translation>IQR 系数</translation>
    </message>
    <message>
        <source>Gate [Q1 - k IQR, Q3 + k IQR] of z per slice (paper: 0.5).</source>
        <translation>每个切片 z 值的门限 [Q1 - k IQR, Q3 + k IQR]（论文：0.5）。</translation>
    </message>
    <message>
        <source>Plane RANSAC threshold</source>
        <translation>平面 RANSAC 阈值</translation>
    </message>
    <message>
        <source>Inlier distance of the plane RANSAC; not in the paper: 2 sigma of the LiDAR's 2 cm range noise.</source>
        <translation>平面 RANSAC 的内点距离；论文中未给出：取 LiDAR 2 cm 测距噪声的 2 sigma。</translation>
    </message>
    <message>
        <source>Plane RANSAC iterations</source>
        <translation>平面 RANSAC 迭代次数</translation>
    </message>
    <message>
        <source>Samples per plane; not in the paper: 60 find a plane holding &gt;= 40 % of the gated points with probability &gt; 0.98.</source>
        <translation>每个平面的采样次数；论文中未给出：60 次能以 &gt; 0.98 的概率找到包含 &gt;= 40 % 门限内点的平面。</translation>
    </message>
    <message>
        <source>Validation angle</source>
        <translation>验证角度</translation>
    </message>
    <message>
        <source>Largest normal change between neighbouring slices (paper: 15).</source>
        <translation>相邻切片间法向量的最大变化（论文：15）。</translation>
    </message>
    <message>
        <source>Validation offset</source>
        <translation>验证偏移</translation>
    </message>
    <message>
        <source>Largest height step between neighbouring slices where they meet (paper: 0.05).</source>
        <translation>相邻切片交界处的最大高度差（论文：0.05）。</translation>
    </message>
    <message>
        <source>Ground distance</source>
        <translation>地面距离</translation>
    </message>
    <message>
        <source>Points lower than this over their slice plane are ground; not in the paper: 2.5 sigma of the range noise, so few ground points stay while a stalk loses 5 cm.</source>
        <translation>高出所在切片平面不足此值的点视为地面；论文中未给出：取测距噪声的 2.5 sigma，使残留的地面点很少，而茎秆仅损失 5 cm。</translation>
    </message>
    <message>
        <source>Seed slice height</source>
        <translation>种子切片高度</translation>
    </message>
    <message>
        <source>Centre of the seed slice above the local ground (paper: 0.27).</source>
        <translation>种子切片中心距局部地面的高度（论文：0.27）。</translation>
    </message>
    <message>
        <source>Seed slice thickness</source>
        <translation>种子切片厚度</translation>
    </message>
    <message>
        <source>Thickness of the seed slice (paper: 0.05). 0.15 here: the paper's RS-LiDAR-32 packs its rings near the horizon, agrisim's spreads 32 rings evenly 1.29 deg apart, so 5 cm holds 0-1 ring of a stalk 3 m away (7 cm between rings) and no cluster.</source>
        <translation>种子切片的厚度（论文：0.05）。此处取 0.15：论文中的 RS-LiDAR-32 线束集中在水平方向附近，而 agrisim 的 32 条线束以 1.29 deg 均匀分布，因此 5 cm 内对 3 m 外的茎秆只含 0-1 条线束（线束间距 7 cm），无法形成聚类。</translation>
    </message>
    <message>
        <source>DBSCAN eps</source>
        <translation>DBSCAN eps</translation>
    </message>
    <message>
        <source>DBSCAN neighbourhood radius R_eps (paper: 0.1).</source>
        <translation>DBSCAN 邻域半径 R_eps（论文：0.1）。</translation>
    </message>
    <message>
        <source>DBSCAN MinPts</source>
        <translation>DBSCAN MinPts</translation>
    </message>
    <message>
        <source>DBSCAN core-point count R_MinPts, the point itself included (paper: 5). 3 here: a 2 cm stalk 3 m away returns 2-3 points per ring at 0.2 deg azimuth steps.</source>
        <translation>DBSCAN 核心点计数 R_MinPts，含该点自身（论文：5）。此处取 3：3 m 外直径 2 cm 的茎秆在 0.2 deg 方位角步长下每条线束仅返回 2-3 个点。</translation>
    </message>
    <message>
        <source>Seed width limit</source>
        <translation>种子宽度上限</translation>
    </message>
    <message>
        <source>A seed cluster wider than this is leaves or several plants; not in the paper: twice a stalk's diameter plus the 2 cm noise on both sides.</source>
        <translation>宽于此值的种子聚类为叶片或多株植物；论文中未给出：取茎秆直径的两倍加两侧各 2 cm 噪声。</translation>
    </message>
    <message>
        <source>Planting-line check</source>
        <translation>种植线检查</translation>
    </message>
    <message>
        <source>Keep only seed clusters near planting lines at the row spacing (paper).</source>
        <translation>仅保留位于按行距排列的种植线附近的种子聚类（论文）。</translation>
    </message>
    <message>
        <source>Distance between planting lines, known from sowing (agrisim: 0.6).</source>
        <translation>种植线之间的距离，由播种已知（agrisim：0.6）。</translation>
    </message>
    <message>
        <source>Row tolerance</source>
        <translation>行容差</translation>
    </message>
    <message>
        <source>Largest distance of a stalk from its planting line; not in the paper: four times agrisim's 3 cm plant jitter.</source>
        <translation>茎秆距其种植线的最大距离；论文中未给出：取 agrisim 3 cm 植株抖动的四倍。</translation>
    </message>
    <message>
        <source>Region growing</source>
        <translation>区域生长</translation>
    </message>
    <message>
        <source>The paper's box method (fast) or Jin et al.'s median direction (more accurate).</source>
        <translation>论文的盒子法（快速）或 Jin et al. 的中值方向法（更精确）。</translation>
    </message>
    <message>
        <source>Growing box size</source>
        <translation>生长盒尺寸</translation>
    </message>
    <message>
        <source>Footprint of the box method's slice (paper: 0.10 x 0.10).</source>
        <translation>盒子法切片的底面尺寸（论文：0.10 x 0.10）。</translation>
    </message>
    <message>
        <source>Growing box height</source>
        <translation>生长盒高度</translation>
    </message>
    <message>
        <source>Thickness of the box method's slice (paper: 0.05).</source>
        <translation>盒子法切片的厚度（论文：0.05）。</translation>
    </message>
    <message>
        <source>Growth radius</source>
        <translation>生长半径</translation>
    </message>
    <message>
        <source>R_d of the median-direction method (paper: 0.05).</source>
        <translation>中值方向法的 R_d（论文：0.05）。</translation>
    </message>
    <message>
        <source>Growth height limit</source>
        <translation>生长高度上限</translation>
    </message>
    <message>
        <source>Growing upwards stops this high over the ground; not in the paper: above 1 m leaves of 60-95 day maize hide the stalk.</source>
        <translation>向上生长到距地面此高度时停止；论文中未给出：1 m 以上，生长 60-95 天的玉米叶片会遮挡茎秆。</translation>
    </message>
    <message>
        <source>Growth gap</source>
        <translation>生长间隙</translation>
    </message>
    <message>
        <source>Empty growing steps crossed before growing stops; not in the paper, whose 5 cm steps assume rings closer than 5 cm: agrisim's are 7 cm apart at 3 m.</source>
        <translation>生长停止前可跨越的空生长步数；论文中未给出，其 5 cm 步长假设线束间距小于 5 cm，而 agrisim 的线束在 3 m 处相距 7 cm。</translation>
    </message>
    <message>
        <source>Stalk points</source>
        <translation>茎秆点数</translation>
    </message>
    <message>
        <source>Fewest line inliers of a stalk; not in the paper: two rings of two returns each plus the seeds.</source>
        <translation>一根茎秆所需的最少直线内点数；论文中未给出：两条线束各两个回波，再加种子点。</translation>
    </message>
    <message>
        <source>Line RANSAC threshold</source>
        <translation>直线 RANSAC 阈值</translation>
    </message>
    <message>
        <source>Inlier distance of the stalk line; not in the paper: stalk radius (~1 cm) plus the 2 cm range noise, so leaf points 5 cm out are outliers.</source>
        <translation>茎秆直线的内点距离；论文中未给出：茎秆半径（~1 cm）加 2 cm 测距噪声，使 5 cm 外的叶片点成为离群点。</translation>
    </message>
    <message>
        <source>Vertical stalk lines</source>
        <translation>垂直茎秆直线</translation>
    </message>
    <message>
        <source>The RANSAC line selects the stalk's points; the landmark is then the vertical line through their mean. Not in the paper: from 2-3 rings 7 cm apart with 2 cm noise the fitted direction is off by up to 15 deg, and a tilted reference line drags the pose's pitch and roll; maize stalks stand within a few degrees of vertical.</source>
        <translation>RANSAC 直线用于选出茎秆的点；路标则取经过这些点均值的垂直线。论文中未给出：由相距 7 cm、噪声 2 cm 的 2-3 条线束拟合的方向最多可偏差 15 deg，倾斜的参考直线会牵动位姿的俯仰角和横滚角；而玉米茎秆与垂直方向的偏差仅在几度以内。</translation>
    </message>
    <message>
        <source>Stalk tilt limit</source>
        <translation>茎秆倾斜上限</translation>
    </message>
    <message>
        <source>Lines farther than this from vertical are no stalk (a leaf blade); not in the paper.</source>
        <translation>偏离垂直方向超过此值的直线不视为茎秆（而是叶片）；论文中未给出。</translation>
    </message>
    <message>
        <source>Association gate</source>
        <translation>关联门限</translation>
    </message>
    <message>
        <source>A stalk point votes for the nearest line within this distance; not in the paper: less than half the 0.25 m plant spacing, so a neighbour is never nearer.</source>
        <translation>茎秆点在此距离内为最近的直线投票；论文中未给出：小于 0.25 m 株距的一半，从而相邻植株永远不会更近。</translation>
    </message>
    <message>
        <source>Vote share</source>
        <translation>投票比例</translation>
    </message>
    <message>
        <source>Share of a stalk's points that must vote for one line to associate them.</source>
        <translation>将茎秆与某直线关联所需的、为该直线投票的茎秆点比例。</translation>
    </message>
    <message>
        <source>Huber loss scale of the residuals; not in the paper: past 5 cm a point is a leaf or a wrong match more often than noise.</source>
        <translation>残差的 Huber 损失尺度；论文中未给出：超过 5 cm 时，一个点更可能是叶片或错误匹配而非噪声。</translation>
    </message>
    <message>
        <source>LM iterations</source>
        <translation>LM 迭代次数</translation>
    </message>
    <message>
        <source>Levenberg-Marquardt iterations per registration.</source>
        <translation>每次配准的 Levenberg-Marquardt 迭代次数。</translation>
    </message>
    <message>
        <source>Ground weight</source>
        <translation>地面权重</translation>
    </message>
    <message>
        <source>Weight of the ground point-to-plane term; not in the paper, which leaves z, roll and pitch to vertical stalk lines that cannot fix them.</source>
        <translation>地面点到平面项的权重；论文中未给出，论文将 z、横滚角和俯仰角交给无法约束它们的垂直茎秆直线。</translation>
    </message>
    <message>
        <source>Tilt prior weight</source>
        <translation>倾角先验权重</translation>
    </message>
    <message>
        <source>Weight of the roll and pitch change from the motion prior; not in the paper. Between tall rows the ground is seen only along the lane, which leaves the roll to the stalks; at 60 days it drifted 40 deg in 6 s without this. 50: 1 deg costs about as much as 10 stalk points 3 cm off their lines.</source>
        <translation>相对运动先验的横滚角和俯仰角变化的权重；论文中未给出。在高大的作物行之间，只能沿行间通道看到地面，横滚角只能由茎秆约束；在 60 天时，若无此项，6 s 内漂移达 40 deg。50：1 deg 的代价约等于 10 个偏离其直线 3 cm 的茎秆点。</translation>
    </message>
    <message>
        <source>Matched stalks</source>
        <translation>匹配茎秆数</translation>
    </message>
    <message>
        <source>Fewer associated stalks (headland turns) keep the motion prior: two lines fix x, y and yaw, a third guards against one wrong match.</source>
        <translation>关联茎秆少于此值时（地头转弯）沿用运动先验：两条直线确定 x、y 和偏航角，第三条用于防范一次错误匹配。</translation>
    </message>
    <message>
        <source>Correction limit</source>
        <translation>校正上限</translation>
    </message>
    <message>
        <source>A registration moving the pose farther than this from the prior is refused: the robot moves 5 cm per sweep at 0.5 m/s and 10 Hz.</source>
        <translation>若配准使位姿偏离先验超过此值则拒绝：机器人在 0.5 m/s、10 Hz 下每帧移动 5 cm。</translation>
    </message>
    <message>
        <source>Odometry window</source>
        <translation>里程计窗口</translation>
    </message>
    <message>
        <source>Sweeps a stalk stays matchable for odometry after it was last segmented; not in the paper (previous sweep only): with 1.29 deg rings a stalk is segmented in about one sweep of four, 5 sweeps are 25 cm of travel.</source>
        <translation>茎秆最后一次被分割后仍可供里程计匹配的帧数；论文中未给出（仅上一帧）：线束间隔 1.29 deg 时，约每四帧才分割出一次茎秆，5 帧对应 25 cm 行程。</translation>
    </message>
    <message>
        <source>Sweeps between registrations against the stalk-line map (paper: 4).</source>
        <translation>两次对照茎秆直线地图配准之间的帧数（论文：4）。</translation>
    </message>
    <message>
        <source>Map radius</source>
        <translation>地图半径</translation>
    </message>
    <message>
        <source>Map stalks nearer than this to the LiDAR are matched; a little beyond the ROI.</source>
        <translation>距 LiDAR 小于此值的地图茎秆参与匹配；略大于 ROI。</translation>
    </message>
    <message>
        <source>Map voxel</source>
        <translation>地图体素</translation>
    </message>
    <message>
        <source>Voxel size of the map cloud.</source>
        <translation>地图点云的体素尺寸。</translation>
    </message>
    <message>
        <source>Stalk grid resolution</source>
        <translation>茎秆栅格分辨率</translation>
    </message>
    <message>
        <source>Cell size of the stalk occupancy grid.</source>
        <translation>茎秆占据栅格的栅格尺寸。</translation>
    </message>
    <message>
        <source>Stalk confirmations</source>
        <translation>茎秆确认次数</translation>
    </message>
    <message>
        <source>Map registrations a stalk needs to be exported (a candidate seen once is not).</source>
        <translation>茎秆被导出所需的地图配准次数（仅见过一次的候选不导出）。</translation>
    </message>
    <message>
        <source>Phase-correlation SLAM</source>
        <translation>相位相关 SLAM</translation>
    </message>
    <message>
        <source>Odometry-free 2D laser SLAM for orchard and vineyard rows by FFT phase correlation of rasterised scans.</source>
        <translation>基于栅格化扫描的 FFT 相位相关、面向果园和葡萄园作物行的无里程计 2D 激光 SLAM。</translation>
    </message>
    <message>
        <source>Lepej &amp; Rakun's orchard and vineyard SLAM: consecutive laser scans rasterised and registered by FFT phase correlation, no odometry.</source>
        <translation>Lepej &amp; Rakun 的果园与葡萄园 SLAM：将连续激光扫描栅格化，并用 FFT 相位相关进行配准，无里程计。</translation>
    </message>
    <message>
        <source>Range filter</source>
        <translation>距离滤波</translation>
    </message>
    <message>
        <source>Neighbour-row filter</source>
        <translation>邻行滤波</translation>
    </message>
    <message>
        <source>Scan images</source>
        <translation>扫描图像</translation>
    </message>
    <message>
        <source>Phase correlation</source>
        <translation>相位相关</translation>
    </message>
    <message>
        <source>Pose integration</source>
        <translation>位姿积分</translation>
    </message>
    <message>
        <source>Closer readings are dropped (SICK TiM310: 0.05).</source>
        <translation>更近的读数将被丢弃（SICK TiM310：0.05）。</translation>
    </message>
    <message>
        <source>Farther readings are dropped; the rotation image spans 0 to this range (TiM310: 4).</source>
        <translation>更远的读数将被丢弃；旋转图像覆盖 0 到此距离（TiM310：4）。</translation>
    </message>
    <message>
        <source>Readings within half of this either side of straight ahead are kept (paper: 180).</source>
        <translation>保留正前方两侧各此值一半范围内的读数（论文：180）。</translation>
    </message>
    <message>
        <source>Per side, drop the readings far from the median lateral distance (Sec. 3.2).</source>
        <translation>每一侧丢弃远离横向距离中值的读数（第 3.2 节）。</translation>
    </message>
    <message>
        <source>Row filter share</source>
        <translation>行滤波比例</translation>
    </message>
    <message>
        <source>Share of each side's readings kept around the median (1st to 5th sextile: 0.667).</source>
        <translation>每侧围绕中值保留的读数比例（第 1 至第 5 六分位：0.667）。</translation>
    </message>
    <message>
        <source>Translation image size</source>
        <translation>平移图像尺寸</translation>
    </message>
    <message>
        <source>Side of the square Cartesian image (paper: 1024).</source>
        <translation>正方形笛卡尔图像的边长（论文：1024）。</translation>
    </message>
    <message>
        <source>Cell size</source>
        <translation>栅格尺寸</translation>
    </message>
    <message>
        <source>Translation image resolution; 0.01 m keeps a 4 m scan inside 1024 px less the crop.</source>
        <translation>平移图像的分辨率；0.01 m 可使 4 m 的扫描落在 1024 px 减去裁剪边框的范围内。</translation>
    </message>
    <message>
        <source>Rotation image size</source>
        <translation>旋转图像尺寸</translation>
    </message>
    <message>
        <source>Side of the angle x range image; its rows span 270 deg (paper: 270).</source>
        <translation>角度 x 距离图像的边长；其行覆盖 270 deg（论文：270）。</translation>
    </message>
    <message>
        <source>Rotation from</source>
        <translation>旋转来源</translation>
    </message>
    <message>
        <source>'angle_range': one correlation of the angle x range images (the paper); 'sides': their left and right halves each, averaged, so that a forward step (which turns the two sides' readings in opposite directions) is not taken for a rotation.</source>
        <translation>'angle_range'：对角度 x 距离图像做一次相关（论文方法）；'sides'：对其左右两半分别相关后取平均，以免将前进一步（会使两侧读数反向转动）误判为旋转。</translation>
    </message>
    <message>
        <source>Dilation</source>
        <translation>膨胀</translation>
    </message>
    <message>
        <source>Radius of the square dilation of both images, so near readings overlap (0 = none).</source>
        <translation>对两幅图像进行方形膨胀的半径，使相近读数重叠（0 = 不膨胀）。</translation>
    </message>
    <message>
        <source>Hanning window</source>
        <translation>Hanning 窗</translation>
    </message>
    <message>
        <source>Weight the images by a Hanning window before the FFT.</source>
        <translation>在 FFT 之前用 Hanning 窗对图像加权。</translation>
    </message>
    <message>
        <source>Template crop</source>
        <translation>模板裁剪</translation>
    </message>
    <message>
        <source>Border of the current translation image zeroed before correlating (paper: 100).</source>
        <translation>相关之前将当前平移图像置零的边框宽度（论文：100）。</translation>
    </message>
    <message>
        <source>Minimum response</source>
        <translation>最小响应</translation>
    </message>
    <message>
        <source>A correlation peak below this is reported and the previous motion used instead.</source>
        <translation>相关峰低于此值时会给出报告，并改用上一次的运动。</translation>
    </message>
    <message>
        <source>Derotate before translating</source>
        <translation>平移前先消除旋转</translation>
    </message>
    <message>
        <source>Rotate the current scan by the found rotation before its translation image is made.</source>
        <translation>在生成平移图像之前，先将当前扫描按求得的旋转量旋转。</translation>
    </message>
    <message>
        <source>1 = the paper: rotation, then translation. Each further pass re-measures the rotation on the current scan moved back by the translation found (a sideways move also turns the angle x range image), then the translation again.</source>
        <translation>1 = 论文方法：先旋转，后平移。此后每多一遍，都会在按已求平移量移回的当前扫描上重新测量旋转（横向移动也会使角度 x 距离图像转动），然后再次求平移。</translation>
    </message>
    <message>
        <source>Maximum shift</source>
        <translation>最大平移</translation>
    </message>
    <message>
        <source>The peak is searched within this of the previous frame's pose; below half the plant spacing a row moved by one plant cannot be mistaken for no motion.</source>
        <translation>在距上一帧位姿此范围内搜索峰值；小于株距一半时，移动了一株的作物行不会被误判为静止。</translation>
    </message>
    <message>
        <source>Maximum rotation</source>
        <translation>最大旋转</translation>
    </message>
    <message>
        <source>The rotation peak is searched within this of the predicted rotation.</source>
        <translation>在预测旋转量附近此范围内搜索旋转峰值。</translation>
    </message>
    <message>
        <source>Keyframe distance</source>
        <translation>关键帧距离</translation>
    </message>
    <message>
        <source>Register against the last keyframe until this far from it; 0 = every previous scan.</source>
        <translation>持续对照上一关键帧配准，直到与其相距此距离；0 = 每次对照上一帧扫描。</translation>
    </message>
    <message>
        <source>Keyframe angle</source>
        <translation>关键帧角度</translation>
    </message>
    <message>
        <source>... or until this much rotation from it.</source>
        <translation>... 或直到相对其旋转此角度。</translation>
    </message>
    <message>
        <source>Integration</source>
        <translation>积分方式</translation>
    </message>
    <message>
        <source>'paper' sums the shifts as measured (Eqs. 10-12); 'world_frame' rotates each by the heading first.</source>
        <translation>'paper' 按测量值直接累加位移（式 10-12）；'world_frame' 先将每个位移按航向角旋转。</translation>
    </message>
    <message>
        <source>Cell size of the occupancy grid.</source>
        <translation>占据栅格的栅格尺寸。</translation>
    </message>
    <message>
        <source>Occupancy a hit gives an unknown cell.</source>
        <translation>一次命中赋予未知栅格的占据概率。</translation>
    </message>
    <message>
        <source>Occupancy a miss gives an unknown cell.</source>
        <translation>一次未命中赋予未知栅格的占据概率。</translation>
    </message>
    <message>
        <source>Lepej &amp; Rakun 2016 as published: 1024 px translation images at 0.01 m (the paper's 0.07 m cannot hold a 4 m scan) with a 100 px crop, every scan registered against the previous one, the translation image not derotated, the shifts summed unrotated (Eqs. 10-12). Use it to reproduce Table 1; the defaults (derotated, world-frame integration) are ours.</source>
        <translation>按已发表的 Lepej &amp; Rakun 2016：0.01 m 分辨率的 1024 px 平移图像（论文的 0.07 m 无法容纳 4 m 扫描），裁剪 100 px，每帧扫描对照上一帧配准，平移图像不消除旋转，位移不经旋转直接累加（式 10-12）。用于复现表 1；默认值（消除旋转、世界坐标系积分）为我们的设置。</translation>
    </message>
    <message>
        <source>UAV lane mapping</source>
        <translation>无人机行间通道建图</translation>
    </message>
    <message>
        <source>CSF ground filter, grid and structure maps, Voronoi lane graph and Dijkstra lanes from a UAV cloud of an orchard.</source>
        <translation>基于果园无人机点云的 CSF 地面滤波、栅格地图与结构地图、Voronoi 通道图及 Dijkstra 行间通道。</translation>
    </message>
    <message>
        <source>Lanes for a ground robot from a UAV photogrammetry cloud of an orchard: CSF ground, grid map, structure map, Voronoi lane graph, Dijkstra lanes (uav-orchard-lane-mapping).</source>
        <translation>由果园无人机摄影测量点云为地面机器人生成行间通道：CSF 地面、栅格地图、结构地图、Voronoi 通道图、Dijkstra 行间通道（uav-orchard-lane-mapping）。</translation>
    </message>
    <message>
        <source>The orchard's cloud.</source>
        <translation>果园点云。</translation>
    </message>
    <message>
        <source>Ground (CSF)</source>
        <translation>地面（CSF）</translation>
    </message>
    <message>
        <source>Grid map</source>
        <translation>栅格地图</translation>
    </message>
    <message>
        <source>Structure map</source>
        <translation>结构地图</translation>
    </message>
    <message>
        <source>Lane graph</source>
        <translation>通道图</translation>
    </message>
    <message>
        <source>Lanes</source>
        <translation>行间通道</translation>
    </message>
    <message>
        <source>Cloth resolution</source>
        <translation>布料分辨率</translation>
    </message>
    <message>
        <source>Spacing of CSF's cloth particles; coarser bridges larger objects.</source>
        <translation>CSF 布料粒子的间距；越粗可跨越越大的物体。</translation>
    </message>
    <message>
        <source>Rigidness</source>
        <translation>刚度</translation>
    </message>
    <message>
        <source>CSF's constraint passes: 1 steep slopes, 2 relief, 3 flat terrain.</source>
        <translation>CSF 的约束迭代次数：1 陡坡，2 起伏地形，3 平坦地形。</translation>
    </message>
    <message>
        <source>Time step</source>
        <translation>时间步长</translation>
    </message>
    <message>
        <source>CSF's simulation time step (0.65 in the CSF paper).</source>
        <translation>CSF 的模拟时间步长（CSF 论文中为 0.65）。</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>迭代次数</translation>
    </message>
    <message>
        <source>At most this many cloth simulation steps (it stops earlier once settled).</source>
        <translation>布料模拟的最大步数（稳定后会提前停止）。</translation>
    </message>
    <message>
        <source>Classification threshold</source>
        <translation>分类阈值</translation>
    </message>
    <message>
        <source>Points within this distance of the cloth are ground (LAS class 2).</source>
        <translation>距布料此距离以内的点为地面（LAS 类别 2）。</translation>
    </message>
    <message>
        <source>Slope smoothing</source>
        <translation>坡度平滑</translation>
    </message>
    <message>
        <source>CSF's post-processing: put hanging particles beside settled ones onto steep terrain.</source>
        <translation>CSF 后处理：将与已稳定粒子相邻的悬空粒子贴合到陡峭地形上。</translation>
    </message>
    <message>
        <source>Points higher than this above the cloth are dropped (paper: 2.0 m, the tallest platform).</source>
        <translation>高出布料超过此值的点将被丢弃（论文：2.0 m，即最高平台）。</translation>
    </message>
    <message>
        <source>Grid cell size</source>
        <translation>栅格尺寸</translation>
    </message>
    <message>
        <source>Cell edge of the grid map (0.1 m: the label rasters' cell, ~7 points per cell at 700 points/m2).</source>
        <translation>栅格地图的单元边长（0.1 m：与标签栅格单元相同，700 点/m2 时每单元约 7 个点）。</translation>
    </message>
    <message>
        <source>Height threshold</source>
        <translation>高度阈值</translation>
    </message>
    <message>
        <source>A point higher than this above the cloth counts as non-ground in the grid map.</source>
        <translation>高出布料超过此值的点在栅格地图中计为非地面。</translation>
    </message>
    <message>
        <source>Crop width min</source>
        <translation>作物行宽下限</translation>
    </message>
    <message>
        <source>Narrowest crop row of the correlation kernels.</source>
        <translation>相关核中最窄的作物行。</translation>
    </message>
    <message>
        <source>Crop width max</source>
        <translation>作物行宽上限</translation>
    </message>
    <message>
        <source>Widest crop row of the correlation kernels.</source>
        <translation>相关核中最宽的作物行。</translation>
    </message>
    <message>
        <source>Lane width min</source>
        <translation>通道宽度下限</translation>
    </message>
    <message>
        <source>Narrowest lane of the kernels (berry 1.0 m, apple 4.0 m).</source>
        <translation>核中最窄的行间通道（浆果 1.0 m，苹果 4.0 m）。</translation>
    </message>
    <message>
        <source>Lane width max</source>
        <translation>通道宽度上限</translation>
    </message>
    <message>
        <source>Widest lane of the kernels (berry 1.5 m, apple 4.5 m).</source>
        <translation>核中最宽的行间通道（浆果 1.5 m，苹果 4.5 m）。</translation>
    </message>
    <message>
        <source>Kernel step</source>
        <translation>核步长</translation>
    </message>
    <message>
        <source>One kernel per this much of the width ranges (paper: 10 cm).</source>
        <translation>在宽度范围内每隔此值生成一个核（论文：10 cm）。</translation>
    </message>
    <message>
        <source>Kernel combination</source>
        <translation>核组合方式</translation>
    </message>
    <message>
        <source>Every crop width with every lane width (crossed) or the i-th with the i-th (paired).</source>
        <translation>每个作物行宽与每个通道宽度组合（交叉），或第 i 个与第 i 个组合（配对）。</translation>
    </message>
    <message>
        <source>Kernel length</source>
        <translation>核长度</translation>
    </message>
    <message>
        <source>Breadth of the kernels along the rows.</source>
        <translation>核沿行方向的长度。</translation>
    </message>
    <message>
        <source>Moving average</source>
        <translation>滑动平均</translation>
    </message>
    <message>
        <source>Moving average along the rows after the correlation.</source>
        <translation>相关之后沿行方向进行滑动平均。</translation>
    </message>
    <message>
        <source>Closing size</source>
        <translation>闭运算尺寸</translation>
    </message>
    <message>
        <source>Square element of the closing after Otsu's threshold.</source>
        <translation>Otsu 阈值分割后闭运算所用的方形结构元素。</translation>
    </message>
    <message>
        <source>Minimum end segment</source>
        <translation>最小末端段</translation>
    </message>
    <message>
        <source>Dead-end edges of the lane graph shorter than this are pruned (paper: 2.0 m).</source>
        <translation>通道图中短于此值的尽头边将被剪除（论文：2.0 m）。</translation>
    </message>
    <message>
        <source>Minimum width</source>
        <translation>最小宽度</translation>
    </message>
    <message>
        <source>Edges narrower than this in the structure map are pruned (paper: 0.5 m).</source>
        <translation>结构地图中窄于此值的边将被剪除（论文：0.5 m）。</translation>
    </message>
    <message>
        <source>Start / goal points</source>
        <translation>起点 / 终点</translation>
    </message>
    <message>
        <source>Point features in the CRS taken in pairs (start, goal); empty: the lanes between detected rows.</source>
        <translation>CRS 中的点要素，按对取用（起点，终点）；为空时：取检测到的作物行之间的行间通道。</translation>
    </message>
    <message>
        <source>Unit of a cloud without CRS</source>
        <translation>无坐标系点云的单位</translation>
    </message>
    <message>
        <source>Metres per coordinate unit of a cloud whose unit is unknown (no CRS; 0.3048 for feet), so that metre parameters mean metres; 1 for metres or a cloud whose CRS names its unit.</source>
        <translation>单位未知（无坐标系）的点云每个坐标单位对应的米数（英尺为 0.3048），使以米为单位的参数确实表示米；米或坐标系已给出单位的点云为 1。</translation>
    </message>
    <message>
        <source>Points per tile</source>
        <translation>每块点数</translation>
    </message>
    <message>
        <source>A cloud of more points is ground-filtered in overlapping tiles of about this many points (CSF's memory is one tile's); 0: never tiled.</source>
        <translation>点数更多的点云按每块约此点数的重叠分块进行地面滤波（CSF 只需一块的内存）；0：从不分块。</translation>
    </message>
    <message>
        <source>Tile overlap</source>
        <translation>分块重叠</translation>
    </message>
    <message>
        <source>Each tile is grown by this on every side: wider than what the cloth must bridge.</source>
        <translation>每块在各边扩展此距离：应宽于布料需要跨越的物体。</translation>
    </message>
    <message>
        <source>Full ratio</source>
        <translation>满占比</translation>
    </message>
    <message>
        <source>Share of a cell's points above the height threshold at which it is fully occupied (the ratios are normalised by it); 1: the plain ratio.</source>
        <translation>栅格中高于高度阈值的点所占比例达到此值时该栅格视为完全占据（比例按此归一化）；1：原始比例。</translation>
    </message>
    <message>
        <source>Apple orchard on trunks (spindle trees up to ~3.5 m, rows ~4.5 m apart): the height cut above the crowns (4 m), grass below 0.5 m is ground, a cell half covered by canopy points is occupied, canopies 0.8-1.5 m wide, free lanes 3.0-3.7 m.</source>
        <translation>有树干的苹果园（纺锤形树高至约 3.5 m，行距约 4.5 m）：高度截断在树冠之上（4 m），低于 0.5 m 的草视为地面，一半被树冠点覆盖的栅格视为占据，树冠宽 0.8-1.5 m，空闲行间 3.0-3.7 m。</translation>
    </message>
    <message>
        <source>Berry field: the paper's crop rows 0.2-0.7 m and lanes 1.0-1.5 m; lane grass below 0.35 m is ground, a cell half covered by canopy points is occupied.</source>
        <translation>浆果田：论文的作物行 0.2-0.7 m、行间 1.0-1.5 m；行间低于 0.35 m 的草视为地面，一半被植株点覆盖的栅格视为占据。</translation>
    </message>
    <message>
        <source>Drops points of chosen classes, crops a point cloud to a region of interest, downsamples it on a voxel grid and removes statistical outliers.</source>
        <translation>删除所选类别的点，将点云裁剪到感兴趣区域，在体素网格上降采样并去除统计离群点。</translation>
    </message>
    <message>
        <source>Class filter</source>
        <translation>类别过滤</translation>
    </message>
    <message>
        <source>Drop classes</source>
        <translation>删除类别</translation>
    </message>
    <message>
        <source>Classes whose points are removed, as comma-separated codes and ranges: 7,18 drops LAS noise, 3-5 the vegetation classes. The cloud's own classes (LAS classification, a recording's label field). Empty (the default) keeps every point.</source>
        <translation>要删除其点的类别，以逗号分隔的代码和范围表示：7,18 删除 LAS 噪声，3-5 删除植被类别。使用点云自身的类别（LAS 分类、记录的 label 字段）。为空（默认）时保留所有点。</translation>
    </message>
    <message>
        <source>Doubtful margin</source>
        <translation>可疑裕度</translation>
    </message>
    <message>
        <source>A node is doubtful when its match scores less than this above the best pose outside 0.3 m / 10 deg of it (branch-and-bound matches only).</source>
        <translation>若节点匹配得分比其 0.3 m / 10° 之外的最佳位姿高出不到此值，则该节点可疑（仅限分支定界匹配）。</translation>
    </message>
    <message>
        <source>Doubtful beam conflicts</source>
        <translation>可疑光束冲突</translation>
    </message>
    <message>
        <source>A node is doubtful when more than this share of its beams cross submap walls.</source>
        <translation>若节点穿过子图墙体的光束比例超过此值，则该节点可疑。</translation>
    </message>
    <message>
        <source>Hold after a doubtful match</source>
        <translation>可疑匹配后保持</translation>
    </message>
    <message>
        <source>Without odometry: after a doubtful match, predict the next scan at its pose instead of repeating its motion (constant velocity spins a wrong turn on).</source>
        <translation>无里程计时：可疑匹配之后，在其位姿处预测下一帧扫描，而不是重复其运动（匀速模型会延续错误的转向）。</translation>
    </message>
    <message>
        <source>Re-match doubtful nodes</source>
        <translation>重新匹配可疑节点</translation>
    </message>
    <message>
        <source>After the loop rounds, match each doubtful node again against its neighbours' scans at their optimised poses (without its own) and keep a confident result.</source>
        <translation>闭环轮次之后，将每个可疑节点在其邻居优化后的位姿处与邻居扫描（不含自身）重新匹配，并保留可信的结果。</translation>
    </message>
    <message>
        <source>Re-match neighbours</source>
        <translation>重新匹配的邻居数</translation>
    </message>
    <message>
        <source>Nodes before and after a doubtful node whose scans it is matched against.</source>
        <translation>可疑节点前后用于匹配其扫描的节点数。</translation>
    </message>
    <message>
        <source>Loop closure on the likelihood field</source>
        <translation>基于似然场的闭环</translation>
    </message>
    <message>
        <source>Score loop closures on each finished submap's likelihood field (likelihood_sigma) instead of its probabilities; loop_min_score is then a mean likelihood. For large halls seen by sparse beams, whose young submaps never reach a mean probability of 0.55.</source>
        <translation>在每个已完成子图的似然场（likelihood_sigma）上而非其概率上为闭环打分；此时 loop_min_score 为平均似然。适用于光束稀疏的大厅，其新子图的平均概率达不到 0.55。</translation>
    </message>
    <message>
        <source>Planted failure scan</source>
        <translation>植入故障的扫描</translation>
    </message>
    <message>
        <source>Test hook: the match of this frame is moved by plant_failure_distance forward and plant_failure_angle, and local SLAM goes on from there. -1: none.</source>
        <translation>测试钩子：此帧的匹配向前移动 plant_failure_distance 并旋转 plant_failure_angle，局部 SLAM 从此处继续。-1：无。</translation>
    </message>
    <message>
        <source>Planted failure distance</source>
        <translation>植入故障的距离</translation>
    </message>
    <message>
        <source>How far forward the planted failure moves its match.</source>
        <translation>植入故障将其匹配向前移动的距离。</translation>
    </message>
    <message>
        <source>Planted failure angle</source>
        <translation>植入故障的角度</translation>
    </message>
    <message>
        <source>How far the planted failure turns its match.</source>
        <translation>植入故障将其匹配旋转的角度。</translation>
    </message>
    <message>
        <source>Remove ground</source>
        <translation>去除地面</translation>
    </message>
    <message>
        <source>Drop points lower than ground_height above base_link before registration. The ground rings of a tilted LiDAR lie at the same place in every sweep and pull GICP towards zero motion (agrisim maize: 72 % of the true motion with them, 96 % without).</source>
        <translation>配准前删除低于 base_link 之上 ground_height 的点。倾斜激光雷达的地面环在每一帧中位于同一位置，会把 GICP 拉向零运动（agrisim 玉米场景：保留地面时为真实运动的 72%，去除后为 96%）。</translation>
    </message>
    <message>
        <source>Ground height</source>
        <translation>地面高度</translation>
    </message>
    <message>
        <source>With remove_ground: points below this height above base_link (flat ground) go.</source>
        <translation>启用 remove_ground 时：删除低于 base_link 之上此高度的点（平坦地面）。</translation>
    </message>
    <message>
        <source>Manual closure linear window</source>
        <translation>手动闭环线性窗口</translation>
    </message>
    <message>
        <source>Half size in x and y of the search around an operator's placement of a scan over a submap (a manual loop closure): how far off the placement may be.</source>
        <translation>操作员将扫描放在子图上（手动闭环）后，在 x 和 y 方向上搜索范围的一半：放置可以偏离多远。</translation>
    </message>
    <message>
        <source>Manual closure angular window</source>
        <translation>手动闭环角度窗口</translation>
    </message>
    <message>
        <source>Half size in yaw of the search around an operator's placement.</source>
        <translation>围绕操作员放置位置在偏航角上搜索范围的一半。</translation>
    </message>
    <message>
        <source>Motion of a rejected frame</source>
        <translation>被拒绝帧的运动</translation>
    </message>
    <message>
        <source>A frame below min_response repeats the previous motion ('repeat'), or its translation without its rotation ('straight': an empty scan past a row's end would otherwise keep turning by the last noisy rotation).</source>
        <translation>低于 min_response 的帧重复上一帧的运动（'repeat'），或只重复其平移而不重复旋转（'straight'：否则行末之后的空扫描会按最后一次带噪声的旋转继续转动）。</translation>
    </message>
    <message>
        <source>Refinement</source>
        <translation>细化</translation>
    </message>
    <message>
        <source>Not in the paper: each pose refined against a local map of the previous scans by afpcp's Ceres matcher ('ceres'), or its correlative search then Ceres ('correlative_ceres'); 'none' = the paper.</source>
        <translation>论文中没有：每个位姿用 afpcp 的 Ceres 匹配器（'ceres'），或先用其相关搜索再用 Ceres（'correlative_ceres'），对照之前扫描的局部地图进行细化；'none' = 论文方法。</translation>
    </message>
    <message>
        <source>Refinement window</source>
        <translation>细化窗口</translation>
    </message>
    <message>
        <source>Previous scans drawn into the local map.</source>
        <translation>绘入局部地图的之前扫描数。</translation>
    </message>
    <message>
        <source>Refinement scan spacing</source>
        <translation>细化扫描间距</translation>
    </message>
    <message>
        <source>Only scans at least this far apart are drawn into the local map (0 = every scan).</source>
        <translation>只有相距至少这么远的扫描才绘入局部地图（0 = 每个扫描）。</translation>
    </message>
    <message>
        <source>Refinement map resolution</source>
        <translation>细化地图分辨率</translation>
    </message>
    <message>
        <source>Cell size of the local map.</source>
        <translation>局部地图的栅格大小。</translation>
    </message>
    <message>
        <source>Refinement translation weight</source>
        <translation>细化平移权重</translation>
    </message>
    <message>
        <source>Ceres weight holding x, y at the phase-correlation pose.</source>
        <translation>将 x、y 保持在相位相关位姿处的 Ceres 权重。</translation>
    </message>
    <message>
        <source>Refinement rotation weight</source>
        <translation>细化旋转权重</translation>
    </message>
    <message>
        <source>Ceres weight holding the yaw at its start.</source>
        <translation>将偏航角保持在初始值的 Ceres 权重。</translation>
    </message>
    <message>
        <source>Refinement linear window</source>
        <translation>细化线性窗口</translation>
    </message>
    <message>
        <source>Correlative search +- in x and y ('correlative_ceres').</source>
        <translation>在 x 和 y 方向上的相关搜索 +-（'correlative_ceres'）。</translation>
    </message>
    <message>
        <source>Refinement angular window</source>
        <translation>细化角度窗口</translation>
    </message>
    <message>
        <source>Correlative search +- in yaw ('correlative_ceres').</source>
        <translation>在偏航角上的相关搜索 +-（'correlative_ceres'）。</translation>
    </message>
    <message>
        <source>Not the paper: each phase-correlation pose refined against a local map of the last 100 scans (afpcp's correlative search within 0.1 m / 15 deg, then Ceres with translation weight 1 and rotation weight 0.5), 512 px images at 0.02 m (crop 50), and a rejected frame (an empty scan past a row's end) repeating the translation without the rotation. Chosen on two rows (vineyard 16 m at 1.2 m, apple 16 m at 0.4 m); docs/benchmarks/phasecorr.md reports the other six and the 60 m row.</source>
        <translation>非论文方法：每个相位相关位姿都对照最近 100 次扫描的局部地图进行细化（afpcp 的相关搜索，范围 0.1 m / 15 度，然后 Ceres，平移权重 1，旋转权重 0.5），图像 512 px、0.02 m（裁剪 50），被拒绝的帧（行末之后的空扫描）只重复平移而不重复旋转。在两行上选定（葡萄园 16 m、1.2 m 高，苹果 16 m、0.4 m 高）；docs/benchmarks/phasecorr.md 报告其余六行和 60 m 行。</translation>
    </message>
    <message>
        <source>Follow the runner-up of a doubtful match</source>
        <translation>跟踪可疑匹配的次优位姿</translation>
    </message>
    <message>
        <source>After a doubtful match, also run local SLAM on from its runner-up pose (the best pose outside 0.3 m / 10 deg of it) for this many frames, and take the runner-up when its matches of those frames score higher on average by more than doubt_min_margin. 0: off.</source>
        <translation>可疑匹配之后，也从其次优位姿（距其 0.3 m / 10° 以外的最佳位姿）继续运行局部 SLAM 这么多帧；若这些帧的匹配平均得分比原匹配高出 doubt_min_margin 以上，则采用次优位姿。0：关闭。</translation>
    </message>
    <message>
        <source>ROI behind</source>
        <translation>后方 ROI</translation>
    </message>
    <message>
        <source>Near end of the ROI behind the LiDAR (paper: 0, the ROI starts at the LiDAR). 10 here, the whole ring: past the row end the paper's ROI holds no stalk, odometry kept the wheel prior through the turn and the heading error it took stayed (48 days, seed 2, with max_row_angle and max_turn: end-point error 5.82 -&gt; 1.62 % over 34 m, docs/benchmarks/maize.md). The RS-LiDAR-32 sees 360 deg; behind, the tilted beams meet the seed slice from 3.5 m on.</source>
        <translation>LiDAR 后方 ROI 的近端（论文：0，ROI 从 LiDAR 处开始）。此处为 10，即整圈：越过行尾后论文的 ROI 中没有茎秆，里程计在转弯中一直沿用轮式先验，所产生的航向误差保留了下来（48 天，种子 2，配合 max_row_angle 与 max_turn：34 m 上的终点误差 5.82 -&gt; 1.62 %，见 docs/benchmarks/maize.md）。RS-LiDAR-32 可视 360°；在后方，倾斜的光束从 3.5 m 起与种子切片相交。</translation>
    </message>
    <message>
        <source>Row direction search</source>
        <translation>行方向搜索</translation>
    </message>
    <message>
        <source>The planting-line check searches the rows' direction within this angle of the LiDAR's x axis (paper: 0, rows straight ahead). 90 here: in a headland turn the rows run at any angle through the LiDAR frame, and the check along x alone rejects most stalks in view (a field turned by 37 deg: under 60 of 100 kept).</source>
        <translation>种植线检查在与 LiDAR x 轴成此角度的范围内搜索行的方向（论文：0，行在正前方）。此处为 90：在地头转弯时，行以任意角度穿过 LiDAR 坐标系，仅沿 x 的检查会剔除视野中的大多数茎秆（田块旋转 37°：100 株中保留不到 60 株）。</translation>
    </message>
    <message>
        <source>Turn limit</source>
        <translation>转向上限</translation>
    </message>
    <message>
        <source>A sweep turning more than this (by the motion prior) keeps the prior in odometry and mapping; 0 never; not in the paper. 3 here: in agrisim's 0.3 m headland turn the robot turns 9.5 deg per 0.1 s sweep, which skews a stalk 5 m away by up to 0.8 m (no deskew); registering those sweeps left -5.7 deg of heading error after the turn (48 days, seed 1), the wheels' yaw over the 2 s of the turn -0.4 deg. Along a lane the robot turns &lt; 0.5 deg per sweep.</source>
        <translation>按运动先验转动超过此角度的扫描在里程计和建图中沿用先验；0 表示从不；论文中没有。此处为 3：在 agrisim 的 0.3 m 地头转弯中，机器人每个 0.1 s 扫描转动 9.5°，使 5 m 外的茎秆最多偏移 0.8 m（未去畸变）；配准这些扫描会在转弯后留下 -5.7° 的航向误差（48 天，种子 1），而车轮在转弯 2 s 内的偏航误差为 -0.4°。沿作业行行驶时机器人每个扫描转动不到 0.5°。</translation>
    </message>
    <message>
        <source>Deskew</source>
        <translation>去畸变</translation>
    </message>
    <message>
        <source>Move each point to where it would have been seen at the sweep's stamp, by its time field and the wheel odometry's last motion (constant velocity; off without odometry or time). A turning sweep (9.5 deg per 0.1 s in a headland turn) smears a stalk 5 m away by ~0.8 m otherwise. Off: on agrisim maize (seed 2) it made the end-point error worse at 48 and 95 days (1.62 -&gt; 2.14 %, 8.20 -&gt; 14.16 %) and did not let the turn's sweeps be registered (docs/benchmarks/maize.md).</source>
        <translation>按每个点的 time 字段和轮式里程计的最近一次运动（匀速假设；无里程计或无 time 时不起作用），把每个点移到它在该扫描时间戳时应被看到的位置。否则，转弯中的扫描（地头转弯时每 0.1 s 转 9.5°）会把 5 m 外的茎秆拖出约 0.8 m。默认关闭：在 agrisim 玉米场景（种子 2）上，它使 48 天和 95 天的终点误差变差（1.62 -&gt; 2.14 %，8.20 -&gt; 14.16 %），也没有使转弯中的扫描得以配准（docs/benchmarks/maize.md）。</translation>
    </message>
    <message>
        <source>Keep a misfit scan out of the submaps</source>
        <translation>不将失配扫描写入子图</translation>
    </message>
    <message>
        <source>A doubtful match scoring under this share of the median score of the last 20 nodes keeps its scan out of the submaps (its node and pose stay; never two in a row): a scan that fits nowhere would put what it sees into the submap at a wrong angle for the next scans to inherit. 0: off. The CARMEN presets use 0.6 (edmonton 1.67 -&gt; 0.42 m, no shared log worse; docs/benchmarks/afpcp.md).</source>
        <translation>得分低于最近 20 个节点得分中位数此比例的可疑匹配，其扫描不写入子图（节点和位姿保留；不会连续两次）：一个处处不匹配的扫描否则会以错误角度把所见写入子图，后续扫描会继承这一错误。0：关闭。CARMEN 预设使用 0.6（edmonton 1.67 -&gt; 0.42 m，没有共享日志变差；docs/benchmarks/afpcp.md）。</translation>
    </message>
    <message>
        <source>Scan-only 2D laser logs with 1 deg beams that keep a scan every 0.7-1 m and 20-90 deg (the CARMEN benchmark logs, e.g. Intel): no odometry, a 1.5 m / 45 deg real-time window searched by branch and bound on the likelihood field (sigma 0.15 m, about the gap between 1 deg beams 9 m away) with the beam-conflict check, 20 scans per submap, loop closure in five rounds (4 m / 30 deg, 15 m, Huber scale 3). Set range_max to the log's useful range (30 m for Intel) and csm_angular_window=90 where keyframes turn by more than 45 deg. Loop closures are scored on the submaps' likelihood fields (min score 0.7), after a doubtful match its runner-up pose is followed for 10 frames and taken when it matches them better, and a doubtful match scoring under 0.6 of the recent median keeps its scan out of the submaps; all chosen leave-one-out on six CARMEN logs (docs/benchmarks/afpcp.md, 2D robustness).</source>
        <translation>仅含扫描的 2D 激光日志，光束间隔 1 deg，每 0.7-1 m 及 20-90 deg 保留一帧扫描（CARMEN 基准日志，如 Intel）：无里程计，在似然场上用分支定界搜索 1.5 m / 45 deg 的实时窗口（sigma 0.15 m，约为 9 m 处 1 deg 光束的间距），启用光束冲突检查，每子图 20 帧扫描，回环检测分五轮（4 m / 30 deg，15 m，Huber 尺度 3）。将 range_max 设为日志的有效距离（Intel 为 30 m）；关键帧转角超过 45 deg 时设 csm_angular_window=90。闭环在子图的似然场上评分（最低分 0.7）；可疑匹配之后，其次优位姿会被同时跟踪 10 帧，若它对这些帧匹配得更好则采用它；得分低于近期中位数 0.6 倍的可疑匹配，其扫描不写入子图；以上均在六个 CARMEN 日志上以留一法选定（docs/benchmarks/afpcp.md，二维鲁棒性）。</translation>
    </message>
    <message>
        <source>Scan-only 2D laser logs with 0.5 deg beams that keep a scan every 0.7-1 m (CARMEN benchmark logs such as MIT CSAIL): the carmen-keyframes settings with the likelihood field's sigma halved to 0.075 m (the gap between 0.5 deg beams 9 m away) and a 90 deg real-time window for keyframes that turn by more than 45 deg. Set range_max to the log's useful range (30 m for CSAIL, 50 m for the Freiburg campus, with csm_angular_window=45 there). Loop closures are scored on the submaps' likelihood fields (min score 0.7), after a doubtful match its runner-up pose is followed for 10 frames and taken when it matches them better, and a doubtful match scoring under 0.6 of the recent median keeps its scan out of the submaps; all chosen leave-one-out on six CARMEN logs (docs/benchmarks/afpcp.md, 2D robustness).</source>
        <translation>仅含扫描的 2D 激光日志，光束间隔 0.5 deg，每 0.7-1 m 保留一帧扫描（CARMEN 基准日志，如 MIT CSAIL）：采用 carmen-keyframes 设置，但似然场的 sigma 减半为 0.075 m（9 m 处 0.5 deg 光束的间距），并为转角超过 45 deg 的关键帧使用 90 deg 的实时窗口。将 range_max 设为日志的有效距离（CSAIL 为 30 m，Freiburg 校园为 50 m，后者同时设 csm_angular_window=45）。闭环在子图的似然场上评分（最低分 0.7）；可疑匹配之后，其次优位姿会被同时跟踪 10 帧，若它对这些帧匹配得更好则采用它；得分低于近期中位数 0.6 倍的可疑匹配，其扫描不写入子图；以上均在六个 CARMEN 日志上以留一法选定（docs/benchmarks/afpcp.md，二维鲁棒性）。</translation>
    </message>
</context>
</TS>