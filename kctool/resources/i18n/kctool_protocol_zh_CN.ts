<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>protocol</name>
    <message>
        <source>variables</source>
        <comment>变量操作服务</comment>
        <translation>变量操作服务</translation>
    </message>
    <message>
        <source>laser navigation</source>
        <comment>激光导航服务</comment>
        <translation>激光导航服务</translation>
    </message>
    <message>
        <source>QR-code navigation</source>
        <comment>二维码导航服务</comment>
        <translation>二维码导航服务</translation>
    </message>
    <message>
        <source>magnetic navigation</source>
        <comment>磁导航服务</comment>
        <translation>磁导航服务</translation>
    </message>
    <message>
        <source>dispatch navigation</source>
        <comment>调度导航</comment>
        <translation>调度导航</translation>
    </message>
    <message>
        <source>traffic resources</source>
        <comment>交通资源</comment>
        <translation>交通资源</translation>
    </message>
    <message>
        <source>authorisation code</source>
        <comment>协议授权码</comment>
        <translation>协议授权码</translation>
    </message>
    <message>
        <source>16 bytes from Kecong sales; a wrong code is answered with exec code 0xFF</source>
        <comment>联系科聪销售员获取</comment>
        <translation>联系科聪销售员获取</translation>
    </message>
    <message>
        <source>protocol version</source>
        <comment>协议版本号</comment>
        <translation>协议版本号</translation>
    </message>
    <message>
        <source>always 0x01</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>message type</source>
        <comment>报文类型</comment>
        <translation>报文类型</translation>
    </message>
    <message>
        <source>request</source>
        <comment>请求报文</comment>
        <translation>请求报文</translation>
    </message>
    <message>
        <source>reply</source>
        <comment>应答报文</comment>
        <translation>应答报文</translation>
    </message>
    <message>
        <source>sequence number</source>
        <comment>通信序列号</comment>
        <translation>通信序列号</translation>
    </message>
    <message>
        <source>+1 per request; the reply repeats the request's number</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>service code</source>
        <comment>服务码</comment>
        <translation>服务码</translation>
    </message>
    <message>
        <source>always 0x10</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>command code</source>
        <comment>命令码</comment>
        <translation>命令码</translation>
    </message>
    <message>
        <source>execution code</source>
        <comment>执行码</comment>
        <translation>执行码</translation>
    </message>
    <message>
        <source>set by the controller in replies; 0 in requests</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>success</source>
        <comment>成功执行</comment>
        <translation>成功执行</translation>
    </message>
    <message>
        <source>failed, reason unknown</source>
        <comment>执行失败，原因未知</comment>
        <translation>执行失败，原因未知</translation>
    </message>
    <message>
        <source>wrong service code</source>
        <comment>服务码错误</comment>
        <translation>服务码错误</translation>
    </message>
    <message>
        <source>wrong command code</source>
        <comment>命令码错误</comment>
        <translation>命令码错误</translation>
    </message>
    <message>
        <source>bad header</source>
        <comment>报文头部错误</comment>
        <translation>报文头部错误</translation>
    </message>
    <message>
        <source>bad length</source>
        <comment>报文长度错误</comment>
        <translation>报文长度错误</translation>
    </message>
    <message>
        <source>conflicts with the vehicle's current navigation state</source>
        <comment>与车辆当前导航状态冲突，无法执行</comment>
        <translation>与车辆当前导航状态冲突，无法执行</translation>
    </message>
    <message>
        <source>too many path points</source>
        <comment>路径点数量超过限制</comment>
        <translation>路径点数量超过限制</translation>
    </message>
    <message>
        <source>splice offset does not match</source>
        <comment>路径拼接偏移不匹配</comment>
        <translation>路径拼接偏移不匹配</translation>
    </message>
    <message>
        <source>splice path sequence number does not match</source>
        <comment>拼接路径序列号不匹配</comment>
        <translation>拼接路径序列号不匹配</translation>
    </message>
    <message>
        <source>splice task sequence number does not match</source>
        <comment>拼接任务序列号不匹配</comment>
        <translation>拼接任务序列号不匹配</translation>
    </message>
    <message>
        <source>spliced task exceeds the maximum segment count</source>
        <comment>任务拼接超过最大任务数</comment>
        <translation>任务拼接超过最大任务数</translation>
    </message>
    <message>
        <source>wrong protocol authorisation code</source>
        <comment>协议授权码错误</comment>
        <translation>协议授权码错误</translation>
    </message>
    <message>
        <source>reserved</source>
        <comment>保留</comment>
        <translation>保留</translation>
    </message>
    <message>
        <source>data length</source>
        <comment>报文数据区长度</comment>
        <translation>报文数据区长度</translation>
    </message>
    <message>
        <source>length of the data area; at most 512</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no event</source>
        <comment>无事件</comment>
        <translation>无事件</translation>
    </message>
    <message>
        <source>station position correction failed</source>
        <comment>站点位置校正失败</comment>
        <translation>站点位置校正失败</translation>
    </message>
    <message>
        <source>navigation signal lost</source>
        <comment>导航信号丢失</comment>
        <translation>导航信号丢失</translation>
    </message>
    <message>
        <source>landmark signal abnormal</source>
        <comment>地标信号异常</comment>
        <translation>地标信号异常</translation>
    </message>
    <message>
        <source>navigation sensor abnormal</source>
        <comment>导航传感器异常</comment>
        <translation>导航传感器异常</translation>
    </message>
    <message>
        <source>too many points in one task (QR)</source>
        <comment>单次任务点数过多</comment>
        <translation>单次任务点数过多</translation>
    </message>
    <message>
        <source>needs localisation on a code (QR)</source>
        <comment>需要在码上定位</comment>
        <translation>需要在码上定位</translation>
    </message>
    <message>
        <source>task download failed (QR)</source>
        <comment>任务下载失败</comment>
        <translation>任务下载失败</translation>
    </message>
    <message>
        <source>slowing for an obstacle (laser)</source>
        <comment>障碍物减速</comment>
        <translation>障碍物减速</translation>
    </message>
    <message>
        <source>IO board fault</source>
        <comment>IO板故障</comment>
        <translation>IO板故障</translation>
    </message>
    <message>
        <source>CANopen sensor error</source>
        <comment>CANopen传感器错误</comment>
        <translation>CANopen传感器错误</translation>
    </message>
    <message>
        <source>steering angle error</source>
        <comment>舵角错误</comment>
        <translation>舵角错误</translation>
    </message>
    <message>
        <source>servo fault</source>
        <comment>伺服故障</comment>
        <translation>伺服故障</translation>
    </message>
    <message>
        <source>network communication lost</source>
        <comment>网络通讯断开</comment>
        <translation>网络通讯断开</translation>
    </message>
    <message>
        <source>CAN communication fault</source>
        <comment>CAN通讯故障</comment>
        <translation>CAN通讯故障</translation>
    </message>
    <message>
        <source>steering hit limit</source>
        <comment>舵轮到达限位</comment>
        <translation>舵轮到达限位</translation>
    </message>
    <message>
        <source>wheel overheated</source>
        <comment>轮子过热</comment>
        <translation>轮子过热</translation>
    </message>
    <message>
        <source>hardware bumper enabled/disabled</source>
        <comment>硬件防撞使能/禁用</comment>
        <translation>硬件防撞使能/禁用</translation>
    </message>
    <message>
        <source>user emergency stop</source>
        <comment>用户急停</comment>
        <translation>用户急停</translation>
    </message>
    <message>
        <source>user pause</source>
        <comment>用户暂停</comment>
        <translation>用户暂停</translation>
    </message>
    <message>
        <source>hardware bumper collision</source>
        <comment>硬件防撞触发</comment>
        <translation>硬件防撞触发</translation>
    </message>
    <message>
        <source>software bumper collision</source>
        <comment>软件防撞触发</comment>
        <translation>软件防撞触发</translation>
    </message>
    <message>
        <source>console pause</source>
        <comment>控制台暂停</comment>
        <translation>控制台暂停</translation>
    </message>
    <message>
        <source>obstacle in a zone that cannot be switched</source>
        <comment>不可切换区域有障碍</comment>
        <translation>不可切换区域有障碍</translation>
    </message>
    <message>
        <source>stop button pressed</source>
        <comment>停止按钮按下</comment>
        <translation>停止按钮按下</translation>
    </message>
    <message>
        <source>non-contact safety relay fault</source>
        <comment>非接触安全继电器故障</comment>
        <translation>非接触安全继电器故障</translation>
    </message>
    <message>
        <source>non-contact safety: near-field emergency stop</source>
        <comment>非接触安全近场急停</comment>
        <translation>非接触安全近场急停</translation>
    </message>
    <message>
        <source>non-contact safety: mid-field stop</source>
        <comment>非接触安全中场停止</comment>
        <translation>非接触安全中场停止</translation>
    </message>
    <message>
        <source>non-contact safety: obstacle mode setting error</source>
        <comment>非接触安全避障模式设置错误</comment>
        <translation>非接触安全避障模式设置错误</translation>
    </message>
    <message>
        <source>non-contact safety: zone switching error</source>
        <comment>非接触安全区域切换错误</comment>
        <translation>非接触安全区域切换错误</translation>
    </message>
    <message>
        <source>wrong task</source>
        <comment>任务错误</comment>
        <translation>任务错误</translation>
    </message>
    <message>
        <source>task key sequence error</source>
        <comment>任务KEY序列错误</comment>
        <translation>任务KEY序列错误</translation>
    </message>
    <message>
        <source>task forcibly interrupted</source>
        <comment>任务被强制中断</comment>
        <translation>任务被强制中断</translation>
    </message>
    <message>
        <source>task junction point mismatch</source>
        <comment>任务衔接点不匹配</comment>
        <translation>任务衔接点不匹配</translation>
    </message>
    <message>
        <source>task cannot be executed</source>
        <comment>任务无法执行</comment>
        <translation>任务无法执行</translation>
    </message>
    <message>
        <source>point sequence error</source>
        <comment>点序列错误</comment>
        <translation>点序列错误</translation>
    </message>
    <message>
        <source>path sequence error</source>
        <comment>路径序列错误</comment>
        <translation>路径序列错误</translation>
    </message>
    <message>
        <source>resume-action sequence number error</source>
        <comment>恢复动作序列号错误</comment>
        <translation>恢复动作序列号错误</translation>
    </message>
    <message>
        <source>driving posture error on path</source>
        <comment>路径行驶姿态错误</comment>
        <translation>路径行驶姿态错误</translation>
    </message>
    <message>
        <source>task point unreachable</source>
        <comment>任务点不可达</comment>
        <translation>任务点不可达</translation>
    </message>
    <message>
        <source>map update error</source>
        <comment>地图更新错误</comment>
        <translation>地图更新错误</translation>
    </message>
    <message>
        <source>map not verified</source>
        <comment>地图未校验</comment>
        <translation>地图未校验</translation>
    </message>
    <message>
        <source>battery: total voltage high</source>
        <comment>电池：total voltage high</comment>
        <translation>电池：total voltage high</translation>
    </message>
    <message>
        <source>battery: total voltage low</source>
        <comment>电池：total voltage low</comment>
        <translation>电池：total voltage low</translation>
    </message>
    <message>
        <source>battery: cell voltage high</source>
        <comment>电池：cell voltage high</comment>
        <translation>电池：cell voltage high</translation>
    </message>
    <message>
        <source>battery: cell voltage low</source>
        <comment>电池：cell voltage low</comment>
        <translation>电池：cell voltage low</translation>
    </message>
    <message>
        <source>battery: cell imbalance</source>
        <comment>电池：cell imbalance</comment>
        <translation>电池：cell imbalance</translation>
    </message>
    <message>
        <source>battery: cell temperature imbalance</source>
        <comment>电池：cell temperature imbalance</comment>
        <translation>电池：cell temperature imbalance</translation>
    </message>
    <message>
        <source>battery: charge over-current</source>
        <comment>电池：charge over-current</comment>
        <translation>电池：charge over-current</translation>
    </message>
    <message>
        <source>battery: discharge over-current</source>
        <comment>电池：discharge over-current</comment>
        <translation>电池：discharge over-current</translation>
    </message>
    <message>
        <source>battery: discharge over-temperature</source>
        <comment>电池：discharge over-temperature</comment>
        <translation>电池：discharge over-temperature</translation>
    </message>
    <message>
        <source>battery: charge under-temperature</source>
        <comment>电池：charge under-temperature</comment>
        <translation>电池：charge under-temperature</translation>
    </message>
    <message>
        <source>battery: discharge under-temperature</source>
        <comment>电池：discharge under-temperature</comment>
        <translation>电池：discharge under-temperature</translation>
    </message>
    <message>
        <source>battery: SOC low</source>
        <comment>电池：SOC low</comment>
        <translation>电池：SOC low</translation>
    </message>
    <message>
        <source>battery: positive insulation fault</source>
        <comment>电池：positive insulation fault</comment>
        <translation>电池：positive insulation fault</translation>
    </message>
    <message>
        <source>battery: negative insulation fault</source>
        <comment>电池：negative insulation fault</comment>
        <translation>电池：negative insulation fault</translation>
    </message>
    <message>
        <source>battery: max cell voltage limit</source>
        <comment>电池：max cell voltage limit</comment>
        <translation>电池：max cell voltage limit</translation>
    </message>
    <message>
        <source>battery: min cell voltage limit</source>
        <comment>电池：min cell voltage limit</comment>
        <translation>电池：min cell voltage limit</translation>
    </message>
    <message>
        <source>battery: max cell temperature limit</source>
        <comment>电池：max cell temperature limit</comment>
        <translation>电池：max cell temperature limit</translation>
    </message>
    <message>
        <source>battery: BMS hardware fault</source>
        <comment>电池：BMS hardware fault</comment>
        <translation>电池：BMS hardware fault</translation>
    </message>
    <message>
        <source>navigation</source>
        <comment>导航</comment>
        <translation>导航</translation>
    </message>
    <message>
        <source>vehicle body</source>
        <comment>车体</comment>
        <translation>车体</translation>
    </message>
    <message>
        <source>safety</source>
        <comment>安全</comment>
        <translation>安全</translation>
    </message>
    <message>
        <source>task</source>
        <comment>任务</comment>
        <translation>任务</translation>
    </message>
    <message>
        <source>map</source>
        <comment>地图</comment>
        <translation>地图</translation>
    </message>
    <message>
        <source>battery</source>
        <comment>电池</comment>
        <translation>电池</translation>
    </message>
    <message>
        <source>user-defined</source>
        <comment>用户自定义</comment>
        <translation>用户自定义</translation>
    </message>
    <message>
        <source>undefined</source>
        <comment>未定义</comment>
        <translation>未定义</translation>
    </message>
    <message>
        <source>undefined execution code</source>
        <comment>未定义的执行码</comment>
        <translation>未定义的执行码</translation>
    </message>
    <message>
        <source>{kind} event 0x{code}</source>
        <comment>{kind}事件 0x{code}</comment>
        <translation>{kind}事件 0x{code}</translation>
    </message>
    <message>
        <source>write variable</source>
        <comment>写变量值</comment>
        <translation>写变量值</translation>
    </message>
    <message>
        <source>variable name</source>
        <comment>变量名</comment>
        <translation>变量名</translation>
    </message>
    <message>
        <source>variable name as configured in the controller, ASCII, at most 16 bytes</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>variable value</source>
        <comment>变量值</comment>
        <translation>变量值</translation>
    </message>
    <message>
        <source>the variable's bytes, little-endian; its size depends on its type</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>read variable</source>
        <comment>读变量值</comment>
        <translation>读变量值</translation>
    </message>
    <message>
        <source>read several variables</source>
        <comment>读多变量值</comment>
        <translation>读多变量值</translation>
    </message>
    <message>
        <source>variable count</source>
        <comment>变量数量</comment>
        <translation>变量数量</translation>
    </message>
    <message>
        <source>value id</source>
        <comment>变量序列号</comment>
        <translation>变量序列号</translation>
    </message>
    <message>
        <source>echoed in the reply so the caller can match it to this request</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>variables</source>
        <comment>变量</comment>
        <translation>变量</translation>
    </message>
    <message>
        <source>member count</source>
        <comment>变量成员数量</comment>
        <translation>变量成员数量</translation>
    </message>
    <message>
        <source>members</source>
        <comment>变量成员</comment>
        <translation>变量成员</translation>
    </message>
    <message>
        <source>member offset</source>
        <comment>变量成员偏移</comment>
        <translation>变量成员偏移</translation>
    </message>
    <message>
        <source>member length</source>
        <comment>变量成员长度</comment>
        <translation>变量成员长度</translation>
    </message>
    <message>
        <source>total length</source>
        <comment>应答数据总长度</comment>
        <translation>应答数据总长度</translation>
    </message>
    <message>
        <source>length of the whole data area (8 + values); 0 means the request was malformed</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>values</source>
        <comment>变量值</comment>
        <translation>变量值</translation>
    </message>
    <message>
        <source>each requested member, 4-byte aligned, packed in request order</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>write several variables</source>
        <comment>写多变量值</comment>
        <translation>写多变量值</translation>
    </message>
    <message>
        <source>member value</source>
        <comment>变量成员值</comment>
        <translation>变量成员值</translation>
    </message>
    <message>
        <source>switch manual/automatic</source>
        <comment>手自动切换</comment>
        <translation>手自动切换</translation>
    </message>
    <message>
        <source>mode</source>
        <comment>手自动切换</comment>
        <translation>手自动切换</translation>
    </message>
    <message>
        <source>manual allows relocation (0x14); automatic allows navigation</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>manual</source>
        <comment>切换至手动模式</comment>
        <translation>切换至手动模式</translation>
    </message>
    <message>
        <source>automatic</source>
        <comment>切换至自动模式</comment>
        <translation>切换至自动模式</translation>
    </message>
    <message>
        <source>relocate (manual)</source>
        <comment>机器人手动定位</comment>
        <translation>机器人手动定位</translation>
    </message>
    <message>
        <source>only in manual mode; confirm with 0x1F before navigating</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x</source>
        <comment>机器人坐标x</comment>
        <translation>机器人坐标x</translation>
    </message>
    <message>
        <source>y</source>
        <comment>机器人坐标y</comment>
        <translation>机器人坐标y</translation>
    </message>
    <message>
        <source>heading</source>
        <comment>机器人朝向角A</comment>
        <translation>机器人朝向角A</translation>
    </message>
    <message>
        <source>get position</source>
        <comment>获取机器人当前位置</comment>
        <translation>获取机器人当前位置</translation>
    </message>
    <message>
        <source>localisation confidence</source>
        <comment>定位置信度</comment>
        <translation>定位置信度</translation>
    </message>
    <message>
        <source>laser beams</source>
        <comment>总激光数量</comment>
        <translation>总激光数量</translation>
    </message>
    <message>
        <source>natural-feature localisation</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>valid beams</source>
        <comment>有效激光数量</comment>
        <translation>有效激光数量</translation>
    </message>
    <message>
        <source>matched beams</source>
        <comment>匹配到的有效激光数量</comment>
        <translation>匹配到的有效激光数量</translation>
    </message>
    <message>
        <source>matched reflectors</source>
        <comment>匹配到的反光柱数量</comment>
        <translation>匹配到的反光柱数量</translation>
    </message>
    <message>
        <source>reflector localisation</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current point id</source>
        <comment>机器人所在路径点ID</comment>
        <translation>机器人所在路径点ID</translation>
    </message>
    <message>
        <source>0: not on a point</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current path id</source>
        <comment>机器人所在的路径ID</comment>
        <translation>机器人所在的路径ID</translation>
    </message>
    <message>
        <source>0: not on a path</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>first advanced area id</source>
        <comment>机器人所在的第一个高级区域ID</comment>
        <translation>机器人所在的第一个高级区域ID</translation>
    </message>
    <message>
        <source>0: not in an advanced area</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>obstacle-avoidance group</source>
        <comment>机器人所在高级区域的避障分组编号</comment>
        <translation>机器人所在高级区域的避障分组编号</translation>
    </message>
    <message>
        <source>odometry x</source>
        <comment>机器人里程计x坐标</comment>
        <translation>机器人里程计x坐标</translation>
    </message>
    <message>
        <source>odometry y</source>
        <comment>机器人里程计y坐标</comment>
        <translation>机器人里程计y坐标</translation>
    </message>
    <message>
        <source>odometry heading</source>
        <comment>机器人里程计的角度</comment>
        <translation>机器人里程计的角度</translation>
    </message>
    <message>
        <source>advanced area ids</source>
        <comment>当前所在高级区域ID</comment>
        <translation>当前所在高级区域ID</translation>
    </message>
    <message>
        <source>ids of the advanced areas the vehicle is in; 0 = unused slot</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>navigation control</source>
        <comment>导航控制</comment>
        <translation>导航控制</translation>
    </message>
    <message>
        <source>operation</source>
        <comment>操作</comment>
        <translation>操作</translation>
    </message>
    <message>
        <source>start</source>
        <comment>开始导航</comment>
        <translation>开始导航</translation>
    </message>
    <message>
        <source>cancel</source>
        <comment>取消导航</comment>
        <translation>取消导航</translation>
    </message>
    <message>
        <source>pause</source>
        <comment>暂停导航</comment>
        <translation>暂停导航</translation>
    </message>
    <message>
        <source>resume</source>
        <comment>继续导航</comment>
        <translation>继续导航</translation>
    </message>
    <message>
        <source>create paused</source>
        <comment>创建导航任务并暂停导航</comment>
        <translation>创建导航任务并暂停导航</translation>
    </message>
    <message>
        <source>return home (inactive)</source>
        <comment>返航（未启用）</comment>
        <translation>返航（未启用）</translation>
    </message>
    <message>
        <source>from off-path onto the path</source>
        <comment>从路径外导航到路径上</comment>
        <translation>从路径外导航到路径上</translation>
    </message>
    <message>
        <source>cancel at once</source>
        <comment>立即取消</comment>
        <translation>立即取消</translation>
    </message>
    <message>
        <source>navigation mode</source>
        <comment>导航方式</comment>
        <translation>导航方式</translation>
    </message>
    <message>
        <source>to a point</source>
        <comment>导航到路径点</comment>
        <translation>导航到路径点</translation>
    </message>
    <message>
        <source>to a point on a path</source>
        <comment>导航到路径上的点</comment>
        <translation>导航到路径上的点</translation>
    </message>
    <message>
        <source>free navigation to a map coordinate</source>
        <comment>自由导航到地图坐标</comment>
        <translation>自由导航到地图坐标</translation>
    </message>
    <message>
        <source>specified path</source>
        <comment>是否指定导航路径</comment>
        <translation>是否指定导航路径</translation>
    </message>
    <message>
        <source>no</source>
        <comment>否</comment>
        <translation>否</translation>
    </message>
    <message>
        <source>yes</source>
        <comment>是</comment>
        <translation>是</translation>
    </message>
    <message>
        <source>traffic management</source>
        <comment>是否启用交通管理</comment>
        <translation>是否启用交通管理</translation>
    </message>
    <message>
        <source>1: every point and path must be requested before use</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target point id</source>
        <comment>路径点ID</comment>
        <translation>路径点ID</translation>
    </message>
    <message>
        <source>text; used with mode 0</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target path start id</source>
        <comment>目标路径起点ID</comment>
        <translation>目标路径起点ID</translation>
    </message>
    <message>
        <source>used with mode 1</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target path end id</source>
        <comment>目标路径终点ID</comment>
        <translation>目标路径终点ID</translation>
    </message>
    <message>
        <source>target x</source>
        <comment>目标点坐标x</comment>
        <translation>目标点坐标x</translation>
    </message>
    <message>
        <source>used with mode 1 (and 2)</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target y</source>
        <comment>目标点坐标y</comment>
        <translation>目标点坐标y</translation>
    </message>
    <message>
        <source>target heading</source>
        <comment>目标点坐标theta</comment>
        <translation>目标点坐标theta</translation>
    </message>
    <message>
        <source>stop at the next point (cancel)</source>
        <comment>取消时到下一个点停车</comment>
        <translation>取消时到下一个点停车</translation>
    </message>
    <message>
        <source>specified path point count</source>
        <comment>指定路径的路径点数量</comment>
        <translation>指定路径的路径点数量</translation>
    </message>
    <message>
        <source>specified path point ids</source>
        <comment>指定路径的所有路径点ID</comment>
        <translation>指定路径的所有路径点ID</translation>
    </message>
    <message>
        <source>start and end included; used when 'specified path' is 1</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed factor</source>
        <comment>速度系数</comment>
        <translation>速度系数</translation>
    </message>
    <message>
        <source>0: unused</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forbidden path count</source>
        <comment>禁止通行路径的路径数量</comment>
        <translation>禁止通行路径的路径数量</translation>
    </message>
    <message>
        <source>forbidden paths</source>
        <comment>禁止通行路径</comment>
        <translation>禁止通行路径</translation>
    </message>
    <message>
        <source>start point id</source>
        <comment>路径起点ID</comment>
        <translation>路径起点ID</translation>
    </message>
    <message>
        <source>end point id</source>
        <comment>路径终点ID</comment>
        <translation>路径终点ID</translation>
    </message>
    <message>
        <source>get run status</source>
        <comment>查询机器人运行状态</comment>
        <translation>查询机器人运行状态</translation>
    </message>
    <message>
        <source>body temperature</source>
        <comment>本体温度</comment>
        <translation>本体温度</translation>
    </message>
    <message>
        <source>x</source>
        <comment>位置的X坐标</comment>
        <translation>位置的X坐标</translation>
    </message>
    <message>
        <source>y</source>
        <comment>位置的Y坐标</comment>
        <translation>位置的Y坐标</translation>
    </message>
    <message>
        <source>heading</source>
        <comment>位置的朝向角度</comment>
        <translation>位置的朝向角度</translation>
    </message>
    <message>
        <source>battery level</source>
        <comment>电池电量</comment>
        <translation>电池电量</translation>
    </message>
    <message>
        <source>0..1</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>blocked</source>
        <comment>是否被阻挡</comment>
        <translation>是否被阻挡</translation>
    </message>
    <message>
        <source>no</source>
        <comment>未被阻挡</comment>
        <translation>未被阻挡</translation>
    </message>
    <message>
        <source>yes</source>
        <comment>被阻挡</comment>
        <translation>被阻挡</translation>
    </message>
    <message>
        <source>charging</source>
        <comment>是否在充电</comment>
        <translation>是否在充电</translation>
    </message>
    <message>
        <source>no</source>
        <comment>未在充电</comment>
        <translation>未在充电</translation>
    </message>
    <message>
        <source>yes</source>
        <comment>正在充电</comment>
        <translation>正在充电</translation>
    </message>
    <message>
        <source>mode</source>
        <comment>运行模式</comment>
        <translation>运行模式</translation>
    </message>
    <message>
        <source>manual</source>
        <comment>手动</comment>
        <translation>手动</translation>
    </message>
    <message>
        <source>automatic</source>
        <comment>自动</comment>
        <translation>自动</translation>
    </message>
    <message>
        <source>map load state</source>
        <comment>地图载入状态</comment>
        <translation>地图载入状态</translation>
    </message>
    <message>
        <source>loaded</source>
        <comment>载入成功</comment>
        <translation>载入成功</translation>
    </message>
    <message>
        <source>failed</source>
        <comment>载入失败</comment>
        <translation>载入失败</translation>
    </message>
    <message>
        <source>no map</source>
        <comment>未载入地图</comment>
        <translation>未载入地图</translation>
    </message>
    <message>
        <source>loading</source>
        <comment>正在载入地图</comment>
        <translation>正在载入地图</translation>
    </message>
    <message>
        <source>current target point id</source>
        <comment>当前的目标点id</comment>
        <translation>当前的目标点id</translation>
    </message>
    <message>
        <source>forward speed</source>
        <comment>前进速度</comment>
        <translation>前进速度</translation>
    </message>
    <message>
        <source>turning speed</source>
        <comment>转弯速度</comment>
        <translation>转弯速度</translation>
    </message>
    <message>
        <source>battery voltage</source>
        <comment>电池电压</comment>
        <translation>电池电压</translation>
    </message>
    <message>
        <source>positive while charging</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current</source>
        <comment>电流</comment>
        <translation>电流</translation>
    </message>
    <message>
        <source>positive while charging, negative discharging</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task status</source>
        <comment>当前任务状态</comment>
        <translation>当前任务状态</translation>
    </message>
    <message>
        <source>no navigation task</source>
        <comment>无导航点任务</comment>
        <translation>无导航点任务</translation>
    </message>
    <message>
        <source>waiting</source>
        <comment>等待</comment>
        <translation>等待</translation>
    </message>
    <message>
        <source>heading to the target</source>
        <comment>正在前往导航点</comment>
        <translation>正在前往导航点</translation>
    </message>
    <message>
        <source>paused</source>
        <comment>暂停</comment>
        <translation>暂停</translation>
    </message>
    <message>
        <source>completed</source>
        <comment>完成</comment>
        <translation>完成</translation>
    </message>
    <message>
        <source>failed</source>
        <comment>失败</comment>
        <translation>失败</translation>
    </message>
    <message>
        <source>exited</source>
        <comment>退出</comment>
        <translation>退出</translation>
    </message>
    <message>
        <source>waiting for a door</source>
        <comment>等待开/关门</comment>
        <translation>等待开/关门</translation>
    </message>
    <message>
        <source>localisation method</source>
        <comment>当前定位方式</comment>
        <translation>当前定位方式</translation>
    </message>
    <message>
        <source>QR code</source>
        <comment>二维码定位</comment>
        <translation>二维码定位</translation>
    </message>
    <message>
        <source>magnetic</source>
        <comment>磁定位</comment>
        <translation>磁定位</translation>
    </message>
    <message>
        <source>laser, natural features</source>
        <comment>激光无反定位</comment>
        <translation>激光无反定位</translation>
    </message>
    <message>
        <source>laser, reflectors</source>
        <comment>激光有反定位</comment>
        <translation>激光有反定位</translation>
    </message>
    <message>
        <source>AprilTag / reflective code</source>
        <comment>april_tag/高反码定位</comment>
        <translation>april_tag/高反码定位</translation>
    </message>
    <message>
        <source>GPS</source>
        <comment>gps定位</comment>
        <translation>gps定位</translation>
    </message>
    <message>
        <source>map version</source>
        <comment>地图版本号</comment>
        <translation>地图版本号</translation>
    </message>
    <message>
        <source>total mileage</source>
        <comment>累计行驶里程</comment>
        <translation>累计行驶里程</translation>
    </message>
    <message>
        <source>time since power-on</source>
        <comment>本次运行时间</comment>
        <translation>本次运行时间</translation>
    </message>
    <message>
        <source>total running time</source>
        <comment>累计运行时间</comment>
        <translation>累计运行时间</translation>
    </message>
    <message>
        <source>localisation state</source>
        <comment>机器人定位状态</comment>
        <translation>机器人定位状态</translation>
    </message>
    <message>
        <source>succeeded</source>
        <comment>成功</comment>
        <translation>成功</translation>
    </message>
    <message>
        <source>locating</source>
        <comment>定位中</comment>
        <translation>定位中</translation>
    </message>
    <message>
        <source>done</source>
        <comment>定位完成</comment>
        <translation>定位完成</translation>
    </message>
    <message>
        <source>traffic control</source>
        <comment>交通管制</comment>
        <translation>交通管制</translation>
    </message>
    <message>
        <source>free</source>
        <comment>未交通管制</comment>
        <translation>未交通管制</translation>
    </message>
    <message>
        <source>held</source>
        <comment>交通管制</comment>
        <translation>交通管制</translation>
    </message>
    <message>
        <source>map count</source>
        <comment>地图数量</comment>
        <translation>地图数量</translation>
    </message>
    <message>
        <source>current map name</source>
        <comment>当前地图名称</comment>
        <translation>当前地图名称</translation>
    </message>
    <message>
        <source>confidence</source>
        <comment>置信度</comment>
        <translation>置信度</translation>
    </message>
    <message>
        <source>get navigation status</source>
        <comment>查询机器人导航状态</comment>
        <translation>查询机器人导航状态</translation>
    </message>
    <message>
        <source>status</source>
        <comment>状态</comment>
        <translation>状态</translation>
    </message>
    <message>
        <source>target point id</source>
        <comment>目标点ID</comment>
        <translation>目标点ID</translation>
    </message>
    <message>
        <source>passed point ids</source>
        <comment>已经经过的路径点ID</comment>
        <translation>已经经过的路径点ID</translation>
    </message>
    <message>
        <source>0 marks an unused slot</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>remaining point ids</source>
        <comment>未经过的路径点ID</comment>
        <translation>未经过的路径点ID</translation>
    </message>
    <message>
        <source>confirm position</source>
        <comment>确认机器人位置</comment>
        <translation>确认机器人位置</translation>
    </message>
    <message>
        <source>needed after power-on and after a relocation</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>QR task control</source>
        <comment>二维码导航任务控制</comment>
        <translation>二维码导航任务控制</translation>
    </message>
    <message>
        <source>control</source>
        <comment>控制指令</comment>
        <translation>控制指令</translation>
    </message>
    <message>
        <source>other codes cancel the task</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pause at the next point</source>
        <comment>到点暂停任务</comment>
        <translation>到点暂停任务</translation>
    </message>
    <message>
        <source>continue</source>
        <comment>继续任务</comment>
        <translation>继续任务</translation>
    </message>
    <message>
        <source>cancel</source>
        <comment>取消任务</comment>
        <translation>取消任务</translation>
    </message>
    <message>
        <source>start</source>
        <comment>启动任务</comment>
        <translation>启动任务</translation>
    </message>
    <message>
        <source>pass the traffic-controlled section</source>
        <comment>允许通过交通管制路段</comment>
        <translation>允许通过交通管制路段</translation>
    </message>
    <message>
        <source>clear fault</source>
        <comment>清除故障</comment>
        <translation>清除故障</translation>
    </message>
    <message>
        <source>cancel at the next QR point</source>
        <comment>延时取消任务，到下一个二维码点取消任务</comment>
        <translation>延时取消任务，到下一个二维码点取消任务</translation>
    </message>
    <message>
        <source>pause at once</source>
        <comment>立即暂停任务</comment>
        <translation>立即暂停任务</translation>
    </message>
    <message>
        <source>start, no adjustment at points</source>
        <comment>启动任务到点不调整</comment>
        <translation>启动任务到点不调整</translation>
    </message>
    <message>
        <source>flexible arrival</source>
        <comment>柔性到点</comment>
        <translation>柔性到点</translation>
    </message>
    <message>
        <source>disabled</source>
        <comment>不启用</comment>
        <translation>不启用</translation>
    </message>
    <message>
        <source>enabled</source>
        <comment>启用</comment>
        <translation>启用</translation>
    </message>
    <message>
        <source>QR task (≤30 segments)</source>
        <comment>下发二维码导航任务</comment>
        <translation>下发二维码导航任务</translation>
    </message>
    <message>
        <source>segment count</source>
        <comment>任务段数量</comment>
        <translation>任务段数量</translation>
    </message>
    <message>
        <source>angle limit</source>
        <comment>是否启用角度限制</comment>
        <translation>是否启用角度限制</translation>
    </message>
    <message>
        <source>angle limit value</source>
        <comment>角度限制值</comment>
        <translation>角度限制值</translation>
    </message>
    <message>
        <source>effective when the angle limit is enabled</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>segments</source>
        <comment>任务段信息</comment>
        <translation>任务段信息</translation>
    </message>
    <message>
        <source>end tag id</source>
        <comment>任务段终点二维码标签ID</comment>
        <translation>任务段终点二维码标签ID</translation>
    </message>
    <message>
        <source>segment id</source>
        <comment>任务路段ID</comment>
        <translation>任务路段ID</translation>
    </message>
    <message>
        <source>dx start→end</source>
        <comment>任务段起点到终点X方向距离</comment>
        <translation>任务段起点到终点X方向距离</translation>
    </message>
    <message>
        <source>positive towards +x (forward); 0 for motion on the spot</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dy start→end</source>
        <comment>任务段起点到终点Y方向距离</comment>
        <translation>任务段起点到终点Y方向距离</translation>
    </message>
    <message>
        <source>positive towards +y; 0 for motion on the spot</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading at the end</source>
        <comment>到任务段终点车头方向角度值</comment>
        <translation>到任务段终点车头方向角度值</translation>
    </message>
    <message>
        <source>stop at the end</source>
        <comment>到该段终点后中止标志</comment>
        <translation>到该段终点后中止标志</translation>
    </message>
    <message>
        <source>no stop</source>
        <comment>不必中止</comment>
        <translation>不必中止</translation>
    </message>
    <message>
        <source>stop</source>
        <comment>需要中止</comment>
        <translation>需要中止</translation>
    </message>
    <message>
        <source>laser masking</source>
        <comment>激光屏蔽使能</comment>
        <translation>激光屏蔽使能</translation>
    </message>
    <message>
        <source>not masked</source>
        <comment>不屏蔽</comment>
        <translation>不屏蔽</translation>
    </message>
    <message>
        <source>masked</source>
        <comment>屏蔽</comment>
        <translation>屏蔽</translation>
    </message>
    <message>
        <source>speed</source>
        <comment>该任务路段运行线速度</comment>
        <translation>该任务路段运行线速度</translation>
    </message>
    <message>
        <source>rotation direction</source>
        <comment>角度旋转限制</comment>
        <translation>角度旋转限制</translation>
    </message>
    <message>
        <source>both ways</source>
        <comment>双向</comment>
        <translation>双向</translation>
    </message>
    <message>
        <source>clockwise</source>
        <comment>顺时针</comment>
        <translation>顺时针</translation>
    </message>
    <message>
        <source>counter-clockwise</source>
        <comment>逆时针</comment>
        <translation>逆时针</translation>
    </message>
    <message>
        <source>get QR status</source>
        <comment>获取二维码导航状态</comment>
        <translation>获取二维码导航状态</translation>
    </message>
    <message>
        <source>run status</source>
        <comment>运行状态</comment>
        <translation>运行状态</translation>
    </message>
    <message>
        <source>idle / task completed</source>
        <comment>空闲/完成导航任务</comment>
        <translation>空闲/完成导航任务</translation>
    </message>
    <message>
        <source>running</source>
        <comment>正在执行导航任务</comment>
        <translation>正在执行导航任务</translation>
    </message>
    <message>
        <source>paused</source>
        <comment>导航任务被暂停</comment>
        <translation>导航任务被暂停</translation>
    </message>
    <message>
        <source>too many segments</source>
        <comment>任务段个数超限</comment>
        <translation>任务段个数超限</translation>
    </message>
    <message>
        <source>vehicle must stand on the right QR tag</source>
        <comment>需要小车停在正确的二维码标签上</comment>
        <translation>需要小车停在正确的二维码标签上</translation>
    </message>
    <message>
        <source>task download failed</source>
        <comment>任务下发失败</comment>
        <translation>任务下发失败</translation>
    </message>
    <message>
        <source>wrong tag id detected</source>
        <comment>当前检测标签ID错误</comment>
        <translation>当前检测标签ID错误</translation>
    </message>
    <message>
        <source>lost the QR code while localising</source>
        <comment>定位时脱离二维码</comment>
        <translation>定位时脱离二维码</translation>
    </message>
    <message>
        <source>left the QR track while running</source>
        <comment>运行时脱离二维码轨道</comment>
        <translation>运行时脱离二维码轨道</translation>
    </message>
    <message>
        <source>current task data wrong</source>
        <comment>当前执行的任务信息出错</comment>
        <translation>当前执行的任务信息出错</translation>
    </message>
    <message>
        <source>idle</source>
        <comment>空闲</comment>
        <translation>空闲</translation>
    </message>
    <message>
        <source>wrong tag under traffic control</source>
        <comment>交管时标签错误</comment>
        <translation>交管时标签错误</translation>
    </message>
    <message>
        <source>wrong tag angle while running</source>
        <comment>运行时标签角度错误</comment>
        <translation>运行时标签角度错误</translation>
    </message>
    <message>
        <source>waiting to stop</source>
        <comment>等待结束中止</comment>
        <translation>等待结束中止</translation>
    </message>
    <message>
        <source>no</source>
        <comment>没有等待</comment>
        <translation>没有等待</translation>
    </message>
    <message>
        <source>waiting</source>
        <comment>正在等待</comment>
        <translation>正在等待</translation>
    </message>
    <message>
        <source>heading</source>
        <comment>小车车头方向角度</comment>
        <translation>小车车头方向角度</translation>
    </message>
    <message>
        <source>last tag id read</source>
        <comment>最后一次读到的二维码ID号</comment>
        <translation>最后一次读到的二维码ID号</translation>
    </message>
    <message>
        <source>x from the last tag</source>
        <comment>小车距离上一个二维码X轴方向的距离</comment>
        <translation>小车距离上一个二维码X轴方向的距离</translation>
    </message>
    <message>
        <source>y from the last tag</source>
        <comment>小车距离上一个二维码Y轴方向的距离</comment>
        <translation>小车距离上一个二维码Y轴方向的距离</translation>
    </message>
    <message>
        <source>tag id waited at</source>
        <comment>等待结束中止的二维码ID</comment>
        <translation>等待结束中止的二维码ID</translation>
    </message>
    <message>
        <source>valid while waiting</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>long QR task (≤2048 segments)</source>
        <comment>下发长路径二维码任务</comment>
        <translation>下发长路径二维码任务</translation>
    </message>
    <message>
        <source>total segment count</source>
        <comment>总任务段数量</comment>
        <translation>总任务段数量</translation>
    </message>
    <message>
        <source>offset of this packet</source>
        <comment>本次任务段偏移</comment>
        <translation>本次任务段偏移</translation>
    </message>
    <message>
        <source>0, 30, 60, …</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>segments in this packet</source>
        <comment>本次任务段数量</comment>
        <translation>本次任务段数量</translation>
    </message>
    <message>
        <source>long QR task with actions</source>
        <comment>下发长路径带动作二维码任务</comment>
        <translation>下发长路径带动作二维码任务</translation>
    </message>
    <message>
        <source>0, 20, 40, …</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as many as fit in 512 bytes with their actions</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rotation speed</source>
        <comment>旋转速度</comment>
        <translation>旋转速度</translation>
    </message>
    <message>
        <source>adjustment limits</source>
        <comment>调整限制</comment>
        <translation>调整限制</translation>
    </message>
    <message>
        <source>only for points that need adjusting</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no fore/aft adjustment</source>
        <comment>不调整前后</comment>
        <translation>不调整前后</translation>
    </message>
    <message>
        <source>no angle adjustment</source>
        <comment>不调整角度</comment>
        <translation>不调整角度</translation>
    </message>
    <message>
        <source>action count</source>
        <comment>携带动作数量</comment>
        <translation>携带动作数量</translation>
    </message>
    <message>
        <source>action attribute</source>
        <comment>动作属性</comment>
        <translation>动作属性</translation>
    </message>
    <message>
        <source>no navigation during actions</source>
        <comment>动作时不允许导航</comment>
        <translation>动作时不允许导航</translation>
    </message>
    <message>
        <source>navigation during actions</source>
        <comment>动作时允许导航</comment>
        <translation>动作时允许导航</translation>
    </message>
    <message>
        <source>action order</source>
        <comment>动作优先级</comment>
        <translation>动作优先级</translation>
    </message>
    <message>
        <source>before the segment</source>
        <comment>该段任务前执行动作</comment>
        <translation>该段任务前执行动作</translation>
    </message>
    <message>
        <source>after the segment</source>
        <comment>该段任务后执行动作</comment>
        <translation>该段任务后执行动作</translation>
    </message>
    <message>
        <source>actions</source>
        <comment>动作段信息</comment>
        <translation>动作段信息</translation>
    </message>
    <message>
        <source>turntable action</source>
        <comment>ActionType动作类型</comment>
        <translation>ActionType动作类型</translation>
    </message>
    <message>
        <source>none</source>
        <comment>无效</comment>
        <translation>无效</translation>
    </message>
    <message>
        <source>turntable follows</source>
        <comment>转盘随动</comment>
        <translation>转盘随动</translation>
    </message>
    <message>
        <source>turntable, position mode</source>
        <comment>转盘动作-位置式</comment>
        <translation>转盘动作-位置式</translation>
    </message>
    <message>
        <source>turntable, speed mode</source>
        <comment>转盘动作-速度式</comment>
        <translation>转盘动作-速度式</translation>
    </message>
    <message>
        <source>blocking</source>
        <comment>堵塞类型</comment>
        <translation>堵塞类型</translation>
    </message>
    <message>
        <source>blocking: navigation waits until the action is done</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <comment>不堵塞</comment>
        <translation>不堵塞</translation>
    </message>
    <message>
        <source>blocking</source>
        <comment>堵塞</comment>
        <translation>堵塞</translation>
    </message>
    <message>
        <source>action</source>
        <comment>动作下发指令信息</comment>
        <translation>动作下发指令信息</translation>
    </message>
    <message>
        <source>one action of the action set (12-byte head + parameters)</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>action type</source>
        <comment>动作类型</comment>
        <translation>动作类型</translation>
    </message>
    <message>
        <source>see the action set; other types carry raw parameter bytes</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pause</source>
        <comment>暂停</comment>
        <translation>暂停</translation>
    </message>
    <message>
        <source>resume</source>
        <comment>恢复</comment>
        <translation>恢复</translation>
    </message>
    <message>
        <source>cancel task</source>
        <comment>取消任务</comment>
        <translation>取消任务</translation>
    </message>
    <message>
        <source>fork lift</source>
        <comment>叉车升降</comment>
        <translation>叉车升降</translation>
    </message>
    <message>
        <source>tray lift</source>
        <comment>托盘升降</comment>
        <translation>托盘升降</translation>
    </message>
    <message>
        <source>execution mode</source>
        <comment>执行动作并行方式</comment>
        <translation>执行动作并行方式</translation>
    </message>
    <message>
        <source>move and actions in parallel</source>
        <comment>移动和动作间都可并行</comment>
        <translation>移动和动作间都可并行</translation>
    </message>
    <message>
        <source>actions in parallel, no movement</source>
        <comment>动作间可以并行，不能移动</comment>
        <translation>动作间可以并行，不能移动</translation>
    </message>
    <message>
        <source>only this action</source>
        <comment>只能执行当前动作</comment>
        <translation>只能执行当前动作</translation>
    </message>
    <message>
        <source>action id</source>
        <comment>动作ID</comment>
        <translation>动作ID</translation>
    </message>
    <message>
        <source>parameter length</source>
        <comment>参数长度</comment>
        <translation>参数长度</translation>
    </message>
    <message>
        <source>parameters</source>
        <comment>参数内容</comment>
        <translation>参数内容</translation>
    </message>
    <message>
        <source>layout chosen by the action type; unknown types keep raw bytes (4-byte aligned)</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move</source>
        <comment>升降</comment>
        <translation>升降</translation>
    </message>
    <message>
        <source>up</source>
        <comment>上升</comment>
        <translation>上升</translation>
    </message>
    <message>
        <source>down</source>
        <comment>下降</comment>
        <translation>下降</translation>
    </message>
    <message>
        <source>height</source>
        <comment>高度</comment>
        <translation>高度</translation>
    </message>
    <message>
        <source>height meaning</source>
        <comment>高度含义</comment>
        <translation>高度含义</translation>
    </message>
    <message>
        <source>relative</source>
        <comment>相对高度</comment>
        <translation>相对高度</translation>
    </message>
    <message>
        <source>absolute</source>
        <comment>绝对高度</comment>
        <translation>绝对高度</translation>
    </message>
    <message>
        <source>task operation</source>
        <comment>任务操作</comment>
        <translation>任务操作</translation>
    </message>
    <message>
        <source>none</source>
        <comment>无</comment>
        <translation>无</translation>
    </message>
    <message>
        <source>start</source>
        <comment>开始</comment>
        <translation>开始</translation>
    </message>
    <message>
        <source>continue</source>
        <comment>继续</comment>
        <translation>继续</translation>
    </message>
    <message>
        <source>abandon</source>
        <comment>放弃</comment>
        <translation>放弃</translation>
    </message>
    <message>
        <source>order id</source>
        <comment>订单ID</comment>
        <translation>订单ID</translation>
    </message>
    <message>
        <source>stop now</source>
        <comment>立即停止</comment>
        <translation>立即停止</translation>
    </message>
    <message>
        <source>stop at the next point</source>
        <comment>到下一个点停止</comment>
        <translation>到下一个点停止</translation>
    </message>
    <message>
        <source>stop at once, gently</source>
        <comment>立即平缓停止</comment>
        <translation>立即平缓停止</translation>
    </message>
    <message>
        <source>task key</source>
        <comment>任务KEY</comment>
        <translation>任务KEY</translation>
    </message>
    <message>
        <source>spliceable QR task with actions</source>
        <comment>下发可拼接的带动作二维码任务</comment>
        <translation>下发可拼接的带动作二维码任务</translation>
    </message>
    <message>
        <source>task end tag id</source>
        <comment>总任务终点二维码标签ID</comment>
        <translation>总任务终点二维码标签ID</translation>
    </message>
    <message>
        <source>task sequence number</source>
        <comment>任务序列号</comment>
        <translation>任务序列号</translation>
    </message>
    <message>
        <source>path sequence number</source>
        <comment>路径序列号</comment>
        <translation>路径序列号</translation>
    </message>
    <message>
        <source>starts at 0</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>segments in this packet</source>
        <comment>本次路径段数量</comment>
        <translation>本次路径段数量</translation>
    </message>
    <message>
        <source>packet at most 512 bytes; at most 1392 segments spliced</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>positive towards +x (forward); 0 for motion on the spot (in the segment-start tag's frame)</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>positive towards +y; 0 for motion on the spot (in the segment-start tag's frame)</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gyro angle compensation</source>
        <comment>惯导角度补偿</comment>
        <translation>惯导角度补偿</translation>
    </message>
    <message>
        <source>-10°..+10°; the spec types it U8 but gives a signed range</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle limit at the end</source>
        <comment>终点启用角度限制</comment>
        <translation>终点启用角度限制</translation>
    </message>
    <message>
        <source>no flexible arrival at chargers</source>
        <comment>充电桩不柔性到点</comment>
        <translation>充电桩不柔性到点</translation>
    </message>
    <message>
        <source>get QR segment status</source>
        <comment>获取带任务段二维码导航状态</comment>
        <translation>获取带任务段二维码导航状态</translation>
    </message>
    <message>
        <source>task completed</source>
        <comment>完成导航任务</comment>
        <translation>完成导航任务</translation>
    </message>
    <message>
        <source>auto-calibrating</source>
        <comment>自动标定中</comment>
        <translation>自动标定中</translation>
    </message>
    <message>
        <source>other status</source>
        <comment>其他状态</comment>
        <translation>其他状态</translation>
    </message>
    <message>
        <source>no code in view</source>
        <comment>没有扫到二维码</comment>
        <translation>没有扫到二维码</translation>
    </message>
    <message>
        <source>magnetic task</source>
        <comment>任务信息下发</comment>
        <translation>任务信息下发</translation>
    </message>
    <message>
        <source>segment count</source>
        <comment>路段数量</comment>
        <translation>路段数量</translation>
    </message>
    <message>
        <source>tag count</source>
        <comment>路标数量</comment>
        <translation>路标数量</translation>
    </message>
    <message>
        <source>stop distance</source>
        <comment>停止距离</comment>
        <translation>停止距离</translation>
    </message>
    <message>
        <source>the spec gives no unit</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>segments</source>
        <comment>路段信息</comment>
        <translation>路段信息</translation>
    </message>
    <message>
        <source>segment id</source>
        <comment>路段ID</comment>
        <translation>路段ID</translation>
    </message>
    <message>
        <source>motion control</source>
        <comment>运动控制</comment>
        <translation>运动控制</translation>
    </message>
    <message>
        <source>high nibble: segment type; low nibble: motion</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motion</source>
        <comment>运动方式</comment>
        <translation>运动方式</translation>
    </message>
    <message>
        <source>forward</source>
        <comment>前进</comment>
        <translation>前进</translation>
    </message>
    <message>
        <source>forward + left turn</source>
        <comment>前进+左转</comment>
        <translation>前进+左转</translation>
    </message>
    <message>
        <source>forward + right turn</source>
        <comment>前进+右转</comment>
        <translation>前进+右转</translation>
    </message>
    <message>
        <source>backward</source>
        <comment>后退</comment>
        <translation>后退</translation>
    </message>
    <message>
        <source>backward + left turn</source>
        <comment>后退+左转</comment>
        <translation>后退+左转</translation>
    </message>
    <message>
        <source>backward + right turn</source>
        <comment>后退+右转</comment>
        <translation>后退+右转</translation>
    </message>
    <message>
        <source>turn left 90° on the spot + forward</source>
        <comment>原地左转90°+前进</comment>
        <translation>原地左转90°+前进</translation>
    </message>
    <message>
        <source>turn right 90° on the spot + forward</source>
        <comment>原地右转90°+前进</comment>
        <translation>原地右转90°+前进</translation>
    </message>
    <message>
        <source>turn left 90° on the spot + backward</source>
        <comment>原地左转90°+后退</comment>
        <translation>原地左转90°+后退</translation>
    </message>
    <message>
        <source>turn right 90° on the spot + backward</source>
        <comment>原地右转90°+后退</comment>
        <translation>原地右转90°+后退</translation>
    </message>
    <message>
        <source>crab right</source>
        <comment>右横移</comment>
        <translation>右横移</translation>
    </message>
    <message>
        <source>crab left</source>
        <comment>左横移</comment>
        <translation>左横移</translation>
    </message>
    <message>
        <source>segment type</source>
        <comment>路段类型</comment>
        <translation>路段类型</translation>
    </message>
    <message>
        <source>straight</source>
        <comment>直路</comment>
        <translation>直路</translation>
    </message>
    <message>
        <source>left fork</source>
        <comment>左岔路</comment>
        <translation>左岔路</translation>
    </message>
    <message>
        <source>right fork</source>
        <comment>右岔路</comment>
        <translation>右岔路</translation>
    </message>
    <message>
        <source>left and right fork</source>
        <comment>左右岔路</comment>
        <translation>左右岔路</translation>
    </message>
    <message>
        <source>traffic control</source>
        <comment>交通管理标志</comment>
        <translation>交通管理标志</translation>
    </message>
    <message>
        <source>not controlled</source>
        <comment>非交通管制</comment>
        <translation>非交通管制</translation>
    </message>
    <message>
        <source>controlled</source>
        <comment>交通管制</comment>
        <translation>交通管制</translation>
    </message>
    <message>
        <source>length</source>
        <comment>路段的长度</comment>
        <translation>路段的长度</translation>
    </message>
    <message>
        <source>straight speed</source>
        <comment>直路速度</comment>
        <translation>直路速度</translation>
    </message>
    <message>
        <source>angular speed</source>
        <comment>角速度</comment>
        <translation>角速度</translation>
    </message>
    <message>
        <source>derail distance</source>
        <comment>脱轨距离</comment>
        <translation>脱轨距离</translation>
    </message>
    <message>
        <source>tags</source>
        <comment>路标信息</comment>
        <translation>路标信息</translation>
    </message>
    <message>
        <source>owning segment id</source>
        <comment>所属路段ID</comment>
        <translation>所属路段ID</translation>
    </message>
    <message>
        <source>tag (point) id</source>
        <comment>路标（路径点）ID</comment>
        <translation>路标（路径点）ID</translation>
    </message>
    <message>
        <source>a tag between two segments is sent twice, once for each</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>magnetic task control</source>
        <comment>任务控制命令下发</comment>
        <translation>任务控制命令下发</translation>
    </message>
    <message>
        <source>0x04 and 0x05 are listed without meaning in the spec</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pause</source>
        <comment>暂停任务</comment>
        <translation>暂停任务</translation>
    </message>
    <message>
        <source>cancel after the turn</source>
        <comment>转弯结束后取消任务</comment>
        <translation>转弯结束后取消任务</translation>
    </message>
    <message>
        <source>get magnetic status</source>
        <comment>运行状态获取</comment>
        <translation>运行状态获取</translation>
    </message>
    <message>
        <source>normal</source>
        <comment>正常</comment>
        <translation>正常</translation>
    </message>
    <message>
        <source>landmark fault</source>
        <comment>地标故障</comment>
        <translation>地标故障</translation>
    </message>
    <message>
        <source>derailed</source>
        <comment>脱轨故障</comment>
        <translation>脱轨故障</translation>
    </message>
    <message>
        <source>arc turn fault</source>
        <comment>弧线转弯故障</comment>
        <translation>弧线转弯故障</translation>
    </message>
    <message>
        <source>right-angle turn fault</source>
        <comment>直角转弯故障</comment>
        <translation>直角转弯故障</translation>
    </message>
    <message>
        <source>unknown fault</source>
        <comment>未知故障</comment>
        <translation>未知故障</translation>
    </message>
    <message>
        <source>navigation status</source>
        <comment>导航状态</comment>
        <translation>导航状态</translation>
    </message>
    <message>
        <source>cancelled</source>
        <comment>导航任务被取消</comment>
        <translation>导航任务被取消</translation>
    </message>
    <message>
        <source>completed</source>
        <comment>完成导航任务</comment>
        <translation>完成导航任务</translation>
    </message>
    <message>
        <source>tag detected</source>
        <comment>路标检测状态</comment>
        <translation>路标检测状态</translation>
    </message>
    <message>
        <source>no</source>
        <comment>未检测到路标</comment>
        <translation>未检测到路标</translation>
    </message>
    <message>
        <source>yes</source>
        <comment>检测到路标</comment>
        <translation>检测到路标</translation>
    </message>
    <message>
        <source>current segment id</source>
        <comment>所在路段ID</comment>
        <translation>所在路段ID</translation>
    </message>
    <message>
        <source>navigation allowed</source>
        <comment>是否允许导航</comment>
        <translation>是否允许导航</translation>
    </message>
    <message>
        <source>allowed</source>
        <comment>正常</comment>
        <translation>正常</translation>
    </message>
    <message>
        <source>not allowed: magnetic strip fault</source>
        <comment>不允许导航，磁条检测异常</comment>
        <translation>不允许导航，磁条检测异常</translation>
    </message>
    <message>
        <source>waiting for traffic control</source>
        <comment>等待交通管制</comment>
        <translation>等待交通管制</translation>
    </message>
    <message>
        <source>no</source>
        <comment>不等待</comment>
        <translation>不等待</translation>
    </message>
    <message>
        <source>yes</source>
        <comment>等待</comment>
        <translation>等待</translation>
    </message>
    <message>
        <source>distance from the segment start</source>
        <comment>小车位置距离路段起点的距离</comment>
        <translation>小车位置距离路段起点的距离</translation>
    </message>
    <message>
        <source>heading</source>
        <comment>小车朝向角</comment>
        <translation>小车朝向角</translation>
    </message>
    <message>
        <source>heading valid</source>
        <comment>小车朝向角是否有效</comment>
        <translation>小车朝向角是否有效</translation>
    </message>
    <message>
        <source>no</source>
        <comment>无效</comment>
        <translation>无效</translation>
    </message>
    <message>
        <source>yes</source>
        <comment>有效</comment>
        <translation>有效</translation>
    </message>
    <message>
        <source>localisation state</source>
        <comment>小车定位状态</comment>
        <translation>小车定位状态</translation>
    </message>
    <message>
        <source>needs relocation</source>
        <comment>需要重新定位</comment>
        <translation>需要重新定位</translation>
    </message>
    <message>
        <source>controlled segment waited for</source>
        <comment>等待的管制路段ID</comment>
        <translation>等待的管制路段ID</translation>
    </message>
    <message>
        <source>valid while waiting for traffic control</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>path start point id</source>
        <comment>路径起点ID</comment>
        <translation>路径起点ID</translation>
    </message>
    <message>
        <source>magnetic relocation</source>
        <comment>车辆重定位</comment>
        <translation>车辆重定位</translation>
    </message>
    <message>
        <source>segment id</source>
        <comment>所在路段ID</comment>
        <translation>所在路段ID</translation>
    </message>
    <message>
        <source>start point id</source>
        <comment>起始点ID</comment>
        <translation>起始点ID</translation>
    </message>
    <message>
        <source>segment kind</source>
        <comment>路段信息</comment>
        <translation>路段信息</translation>
    </message>
    <message>
        <source>magnetic strip</source>
        <comment>磁条</comment>
        <translation>磁条</translation>
    </message>
    <message>
        <source>magnetic nails</source>
        <comment>磁钉</comment>
        <translation>磁钉</translation>
    </message>
    <message>
        <source>relocation status</source>
        <comment>重定位状态</comment>
        <translation>重定位状态</translation>
    </message>
    <message>
        <source>succeeded</source>
        <comment>重定位成功</comment>
        <translation>重定位成功</translation>
    </message>
    <message>
        <source>failed</source>
        <comment>重定位失败</comment>
        <translation>重定位失败</translation>
    </message>
    <message>
        <source>dispatch order</source>
        <comment>路径拼接</comment>
        <translation>路径拼接</translation>
    </message>
    <message>
        <source>counts up from 1; one id per order</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from 1 per order; +1 each time the resources sent change</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>point count</source>
        <comment>点信息结构体数组中结构体个数</comment>
        <translation>点信息结构体数组中结构体个数</translation>
    </message>
    <message>
        <source>path count</source>
        <comment>边信息结构体数组中结构体个数</comment>
        <translation>边信息结构体数组中结构体个数</translation>
    </message>
    <message>
        <source>free navigation, where unsupported, must be answered 'target unreachable'</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>path splicing</source>
        <comment>路径拼接</comment>
        <translation>路径拼接</translation>
    </message>
    <message>
        <source>free navigation</source>
        <comment>自由导航</comment>
        <translation>自由导航</translation>
    </message>
    <message>
        <source>target-point navigation</source>
        <comment>目标点导航</comment>
        <translation>目标点导航</translation>
    </message>
    <message>
        <source>points</source>
        <comment>任务中点信息结构体</comment>
        <translation>任务中点信息结构体</translation>
    </message>
    <message>
        <source>sequence number</source>
        <comment>序列号</comment>
        <translation>序列号</translation>
    </message>
    <message>
        <source>place in the whole order: points even (0, 2, 4 …), paths odd (1, 3, 5 …)</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>point id</source>
        <comment>点ID</comment>
        <translation>点ID</translation>
    </message>
    <message>
        <source>heading at the point</source>
        <comment>指定角度时路径点的车头角度</comment>
        <translation>指定角度时路径点的车头角度</translation>
    </message>
    <message>
        <source>heading specified</source>
        <comment>是否指定路径点角度</comment>
        <translation>是否指定路径点角度</translation>
    </message>
    <message>
        <source>action count</source>
        <comment>动作结构体数组结构体个数</comment>
        <translation>动作结构体数组结构体个数</translation>
    </message>
    <message>
        <source>actions</source>
        <comment>任务中点或边上动作结构体</comment>
        <translation>任务中点或边上动作结构体</translation>
    </message>
    <message>
        <source>point given as</source>
        <comment>指定DYNMIC_POINT内容</comment>
        <translation>指定DYNMIC_POINT内容</translation>
    </message>
    <message>
        <source>map point id</source>
        <comment>地图路径点ID</comment>
        <translation>地图路径点ID</translation>
    </message>
    <message>
        <source>free map coordinate</source>
        <comment>地图自由位置坐标</comment>
        <translation>地图自由位置坐标</translation>
    </message>
    <message>
        <source>point</source>
        <comment>DYNMIC_POINT</comment>
        <translation>DYNMIC_POINT</translation>
    </message>
    <message>
        <source>x</source>
        <comment>X坐标</comment>
        <translation>X坐标</translation>
    </message>
    <message>
        <source>y</source>
        <comment>Y坐标</comment>
        <translation>Y坐标</translation>
    </message>
    <message>
        <source>paths</source>
        <comment>任务中段信息结构体</comment>
        <translation>任务中段信息结构体</translation>
    </message>
    <message>
        <source>path id</source>
        <comment>段ID</comment>
        <translation>段ID</translation>
    </message>
    <message>
        <source>fixed heading</source>
        <comment>agv固定角</comment>
        <translation>agv固定角</translation>
    </message>
    <message>
        <source>fixed heading mode</source>
        <comment>是否固定角度</comment>
        <translation>是否固定角度</translation>
    </message>
    <message>
        <source>off</source>
        <comment>不使用</comment>
        <translation>不使用</translation>
    </message>
    <message>
        <source>fixed map angle</source>
        <comment>固定地图角度</comment>
        <translation>固定地图角度</translation>
    </message>
    <message>
        <source>fixed angle to the path (not for laser navigation)</source>
        <comment>固定路径角度</comment>
        <translation>固定路径角度</translation>
    </message>
    <message>
        <source>driving posture</source>
        <comment>行驶姿态</comment>
        <translation>行驶姿态</translation>
    </message>
    <message>
        <source>forward</source>
        <comment>正走</comment>
        <translation>正走</translation>
    </message>
    <message>
        <source>backward</source>
        <comment>倒走</comment>
        <translation>倒走</translation>
    </message>
    <message>
        <source>maximum speed</source>
        <comment>指定的目标最大速度</comment>
        <translation>指定的目标最大速度</translation>
    </message>
    <message>
        <source>0: map default</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum angular speed</source>
        <comment>指定的目标最大角速度</comment>
        <translation>指定的目标最大角速度</translation>
    </message>
    <message>
        <source>get AGV status</source>
        <comment>查询AGV状态</comment>
        <translation>查询AGV状态</translation>
    </message>
    <message>
        <source>abnormal event count</source>
        <comment>异常事件状态信息长度</comment>
        <translation>异常事件状态信息长度</translation>
    </message>
    <message>
        <source>action status count</source>
        <comment>动作状态长度</comment>
        <translation>动作状态长度</translation>
    </message>
    <message>
        <source>info count</source>
        <comment>信息数量</comment>
        <translation>信息数量</translation>
    </message>
    <message>
        <source>location</source>
        <comment>位置状态信息</comment>
        <translation>位置状态信息</translation>
    </message>
    <message>
        <source>x</source>
        <comment>机器人全局位置x坐标</comment>
        <translation>机器人全局位置x坐标</translation>
    </message>
    <message>
        <source>y</source>
        <comment>机器人全局位置y坐标</comment>
        <translation>机器人全局位置y坐标</translation>
    </message>
    <message>
        <source>heading</source>
        <comment>机器人绝对车体方向角</comment>
        <translation>机器人绝对车体方向角</translation>
    </message>
    <message>
        <source>last point passed</source>
        <comment>最后通过点ID</comment>
        <translation>最后通过点ID</translation>
    </message>
    <message>
        <source>last path passed</source>
        <comment>最后通过段ID</comment>
        <translation>最后通过段ID</translation>
    </message>
    <message>
        <source>sequence number of the last point</source>
        <comment>点序列号</comment>
        <translation>点序列号</translation>
    </message>
    <message>
        <source>running</source>
        <comment>运行状态信息</comment>
        <translation>运行状态信息</translation>
    </message>
    <message>
        <source>speed</source>
        <comment>线速度</comment>
        <translation>线速度</translation>
    </message>
    <message>
        <source>acceleration</source>
        <comment>线加速度</comment>
        <translation>线加速度</translation>
    </message>
    <message>
        <source>work mode</source>
        <comment>工作模式</comment>
        <translation>工作模式</translation>
    </message>
    <message>
        <source>standby</source>
        <comment>待机</comment>
        <translation>待机</translation>
    </message>
    <message>
        <source>semi-automatic</source>
        <comment>半自动</comment>
        <translation>半自动</translation>
    </message>
    <message>
        <source>teaching</source>
        <comment>示教</comment>
        <translation>示教</translation>
    </message>
    <message>
        <source>service (upgrading)</source>
        <comment>服务</comment>
        <translation>服务</translation>
    </message>
    <message>
        <source>maintenance</source>
        <comment>维修</comment>
        <translation>维修</translation>
    </message>
    <message>
        <source>AGV state</source>
        <comment>AGV状态</comment>
        <translation>AGV状态</translation>
    </message>
    <message>
        <source>running</source>
        <comment>运行</comment>
        <translation>运行</translation>
    </message>
    <message>
        <source>initialising (cannot run tasks)</source>
        <comment>初始化中</comment>
        <translation>初始化中</translation>
    </message>
    <message>
        <source>awaiting confirmation</source>
        <comment>人工确认</comment>
        <translation>人工确认</translation>
    </message>
    <message>
        <source>not initialised (ability set not configured)</source>
        <comment>未初始化</comment>
        <translation>未初始化</translation>
    </message>
    <message>
        <source>navigation failed</source>
        <comment>导航失败</comment>
        <translation>导航失败</translation>
    </message>
    <message>
        <source>ability set configured</source>
        <comment>能力集已配置</comment>
        <translation>能力集已配置</translation>
    </message>
    <message>
        <source>task</source>
        <comment>任务状态信息</comment>
        <translation>任务状态信息</translation>
    </message>
    <message>
        <source>0: no task</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>point count</source>
        <comment>点状态序列长度</comment>
        <translation>点状态序列长度</translation>
    </message>
    <message>
        <source>path count</source>
        <comment>段状态序列长度</comment>
        <translation>段状态序列长度</translation>
    </message>
    <message>
        <source>points to go</source>
        <comment>点状态序列</comment>
        <translation>点状态序列</translation>
    </message>
    <message>
        <source>received and not yet executed</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>id</source>
        <comment>ID</comment>
        <translation>ID</translation>
    </message>
    <message>
        <source>paths to go</source>
        <comment>段状态序列</comment>
        <translation>段状态序列</translation>
    </message>
    <message>
        <source>battery</source>
        <comment>电池状态信息</comment>
        <translation>电池状态信息</translation>
    </message>
    <message>
        <source>battery level</source>
        <comment>电量百分比</comment>
        <translation>电量百分比</translation>
    </message>
    <message>
        <source>the spec's example sends 0..1</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>voltage</source>
        <comment>电压</comment>
        <translation>电压</translation>
    </message>
    <message>
        <source>charging</source>
        <comment>充电情况</comment>
        <translation>充电情况</translation>
    </message>
    <message>
        <source>discharging</source>
        <comment>放电</comment>
        <translation>放电</translation>
    </message>
    <message>
        <source>charging</source>
        <comment>充电</comment>
        <translation>充电</translation>
    </message>
    <message>
        <source>full</source>
        <comment>充满电</comment>
        <translation>充满电</translation>
    </message>
    <message>
        <source>abnormal events</source>
        <comment>异常事件状态信息</comment>
        <translation>异常事件状态信息</translation>
    </message>
    <message>
        <source>event code</source>
        <comment>事件码</comment>
        <translation>事件码</translation>
    </message>
    <message>
        <source>level</source>
        <comment>异常等级</comment>
        <translation>异常等级</translation>
    </message>
    <message>
        <source>info</source>
        <comment>信息</comment>
        <translation>信息</translation>
    </message>
    <message>
        <source>warning</source>
        <comment>警告</comment>
        <translation>警告</translation>
    </message>
    <message>
        <source>error</source>
        <comment>错误</comment>
        <translation>错误</translation>
    </message>
    <message>
        <source>action states</source>
        <comment>动作状态</comment>
        <translation>动作状态</translation>
    </message>
    <message>
        <source>action id</source>
        <comment>动作id</comment>
        <translation>动作id</translation>
    </message>
    <message>
        <source>0: no data</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>state</source>
        <comment>动作状态</comment>
        <translation>动作状态</translation>
    </message>
    <message>
        <source>initialising</source>
        <comment>初始化中</comment>
        <translation>初始化中</translation>
    </message>
    <message>
        <source>running</source>
        <comment>执行中</comment>
        <translation>执行中</translation>
    </message>
    <message>
        <source>finished</source>
        <comment>完成</comment>
        <translation>完成</translation>
    </message>
    <message>
        <source>cancelled</source>
        <comment>取消</comment>
        <translation>取消</translation>
    </message>
    <message>
        <source>reported information</source>
        <comment>机器人上报需要处理的信息</comment>
        <translation>机器人上报需要处理的信息</translation>
    </message>
    <message>
        <source>content size</source>
        <comment>信息内容size</comment>
        <translation>信息内容size</translation>
    </message>
    <message>
        <source>message type</source>
        <comment>消息类型</comment>
        <translation>消息类型</translation>
    </message>
    <message>
        <source>content</source>
        <comment>信息内容</comment>
        <translation>信息内容</translation>
    </message>
    <message>
        <source>get load status</source>
        <comment>查询载货状态</comment>
        <translation>查询载货状态</translation>
    </message>
    <message>
        <source>load count</source>
        <comment>载货状态的数量</comment>
        <translation>载货状态的数量</translation>
    </message>
    <message>
        <source>loads</source>
        <comment>载货状态信息结构体</comment>
        <translation>载货状态信息结构体</translation>
    </message>
    <message>
        <source>load id</source>
        <comment>货物ID</comment>
        <translation>货物ID</translation>
    </message>
    <message>
        <source>filled where RFID is used</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>state</source>
        <comment>货物状态</comment>
        <translation>货物状态</translation>
    </message>
    <message>
        <source>empty</source>
        <comment>无货</comment>
        <translation>无货</translation>
    </message>
    <message>
        <source>loaded</source>
        <comment>有货</comment>
        <translation>有货</translation>
    </message>
    <message>
        <source>load type</source>
        <comment>货物类型</comment>
        <translation>货物类型</translation>
    </message>
    <message>
        <source>defined by the application</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>position index</source>
        <comment>货物的方位索引</comment>
        <translation>货物的方位索引</translation>
    </message>
    <message>
        <source>subscribe</source>
        <comment>下发订阅信令</comment>
        <translation>下发订阅信令</translation>
    </message>
    <message>
        <source>the controller pushes 0xAF/0xB0 at the interval for the duration</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>subscriptions</source>
        <comment>订阅的信令信息结构体</comment>
        <translation>订阅的信令信息结构体</translation>
    </message>
    <message>
        <source>command</source>
        <comment>命令码</comment>
        <translation>命令码</translation>
    </message>
    <message>
        <source>unused</source>
        <comment>不订阅</comment>
        <translation>不订阅</translation>
    </message>
    <message>
        <source>AGV status (0xAF)</source>
        <comment>AGV状态</comment>
        <translation>AGV状态</translation>
    </message>
    <message>
        <source>load status (0xB0)</source>
        <comment>载货状态</comment>
        <translation>载货状态</translation>
    </message>
    <message>
        <source>interval</source>
        <comment>上报间隔时间</comment>
        <translation>上报间隔时间</translation>
    </message>
    <message>
        <source>duration</source>
        <comment>上报持续时间</comment>
        <translation>上报持续时间</translation>
    </message>
    <message>
        <source>renew before it runs out</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>uuid</source>
        <comment>uuid</comment>
        <translation>uuid</translation>
    </message>
    <message>
        <source>echoed in the reply</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>result</source>
        <comment>errcode</comment>
        <translation>errcode</translation>
    </message>
    <message>
        <source>instant action</source>
        <comment>立即动作指令</comment>
        <translation>立即动作指令</translation>
    </message>
    <message>
        <source>set abilities</source>
        <comment>设置能力集指令</comment>
        <translation>设置能力集指令</translation>
    </message>
    <message>
        <source>ability count</source>
        <comment>指定能力数量</comment>
        <translation>指定能力数量</translation>
    </message>
    <message>
        <source>abilities</source>
        <comment>能力集合</comment>
        <translation>能力集合</translation>
    </message>
    <message>
        <source>ability</source>
        <comment>能力类型</comment>
        <translation>能力类型</translation>
    </message>
    <message>
        <source>caller-specified recognition adjustment</source>
        <comment>调用方指定识别调整</comment>
        <translation>调用方指定识别调整</translation>
    </message>
    <message>
        <source>nearby vehicles</source>
        <comment>避障车附近其他车辆信息下发</comment>
        <translation>避障车附近其他车辆信息下发</translation>
    </message>
    <message>
        <source>vehicle count</source>
        <comment>周围机器人数量</comment>
        <translation>周围机器人数量</translation>
    </message>
    <message>
        <source>vehicle outlines</source>
        <comment>周围n个的实时多边形</comment>
        <translation>周围n个的实时多边形</translation>
    </message>
    <message>
        <source>vertex count</source>
        <comment>多边形数量</comment>
        <translation>多边形数量</translation>
    </message>
    <message>
        <source>vertices</source>
        <comment>机器人实时占据的多边形</comment>
        <translation>机器人实时占据的多边形</translation>
    </message>
    <message>
        <source>counter-clockwise (boost::geometry polygon)</source>
        <comment></comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>query traffic-resource request</source>
        <comment>查询交通资源请求</comment>
        <translation>查询交通资源请求</translation>
    </message>
    <message>
        <source>request</source>
        <comment>请求</comment>
        <translation>请求</translation>
    </message>
    <message>
        <source>request to occupy</source>
        <comment>请求占用</comment>
        <translation>请求占用</translation>
    </message>
    <message>
        <source>path count</source>
        <comment>数量</comment>
        <translation>数量</translation>
    </message>
    <message>
        <source>paths</source>
        <comment>路径</comment>
        <translation>路径</translation>
    </message>
    <message>
        <source>path id</source>
        <comment>路径ID</comment>
        <translation>路径ID</translation>
    </message>
    <message>
        <source>path end point id</source>
        <comment>路径终点ID</comment>
        <translation>路径终点ID</translation>
    </message>
    <message>
        <source>notify occupation result</source>
        <comment>通知占用结果</comment>
        <translation>通知占用结果</translation>
    </message>
    <message>
        <source>result</source>
        <comment>结果</comment>
        <translation>结果</translation>
    </message>
</context>
</TS>
