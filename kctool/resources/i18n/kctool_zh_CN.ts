<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name></name>
    <message>
        <source>QR task</source>
        <translation>二维码任务</translation>
    </message>
    <message>
        <source>Magnetic task</source>
        <translation>磁导航任务</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Task parameters</source>
        <extracomment>a choice may elide its text rather than push the row wider than the dock</extracomment>
        <translation>任务参数</translation>
    </message>
    <message>
        <source>Send task</source>
        <extracomment>kinds this editor accepts from a file (task dict, default name) → saves a task preset; set by the app (`set_preset_saver`)</extracomment>
        <translation>下发任务</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>启动任务</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>打开…</translation>
    </message>
    <message>
        <source>Save as preset…</source>
        <translation>保存为预设…</translation>
    </message>
    <message>
        <source>packet %v/%m</source>
        <translation>数据包 %v/%m</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>packet {n}/{total} · segments {first}–{last}</source>
        <translation>数据包 {n}/{total} · 任务段 {first}–{last}</translation>
    </message>
    <message>
        <source>{segments} segment(s) · {packets} packet(s) · bytes per packet: {sizes}</source>
        <translation>{segments} 个任务段 · {packets} 个数据包 · 每包字节数：{sizes}</translation>
    </message>
    <message>
        <source>Findings ({n})</source>
        <translation>检查结果（{n}）</translation>
    </message>
    <message>
        <source>Findings</source>
        <translation>检查结果</translation>
    </message>
    <message>
        <source>Build from map</source>
        <translation>从地图生成</translation>
    </message>
    <message>
        <source>Store segment</source>
        <translation>存入任务段参数</translation>
    </message>
    <message>
        <source>Import CSV…</source>
        <translation>导入 CSV…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>导出 CSV…</translation>
    </message>
</context>
<context>
    <name>AboutDialog</name>
    <message>
        <source>development checkout</source>
        <translation>开发版（源码检出）</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>版本</translation>
    </message>
    <message>
        <source>Build date</source>
        <translation>构建日期</translation>
    </message>
    <message>
        <source>System</source>
        <translation>系统</translation>
    </message>
    <message>
        <source>Log file</source>
        <translation>日志文件</translation>
    </message>
    <message>
        <source>Test and commissioning tool for Kecong MRC vehicle controllers (UDP 2.0 protocol).</source>
        <translation>科聪 MRC 系列车辆控制器测试与调试工具（UDP 2.0 协议）。</translation>
    </message>
    <message>
        <source>Bundled libraries</source>
        <translation>随附的库</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>库</translation>
    </message>
    <message>
        <source>Licence</source>
        <translation>许可证</translation>
    </message>
    <message>
        <source>Qt and PySide6 are used under the LGPL-3.0; their source code is available from qt.io.</source>
        <translation>Qt 与 PySide6 依据 LGPL-3.0 许可证使用；其源代码可从 qt.io 获取。</translation>
    </message>
    <message>
        <source>About kctool</source>
        <translation>关于 kctool</translation>
    </message>
</context>
<context>
    <name>AppController</name>
    <message>
        <source>STOP: sent {names}{more}</source>
        <translation>停车：已发送 {names}{more}</translation>
    </message>
    <message>
        <source> (navigation unknown: every cancel)</source>
        <translation>（导航方式未知：已发送全部取消命令）</translation>
    </message>
    <message>
        <source>The built-in simulator is stopped: Simulator ▸ Start simulator</source>
        <translation>内置仿真器已停止：仿真器 ▸ 启动仿真器</translation>
    </message>
    <message>
        <source>Disarmed: commands that move “{name}” or write its state need the Armed button in the connection bar</source>
        <translation>已锁定：使“{name}”移动或写入其状态的命令需先在连接栏中解锁</translation>
    </message>
    <message>
        <source>no socket</source>
        <extracomment>what arming gates the navigation rules (what starts / ends which navigation, STOP&apos;s cancels) are declared with the commands and derived, Qt-free, in kctool.protocol.navigation</extracomment>
        <translation>无套接字</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>Cannot send from adapter {ip}: it is not an address of this machine</source>
        <translation>无法从网卡 {ip} 发送：它不是本机的地址</translation>
    </message>
    <message>
        <source>Idle: nothing sent to {name} yet</source>
        <translation>空闲：尚未向 {name} 发送任何请求</translation>
    </message>
    <message>
        <source>{cmd}: nothing to stop at {when}</source>
        <translation>{cmd}：无需停止（{when}）</translation>
    </message>
    <message>
        <source>nothing to stop</source>
        <translation>无需停止</translation>
    </message>
    <message>
        <source>{cmd}: answered exec 0x{code:02X} ({meaning}) at {when}</source>
        <translation>{cmd}：{when} 应答执行码 0x{code:02X}（{meaning}）</translation>
    </message>
    <message>
        <source>{cmd}: answered after {n} attempts ({ms} ms) at {when}</source>
        <translation>{cmd}：{when} 经 {n} 次尝试后应答（{ms} ms）</translation>
    </message>
    <message>
        <source>{n} tries</source>
        <translation>{n} 次尝试</translation>
    </message>
    <message>
        <source>{cmd}: answered in {ms} ms at {when}</source>
        <translation>{cmd}：{when} 应答，用时 {ms} ms</translation>
    </message>
    <message>
        <source>{cmd}: no reply from {ep} within {ms} ms ({n} attempt(s)) at {when}</source>
        <translation>{cmd}：{when} {ep} 在 {ms} ms 内没有应答（共 {n} 次尝试）</translation>
    </message>
    <message>
        <source>no reply</source>
        <translation>无应答</translation>
    </message>
    <message>
        <source>{cmd}: no reply yet, attempt {n}</source>
        <translation>{cmd}：尚无应答，第 {n} 次尝试</translation>
    </message>
    <message>
        <source>retrying</source>
        <translation>重试中</translation>
    </message>
    <message>
        <source>cancelled before it was sent (STOP)</source>
        <translation>发送前已取消（停车）</translation>
    </message>
    <message>
        <source>no longer awaited: the profile changed</source>
        <translation>不再等待：连接配置已更改</translation>
    </message>
    <message>
        <source>Socket error: {why}</source>
        <translation>套接字错误：{why}</translation>
    </message>
    <message>
        <source>socket error</source>
        <translation>套接字错误</translation>
    </message>
    <message>
        <source>The built-in simulator is not running</source>
        <translation>内置仿真器未运行</translation>
    </message>
    <message>
        <source>Start it: Simulator ▸ Start simulator.</source>
        <translation>请启动它：仿真器 ▸ 启动仿真器。</translation>
    </message>
</context>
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
    <name>CaptureActions</name>
    <message>
        <source>Capture</source>
        <extracomment>endpoints of imported rows, by their data object: id -&gt; (data, src, dst)</extracomment>
        <translation>抓包</translation>
    </message>
    <message>
        <source>pcap/pcapng: export the log, import a capture, replay one, or relay a dispatcher&apos;s traffic</source>
        <translation>pcap/pcapng：导出日志、导入抓包文件、回放抓包，或中继调度系统的通信</translation>
    </message>
    <message>
        <source>Export pcapng (with summaries)…</source>
        <translation>导出 pcapng（带摘要）…</translation>
    </message>
    <message>
        <source>Export pcap…</source>
        <translation>导出 pcap…</translation>
    </message>
    <message>
        <source>Import capture…</source>
        <translation>导入抓包文件…</translation>
    </message>
    <message>
        <source>Replay capture…</source>
        <translation>回放抓包文件…</translation>
    </message>
    <message>
        <source>Relay session…</source>
        <translation>中继会话…</translation>
    </message>
    <message>
        <source>pcapng captures (*.pcapng)</source>
        <translation>pcapng 抓包文件 (*.pcapng)</translation>
    </message>
    <message>
        <source>pcap captures (*.pcap)</source>
        <translation>pcap 抓包文件 (*.pcap)</translation>
    </message>
    <message>
        <source>Export traffic log as a capture</source>
        <translation>将通信日志导出为抓包文件</translation>
    </message>
    <message>
        <source>{n} datagrams written to {name}</source>
        <translation>已将 {n} 个数据报写入 {name}</translation>
    </message>
    <message>
        <source>{n} datagrams imported from {name}</source>
        <translation>已从 {name} 导入 {n} 个数据报</translation>
    </message>
    <message>
        <source>{n} other packets skipped</source>
        <translation>跳过 {n} 个其他数据包</translation>
    </message>
    <message>
        <source>Import capture</source>
        <translation>导入抓包文件</translation>
    </message>
    <message>
        <source>Replay capture</source>
        <translation>回放抓包文件</translation>
    </message>
    <message>
        <source>Captures (*.pcapng *.pcap *.cap);;All files (*)</source>
        <translation>抓包文件 (*.pcapng *.pcap *.cap);;所有文件 (*)</translation>
    </message>
</context>
<context>
    <name>ChecklistDock</name>
    <message>
        <source>Open…</source>
        <translation>打开…</translation>
    </message>
    <message>
        <source>Open a checklist file (.yaml)</source>
        <translation>打开检查单文件 (.yaml)</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>重新加载</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Run every step from the first</source>
        <translation>从第一步开始运行所有步骤</translation>
    </message>
    <message>
        <source>Run from here</source>
        <translation>从此处运行</translation>
    </message>
    <message>
        <source>Run from the selected step to the end</source>
        <translation>从所选步骤运行到最后</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>单步</translation>
    </message>
    <message>
        <source>Run the selected step alone, then select the next</source>
        <translation>只运行所选步骤，然后选中下一步</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>STOP: abort the run and send the cancels (as the STOP button)</source>
        <translation>停车：中止运行并发送取消命令（与停车按钮相同）</translation>
    </message>
    <message>
        <source>Save report…</source>
        <translation>保存报告…</translation>
    </message>
    <message>
        <source>Save the hand-over report (HTML, or Markdown for .md)</source>
        <translation>保存交接报告（HTML；.md 为 Markdown）</translation>
    </message>
    <message>
        <source>Comment (what you saw)</source>
        <translation>备注（你看到的情况）</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>Fail</source>
        <translation>不通过</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>用时</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>pending</source>
        <translation>待运行</translation>
    </message>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>skipped</source>
        <translation>已跳过</translation>
    </message>
    <message>
        <source>No checklist open: Open… a .yaml file</source>
        <translation>未打开检查单：请“打开…”一个 .yaml 文件</translation>
    </message>
    <message>
        <source>This checklist cannot run:</source>
        <translation>此检查单无法运行：</translation>
    </message>
    <message>
        <source>Checklist {name}: {n} problem(s)</source>
        <translation>检查单 {name}：{n} 个问题</translation>
    </message>
    <message>
        <source>Report saved: {path}</source>
        <translation>报告已保存：{path}</translation>
    </message>
    <message>
        <source>Open a checklist first (Checklists ▸ Open…)</source>
        <translation>请先打开一个检查单（检查单 ▸ 打开…）</translation>
    </message>
    <message>
        <source>Could not append “{name}”: {why}</source>
        <translation>无法追加“{name}”：{why}</translation>
    </message>
    <message>
        <source>Appended preset “{name}” to {file}</source>
        <translation>已将预设“{name}”追加到 {file}</translation>
    </message>
    <message>
        <source>expected {want}, got {got}</source>
        <translation>期望 {want}，实际 {got}</translation>
    </message>
    <message>
        <source>Not filled in (saved by an earlier step at run time): {fields}</source>
        <translation>未填入（运行时由前面的步骤保存）：{fields}</translation>
    </message>
    <message>
        <source>Open checklist</source>
        <translation>打开检查单</translation>
    </message>
    <message>
        <source>Checklists (*.yaml *.yml);;All files (*)</source>
        <translation>检查单 (*.yaml *.yml);;所有文件 (*)</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>停车</translation>
    </message>
    <message>
        <source>the vehicle profile changed</source>
        <translation>车辆配置已切换</translation>
    </message>
    <message>
        <source>Save report</source>
        <translation>保存报告</translation>
    </message>
    <message>
        <source>HTML (*.html);;Markdown (*.md)</source>
        <translation>HTML (*.html);;Markdown (*.md)</translation>
    </message>
    <message>
        <source>Could not save the report: {why}</source>
        <translation>无法保存报告：{why}</translation>
    </message>
    <message>
        <source>Step {n}: {question}</source>
        <translation>第 {n} 步：{question}</translation>
    </message>
    <message>
        <source>Checklist: {p} passed, {f} failed, {s} skipped</source>
        <translation>检查单：{p} 项通过，{f} 项失败，{s} 项跳过</translation>
    </message>
</context>
<context>
    <name>ChecklistDriver</name>
    <message>
        <source>STOP</source>
        <translation>停车</translation>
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
    <name>ConnectionBar</name>
    <message>
        <source>&amp;New profile…</source>
        <extracomment>the bar&apos;s own looks (to be merged into kctool/ui/style.py by its owner)</extracomment>
        <translation>新建配置(&amp;N)…</translation>
    </message>
    <message>
        <source>D&amp;uplicate…</source>
        <translation>复制(&amp;U)…</translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation>重命名(&amp;R)…</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>删除(&amp;D)</translation>
    </message>
    <message>
        <source>New, duplicate, rename or delete profiles</source>
        <translation>新建、复制、重命名或删除连接配置</translation>
    </message>
    <message>
        <source>Connection profile: site / vehicle</source>
        <translation>连接配置：现场 / 车辆</translation>
    </message>
    <message>
        <source>Host and port per command group, split units, timeout, retries</source>
        <translation>各命令组的主机和端口、分体单元、超时、重试</translation>
    </message>
    <message>
        <source>Auth</source>
        <translation>授权码</translation>
    </message>
    <message>
        <source>Show or hide the auth code</source>
        <translation>显示或隐藏授权码</translation>
    </message>
    <message>
        <source>Pacing</source>
        <translation>发送间隔</translation>
    </message>
    <message>
        <source>Minimum time between two requests to one unit (the controller handles one every 50-500 ms)</source>
        <translation>向同一单元发送两个请求的最小间隔（控制器每 50-500 ms 处理一个）</translation>
    </message>
    <message>
        <source>Local network adapter to send from</source>
        <translation>用于发送的本机网卡</translation>
    </message>
    <message>
        <source>Doctor</source>
        <translation>诊断</translation>
    </message>
    <message>
        <source>Check the connection and say what to do</source>
        <translation>检查连接并给出处理建议</translation>
    </message>
    <message>
        <source>Profiles</source>
        <translation>连接配置</translation>
    </message>
    <message>
        <source>Built-in simulator</source>
        <translation>内置仿真器</translation>
    </message>
    <message>
        <source>simulator stopped</source>
        <translation>仿真器已停止</translation>
    </message>
    <message>
        <source>Target: the built-in simulator&apos;s ports</source>
        <translation>目标：内置仿真器的端口</translation>
    </message>
    <message>
        <source>Target host:port for every command group</source>
        <translation>所有命令组的目标 主机:端口</translation>
    </message>
    <message>
        <source>Split units: edit the endpoints per command group with ⚙</source>
        <translation>分体单元：用 ⚙ 按命令组编辑地址</translation>
    </message>
    <message>
        <source>Protocol authorisation code: 32 hex digits</source>
        <translation>协议授权码：32 位十六进制数</translation>
    </message>
    <message>
        <source>any adapter</source>
        <translation>任意网卡</translation>
    </message>
    <message>
        <source>{ip} (not on this machine)</source>
        <translation>{ip}（不在本机）</translation>
    </message>
    <message>
        <source>No arming needed</source>
        <translation>无需解锁</translation>
    </message>
    <message>
        <source>Commands to the built-in simulator need no arming</source>
        <translation>发往内置仿真器的命令无需解锁</translation>
    </message>
    <message>
        <source>⚠ ARMED</source>
        <translation>⚠ 已解锁</translation>
    </message>
    <message>
        <source>Motion and write commands are enabled for this vehicle. Press to disarm.</source>
        <translation>已允许对此车辆发送运动和写入命令。点击以锁定。</translation>
    </message>
    <message>
        <source>Disarmed</source>
        <translation>已锁定</translation>
    </message>
    <message>
        <source>Press to arm: allow commands that move the vehicle or write its state. Disarms when the profile or target changes.</source>
        <translation>点击以解锁：允许发送使车辆移动或写入其状态的命令。切换连接配置或目标时自动锁定。</translation>
    </message>
    <message>
        <source>Idle: nothing sent yet</source>
        <translation>空闲：尚未发送任何请求</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>Auth code not applied: {why}</source>
        <translation>授权码未生效：{why}</translation>
    </message>
    <message>
        <source>New profile</source>
        <translation>新建连接配置</translation>
    </message>
    <message>
        <source>Site / vehicle (e.g. Warehouse A / AGV 3):</source>
        <translation>现场 / 车辆（如 A 仓库 / AGV 3）：</translation>
    </message>
    <message>
        <source>Duplicate profile</source>
        <translation>复制连接配置</translation>
    </message>
    <message>
        <source>Site / vehicle:</source>
        <translation>现场 / 车辆：</translation>
    </message>
    <message>
        <source>Rename profile</source>
        <translation>重命名连接配置</translation>
    </message>
    <message>
        <source>Delete profile</source>
        <translation>删除连接配置</translation>
    </message>
    <message>
        <source>Delete the profile “{name}”?</source>
        <translation>删除连接配置“{name}”？</translation>
    </message>
</context>
<context>
    <name>ConnectionDoctor</name>
    <message>
        <source>Local adapter: any (the system picks the adapter by route)</source>
        <extracomment>probe commands, in order of preference (all read-only, no request body)</extracomment>
        <translation>本机网卡：任意（由系统按路由选择网卡）</translation>
    </message>
    <message>
        <source>Local adapter {ip} exists ({name})</source>
        <translation>本机网卡 {ip} 存在（{name}）</translation>
    </message>
    <message>
        <source>Local adapter {ip} is not an address of this machine</source>
        <translation>本机网卡 {ip} 不是本机的地址</translation>
    </message>
    <message>
        <source>Choose another adapter in the connection bar, or “any”; a cable unplugged or a changed DHCP lease takes the address away.</source>
        <translation>在连接栏中选择其他网卡或“任意网卡”；拔掉网线或 DHCP 租约变化都会使该地址失效。</translation>
    </message>
    <message>
        <source>Target {host} is a host name, not an IP address</source>
        <translation>目标 {host} 是主机名，不是 IP 地址</translation>
    </message>
    <message>
        <source>Controllers are reached by IP address; use the address from the vehicle&apos;s network settings.</source>
        <translation>控制器须通过 IP 地址访问；使用车辆网络设置中的地址。</translation>
    </message>
    <message>
        <source>Target {host} is this machine</source>
        <translation>目标 {host} 是本机</translation>
    </message>
    <message>
        <source> (the built-in simulator)</source>
        <translation>（内置仿真器）</translation>
    </message>
    <message>
        <source>Target {host} is on the local subnet {net} of {name}</source>
        <translation>目标 {host} 位于 {name} 的本地子网 {net}</translation>
    </message>
    <message>
        <source>This machine has no IPv4 network address</source>
        <translation>本机没有 IPv4 网络地址</translation>
    </message>
    <message>
        <source>Plug in the network cable (or join the vehicle&apos;s Wi-Fi) and enable the adapter; then give it an address in the vehicle&apos;s subnet.</source>
        <translation>插好网线（或连接车辆的 Wi-Fi）并启用网卡，再为其设置车辆子网内的地址。</translation>
    </message>
    <message>
        <source>Target {host} is not on any local subnet ({mine})</source>
        <translation>目标 {host} 不在任何本地子网内（{mine}）</translation>
    </message>
    <message>
        <source>Give this PC an address in {net} (for example {example}/24), or check the vehicle&apos;s IP address; without a route the packets go to the default gateway.</source>
        <translation>为本机设置 {net} 网段的地址（例如 {example}/24），或检查车辆的 IP 地址；没有路由时报文会发往默认网关。</translation>
    </message>
    <message>
        <source>Simulator ports {ports}</source>
        <translation>仿真器端口 {ports}</translation>
    </message>
    <message>
        <source>navigation unit</source>
        <translation>导航单元</translation>
    </message>
    <message>
        <source>controller / logic unit</source>
        <translation>控制器 / 逻辑单元</translation>
    </message>
    <message>
        <source>Port {port} ({unit}) for {groups}</source>
        <translation>端口 {port}（{unit}）用于 {groups}</translation>
    </message>
    <message>
        <source>Unusual port {port} for {groups}</source>
        <translation>{groups} 使用了非常规端口 {port}</translation>
    </message>
    <message>
        <source>Controllers listen on 17800; split vehicles serve laser navigation on the navigation unit at 17804.</source>
        <translation>控制器监听 17800；分体式车辆的激光导航由导航单元在 17804 提供。</translation>
    </message>
    <message>
        <source>(a reply came from {addr} instead: {why})</source>
        <translation>（收到的应答来自 {addr}：{why}）</translation>
    </message>
    <message>
        <source>No reply from {ep} to {cmd} within {ms} ms ({n} attempt(s))</source>
        <translation>{ep} 在 {ms} ms 内没有应答 {cmd}（共 {n} 次尝试）</translation>
    </message>
    <message>
        <source>Check the cable and link lights, the vehicle&apos;s IP address and port, and the firewall of this PC (allow UDP in); the navigation unit answers on 17804, the logic unit on 17800.</source>
        <translation>检查网线和网口指示灯、车辆的 IP 地址和端口，以及本机防火墙（允许 UDP 入站）；导航单元在 17804 应答，逻辑单元在 17800 应答。</translation>
    </message>
    <message>
        <source>{ep} answered {cmd} with exec 0xFF: wrong authorisation code</source>
        <translation>{ep} 对 {cmd} 应答执行码 0xFF：授权码错误</translation>
    </message>
    <message>
        <source>Enter the controller&apos;s 32-digit auth code in the connection bar (eye button to check it); the spec&apos;s sample code only works where it was never changed.</source>
        <translation>在连接栏中输入控制器的 32 位授权码（可用眼睛按钮核对）；协议文档中的示例授权码仅在从未修改过时有效。</translation>
    </message>
    <message>
        <source>{ep} is reachable: {cmd} answered exec 0x{code:02X} ({meaning}) in {rtt} ms</source>
        <translation>{ep} 可达：{cmd} 在 {rtt} ms 内应答执行码 0x{code:02X}（{meaning}）</translation>
    </message>
    <message>
        <source>The link works; the controller refused this query in its current state.</source>
        <translation>链路正常；控制器在当前状态下拒绝了此查询。</translation>
    </message>
    <message>
        <source>after {n} attempts</source>
        <translation>（经 {n} 次尝试）</translation>
    </message>
    <message>
        <source>{ep} answered {cmd} in {rtt} ms</source>
        <translation>{ep} 在 {rtt} ms 内应答 {cmd}</translation>
    </message>
    <message>
        <source>Some datagrams were lost: check the Wi-Fi or cabling.</source>
        <translation>部分报文丢失：检查 Wi-Fi 或网线。</translation>
    </message>
    <message>
        <source>Probe {cmd} not sent: {why}</source>
        <translation>探测 {cmd} 未发送：{why}</translation>
    </message>
    <message>
        <source>Probe to {ep} cancelled (the profile changed)</source>
        <translation>对 {ep} 的探测已取消（连接配置已更改）</translation>
    </message>
</context>
<context>
    <name>CrashDialog</name>
    <message>
        <source>kctool: unexpected error</source>
        <translation>kctool：意外错误</translation>
    </message>
    <message>
        <source>Something went wrong inside kctool: {error}</source>
        <translation>kctool 内部出错：{error}</translation>
    </message>
    <message>
        <source>(no log file: the log folder could not be created)</source>
        <translation>（没有日志文件：无法创建日志文件夹）</translation>
    </message>
    <message>
        <source>What you typed is still there. The details are in the log file:
{path}
Help ▸ Create support bundle… collects it for support.</source>
        <translation>您输入的内容仍然保留。详细信息在日志文件中：
{path}
帮助 ▸ 创建支持包… 可将其收集后发给技术支持。</translation>
    </message>
</context>
<context>
    <name>DoctorDialog</name>
    <message>
        <source>Connection doctor — {name}</source>
        <translation>连接诊断 — {name}</translation>
    </message>
    <message>
        <source>Checking…</source>
        <translation>正在检查…</translation>
    </message>
</context>
<context>
    <name>DrivePicker</name>
    <message>
        <source>The drive commands ({group}); every other command is in the Commands workspace (Ctrl+1)</source>
        <translation>行驶命令（{group}）；其他命令在“命令”工作区（Ctrl+1）</translation>
    </message>
</context>
<context>
    <name>EndpointsDialog</name>
    <message>
        <source>Endpoints — {name}</source>
        <translation>通信地址 — {name}</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>主机</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>All on one host (:17800)</source>
        <translation>全部在同一主机（:17800）</translation>
    </message>
    <message>
        <source>The spec&apos;s layout: every command group on the laser row&apos;s host, port 17800</source>
        <translation>协议文档的布局：所有命令组都使用激光导航行的主机，端口 17800</translation>
    </message>
    <message>
        <source>Split units (.178:17804 / .200:17800)</source>
        <translation>分体单元（.178:17804 / .200:17800）</translation>
    </message>
    <message>
        <source>Field vehicles: laser navigation and dispatch on the navigation unit x.x.x.178:17804, QR, magnetic, variables and traffic on the logic unit x.x.x.200:17800</source>
        <translation>现场车辆：激光导航和调度在导航单元 x.x.x.178:17804，二维码、磁导航、变量和交通管制在逻辑单元 x.x.x.200:17800</translation>
    </message>
    <message>
        <source>Automatic retries for read-only queries; motion and write commands are never retried</source>
        <translation>只读查询的自动重试次数；运动和写入命令从不重试</translation>
    </message>
    <message>
        <source>Reply timeout</source>
        <translation>应答超时</translation>
    </message>
    <message>
        <source>Read retries</source>
        <translation>读取重试</translation>
    </message>
    <message>
        <source>The built-in simulator&apos;s endpoints follow its ports.</source>
        <translation>内置仿真器的地址随其端口自动设置。</translation>
    </message>
</context>
<context>
    <name>EventsDock</name>
    <message>
        <source>active</source>
        <translation>活动中</translation>
    </message>
    <message>
        <source>{n} active · {m} listed</source>
        <translation>{n} 个活动 · 共 {m} 条</translation>
    </message>
    <message>
        <source>Appeared</source>
        <translation>出现时间</translation>
    </message>
    <message>
        <source>Cleared</source>
        <translation>清除时间</translation>
    </message>
    <message>
        <source>Code</source>
        <translation>事件码</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>等级</translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation>含义</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>次数</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <source>Clear cleared</source>
        <translation>移除已清除</translation>
    </message>
    <message>
        <source>Forget the events that have cleared; active ones stay</source>
        <translation>移除已清除的事件；活动事件保留</translation>
    </message>
    <message>
        <source>Export events</source>
        <translation>导出事件</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
</context>
<context>
    <name>FieldEditor</name>
    <message>
        <source>required</source>
        <extracomment>units that are angles in the protocol: the editor offers degrees beside them</extracomment>
        <translation>必填</translation>
    </message>
    <message>
        <source>not a number: “{text}”</source>
        <translation>不是数字：“{text}”</translation>
    </message>
    <message>
        <source>not a whole number: {text}</source>
        <translation>不是整数：{text}</translation>
    </message>
    <message>
        <source>out of range: {range}</source>
        <translation>超出范围：{range}</translation>
    </message>
    <message>
        <source>Type this angle in degrees or radians (click to switch); it is always sent in rad</source>
        <translation>以度或弧度输入此角度（点击切换）；发送时始终为弧度</translation>
    </message>
    <message>
        <source>not a code: “{text}” (a whole number, decimal or 0x hex)</source>
        <translation>不是代码：“{text}”（整数，十进制或 0x 十六进制）</translation>
    </message>
    <message>
        <source>not ASCII: “{char}” at character {pos}</source>
        <translation>不是 ASCII：第 {pos} 个字符“{char}”</translation>
    </message>
    <message>
        <source>{n} characters: at most {size} fit</source>
        <translation>{n} 个字符：最多 {size} 个</translation>
    </message>
    <message>
        <source>not a hex digit: “{char}”</source>
        <translation>不是十六进制数字：“{char}”</translation>
    </message>
    <message>
        <source>{n} hex digits: a byte is two digits</source>
        <translation>{n} 个十六进制数字：一个字节是两位</translation>
    </message>
    <message>
        <source>{n} bytes: at most {size} fit</source>
        <translation>{n} 个字节：最多 {size} 个</translation>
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
        <source>No datagram yet: {reason}</source>
        <translation>尚无数据报：{reason}</translation>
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
        <extracomment>STOP: Esc is the reflex, F12 is never taken by an input widget; both work in every window and dialog (kctool.ui.stopkeys)</extracomment>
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
        <source>Preset “{name}” loaded; {n} value(s) no longer fit: they are marked in the form and block Send until fixed:</source>
        <translation>已加载预设“{name}”；{n} 个值已不适用：它们在表单中已标出，修正前无法发送：</translation>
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
        <source>Put this workspace back as on first start, every dock of it shown</source>
        <translation>将此工作区恢复为初始布局，显示其全部停靠窗口</translation>
    </message>
    <message>
        <source>&amp;Workspace</source>
        <translation>工作区(&amp;W)</translation>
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
        <source>Dispatch order</source>
        <translation>调度订单</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>曲线</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>事件</translation>
    </message>
    <message>
        <source>Checklists</source>
        <translation>检查单</translation>
    </message>
</context>
<context>
    <name>MapDock</name>
    <message>
        <source>Site map</source>
        <translation>现场地图</translation>
    </message>
</context>
<context>
    <name>MapExtras</name>
    <message>
        <source>Follow</source>
        <translation>跟随</translation>
    </message>
    <message>
        <source>Keep the vehicle in the centre of the map</source>
        <translation>使车辆保持在地图中央</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>测量</translation>
    </message>
    <message>
        <source>Click two places: the distance and the angle between them</source>
        <translation>点击两处：显示两点间的距离和角度</translation>
    </message>
    <message>
        <source>Vehicle label</source>
        <translation>车辆标签</translation>
    </message>
    <message>
        <source>Show or hide the vehicle&apos;s text box</source>
        <translation>显示或隐藏车辆的文字框</translation>
    </message>
    <message>
        <source>Full screen</source>
        <translation>全屏</translation>
    </message>
    <message>
        <source>The map alone on the screen (F11; F11 again to come back)</source>
        <translation>地图全屏显示（F11；再按 F11 返回）</translation>
    </message>
    <message>
        <source>⚠ Not the vehicle&apos;s map: the vehicle reports “{reported}”, the map shown is “{opened}”. Positions and point ids may not match.</source>
        <translation>⚠ 不是车辆的地图：车辆报告的地图是“{reported}”，当前显示的是“{opened}”。位置和点 ID 可能不一致。</translation>
    </message>
    <message>
        <source>{d:.3f} m · {deg:.1f}° ({rad:.4f} rad)</source>
        <translation>{d:.3f} 米 · {deg:.1f}°（{rad:.4f} rad）</translation>
    </message>
    <message>
        <source>Measure: {text}</source>
        <translation>测量：{text}</translation>
    </message>
</context>
<context>
    <name>MapFleet</name>
    <message>
        <source>Watch profile</source>
        <extracomment>key prefix of the simulator fleet&apos;s vehicles 2..N (stored profile keys always hold a &quot;/&quot;)</extracomment>
        <translation>查看配置</translation>
    </message>
    <message>
        <source>Stop watching</source>
        <translation>停止查看</translation>
    </message>
    <message>
        <source>(no other profile)</source>
        <translation>（没有其他配置）</translation>
    </message>
    <message>
        <source>All</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>(none watched)</source>
        <translation>（未查看任何车辆）</translation>
    </message>
</context>
<context>
    <name>MapIntegration</name>
    <message>
        <source>Point {0} already ends the order</source>
        <extracomment>0xAF push interval asked for (ms) and the subscription&apos;s duration (ms; the session renews it at 60 %). A short duration means a crashed tool stops the pushes soon. no push for this long (s) after subscribing or since the last one: poll instead polling period (ms) when there are no pushes: 0x17 + 0x1D each time (2.5 Hz) 0x1D period (ms) alongside the pushes, for the route how often (ms) the push watchdog looks</extracomment>
        <translation>点 {0} 已是路径拼接的终点</translation>
    </message>
    <message>
        <source>Order: point {0} added ({1} points) — press Send to send it</source>
        <translation>路径拼接：已添加点 {0}（共 {1} 个点）— 按“发送”发出</translation>
    </message>
    <message>
        <source>Navigate to point {0} filled in — press Send to send it</source>
        <translation>已填入导航到点 {0} — 按“发送”发出</translation>
    </message>
    <message>
        <source>Specified path {0} → {1} ({2} points) filled in — press Send to send it</source>
        <translation>已填入指定路径 {0} → {1}（共 {2} 个点）— 按“发送”发出</translation>
    </message>
    <message>
        <source>Relocation to x {0:.3f} y {1:.3f} m, {2:.1f}° filled in — press Send to send it</source>
        <translation>已填入重定位到 x {0:.3f} y {1:.3f} m，{2:.1f}° — 按“发送”发出</translation>
    </message>
    <message>
        <source>Navigate to x {0:.3f} y {1:.3f} m on path {2} → {3} filled in — press Send to send it</source>
        <translation>已填入导航到路径 {2} → {3} 上的 x {0:.3f} y {1:.3f} m — 按“发送”发出</translation>
    </message>
</context>
<context>
    <name>MapLayers</name>
    <message>
        <source>LandMark</source>
        <translation>普通点</translation>
    </message>
    <message>
        <source>ChargePoint</source>
        <translation>充电点</translation>
    </message>
    <message>
        <source>HomePoint</source>
        <translation>停靠点</translation>
    </message>
    <message>
        <source>ReturnPoint</source>
        <translation>返回点</translation>
    </message>
    <message>
        <source>Other points</source>
        <translation>其他点</translation>
    </message>
    <message>
        <source>Work areas (divide)</source>
        <translation>工作区域（divide）</translation>
    </message>
    <message>
        <source>Traffic areas</source>
        <translation>交通管制区域</translation>
    </message>
    <message>
        <source>Resource request areas</source>
        <translation>资源申请区域</translation>
    </message>
    <message>
        <source>Sensor override areas (advanced)</source>
        <translation>传感器设置区域（advanced）</translation>
    </message>
    <message>
        <source>Maintenance areas (examine)</source>
        <translation>检修区域（examine）</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>点</translation>
    </message>
    <message>
        <source>Point labels</source>
        <translation>点标签</translation>
    </message>
    <message>
        <source>Paths</source>
        <translation>路径</translation>
    </message>
    <message>
        <source>Drivable paths</source>
        <translation>可行驶路径</translation>
    </message>
    <message>
        <source>Forbidden paths</source>
        <translation>禁行路径</translation>
    </message>
    <message>
        <source>Direction arrows</source>
        <translation>方向箭头</translation>
    </message>
    <message>
        <source>Areas</source>
        <translation>区域</translation>
    </message>
    <message>
        <source>Vehicles</source>
        <translation>车辆</translation>
    </message>
    <message>
        <source>Trails (30 s)</source>
        <translation>轨迹（30 s）</translation>
    </message>
    <message>
        <source>Active routes</source>
        <translation>当前路线</translation>
    </message>
    <message>
        <source>Picks (target, path, pose)</source>
        <translation>选取（目标点、路径、位姿）</translation>
    </message>
</context>
<context>
    <name>MapLoader</name>
    <message>
        <source>{0}: not enough memory to load this map</source>
        <translation>{0}：内存不足，无法加载此地图</translation>
    </message>
    <message>
        <source>{0}: cannot load the map: {1}</source>
        <translation>{0}：无法加载地图：{1}</translation>
    </message>
</context>
<context>
    <name>MapPanel</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop loading this map; the map shown stays</source>
        <translation>停止加载此地图；当前显示的地图保持不变</translation>
    </message>
    <message>
        <source>Reading the map file</source>
        <translation>正在读取地图文件</translation>
    </message>
    <message>
        <source>Loading {0}…</source>
        <translation>正在加载 {0}…</translation>
    </message>
    <message>
        <source>Loading {0} cancelled; the map shown is unchanged</source>
        <translation>已取消加载 {0}；当前显示的地图未改变</translation>
    </message>
    <message>
        <source>{0} (not found)</source>
        <translation>{0}（未找到）</translation>
    </message>
    <message>
        <source>{0}: the file is not there (any more)</source>
        <translation>{0}：文件不存在（已被移动或删除）</translation>
    </message>
    <message>
        <source>{n} entries could not be read</source>
        <translation>{n} 个条目无法读取</translation>
    </message>
    <message>
        <source>Open map…</source>
        <translation>打开地图…</translation>
    </message>
    <message>
        <source>Open a site map (.xmap); the arrow lists recent maps. A map file can also be dropped onto the canvas.</source>
        <translation>打开现场地图（.xmap）；箭头列出最近的地图。也可将地图文件拖放到画布上。</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>全图</translation>
    </message>
    <message>
        <source>Show the whole map</source>
        <translation>显示整张地图</translation>
    </message>
    <message>
        <source>Select</source>
        <translation>选择</translation>
    </message>
    <message>
        <source>Drag to pan, wheel or right-drag to zoom; click a point to see what it is</source>
        <translation>拖动平移，滚轮或右键拖动缩放；单击点可查看其信息</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标点</translation>
    </message>
    <message>
        <source>Click a point: navigation target (0x16 to a point; several clicks make a 0xAE order in click order). Shift-click adds to a path.</source>
        <translation>单击点：设为导航目标（0x16 导航到点；多次单击按单击顺序组成 0xAE 路径拼接）。按住 Shift 单击可加入路径。</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>路径</translation>
    </message>
    <message>
        <source>Click points in order: a specified path (0x16), routed over the map between the clicks</source>
        <translation>按顺序单击各点：组成指定路径（0x16），单击点之间按地图自动寻路</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>位姿</translation>
    </message>
    <message>
        <source>Press at the vehicle&apos;s position and drag towards its heading: relocation (0x14). The middle button still pans.</source>
        <translation>在车辆位置按下并朝车头方向拖动：重定位（0x14）。中键仍可平移。</translation>
    </message>
    <message>
        <source>Point on path</source>
        <translation>路径上的点</translation>
    </message>
    <message>
        <source>Click a path: the nearest spot on it, heading along the path (0x16 mode 1)</source>
        <translation>单击路径：取路径上最近的位置，朝向沿路径方向（0x16 模式 1）</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <source>Clear targets, path, pose and spot ({key}; Esc is STOP)</source>
        <translation>清除目标、路径、位姿和定点（{key}；Esc 为急停）</translation>
    </message>
    <message>
        <source>Vehicles</source>
        <translation>车辆</translation>
    </message>
    <message>
        <source>Watch other vehicles on the map (status only)</source>
        <translation>在地图上查看其他车辆（仅状态）</translation>
    </message>
    <message>
        <source>Find point: id or name</source>
        <translation>查找点：编号或名称</translation>
    </message>
    <message>
        <source>Find a point by its id or name; Enter centres the map on it</source>
        <translation>按编号或名称查找点；回车将地图居中到该点</translation>
    </message>
    <message>
        <source>Legend</source>
        <translation>图例</translation>
    </message>
    <message>
        <source>Show or hide the legend and layer switches</source>
        <translation>显示或隐藏图例和图层开关</translation>
    </message>
    <message>
        <source>Recent maps</source>
        <translation>最近的地图</translation>
    </message>
    <message>
        <source>no map</source>
        <translation>无地图</translation>
    </message>
    <message>
        <source>Open site map</source>
        <translation>打开现场地图</translation>
    </message>
    <message>
        <source>Site maps (*.xmap);;All files (*)</source>
        <translation>现场地图 (*.xmap);;所有文件 (*)</translation>
    </message>
    <message>
        <source>{0}: {1} points, {2} paths, {3} areas</source>
        <translation>{0}：{1} 个点，{2} 条路径，{3} 个区域</translation>
    </message>
    <message>
        <source>Clear list</source>
        <translation>清空列表</translation>
    </message>
    <message>
        <source>(no recent maps)</source>
        <translation>（没有最近的地图）</translation>
    </message>
    <message>
        <source>No point matches “{0}”</source>
        <translation>没有与“{0}”匹配的点</translation>
    </message>
</context>
<context>
    <name>MapView</name>
    <message>
        <source>Press at the position and drag towards the heading</source>
        <extracomment>pan; a click selects a point (no signal beyond hover) click a point → point_picked; shift-click extends a path click successive points → path_picked press at the position, drag towards the heading → pose_picked click a curve → point_on_path_picked</extracomment>
        <translation>在目标位置按下并朝车头方向拖动</translation>
    </message>
    <message>
        <source>No point here</source>
        <translation>此处没有点</translation>
    </message>
    <message>
        <source>No path here</source>
        <translation>此处没有路径</translation>
    </message>
    <message>
        <source>Drag further to give the heading</source>
        <translation>请拖动更远以确定朝向</translation>
    </message>
    <message>
        <source>Fit to map</source>
        <extracomment>the canvas key that clears targets, path, pose and spot (Esc is STOP everywhere) Layer keys for `MapView.set_layer_visible`; a group key (&quot;points&quot;, &quot;curves&quot;, &quot;areas&quot;) hides its members too. the drawing data of the map shown (`kctool.ui.map.prepared`), None before the first</extracomment>
        <translation>显示全图</translation>
    </message>
    <message>
        <source>Copy coordinates {0}</source>
        <translation>复制坐标 {0}</translation>
    </message>
    <message>
        <source>Clear picks</source>
        <translation>清除选取</translation>
    </message>
</context>
<context>
    <name>OrderEditor</name>
    <message>
        <source>point</source>
        <translation>路径点</translation>
    </message>
    <message>
        <source>path</source>
        <translation>路径</translation>
    </message>
    <message>
        <source>Action refused: {0}</source>
        <translation>动作被拒绝：{0}</translation>
    </message>
    <message>
        <source>Type point ids as numbers, e.g. 1, 5, 9</source>
        <translation>请以数字输入路径点编号，如 1, 5, 9</translation>
    </message>
    <message>
        <source>Cannot build the order: {0}</source>
        <translation>无法生成订单：{0}</translation>
    </message>
    <message>
        <source>Not sent: {0}</source>
        <translation>未下发：{0}</translation>
    </message>
    <message>
        <source>{0}: sent, waiting for the reply…</source>
        <translation>{0}：已下发，等待应答…</translation>
    </message>
    <message>
        <source>{0}: exec 0x{1:02X} {2} · {3:.0f} ms</source>
        <translation>{0}：执行码 0x{1:02X} {2} · {3:.0f} ms</translation>
    </message>
    <message>
        <source>Send order</source>
        <translation>下发订单</translation>
    </message>
    <message>
        <source>Order id</source>
        <extracomment>parameters the tool fills for the active order (instant-action types used inside an order) (order dict, default name) → saves a task preset; set by the app (`set_preset_saver`)</extracomment>
        <translation>订单ID</translation>
    </message>
    <message>
        <source>Task key</source>
        <translation>任务KEY</translation>
    </message>
    <message>
        <source>New order</source>
        <translation>新建订单</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>打开…</translation>
    </message>
    <message>
        <source>Save as preset…</source>
        <translation>保存为预设…</translation>
    </message>
    <message>
        <source>point ids, e.g. 1, 5, 9 — or pick targets on the map</source>
        <translation>路径点 ID，例如 1, 5, 9 — 或在地图上选取目标点</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>添加</translation>
    </message>
    <message>
        <source>Remove last</source>
        <translation>移除最后一个</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <source>Seq</source>
        <extracomment>a row&apos;s data: (kind &quot;point&quot; | &quot;path&quot;, sequence number, sent)</extracomment>
        <translation>序列号</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>动作</translation>
    </message>
    <message>
        <source>key</source>
        <translation>任务键</translation>
    </message>
    <message>
        <source>Actions of the selected point or path</source>
        <extracomment>the action types offered, in menu order</extracomment>
        <translation>所选路径点或路径的动作</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>动作</translation>
    </message>
    <message>
        <source>Execution</source>
        <translation>执行方式</translation>
    </message>
    <message>
        <source>Add action</source>
        <translation>添加动作</translation>
    </message>
    <message>
        <source>Remove action</source>
        <translation>移除动作</translation>
    </message>
    <message>
        <source>Extend order</source>
        <translation>追加订单</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>stop now</source>
        <translation>立即停止</translation>
    </message>
    <message>
        <source>Progress (0xAF)</source>
        <translation>进度（0xAF）</translation>
    </message>
    <message>
        <source>Follow (subscribe to 0xAF)</source>
        <translation>跟踪（订阅 0xAF）</translation>
    </message>
    <message>
        <source>AGV state</source>
        <translation>AGV 状态</translation>
    </message>
    <message>
        <source>Last passed</source>
        <translation>最后经过</translation>
    </message>
    <message>
        <source>To go</source>
        <translation>待执行</translation>
    </message>
    <message>
        <source>Action states</source>
        <translation>动作状态</translation>
    </message>
    <message>
        <source>Abnormal events</source>
        <translation>异常事件</translation>
    </message>
    <message>
        <source>Nothing to save: add points first</source>
        <translation>没有可保存的内容：请先添加路径点</translation>
    </message>
    <message>
        <source>Not saved: {0}</source>
        <translation>未保存：{0}</translation>
    </message>
    <message>
        <source>Saved {0}</source>
        <translation>已保存 {0}</translation>
    </message>
    <message>
        <source>Not loaded: {0}</source>
        <translation>未加载：{0}</translation>
    </message>
    <message>
        <source>Loaded {0}</source>
        <translation>已加载 {0}</translation>
    </message>
    <message>
        <source>order {0}</source>
        <translation>订单 {0}</translation>
    </message>
    <message>
        <source>{0}: no reply (timed out)</source>
        <translation>{0}：无应答（超时）</translation>
    </message>
    <message>
        <source>Cannot follow: {0}</source>
        <translation>无法跟踪：{0}</translation>
    </message>
    <message>
        <source>order {0} key {1}</source>
        <translation>订单 {0} 任务KEY {1}</translation>
    </message>
    <message>
        <source>no order</source>
        <translation>无订单</translation>
    </message>
    <message>
        <source>done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>point {0} (seq {1}) · path {2}</source>
        <translation>路径点 {0}（序号 {1}）· 路径 {2}</translation>
    </message>
    <message>
        <source>points {0} · paths {1}</source>
        <translation>路径点 {0} · 路径 {1}</translation>
    </message>
</context>
<context>
    <name>PacketDetail</name>
    <message>
        <source>Select a row to see its datagram decoded field by field.</source>
        <translation>选择一行，查看其报文的逐字段解析。</translation>
    </message>
    <message>
        <source>sent to {endpoint}</source>
        <translation>发往 {endpoint}</translation>
    </message>
    <message>
        <source>received from {endpoint}</source>
        <translation>收自 {endpoint}</translation>
    </message>
    <message>
        <source>from {endpoint}</source>
        <translation>来自 {endpoint}</translation>
    </message>
    <message>
        <source>sequence {seq}</source>
        <translation>序列号 {seq}</translation>
    </message>
    <message>
        <source>attempt {n}</source>
        <translation>第 {n} 次尝试</translation>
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
</context>
<context>
    <name>PlotActions</name>
    <message>
        <source>Save setup as preset…</source>
        <translation>将曲线设置保存为预设…</translation>
    </message>
    <message>
        <source>Load preset</source>
        <translation>加载预设</translation>
    </message>
    <message>
        <source>Delete preset</source>
        <translation>删除预设</translation>
    </message>
    <message>
        <source>XY source</source>
        <translation>XY 数据来源</translation>
    </message>
    <message>
        <source>XY samples…</source>
        <translation>XY 采样数…</translation>
    </message>
    <message>
        <source>Buffer size…</source>
        <translation>缓冲区大小…</translation>
    </message>
    <message>
        <source>Publish to PlotJuggler (UDP JSON)…</source>
        <translation>发布到 PlotJuggler（UDP JSON）…</translation>
    </message>
    <message>
        <source>Export the visible window</source>
        <translation>导出可见时间窗</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <source>{n} row(s) written to {path}</source>
        <translation>已写入 {n} 行到 {path}</translation>
    </message>
    <message>
        <source>Export the plot</source>
        <translation>导出曲线图</translation>
    </message>
    <message>
        <source>PNG (*.png)</source>
        <translation>PNG (*.png)</translation>
    </message>
    <message>
        <source>Plot written to {path}</source>
        <translation>曲线图已写入 {path}</translation>
    </message>
    <message>
        <source>Save plot preset</source>
        <translation>保存曲线预设</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Buffer size</source>
        <translation>缓冲区大小</translation>
    </message>
    <message>
        <source>Minutes kept per series at 20 samples a second</source>
        <translation>每条曲线保留的分钟数（按每秒 20 个采样）</translation>
    </message>
    <message>
        <source>XY samples</source>
        <translation>XY 采样数</translation>
    </message>
    <message>
        <source>Positions drawn in the XY trajectory</source>
        <translation>XY 轨迹中绘制的位置数</translation>
    </message>
    <message>
        <source>Publish to PlotJuggler</source>
        <translation>发布到 PlotJuggler</translation>
    </message>
    <message>
        <source>UDP port on 127.0.0.1 (0: off)</source>
        <translation>127.0.0.1 上的 UDP 端口（0：关闭）</translation>
    </message>
</context>
<context>
    <name>PlotCanvas</name>
    <message>
        <source>time (s, 0 = newest)</source>
        <translation>时间（秒，0 = 最新）</translation>
    </message>
</context>
<context>
    <name>PlotDock</name>
    <message>
        <source>Plot preset “{name}” saved</source>
        <extracomment>redraw period (ms): 20 frames a second at most, only when something changed the dock asks for this much height (px) when a series is plotted</extracomment>
        <translation>曲线预设“{name}”已保存</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>时间窗</translation>
    </message>
    <message>
        <source>{n} s</source>
        <translation>{n} 秒</translation>
    </message>
    <message>
        <source>{n} min</source>
        <translation>{n} 分钟</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Stop the plots moving; values keep recording</source>
        <translation>曲线停止滚动；数据继续记录</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清空</translation>
    </message>
    <message>
        <source>Drop every recorded sample; the series stay</source>
        <translation>清除所有已记录的采样；曲线保留</translation>
    </message>
    <message>
        <source>Autoscale</source>
        <translation>自动缩放</translation>
    </message>
    <message>
        <source>Fit the y axes to the visible values</source>
        <translation>按可见数据调整 y 轴范围</translation>
    </message>
    <message>
        <source>Stacked</source>
        <translation>堆叠</translation>
    </message>
    <message>
        <source>One plot, own axes</source>
        <translation>单图多轴</translation>
    </message>
    <message>
        <source>XY</source>
        <translation>XY</translation>
    </message>
    <message>
        <source>Trajectory of the last samples of x and y, with heading arrows</source>
        <translation>最近若干 x、y 采样的轨迹，带朝向箭头</translation>
    </message>
    <message>
        <source>Add field</source>
        <translation>添加字段</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Visible window as CSV…</source>
        <translation>可见时间窗导出为 CSV…</translation>
    </message>
    <message>
        <source>Plot as PNG…</source>
        <translation>曲线图导出为 PNG…</translation>
    </message>
    <message>
        <source>More</source>
        <translation>更多</translation>
    </message>
    <message>
        <source>Nothing plotted yet. Right-click a number in a reply, in the traffic log&apos;s detail or in the status strip and choose “Plot this field”, or use “Add field”.</source>
        <translation>尚未绘制曲线。在应答、通信日志详情或状态栏中右键单击数值，选择“绘制此字段”，或使用“添加字段”。</translation>
    </message>
    <message>
        <source>Paused: values keep recording</source>
        <translation>已暂停：数据继续记录</translation>
    </message>
    <message>
        <source>Remove from the plot</source>
        <translation>从曲线中移除</translation>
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
        <source>Append to checklist</source>
        <translation>追加到检查单</translation>
    </message>
    <message>
        <source>task</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>modified {when}</source>
        <translation>修改于 {when}</translation>
    </message>
    <message>
        <source>{n} file(s) could not be read</source>
        <translation>{n} 个文件无法读取</translation>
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
        <source>Saved task preset “{name}”</source>
        <translation>已保存任务预设“{name}”</translation>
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
    <message>
        <source>No task editor takes the preset “{name}”</source>
        <translation>没有任务编辑器能打开预设“{name}”</translation>
    </message>
    <message>
        <source>Loaded task preset “{name}”</source>
        <translation>已加载任务预设“{name}”</translation>
    </message>
</context>
<context>
    <name>ProblemList</name>
    <message>
        <source>{n} field(s) to fix before sending — click one to go to it:</source>
        <extracomment>at most this many lines; the rest are counted</extracomment>
        <translation>发送前需修正 {n} 个字段——点击可跳转：</translation>
    </message>
    <message>
        <source>… and {n} more</source>
        <translation>……另有 {n} 个</translation>
    </message>
</context>
<context>
    <name>RelayDialog</name>
    <message>
        <source>Relay session</source>
        <translation>中继会话</translation>
    </message>
    <message>
        <source>Listen on (dispatcher side)</source>
        <translation>监听地址（调度系统一侧）</translation>
    </message>
    <message>
        <source>Forward to (vehicle)</source>
        <translation>转发到（车辆）</translation>
    </message>
    <message>
        <source>Stop relay</source>
        <translation>停止中继</translation>
    </message>
    <message>
        <source>Start relay</source>
        <translation>开始中继</translation>
    </message>
    <message>
        <source>Listen on</source>
        <translation>监听地址</translation>
    </message>
    <message>
        <source>Forward to</source>
        <translation>转发到</translation>
    </message>
    <message>
        <source>{what}: “{text}” is not HOST:PORT</source>
        <translation>{what}：“{text}”不是 主机:端口 格式</translation>
    </message>
    <message>
        <source>Relaying {a} ⇄ {b}</source>
        <translation>正在中继 {a} ⇄ {b}</translation>
    </message>
    <message>
        <source>dispatcher</source>
        <translation>调度系统</translation>
    </message>
    <message>
        <source>vehicle</source>
        <translation>车辆</translation>
    </message>
    <message>
        <source>requests faster than 50 ms</source>
        <translation>请求间隔小于 50 ms</translation>
    </message>
    <message>
        <source>sequence number reused while open</source>
        <translation>序列号在交互未完成时被重复使用</translation>
    </message>
    <message>
        <source>reply not waited for</source>
        <translation>未等待应答</translation>
    </message>
    <message>
        <source>subscription not renewed before expiry</source>
        <translation>订阅到期前未续订</translation>
    </message>
    <message>
        <source>order sequence does not continue</source>
        <translation>订单序列号不连续</translation>
    </message>
    <message>
        <source>data_length mismatch</source>
        <translation>data_length 不符</translation>
    </message>
    <message>
        <source>reply to no request</source>
        <translation>无对应请求的应答</translation>
    </message>
    <message>
        <source>[{side}] {rule}: {detail}</source>
        <translation>[{side}] {rule}：{detail}</translation>
    </message>
</context>
<context>
    <name>ReplayWindow</name>
    <message>
        <source>Replay: {name}</source>
        <translation>回放：{name}</translation>
    </message>
    <message>
        <source>1×</source>
        <translation>1×</translation>
    </message>
    <message>
        <source>5×</source>
        <translation>5×</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最快</translation>
    </message>
    <message>
        <source>Replay speed against the recorded times</source>
        <translation>相对于记录时间的回放速度</translation>
    </message>
    <message>
        <source>Drag to jump in the recording; what lies before is skipped</source>
        <translation>拖动以在记录中跳转；之前的内容将被跳过</translation>
    </message>
    <message>
        <source>{n} of {total} datagrams replayed</source>
        <translation>已回放 {n} / {total} 个数据报</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>播放</translation>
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
    <message>
        <source>Copy value</source>
        <translation>复制值</translation>
    </message>
    <message>
        <source>Plot this field</source>
        <translation>绘制此字段</translation>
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
    <name>SimulatorControl</name>
    <message>
        <source>Simulator not started: {why}</source>
        <extracomment>how many vehicles the simulator can run at once</extracomment>
        <translation>仿真器未启动：{why}</translation>
    </message>
    <message>
        <source>Simulator running on {addrs} with map {map}</source>
        <translation>仿真器运行于 {addrs}，地图 {map}</translation>
    </message>
    <message>
        <source> ({n} vehicles)</source>
        <translation>（{n} 台车辆）</translation>
    </message>
    <message>
        <source>Simulator stopped</source>
        <translation>仿真器已停止</translation>
    </message>
</context>
<context>
    <name>SimulatorDialog</name>
    <message>
        <source>Built-in simulator</source>
        <translation>内置仿真器</translation>
    </message>
    <message>
        <source>demo warehouse (bundled)</source>
        <translation>演示仓库（内置）</translation>
    </message>
    <message>
        <source>Authorisation code</source>
        <translation>协议授权码</translation>
    </message>
    <message>
        <source>Authorisation code: {why}</source>
        <translation>协议授权码：{why}</translation>
    </message>
    <message>
        <source>not hex digits</source>
        <translation>不是十六进制数字</translation>
    </message>
    <message>
        <source>{n} bytes; the code is 16 (32 hex digits)</source>
        <translation>{n} 字节；授权码为 16 字节（32 个十六进制数字）</translation>
    </message>
    <message>
        <source>Accept any authorisation code (replies repeat it)</source>
        <translation>接受任意授权码（应答中回送该授权码）</translation>
    </message>
    <message>
        <source>The authorisation code the simulator expects (32 hex digits); empty: the spec&apos;s example code. The simulator profile&apos;s code must be the same, unless any code is accepted.</source>
        <translation>仿真器要求的协议授权码（32 个十六进制数字）；留空：协议示例中的授权码。仿真器连接配置中的授权码必须与之相同，除非接受任意授权码。</translation>
    </message>
    <message>
        <source>Start ready (automatic mode, position confirmed)</source>
        <translation>启动即就绪（自动模式，位置已确认）</translation>
    </message>
    <message>
        <source>Simulated seconds per real second (motion, battery, actions)</source>
        <translation>每实际秒对应的仿真秒数（运动、电池、动作）</translation>
    </message>
    <message>
        <source>Listen on 17800 / 17804 (else free ports)</source>
        <translation>监听 17800 / 17804（否则使用空闲端口）</translation>
    </message>
    <message>
        <source>Vehicles on the map, each on its own start point and ports; vehicle 1 is the simulator profile&apos;s, the others are watched on the map (status only)</source>
        <translation>地图上的车辆，各有自己的起点和端口；1 号车属于仿真器配置，其他车辆在地图上查看（仅状态）</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>地图</translation>
    </message>
    <message>
        <source>Time scale</source>
        <translation>时间倍率</translation>
    </message>
    <message>
        <source>Vehicles</source>
        <translation>车辆</translation>
    </message>
    <message>
        <source>Faults (applied at once)</source>
        <translation>故障注入（立即生效）</translation>
    </message>
    <message>
        <source>Drop replies</source>
        <translation>丢弃应答</translation>
    </message>
    <message>
        <source>Delay replies</source>
        <translation>延迟应答</translation>
    </message>
    <message>
        <source>Duplicate replies</source>
        <translation>重复应答</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Raise</source>
        <translation>触发</translation>
    </message>
    <message>
        <source>Clear all</source>
        <translation>全部清除</translation>
    </message>
    <message>
        <source>Events (0xAF)</source>
        <translation>事件（0xAF）</translation>
    </message>
    <message>
        <source>Simulator map</source>
        <translation>仿真器地图</translation>
    </message>
    <message>
        <source>Maps (*.xmap *.xml);;All files (*)</source>
        <translation>地图 (*.xmap *.xml);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>重启</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>启动</translation>
    </message>
    <message>
        <source>Stopped.</source>
        <translation>已停止。</translation>
    </message>
    <message>
        <source>Running on {addrs} · map {map}</source>
        <translation>运行于 {addrs} · 地图 {map}</translation>
    </message>
</context>
<context>
    <name>SimulatorMenu</name>
    <message>
        <source>&amp;Simulator</source>
        <translation>仿真器(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Restart simulator</source>
        <translation>重启仿真器(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Start simulator</source>
        <translation>启动仿真器(&amp;S)</translation>
    </message>
    <message>
        <source>S&amp;top simulator</source>
        <translation>停止仿真器(&amp;T)</translation>
    </message>
    <message>
        <source>Make &amp;ready (automatic, localised)</source>
        <translation>设为就绪（自动模式，已定位）(&amp;R)</translation>
    </message>
    <message>
        <source>Simulator &amp;settings…</source>
        <translation>仿真器设置(&amp;S)…</translation>
    </message>
</context>
<context>
    <name>StartFiles</name>
    <message>
        <source>{n} setting(s) could not be read: {first}</source>
        <extracomment>the settings key of the folders saved into, a JSON list (declared in kctool.ui.settings) the folders remembered, most recent first</extracomment>
        <translation>{n} 项设置无法读取：{first}</translation>
    </message>
</context>
<context>
    <name>StatusStrip</name>
    <message>
        <source>Mode: {v}</source>
        <extracomment>how often the age is refreshed (ms), how long a new error flashes (ms) and how fast</extracomment>
        <translation>模式：{v}</translation>
    </message>
    <message>
        <source>Localisation: {v}</source>
        <translation>定位：{v}</translation>
    </message>
    <message>
        <source>point {id}</source>
        <translation>点 {id}</translation>
    </message>
    <message>
        <source>Task: {v}</source>
        <translation>任务：{v}</translation>
    </message>
    <message>
        <source>Battery: {v}</source>
        <translation>电量：{v}</translation>
    </message>
    <message>
        <source>charging</source>
        <translation>充电中</translation>
    </message>
    <message>
        <source>low</source>
        <translation>电量低</translation>
    </message>
    <message>
        <source>Speed: {v}</source>
        <translation>速度：{v}</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>急停</translation>
    </message>
    <message>
        <source>blocked</source>
        <translation>被阻挡</translation>
    </message>
    <message>
        <source>not blocked</source>
        <translation>未阻挡</translation>
    </message>
    <message>
        <source>no status received yet</source>
        <translation>尚未收到状态</translation>
    </message>
    <message>
        <source>updated {s} s ago</source>
        <translation>{s} 秒前更新</translation>
    </message>
    <message>
        <source>stale</source>
        <translation>已过时</translation>
    </message>
    <message>
        <source>Greyed when the newest value is older than {s} s</source>
        <translation>最新数据超过 {s} 秒时显示为灰色</translation>
    </message>
    <message>
        <source>Poll</source>
        <translation>轮询</translation>
    </message>
    <message>
        <source>Ask 0x17 once a second; off: the strip only shows what the session receives anyway</source>
        <translation>每秒查询一次 0x17；关闭时状态栏只显示会话本来就收到的数据</translation>
    </message>
    <message>
        <source>Error event from the vehicle (0xAF); see the Events dock</source>
        <translation>车辆上报的错误事件（0xAF）；详见“事件”面板</translation>
    </message>
    <message>
        <source>Plot this field</source>
        <translation>绘制此字段</translation>
    </message>
</context>
<context>
    <name>StopOutcome</name>
    <message>
        <source>laser navigation</source>
        <extracomment>the exec code a controller answers to a cancel when no navigation of that kind runs</extracomment>
        <translation>激光导航</translation>
    </message>
    <message>
        <source>QR task</source>
        <translation>二维码任务</translation>
    </message>
    <message>
        <source>magnetic task</source>
        <translation>磁导航任务</translation>
    </message>
    <message>
        <source>dispatch order</source>
        <translation>调度订单</translation>
    </message>
    <message>
        <source>STOP: check the vehicle — not every cancel was confirmed</source>
        <translation>急停：请检查车辆——并非所有取消都已确认</translation>
    </message>
    <message>
        <source>STOP: stopped {what}</source>
        <translation>急停：已停止{what}</translation>
    </message>
    <message>
        <source>Nothing to stop: no navigation task was running</source>
        <translation>无需停止：没有正在运行的导航任务</translation>
    </message>
    <message>
        <source>{cmd}: cancelled ({what})</source>
        <translation>{cmd}：已取消（{what}）</translation>
    </message>
    <message>
        <source>{cmd}: nothing to stop (no {what})</source>
        <translation>{cmd}：无需停止（无{what}）</translation>
    </message>
    <message>
        <source>{cmd}: refused, exec 0x{code:02X} {meaning}</source>
        <translation>{cmd}：被拒绝，执行码 0x{code:02X} {meaning}</translation>
    </message>
    <message>
        <source>{cmd}: no reply</source>
        <translation>{cmd}：无应答</translation>
    </message>
    <message>
        <source>{cmd}: not sent (cancelled)</source>
        <translation>{cmd}：未发送（已取消）</translation>
    </message>
</context>
<context>
    <name>SupportBundle</name>
    <message>
        <source>Create support bundle</source>
        <translation>创建支持包</translation>
    </message>
    <message>
        <source>Zip files (*.zip)</source>
        <translation>Zip 文件 (*.zip)</translation>
    </message>
    <message>
        <source>The support bundle could not be written: {error}</source>
        <translation>无法写入支持包：{error}</translation>
    </message>
    <message>
        <source>Support bundle written: {path}</source>
        <translation>支持包已写入：{path}</translation>
    </message>
    <message>
        <source>Create &amp;support bundle…</source>
        <translation>创建支持包(&amp;S)…</translation>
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
    <name>TaskEditor</name>
    <message>
        <source>packet %v/%m</source>
        <translation>数据包 %v/%m</translation>
    </message>
    <message>
        <source>packet {n}/{total} · segments {first}–{last}</source>
        <translation>数据包 {n}/{total} · 任务段 {first}–{last}</translation>
    </message>
    <message>
        <source>{segments} segment(s) · {packets} packet(s) · bytes per packet: {sizes}</source>
        <translation>{segments} 段 · {packets} 包 · 每包字节数: {sizes}</translation>
    </message>
    <message>
        <source>Store segment (存入任务段参数)</source>
        <extracomment>texts used through variables; the marks make lupdate extract them</extracomment>
        <translation>存入任务段参数</translation>
    </message>
    <message>
        <source>Update</source>
        <translation>修改</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>上移</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>下移</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>Send task</source>
        <translation>下发任务</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>启动任务</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Build from map</source>
        <translation>从地图生成</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>打开…</translation>
    </message>
    <message>
        <source>Import CSV…</source>
        <translation>导入 CSV…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <source>Task parameters</source>
        <translation>任务参数</translation>
    </message>
    <message>
        <source>Segments</source>
        <translation>任务段</translation>
    </message>
    <message>
        <source>Landmarks (segments)</source>
        <translation>路段</translation>
    </message>
    <message>
        <source>Tagmarks</source>
        <translation>标签</translation>
    </message>
    <message>
        <source>QR task</source>
        <translation>二维码任务</translation>
    </message>
    <message>
        <source>Magnetic task</source>
        <translation>磁导航任务</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>Task command</source>
        <translation>任务命令</translation>
    </message>
    <message>
        <source>{cmd}: {n} packet(s)…</source>
        <translation>{cmd}：{n} 个数据包…</translation>
    </message>
    <message>
        <source>{kind}: {segments} segment(s) in {packets} packet(s)</source>
        <translation>{kind}：{segments} 个任务段，分 {packets} 个数据包</translation>
    </message>
    <message>
        <source>packet {n}/{total}{at}, {segments} segment(s): sent</source>
        <translation>数据包 {n}/{total}{at}，{segments} 个任务段：已发送</translation>
    </message>
    <message>
        <source>packet {n}/{total}{at}, {segments} segment(s): acknowledged ({ms} ms)</source>
        <translation>数据包 {n}/{total}{at}，{segments} 个任务段：已确认（{ms} ms）</translation>
    </message>
    <message>
        <source>saved {path}</source>
        <extracomment>(command, body) that starts an uploaded task; None where the packets carry it (0xF7)</extracomment>
        <translation>已保存 {path}</translation>
    </message>
    <message>
        <source>loaded {path}</source>
        <translation>已加载 {path}</translation>
    </message>
    <message>
        <source>{n} segment(s) did not fit {cmd} and were left out</source>
        <translation>{n} 个任务段不适用于 {cmd}，已略去</translation>
    </message>
    <message>
        <source>built {n} segment(s) from map points {ids}</source>
        <translation>已由地图点 {ids} 生成 {n} 个任务段</translation>
    </message>
    <message>
        <source>no map is loaded</source>
        <translation>未加载地图</translation>
    </message>
    <message>
        <source>pick a path (or at least two targets) on the map first</source>
        <translation>请先在地图上选取一条路径（或至少两个目标点）</translation>
    </message>
    <message>
        <source>{path}: a {kind} task does not belong here</source>
        <translation>{path}：{kind}任务不属于此编辑器</translation>
    </message>
    <message>
        <source>packet {n} of {total} not sent: {why}; upload stopped</source>
        <translation>数据包 {n}/{total} 未下发：{why}；上传已停止</translation>
    </message>
</context>
<context>
    <name>TextEditor</name>
    <message>
        <source>ASCII text, up to {n} characters</source>
        <translation>ASCII 文本，最多 {n} 个字符</translation>
    </message>
    <message>
        <source>ASCII text</source>
        <translation>ASCII 文本</translation>
    </message>
</context>
<context>
    <name>TrafficLogDock</name>
    <message>
        <source>All directions</source>
        <translation>全部方向</translation>
    </message>
    <message>
        <source>→ Sent</source>
        <translation>→ 发送</translation>
    </message>
    <message>
        <source>← Received</source>
        <translation>← 接收</translation>
    </message>
    <message>
        <source>⚠ Anomalies</source>
        <translation>⚠ 异常</translation>
    </message>
    <message>
        <source>All commands</source>
        <translation>全部命令</translation>
    </message>
    <message>
        <source>Filter: text, endpoint, command or hex bytes…</source>
        <translation>筛选：文本、地址、命令或十六进制字节…</translation>
    </message>
    <message>
        <source>Matches the summary, the endpoint, the command&apos;s code and names, and the raw bytes as hex (&quot;17 00 1c&quot;)</source>
        <translation>匹配摘要、地址、命令码和命令名称，以及十六进制原始字节（&quot;17 00 1c&quot;）</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Stop adding rows (datagrams are still counted)</source>
        <translation>停止添加新行（报文仍会计数）</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清空</translation>
    </message>
    <message>
        <source>Remove every row</source>
        <translation>删除所有行</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>导出 CSV</translation>
    </message>
    <message>
        <source>All rows…</source>
        <translation>所有行…</translation>
    </message>
    <message>
        <source>Filtered rows…</source>
        <translation>筛选后的行…</translation>
    </message>
    <message>
        <source>Show background traffic</source>
        <translation>显示后台通信</translation>
    </message>
    <message>
        <source>The map&apos;s status polling, pushed status (0xAF/0xB0) and subscription renewals: hidden unless checked, counted in the status line</source>
        <translation>地图的状态轮询、推送的状态（0xAF/0xB0）和订阅续订：勾选后才显示，数量计入状态栏</translation>
    </message>
    <message>
        <source>Wall clock</source>
        <translation>时钟时间</translation>
    </message>
    <message>
        <source>Show the time of day with milliseconds instead of seconds since the first row</source>
        <translation>显示带毫秒的时刻，而不是自第一行起的秒数</translation>
    </message>
    <message>
        <source>Export traffic log</source>
        <translation>导出通信日志</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>Cannot write {path}: {error}</source>
        <translation>无法写入 {path}：{error}</translation>
    </message>
    <message>
        <source>{n} rows written to {name}</source>
        <translation>已将 {n} 行写入 {name}</translation>
    </message>
    <message>
        <source>{shown} of {rows} rows</source>
        <translation>{shown} / {rows} 行</translation>
    </message>
    <message>
        <source>{rows} rows</source>
        <translation>{rows} 行</translation>
    </message>
    <message>
        <source>{n} background hidden</source>
        <translation>已隐藏 {n} 条后台通信</translation>
    </message>
    <message>
        <source>{n} background</source>
        <translation>{n} 条后台通信</translation>
    </message>
    <message>
        <source>{n} oldest dropped</source>
        <translation>已丢弃最早的 {n} 行</translation>
    </message>
    <message>
        <source>paused: {n} not logged</source>
        <translation>已暂停：{n} 条未记录</translation>
    </message>
    <message>
        <source>{n} not logged while paused</source>
        <translation>暂停期间 {n} 条未记录</translation>
    </message>
</context>
<context>
    <name>TrafficLogModel</name>
    <message>
        <source>attempt {n}</source>
        <extracomment>the summary warmer works at most this long per tick (ms), every WARM_INTERVAL_MS: ≤ 10 % of a core</extracomment>
        <translation>第 {n} 次尝试</translation>
    </message>
    <message>
        <source>late reply (request {id} had timed out)</source>
        <translation>迟到的应答（请求 {id} 已超时）</translation>
    </message>
    <message>
        <source>duplicate reply (request {id} already answered)</source>
        <translation>重复的应答（请求 {id} 已应答）</translation>
    </message>
    <message>
        <source>unmatched reply: {reason}</source>
        <translation>无法匹配的应答：{reason}</translation>
    </message>
    <message>
        <source>bad datagram: {reason}</source>
        <translation>错误报文：{reason}</translation>
    </message>
    <message>
        <source>sent</source>
        <translation>发送</translation>
    </message>
    <message>
        <source>received</source>
        <translation>接收</translation>
    </message>
    <message>
        <source>anomaly</source>
        <translation>异常</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>Endpoint</source>
        <translation>地址</translation>
    </message>
    <message>
        <source>Seq</source>
        <translation>序列号</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>命令</translation>
    </message>
    <message>
        <source>Clock</source>
        <translation>时刻</translation>
    </message>
    <message>
        <source>Exec</source>
        <translation>执行码</translation>
    </message>
    <message>
        <source>RTT ms</source>
        <translation>往返 ms</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>摘要</translation>
    </message>
    <message>
        <source>Seconds since the first row (wall-clock time in each row&apos;s tooltip)</source>
        <translation>自第一行起的秒数（每行的提示中显示实际时间）</translation>
    </message>
    <message>
        <source>→ sent · ← received · ⚠ anomaly (late, duplicate or unmatched reply, bad datagram)</source>
        <translation>→ 发送 · ← 接收 · ⚠ 异常（迟到、重复或无法匹配的应答，错误报文）</translation>
    </message>
    <message>
        <source>The controller&apos;s address and port</source>
        <translation>控制器的地址和端口</translation>
    </message>
    <message>
        <source>Sequence number</source>
        <translation>序列号</translation>
    </message>
    <message>
        <source>Command code and name</source>
        <translation>命令码和名称</translation>
    </message>
    <message>
        <source>Execution code of a reply (green: success)</source>
        <translation>应答的执行码（绿色：成功）</translation>
    </message>
    <message>
        <source>Round-trip time of the reply that answered a request, in milliseconds</source>
        <translation>请求得到应答的往返时间，单位毫秒</translation>
    </message>
    <message>
        <source>The data area in one line</source>
        <translation>数据区（单行显示）</translation>
    </message>
</context>
<context>
    <name>Workbench</name>
    <message>
        <source>Repeat every</source>
        <extracomment>(code, body) -&gt; True for requests arming never gates (cancels); set by the controller</extracomment>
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
        <source>Request bytes</source>
        <translation>请求字节</translation>
    </message>
    <message>
        <source>The request as it will go on the wire: 16 bytes a row, or 8 where the pane is narrow</source>
        <translation>将要发出的请求报文：每行 16 字节，窗格较窄时每行 8 字节</translation>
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
    <message>
        <source>{first} (and {n} more invalid field(s))</source>
        <translation>{first}（另有 {n} 个无效字段）</translation>
    </message>
    <message>
        <source>Fix the field(s) listed above to send</source>
        <translation>请先修正上方列出的字段再发送</translation>
    </message>
</context>
<context>
    <name>Workspaces</name>
    <message>
        <source>Commands</source>
        <translation>命令</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>行驶</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>Traffic</source>
        <translation>通信</translation>
    </message>
    <message>
        <source>Checklists</source>
        <translation>检查单</translation>
    </message>
    <message>
        <source>Workspace “{name}” (Ctrl+{n}): its own dock layout; the connection and STOP are shared</source>
        <extracomment>docks added by other parts, and the workspace they belong to</extracomment>
        <translation>工作区“{name}”（Ctrl+{n}）：有自己的停靠布局；连接和急停共用</translation>
    </message>
</context>
<context>
    <name>kctool.checklists</name>
    <message>
        <source>aborted: {reason}</source>
        <extracomment>a poll keeps its first and this many last packets for the report the catalogue context of a run&apos;s messages (kctool_zh_CN.ts)</extracomment>
        <translation>已中止：{reason}</translation>
    </message>
    <message>
        <source>not run: {reason}</source>
        <translation>未运行：{reason}</translation>
    </message>
    <message>
        <source>variable ${{{name}}} has no value</source>
        <translation>变量 ${{{name}}} 没有值</translation>
    </message>
    <message>
        <source>cannot build the request: {error}</source>
        <translation>无法构造请求：{error}</translation>
    </message>
    <message>
        <source>waited {s} s</source>
        <translation>已等待 {s} 秒</translation>
    </message>
    <message>
        <source>expected {expected}, got {got}</source>
        <translation>期望 {expected}，实际为 {got}</translation>
    </message>
    <message>
        <source>met after {n} request(s)</source>
        <translation>{n} 次请求后满足条件</translation>
    </message>
    <message>
        <source>timed out after {s} s: no reply to any of {n} request(s)</source>
        <translation>{s} 秒后超时：{n} 次请求均无应答</translation>
    </message>
    <message>
        <source>timed out after {s} s ({n} request(s)); the last reply is checked</source>
        <translation>{s} 秒后超时（{n} 次请求）；已检查最后一次应答</translation>
    </message>
    <message>
        <source>no preset store to read presets from</source>
        <translation>没有可读取预设的预设库</translation>
    </message>
    <message>
        <source>its command is gone</source>
        <translation>其命令已不存在</translation>
    </message>
    <message>
        <source>preset {name} no longer fits the protocol: {why}</source>
        <translation>预设 {name} 已不符合协议：{why}</translation>
    </message>
    <message>
        <source>cancelled before a reply came</source>
        <translation>应答到达前已取消</translation>
    </message>
    <message>
        <source>no reply from {endpoint} within {ms} ms ({n} attempt(s))</source>
        <translation>{endpoint} 在 {ms} 毫秒内无应答（尝试 {n} 次）</translation>
    </message>
    <message>
        <source>refused: {reason}</source>
        <translation>被拒绝：{reason}</translation>
    </message>
    <message>
        <source>passed: {comment}</source>
        <translation>通过：{comment}</translation>
    </message>
    <message>
        <source>failed: {comment}</source>
        <translation>失败：{comment}</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>pending</source>
        <translation>待运行</translation>
    </message>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>skipped</source>
        <translation>已跳过</translation>
    </message>
    <message>
        <source>reply ({n} B)</source>
        <translation>应答（{n} 字节）</translation>
    </message>
    <message>
        <source>no reply</source>
        <translation>无应答</translation>
    </message>
    <message>
        <source>seq {n}</source>
        <translation>序列号 {n}</translation>
    </message>
    <message>
        <source>request ({n} B)</source>
        <translation>请求（{n} 字节）</translation>
    </message>
    <message>
        <source>{total} exchange(s); the first and the last {n} are shown.</source>
        <translation>共 {total} 次收发；显示第一次和最后 {n} 次。</translation>
    </message>
    <message>
        <source>sent</source>
        <translation>发送</translation>
    </message>
    <message>
        <source>value</source>
        <translation>值</translation>
    </message>
    <message>
        <source>expected</source>
        <translation>期望</translation>
    </message>
    <message>
        <source>got</source>
        <translation>实际</translation>
    </message>
    <message>
        <source>saved: {values}</source>
        <translation>已保存：{values}</translation>
    </message>
    <message>
        <source>question: {text}</source>
        <translation>问题：{text}</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>不通过</translation>
    </message>
    <message>
        <source>answer: {verdict}</source>
        <translation>回答：{verdict}</translation>
    </message>
</context>
<context>
    <name>kctool.protocol</name>
    <message>
        <source>{cmd} {name}: the spec defines no data for this reply; got fields {fields}</source>
        <translation>{cmd} {name}：协议没有为此应答定义数据；却给出了字段 {fields}</translation>
    </message>
    <message>
        <source>{cmd} {name}: the spec defines no data for this request; got fields {fields}</source>
        <translation>{cmd} {name}：协议没有为此请求定义数据；却给出了字段 {fields}</translation>
    </message>
    <message>
        <source>{cmd} {name}: the data area would be {n} bytes; the protocol allows at most {max} (header field data_length, spec §3.1)</source>
        <translation>{cmd} {name}：数据区将为 {n} 字节；协议最多允许 {max} 字节（报头字段 data_length，规范 §3.1）</translation>
    </message>
    <message>
        <source>info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>{path}: expected a number, got {value!r}</source>
        <translation>{path}：应为数字，实际为 {value!r}</translation>
    </message>
    <message>
        <source>{path}: {value!r} does not fit a FLOAT (32-bit)</source>
        <translation>{path}：{value!r} 超出 FLOAT（32 位）的表示范围</translation>
    </message>
    <message>
        <source>{path}: expected an integer, got {value!r}</source>
        <translation>{path}：应为整数，实际为 {value!r}</translation>
    </message>
    <message>
        <source>{path}: {value!r} is out of range {range}{unit}</source>
        <translation>{path}：{value!r} 超出范围 {range}{unit}</translation>
    </message>
    <message>
        <source>{path}: {value!r} is not one of its codes: {allowed}</source>
        <translation>{path}：{value!r} 不是允许的代码之一：{allowed}</translation>
    </message>
    <message>
        <source>{path}: {value!r} is not hex bytes</source>
        <translation>{path}：{value!r} 不是十六进制字节</translation>
    </message>
    <message>
        <source>{path}: expected bytes, got {value!r}</source>
        <translation>{path}：应为字节，实际为 {value!r}</translation>
    </message>
    <message>
        <source>{path}: {n} bytes given, the field takes exactly {size}</source>
        <translation>{path}：给出了 {n} 字节，该字段必须正好为 {size} 字节</translation>
    </message>
    <message>
        <source>{path}: {n} bytes given, the field takes at most {size}</source>
        <translation>{path}：给出了 {n} 字节，该字段最多 {size} 字节</translation>
    </message>
    <message>
        <source>{path}: values do not fit the layout</source>
        <extracomment>keys in wire order, so decoded dicts read like the spec&apos;s tables generated fast paths (None where switched off or not applicable): a decoder into the struct&apos;s dict, a whole-struct value builder, (checked, unchecked) packers taking the struct&apos;s mapping or exactly the chunk&apos;s fields (see fastpath.chunk_packer)</extracomment>
        <translation>{path}：数值与布局不符</translation>
    </message>
    <message>
        <source>{path}: expected a mapping of fields ({title}), got {value!r}</source>
        <extracomment>values used where a field is not given and something depends on it: variant keys (they choose a layout) and tables that must hold at least one element (checked, unchecked) whole-struct packers for single-chunk structs (see _compile) (buf, pos, base, diags, prefix) -&gt; dict for single-chunk structs without bits/lists (checked, unchecked) whole-struct encoders value -&gt; bytes | None, for structs of chunks and tables of fixed elements (see fastpath.struct_packer); None elsewhere</extracomment>
        <translation>{path}：应为字段映射（{title}），实际为 {value!r}</translation>
    </message>
    <message>
        <source>{path}: no such field in {title}; known fields: {known}</source>
        <translation>{path}：{title} 中没有此字段；已知字段：{known}</translation>
    </message>
    <message>
        <source>{path}: expected a list, got {value!r}</source>
        <translation>{path}：应为列表，实际为 {value!r}</translation>
    </message>
    <message>
        <source>{path}: {n} entries given, at most {limit} allowed</source>
        <translation>{path}：给出了 {n} 项，最多允许 {limit} 项</translation>
    </message>
    <message>
        <source>{path}: {n} entries given, at least {min} required</source>
        <translation>{path}：给出了 {n} 项，至少需要 {min} 项</translation>
    </message>
    <message>
        <source>{path}: {n} entries do not fit {capacity} slots</source>
        <translation>{path}：{n} 项放不进 {capacity} 个槽位</translation>
    </message>
    <message>
        <source>{path}: size {size} does not fit {type}</source>
        <translation>{path}：大小 {size} 超出 {type} 的范围</translation>
    </message>
    <message>
        <source>{path}: expected text, got {value!r}</source>
        <translation>{path}：应为文本，实际为 {value!r}</translation>
    </message>
    <message>
        <source>{path}: {value!r} is not ASCII (the protocol sends ASCII only)</source>
        <translation>{path}：{value!r} 不是 ASCII（协议只传输 ASCII）</translation>
    </message>
    <message>
        <source>{path}: {value!r} is {n} bytes; the field holds {size}</source>
        <translation>{path}：{value!r} 为 {n} 字节；该字段只能容纳 {size} 字节</translation>
    </message>
    <message>
        <source>{path}: expected a mapping of bit fields, got {value!r}</source>
        <translation>{path}：应为位域映射，实际为 {value!r}</translation>
    </message>
    <message>
        <source>{path}: unknown bit field {name!r}; known: {known}</source>
        <translation>{path}：未知位域 {name!r}；已知位域：{known}</translation>
    </message>
    <message>
        <source>{path}: {value!r} does not fit {n} bit(s)</source>
        <translation>{path}：{value!r} 超出 {n} 位的范围</translation>
    </message>
</context>
<context>
    <name>kctool.relay</name>
    <message>
        <source>{packet} {gap} after the previous request to {dst}; the controller needs at least {min}</source>
        <extracomment>a request still waits for its reply for this long (s); after it the dispatcher may go on the catalogue context of the findings&apos; sentences (kctool_zh_CN.ts)</extracomment>
        <translation>{packet} 距上一条发往 {dst} 的请求仅 {gap}；控制器要求至少间隔 {min}</translation>
    </message>
    <message>
        <source>{packet} reuses sequence {seq} of {prev} sent {gap} earlier and not answered yet</source>
        <translation>{packet} 重复使用了 {gap} 前发送、尚未应答的 {prev} 的序列号 {seq}</translation>
    </message>
    <message>
        <source>{packet} sent {gap} after seq={seq} (0x{code:02X}) without waiting for its reply</source>
        <translation>{packet} 在 seq={seq}（0x{code:02X}）之后 {gap} 发出，未等待其应答</translation>
    </message>
    <message>
        <source>task key {key} of order {order} does not follow {last}</source>
        <translation>订单 {order} 的任务键 {key} 没有接续 {last}</translation>
    </message>
    <message>
        <source>task key {key} of order {order} starts at sequence {first}; the last one ended at {last}</source>
        <translation>订单 {order} 的任务键 {key} 从序号 {first} 开始；上一个结束于 {last}</translation>
    </message>
    <message>
        <source>new order {order} starts at sequence {first}, not 0</source>
        <translation>新订单 {order} 从序号 {first} 开始，而不是 0</translation>
    </message>
    <message>
        <source>order {order} task key {key}: sequence numbers {seqs} are not consecutive</source>
        <translation>订单 {order} 任务键 {key}：序号 {seqs} 不连续</translation>
    </message>
    <message>
        <source>{packet} answers no request from {dst}</source>
        <translation>{packet} 不是对来自 {dst} 的任何请求的应答</translation>
    </message>
    <message>
        <source>0x{code:02X} subscription uuid={uuid!r} from {src} ran out {late} before a renewal (sent at seq={seq})</source>
        <translation>来自 {src} 的 0x{code:02X} 订阅 uuid={uuid!r} 已过期 {late} 仍未续订（发送于 seq={seq}）</translation>
    </message>
</context>
<context>
    <name>kctool.tasks</name>
    <message>
        <source>segment {n}</source>
        <extracomment>the catalogue context of the task tools&apos; messages (kctool_zh_CN.ts)</extracomment>
        <translation>任务段 {n}</translation>
    </message>
    <message>
        <source>landmark {n}</source>
        <translation>路段 {n}</translation>
    </message>
    <message>
        <source>tagmark {n}</source>
        <translation>标签 {n}</translation>
    </message>
    <message>
        <source>task</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>{severity}: {where}: {message}</source>
        <translation>{severity}：{where}：{message}</translation>
    </message>
    <message>
        <source>the task is a {kind} task, not {expected}</source>
        <translation>该任务是 {kind} 任务，不是 {expected}</translation>
    </message>
    <message>
        <source>&apos;{name}&apos; is derived from the segments; the value given ({value!r}) is not sent</source>
        <translation>“{name}”由任务段推算得出；给定的值（{value!r}）不会发送</translation>
    </message>
    <message>
        <source>{kind} has no task parameter &apos;{name}&apos;; it takes {known}</source>
        <translation>{kind} 没有任务参数“{name}”；它的参数为 {known}</translation>
    </message>
    <message>
        <source>angle limit {value}° is set but the limit is not enabled; the controller ignores it</source>
        <translation>已设置角度限制 {value}°，但未启用限制；控制器会忽略它</translation>
    </message>
    <message>
        <source>the task has no segments; store at least one</source>
        <translation>任务没有任务段；请至少存入一段</translation>
    </message>
    <message>
        <source>{n} segments; {kind} takes at most {max} — use {long} for up to {long_max}</source>
        <translation>{n} 个任务段；{kind} 最多接受 {max} 段——最多 {long_max} 段请用 {long}</translation>
    </message>
    <message>
        <source>{n} segments; {kind} takes at most {max}</source>
        <translation>{n} 个任务段；{kind} 最多接受 {max} 段</translation>
    </message>
    <message>
        <source>same end tag {tag} and heading {heading} as segment {prev}: the vehicle will not run it (两条任务之间必须有不同的ID点或不同的角度) — change the tag or the heading, or delete it</source>
        <translation>与任务段 {prev} 的终点标签 {tag} 和角度 {heading} 相同：车辆不会执行它（两条任务之间必须有不同的ID点或不同的角度）——请修改标签或角度，或删除该段</translation>
    </message>
    <message>
        <source>the segment moves (dx/dy set) at speed 0 cm/s</source>
        <translation>该段有位移（已设 dx/dy），但速度为 0 cm/s</translation>
    </message>
    <message>
        <source>tag {tag} belongs to segment id {sid}, which is not in the task</source>
        <translation>标签 {tag} 属于路段 ID {sid}，但任务中没有该路段</translation>
    </message>
    <message>
        <source>segment id {sid} appears {n} times; tagmarks name segments by id, so their tags cannot be told apart</source>
        <translation>路段 ID {sid} 出现了 {n} 次；标签按 ID 指向路段，因此无法区分它们的标签</translation>
    </message>
    <message>
        <source>segment id {sid} has no tags; send its start and end tags</source>
        <translation>路段 ID {sid} 没有标签；请发送它的起点和终点标签</translation>
    </message>
    <message>
        <source>tag {tag} ends segment id {sid} and must be sent again for segment id {next} (a tag between two segments counts once for each, §7.1)</source>
        <translation>标签 {tag} 是路段 ID {sid} 的终点，必须为路段 ID {next} 再发送一次（两路段之间的标签对每个路段各算一次，§7.1）</translation>
    </message>
    <message>
        <source>segment id {sid} should start with tag {tag}, where segment id {prev} ends; its first tag is {first}</source>
        <translation>路段 ID {sid} 应从标签 {tag}（路段 ID {prev} 的终点）开始；它的第一个标签是 {first}</translation>
    </message>
    <message>
        <source>{kind} magnetic tasks are made of strip segments and tags, not QR hops; build them in the magnetic editor</source>
        <translation>{kind} 磁导航任务由磁条路段和标签组成，而不是二维码点间跳转；请在磁导航任务编辑器中创建</translation>
    </message>
    <message>
        <source>pick at least two points (a start and an end); got {n}</source>
        <translation>请至少选择两个点（起点和终点）；当前为 {n} 个</translation>
    </message>
    <message>
        <source>point {id} is not on the map</source>
        <translation>点 {id} 不在地图上</translation>
    </message>
    <message>
        <source>point {id} has no QR tag (qr_id 0); a QR segment must end on a tag</source>
        <translation>点 {id} 没有二维码标签（qr_id 为 0）；二维码任务段必须终止于标签</translation>
    </message>
    <message>
        <source>point {id} is picked twice in a row; a segment needs two different points</source>
        <translation>点 {id} 被连续选择了两次；一个任务段需要两个不同的点</translation>
    </message>
    <message>
        <source>no way from point {a} to point {b}: {error}</source>
        <translation>从点 {a} 到点 {b} 没有路径：{error}</translation>
    </message>
    <message>
        <source>curve {curve} has no speed and the map gives no default; pass default_speed (m/s)</source>
        <translation>曲线 {curve} 没有速度，地图也没有默认值；请给出 default_speed（m/s）</translation>
    </message>
    <message>
        <source>{kind}: the task has no landmarks (segments); store at least one</source>
        <extracomment>data-area bytes of each packet, header fields included (≤512 each)</extracomment>
        <translation>{kind}：任务没有路段；请至少存入一段</translation>
    </message>
    <message>
        <source>{kind}: the task has no segments; store at least one</source>
        <translation>{kind}：任务没有任务段；请至少存入一段</translation>
    </message>
    <message>
        <source>{kind}: {n} segments; the command takes at most {max} (use {long} for up to {long_max})</source>
        <translation>{kind}：{n} 个任务段；该命令最多接受 {max} 段（最多 {long_max} 段请用 {long}）</translation>
    </message>
    <message>
        <source>{kind}: {n} landmarks (segments); the command takes at most {max}</source>
        <translation>{kind}：{n} 个路段；该命令最多接受 {max} 段</translation>
    </message>
    <message>
        <source>{kind}: {n} segments; the command takes at most {max}</source>
        <translation>{kind}：{n} 个任务段；该命令最多接受 {max} 段</translation>
    </message>
    <message>
        <source>{kind}: {n} landmarks and {tags} tagmarks make {size} bytes; one packet holds at most {limit}</source>
        <translation>{kind}：{n} 个路段和 {tags} 个标签共 {size} 字节；一个数据包最多容纳 {limit} 字节</translation>
    </message>
    <message>
        <source>{kind}: segment {n} alone is {size} bytes with its actions; with the {fixed}-byte packet header it does not fit in {limit}</source>
        <translation>{kind}：任务段 {n} 连同其动作就有 {size} 字节；加上 {fixed} 字节的包头，超出了 {limit} 字节</translation>
    </message>
    <message>
        <source>tag {n}: {error}</source>
        <translation>标签 {n}：{error}</translation>
    </message>
    <message>
        <source>segment {n}: {error}</source>
        <translation>任务段 {n}：{error}</translation>
    </message>
    <message>
        <source>expected a mapping of field names to values, got {type}</source>
        <extracomment>counts and sizes the codec derives; accepted in a record (decoded packets carry them) and ignored</extracomment>
        <translation>应为字段名到值的映射，实际为 {type}</translation>
    </message>
    <message>
        <source>there is no segment {n} (the list holds {count})</source>
        <translation>没有任务段 {n}（列表中共有 {count} 段）</translation>
    </message>
    <message>
        <source>a segment is a mapping of field names to values, not {type}</source>
        <translation>任务段应为字段名到值的映射，而不是 {type}</translation>
    </message>
    <message>
        <source>packet {n} of {total}: {error}</source>
        <translation>数据包 {n}/{total}：{error}</translation>
    </message>
    <message>
        <source> ({where})</source>
        <extracomment>where the packet sits: &quot;offset 30&quot; (0xF5/0xF6), &quot;path sequence 2&quot; (0xF7), None otherwise</extracomment>
        <translation>（{where}）</translation>
    </message>
    <message>
        <source>nothing to upload: no packets</source>
        <extracomment>the task kind, or None for other commands (a list of 0xAE messages uploads the same way)</extracomment>
        <translation>没有可上传的内容：没有数据包</translation>
    </message>
    <message>
        <source>fault for packet {k}: the upload has packets 0..{last}</source>
        <translation>数据包 {k} 的故障设置无效：本次上传的数据包为 0..{last}</translation>
    </message>
    <message>
        <source>this upload is already {state}</source>
        <translation>本次上传已处于 {state} 状态</translation>
    </message>
    <message>
        <source>{packets} packet(s), {segments} segment(s) acknowledged</source>
        <translation>{packets} 个数据包、{segments} 个任务段已确认</translation>
    </message>
    <message>
        <source>packet {n} of {total}{at} refused: exec code 0x{code:02X} {meaning} ({meaning_zh}); upload stopped</source>
        <translation>数据包 {n}/{total}{at}被拒绝：执行码 0x{code:02X} {meaning}；上传已停止</translation>
    </message>
    <message>
        <source>packet {n} of {total}{at}: no reply within {ms} ms; upload stopped</source>
        <translation>数据包 {n}/{total}{at}：{ms} 毫秒内无应答；上传已停止</translation>
    </message>
    <message>
        <source>upload cancelled</source>
        <translation>上传已取消</translation>
    </message>
    <message>
        <source>upload cancelled after {done} of {total} packet(s)</source>
        <translation>上传已取消，已完成 {done}/{total} 个数据包</translation>
    </message>
    <message>
        <source>path sequence {n}</source>
        <translation>路径序号 {n}</translation>
    </message>
    <message>
        <source>offset {n}</source>
        <translation>偏移 {n}</translation>
    </message>
    <message>
        <source>line {n}</source>
        <translation>第 {n} 行</translation>
    </message>
    <message>
        <source>column {name!r}</source>
        <translation>列 {name!r}</translation>
    </message>
    <message>
        <source>{where}: {message}</source>
        <translation>{where}：{message}</translation>
    </message>
    <message>
        <source>order {order} key {key} ({points} points, {paths} paths): {why} — send fewer points now and the rest with OrderBuilder.extend</source>
        <extracomment>map curve driving direction → 0xAE path posture True when the first point repeats the previous key&apos;s last one (join rule)</extracomment>
        <translation>订单 {order} 任务键 {key}（{points} 个点，{paths} 条路径）：{why} — 请先下发较少的点，其余的再用追加下发</translation>
    </message>
    <message>
        <source>point {point} is not in order {order} key {key}</source>
        <translation>点 {point} 不在订单 {order} 任务键 {key} 中</translation>
    </message>
    <message>
        <source>there is no {what} {index} (this key has {count})</source>
        <translation>没有第 {index} 个{what}（此任务键共有 {count} 个）</translation>
    </message>
    <message>
        <source>order ids count up from 1</source>
        <translation>订单编号从 1 开始递增</translation>
    </message>
    <message>
        <source>there is no order to extend; start one with new_order</source>
        <extracomment>the keys sent for the active order, oldest first</extracomment>
        <translation>没有可追加的订单；请先新建订单</translation>
    </message>
    <message>
        <source>extend the order by at least one point</source>
        <translation>追加订单至少需要一个点</translation>
    </message>
    <message>
        <source>action 0x{code:02X}: {why}</source>
        <translation>动作 0x{code:02X}：{why}</translation>
    </message>
    <message>
        <source>no active order</source>
        <translation>没有进行中的订单</translation>
    </message>
    <message>
        <source>not a kctool task file (expected &quot;format&quot;: &quot;{format}&quot;)</source>
        <translation>不是 kctool 任务文件（应有 &quot;format&quot;: &quot;{format}&quot;）</translation>
    </message>
    <message>
        <source>bad format version {version!r}</source>
        <translation>格式版本 {version!r} 无效</translation>
    </message>
    <message>
        <source>format version {version} is newer than this kctool reads ({known}); update kctool</source>
        <translation>格式版本 {version} 比本 kctool 能读取的（{known}）更新；请升级 kctool</translation>
    </message>
    <message>
        <source>must be an object</source>
        <translation>必须是对象</translation>
    </message>
    <message>
        <source>{kind} has no task parameter {name!r}; it takes {names}</source>
        <translation>{kind} 没有任务参数 {name!r}；可用参数：{names}</translation>
    </message>
    <message>
        <source>must be a list</source>
        <translation>必须是列表</translation>
    </message>
    <message>
        <source>{kind} carries no {key}</source>
        <translation>{kind} 不含 {key}</translation>
    </message>
    <message>
        <source>not a kctool order file (expected &quot;format&quot;: &quot;{format}&quot;)</source>
        <translation>不是 kctool 订单文件（应有 &quot;format&quot;: &quot;{format}&quot;）</translation>
    </message>
    <message>
        <source>{name} must be a whole number of at least {low}, found {value!r}</source>
        <translation>{name} 必须是不小于 {low} 的整数，实际为 {value!r}</translation>
    </message>
    <message>
        <source>{name} must be a list of objects</source>
        <translation>{name} 必须是对象列表</translation>
    </message>
    <message>
        <source>an order needs at least one point</source>
        <translation>订单至少需要一个点</translation>
    </message>
    <message>
        <source>actions must be a list</source>
        <translation>actions 必须是列表</translation>
    </message>
    <message>
        <source>{points} points need {need} path ids between them, got {got}</source>
        <translation>{points} 个点之间需要 {need} 个路径编号，实际给了 {got} 个</translation>
    </message>
    <message>
        <source>without a map, give the path ids between the points (path_ids=)</source>
        <translation>没有地图时，请给出各点之间的路径编号</translation>
    </message>
    <message>
        <source>point {point} is not on the map</source>
        <translation>点 {point} 不在地图上</translation>
    </message>
    <message>
        <source>no route from point {a} to point {b}: {why}</source>
        <translation>从点 {a} 到点 {b} 没有路线：{why}</translation>
    </message>
    <message>
        <source>{kind} has no tag list</source>
        <translation>{kind} 没有标签列表</translation>
    </message>
    <message>
        <source>cannot read the file: {why}</source>
        <extracomment>version n → function turning a version-n document into version n+1 (none yet)</extracomment>
        <translation>无法读取文件：{why}</translation>
    </message>
    <message>
        <source>the file is neither UTF-8 nor GB18030 text</source>
        <translation>文件既不是 UTF-8 也不是 GB18030 文本</translation>
    </message>
    <message>
        <source>not valid CSV: {why}</source>
        <translation>不是有效的 CSV：{why}</translation>
    </message>
    <message>
        <source>the file is empty; the first row must name the columns</source>
        <translation>文件为空；第一行必须是列名</translation>
    </message>
    <message>
        <source>unknown column; known: {names}</source>
        <translation>未知列；已知列：{names}</translation>
    </message>
    <message>
        <source>names the same field as column {other!r}</source>
        <translation>与列 {other!r} 指向同一字段</translation>
    </message>
    <message>
        <source>{cells} cells but the header has {columns} columns (extra: {extra})</source>
        <translation>有 {cells} 个单元格，但表头只有 {columns} 列（多出：{extra}）</translation>
    </message>
    <message>
        <source>value {cell!r} under a column with no name</source>
        <translation>值 {cell!r} 位于没有列名的列下</translation>
    </message>
</context>
</TS>
