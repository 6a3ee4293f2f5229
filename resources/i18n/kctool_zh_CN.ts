<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>BytesEditor</name>
    <message>
        <source>hex bytes, e.g. 01 02 ff (up to {n})</source>
        <translation>十六进制字节，如 01 02 ff（最多 {n} 个）</translation>
    </message>
    <message>
        <source>hex bytes, e.g. 01 02 ff</source>
        <translation>十六进制字节，如 01 02 ff</translation>
    </message>
</context>
<context>
    <name>CommandForm</name>
    <message>
        <source>Added by a later edition of the protocol</source>
        <translation>协议后续版本新增的字段</translation>
    </message>
    <message>
        <source>Select a command in the command list.</source>
        <translation>请在命令列表中选择一个命令。</translation>
    </message>
    <message>
        <source>This request carries no data: the header alone is sent.</source>
        <translation>此请求没有数据区：只发送报文头。</translation>
    </message>
</context>
<context>
    <name>CommandTree</name>
    <message>
        <source>Filter: code, key or name (e.g. 0x17, 16, status, 导航)</source>
        <translation>筛选：命令码、键名或名称（如 0x17、16、status、导航）</translation>
    </message>
</context>
<context>
    <name>CommandTreeModel</name>
    <message>
        <source>Code</source>
        <translation>命令码</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>命令</translation>
    </message>
    <message>
        <source>read: safe to repeat</source>
        <translation>读取：可安全重复</translation>
    </message>
    <message>
        <source>write: changes stored state</source>
        <translation>写入：会改变保存的状态</translation>
    </message>
    <message>
        <source>motion: can move the vehicle</source>
        <translation>运动：可能使车辆移动</translation>
    </message>
</context>
<context>
    <name>HexPanel</name>
    <message>
        <source>Bytes</source>
        <translation>字节</translation>
    </message>
    <message>
        <source>Explain</source>
        <translation>逐字段解释</translation>
    </message>
    <message>
        <source>Copy hex</source>
        <translation>复制十六进制</translation>
    </message>
    <message>
        <source>Copy the whole datagram as hex to the clipboard</source>
        <translation>将整个报文以十六进制复制到剪贴板</translation>
    </message>
    <message>
        <source>{n} bytes: {h} header + {d} data</source>
        <translation>{n} 字节：报文头 {h} + 数据 {d}</translation>
    </message>
    <message>
        <source>{n} bytes</source>
        <translation>{n} 字节</translation>
    </message>
</context>
<context>
    <name>ListEditor</name>
    <message>
        <source>comma-separated, e.g. 1, 2, 3 (up to {n})</source>
        <translation>用逗号分隔，如 1, 2, 3（最多 {n} 个）</translation>
    </message>
    <message>
        <source>comma-separated, e.g. 1, 2, 3</source>
        <translation>用逗号分隔，如 1, 2, 3</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Commands</source>
        <extracomment>STOP: Esc is the reflex; F12 is never taken by an input widget (Esc also closes an open popup first)</extracomment>
        <translation>命令列表</translation>
    </message>
    <message>
        <source>Presets</source>
        <translation>预设</translation>
    </message>
    <message>
        <source>Traffic log</source>
        <translation>通信日志</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>地图</translation>
    </message>
    <message>
        <source>Preset “{name}” cannot be loaded: {why}</source>
        <translation>无法加载预设“{name}”：{why}</translation>
    </message>
    <message>
        <source>Preset “{name}” loaded; {n} value(s) no longer fit and were left at their defaults:</source>
        <translation>已加载预设“{name}”；有 {n} 个值已不符合协议，已改用默认值：</translation>
    </message>
    <message>
        <source>Loaded preset “{name}”</source>
        <translation>已加载预设“{name}”</translation>
    </message>
    <message>
        <source>kctool — MRC workbench (UDP 2.0)</source>
        <translation>kctool — MRC 调试工作台（UDP 2.0）</translation>
    </message>
    <message>
        <source>Not connected — the connection bar goes here</source>
        <translation>未连接 — 连接栏将显示在此处</translation>
    </message>
    <message>
        <source>Not available yet</source>
        <translation>暂不可用</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>停车</translation>
    </message>
    <message>
        <source>Stop the vehicle now (Esc or F12). Always enabled; also ends Repeat.</source>
        <translation>立即停车（Esc 或 F12）。始终可用；同时结束循环发送。</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Save form as preset…</source>
        <translation>将表单保存为预设(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;Import presets…</source>
        <translation>导入预设(&amp;I)…</translation>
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
        <source>&amp;Reset layout</source>
        <translation>恢复默认布局(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About kctool</source>
        <translation>关于 kctool(&amp;A)</translation>
    </message>
    <message>
        <source>STOP requested</source>
        <translation>已请求停车</translation>
    </message>
    <message>
        <source>About kctool</source>
        <translation>关于 kctool</translation>
    </message>
    <message>
        <source>kctool — test and commissioning tool for Kecong MRC vehicle controllers (UDP 2.0 protocol).</source>
        <translation>kctool — 科聪 MRC 车载控制器测试与调试工具（UDP 2.0 协议）。</translation>
    </message>
</context>
<context>
    <name>MapDock</name>
    <message>
        <source>Site map</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MapPanel</name>
    <message>
        <source>Open map…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a site map (.xmap); the arrow lists recent maps. A map file can also be dropped onto the canvas.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to pan, wheel or right-drag to zoom; click a point to see what it is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a point: navigation target (0x16 to a point; several clicks make a 0xAE order in click order). Shift-click adds to a path.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click points in order: a specified path (0x16), routed over the map between the clicks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press at the vehicle&apos;s position and drag towards its heading: relocation (0x14). The middle button still pans.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point on path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a path: the nearest spot on it, heading along the path (0x16 mode 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear targets, path, pose and spot (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Find point: id or name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Legend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the legend and layer switches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recent maps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open site map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site maps (*.xmap);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{0}: {1} points, {2} paths, {3} areas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(no recent maps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No point matches “{0}”</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MapView</name>
    <message>
        <source>Press at the position and drag towards the heading</source>
        <extracomment>pan; a click selects a point (no signal beyond hover) click a point → point_picked; shift-click extends a path click successive points → path_picked press at the position, drag towards the heading → pose_picked click a curve → point_on_path_picked Layer keys for `MapView.set_layer_visible`; a group key (&quot;points&quot;, &quot;curves&quot;, &quot;areas&quot;) hides its members too.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No point here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No path here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag further to give the heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit to map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy coordinates {0}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear picks</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PresetsPanel</name>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>Save the current form as a preset (Ctrl+S)</source>
        <translation>将当前表单保存为预设（Ctrl+S）</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>加载</translation>
    </message>
    <message>
        <source>Fill the form from the selected preset (double-click)</source>
        <translation>用所选预设填充表单（双击）</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>重命名…</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Folder…</source>
        <translation>文件夹…</translation>
    </message>
    <message>
        <source>New folder (one per site)</source>
        <translation>新建文件夹（每个现场一个）</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>导入…</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>导出…</translation>
    </message>
    <message>
        <source>modified {when}</source>
        <translation>修改于 {when}</translation>
    </message>
    <message>
        <source>{n} file(s) could not be read: {first}</source>
        <translation>{n} 个文件无法读取：{first}</translation>
    </message>
    <message>
        <source>Saved preset “{name}”</source>
        <translation>已保存预设“{name}”</translation>
    </message>
    <message>
        <source>Presets</source>
        <translation>预设</translation>
    </message>
    <message>
        <source>Save preset</source>
        <translation>保存预设</translation>
    </message>
    <message>
        <source>A preset named “{name}” exists. Replace it?</source>
        <translation>已有名为“{name}”的预设。要替换吗？</translation>
    </message>
    <message>
        <source>Rename preset</source>
        <translation>重命名预设</translation>
    </message>
    <message>
        <source>New name</source>
        <translation>新名称</translation>
    </message>
    <message>
        <source>Delete preset</source>
        <translation>删除预设</translation>
    </message>
    <message>
        <source>Delete the preset “{name}”?</source>
        <translation>删除预设“{name}”？</translation>
    </message>
    <message>
        <source>Delete folder</source>
        <translation>删除文件夹</translation>
    </message>
    <message>
        <source>Delete the empty folder “{name}”?</source>
        <translation>删除空文件夹“{name}”？</translation>
    </message>
    <message>
        <source>New folder</source>
        <translation>新建文件夹</translation>
    </message>
    <message>
        <source>Folder (site) name</source>
        <translation>文件夹（现场）名称</translation>
    </message>
    <message>
        <source>Import presets</source>
        <translation>导入预设</translation>
    </message>
    <message>
        <source>kctool presets (*.json)</source>
        <translation>kctool 预设 (*.json)</translation>
    </message>
    <message>
        <source>Export preset</source>
        <translation>导出预设</translation>
    </message>
    <message>
        <source>Exported to {path}</source>
        <translation>已导出到 {path}</translation>
    </message>
</context>
<context>
    <name>ReplyPanel</name>
    <message>
        <source>Reply</source>
        <translation>应答</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>字段</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>值</translation>
    </message>
    <message>
        <source>Bytes</source>
        <translation>字节</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>级别</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>偏移</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>Fields</source>
        <translation>字段</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>原始字节</translation>
    </message>
    <message>
        <source>No request sent yet. Send one with Ctrl+Enter.</source>
        <translation>尚未发送请求。按 Ctrl+Enter 发送。</translation>
    </message>
    <message>
        <source>sequence {seq}</source>
        <translation>序列号 {seq}</translation>
    </message>
    <message>
        <source>waiting for the reply…</source>
        <translation>等待应答…</translation>
    </message>
    <message>
        <source>({n} attempts)</source>
        <translation>（共 {n} 次尝试）</translation>
    </message>
    <message>
        <source>timed out</source>
        <translation>超时</translation>
    </message>
    <message>
        <source>no reply within {ms} ms</source>
        <translation>{ms} ms 内没有应答</translation>
    </message>
    <message>
        <source>not sent</source>
        <translation>未发送</translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation>诊断</translation>
    </message>
    <message>
        <source>exec 0x{code:02X}</source>
        <translation>执行码 0x{code:02X}</translation>
    </message>
    <message>
        <source>RTT {ms} ms</source>
        <translation>往返 {ms} ms</translation>
    </message>
    <message>
        <source>{n} error(s)</source>
        <translation>{n} 个错误</translation>
    </message>
    <message>
        <source>{n} warning(s)</source>
        <translation>{n} 个警告</translation>
    </message>
    <message>
        <source>Header</source>
        <translation>报文头</translation>
    </message>
    <message>
        <source>{n} entries</source>
        <translation>{n} 项</translation>
    </message>
    <message>
        <source>trailing bytes</source>
        <translation>多余字节</translation>
    </message>
    <message>
        <source>derived</source>
        <translation>推导值</translation>
    </message>
    <message>
        <source>error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>info</source>
        <translation>信息</translation>
    </message>
</context>
<context>
    <name>SavePresetDialog</name>
    <message>
        <source>Save preset</source>
        <translation>保存预设</translation>
    </message>
    <message>
        <source>(no folder)</source>
        <translation>（不放入文件夹）</translation>
    </message>
    <message>
        <source>What this preset is for, where it was tested …</source>
        <translation>此预设的用途、在哪里测试过……</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Folder (site)</source>
        <translation>文件夹（现场）</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>备注</translation>
    </message>
</context>
<context>
    <name>TableEditor</name>
    <message>
        <source>Add</source>
        <translation>添加</translation>
    </message>
    <message>
        <source>Append a row with default values</source>
        <translation>追加一行（默认值）</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>Insert a copy of the selected row below it</source>
        <translation>在所选行下方插入其副本</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Remove the selected row</source>
        <translation>删除所选行</translation>
    </message>
    <message>
        <source>Move the selected row up</source>
        <translation>上移所选行</translation>
    </message>
    <message>
        <source>Move the selected row down</source>
        <translation>下移所选行</translation>
    </message>
    <message>
        <source>No rows. Click Add to append one.</source>
        <translation>没有行。点击“添加”追加一行。</translation>
    </message>
    <message>
        <source>{n} of {lo}–{hi}</source>
        <translation>{n}（允许 {lo}–{hi}）</translation>
    </message>
    <message>
        <source>{n} of up to {hi}</source>
        <translation>{n} / 最多 {hi}</translation>
    </message>
    <message>
        <source>{n} rows</source>
        <translation>{n} 行</translation>
    </message>
    <message>
        <source>The count is derived from the rows when encoding</source>
        <translation>数量在编码时由行数自动得出</translation>
    </message>
    <message>
        <source>Row {row}</source>
        <translation>第 {row} 行</translation>
    </message>
</context>
<context>
    <name>TextEditor</name>
    <message>
        <source>ASCII text, up to {n} characters</source>
        <extracomment>spin-box limits for floats without a declared range (the wire holds ±3.4e38; nobody types it)</extracomment>
        <translation>ASCII 文本，最多 {n} 个字符</translation>
    </message>
    <message>
        <source>ASCII text</source>
        <translation>ASCII 文本</translation>
    </message>
</context>
<context>
    <name>Workbench</name>
    <message>
        <source>Repeat every</source>
        <translation>循环发送，间隔</translation>
    </message>
    <message>
        <source>Send the current request again at this interval until unchecked or STOP</source>
        <translation>按此间隔重复发送当前请求，直到取消勾选或按下停车</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>发送</translation>
    </message>
    <message>
        <source>Send the request (Ctrl+Enter)</source>
        <translation>发送请求（Ctrl+Enter）</translation>
    </message>
    <message>
        <source>Request</source>
        <translation>请求</translation>
    </message>
    <message>
        <source>No command selected</source>
        <translation>未选择命令</translation>
    </message>
    <message>
        <source>read</source>
        <translation>读取</translation>
    </message>
    <message>
        <source>write</source>
        <translation>写入</translation>
    </message>
    <message>
        <source>motion</source>
        <translation>运动</translation>
    </message>
    <message>
        <source>Select a command first</source>
        <translation>请先选择命令</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <source>Motion commands are disarmed</source>
        <translation>运动类命令未解锁</translation>
    </message>
</context>
</TS>
