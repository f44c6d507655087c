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
</context>
<context>
    <name>agrimap::workbench::LogDock</name>
    <message>
        <source>Log</source>
        <translation>日志</translation>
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
        <source>%1 — agrimap workbench</source>
        <translation>%1 — agrimap 工作台</translation>
    </message>
    <message>
        <source>opened %1 (%2 streams)</source>
        <translation>已打开 %1（%2 个数据流）</translation>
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
</TS>
