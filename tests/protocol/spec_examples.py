"""Every example packet printed in the UDP 2.0 spec (udp2-protocol.txt), as plain data.

`hex` is the example exactly as printed (only whitespace normalised) -- NOT corrected.
`spec_parse` is the spec's own parse listing ("报文解析"), copied label by label; a group
heading of the listing ("Point 1", "6. 路段 1") is prefixed to its items as "group / item".
`deviations` lists what is wrong with the example against the field tables, as
(short id, one-line explanation). The field table wins; docs/protocol-notes.md has the
byte-by-byte reasoning and the ruling kctool follows for each.

This module imports nothing from kctool; the test vectors are copied here on purpose.
"""

SPEC_EXAMPLES = [
    {
        "id": '4.1-request',
        "section": '4.1.2',
        "command": 0x00,
        "direction": 'request',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 00 00 00 '
            '10 01 00 00 51 52 5f 49 44 00 00 00 00 00 00 00 00 00 00 00 01 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00'
        ),
        "spec_parse": [],
        "deviations": [
        ],
    },
    {
        "id": '4.1-reply',
        "section": '4.1.2',
        "command": 0x00,
        "direction": 'reply',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 00 00 00 '
            '10 01 00 00'
        ),
        "spec_parse": [],
        "deviations": [
            ('reply-typed-as-request',
             "byte 0x11 (message type) is 0x00 = request; the 28 bytes are the request's header copied, a reply must carry 0x01"),
            ('length-mismatch',
             'data_length 10 01 = 0x0110 (272) but no data follows; the table defines no reply data, so data_length must be 0'),
        ],
    },
    {
        "id": '4.2-request',
        "section": '4.2.2',
        "command": 0x01,
        "direction": 'request',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 01 00 00 '
            '10 00 00 00 51 52 5f 49 44 00 00 00 00 00 00 00 00 00 00 00'
        ),
        "spec_parse": [
            ('变量名', '51 52 5f 49 44 00 00 00 00 00 00 00 00 00 00 00'),
        ],
        "deviations": [
        ],
    },
    {
        "id": '4.2-reply',
        "section": '4.2.2',
        "command": 0x01,
        "direction": 'reply',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 01 00 00 '
            '00 14 00 00 51 52 5f 49 44 00 00 00 00 00 00 00 00 00 00 00 01 00 00 00'
        ),
        "spec_parse": [
            ('变量名', '51 52 5f 49 44 00 00 00 00 00 00 00 00 00 00 00'),
            ('变量值', '01 00 00 00'),
        ],
        "deviations": [
            ('big-endian-length',
             'data_length written 00 14 (big-endian 20); little-endian it reads 0x1400'),
            ('short-value',
             'the value carries 4 bytes (01 00 00 00); the table says U8[256]'),
        ],
    },
    {
        "id": '4.3-request',
        "section": '4.3.2',
        "command": 0x02,
        "direction": 'request',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 02 00 00 '
            '38 00 00 00 02 00 00 00 01 00 00 00 49 73 43 61 72 72 79 00 00 00 00 00 '
            '00 00 00 00 01 00 00 00 00 00 01 00 51 52 5f 49 44 00 00 00 00 00 00 00 '
            '00 00 00 00 01 00 00 00 00 00 04 00'
        ),
        "spec_parse": [
            ('变量数量', '02'),
            ('预留', '00 00 00'),
            ('变量序列号', '01 00 00 00'),
            ('变量结构体 1 变量名', '49 73 43 61 72 72 79 00 00 00 00 00 00 00 00 00'),
            ('变量结构体 1 成员数量', '01 00 00 00'),
            ('变量结构体 1 成员 1 偏移', '00 00'),
            ('变量结构体 1 成员 1 长度', '01 00'),
            ('变量结构体 2 变量名', '51 52 5f 49 44 00 00 00 00 00 00 00 00 00 00 00'),
            ('变量结构体 2 成员数量', '01 00 00 00'),
            ('变量结构体 2 成员 1 偏移', '00 00'),
            ('变量结构体 2 成员 1 长度', '04 00'),
        ],
        "deviations": [
        ],
    },
    {
        "id": '4.3-reply',
        "section": '4.3.2',
        "command": 0x02,
        "direction": 'reply',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 02 00 00 '
            '00 10 00 00 01 00 00 00 10 00 00 00 00 00 00 00 01 00 00 00'
        ),
        "spec_parse": [
            ('变量序列号', '01 00 00 00'),
            ('应答数据总长度', '10 00'),
            ('预留', '00 00'),
            ('变量值', '00 00 00 00 01 00 00 00'),
        ],
        "deviations": [
            ('big-endian-length',
             'data_length written 00 10 (big-endian 16); little-endian it reads 0x1000'),
        ],
    },
    {
        "id": '4.4-request',
        "section": '4.4.2',
        "command": 0x03,
        "direction": 'request',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 03 00 00 '
            '3c 00 00 00 02 00 00 00 49 73 43 61 72 72 79 00 00 00 00 00 00 00 00 00 '
            '01 00 00 00 00 00 01 00 01 00 00 00 51 52 5f 49 44 00 00 00 00 00 00 00 '
            '00 00 00 00 01 00 00 00 00 00 04 00 01 00 00 00'
        ),
        "spec_parse": [
            ('变量数量', '02'),
            ('第 1 个变量的变量名', '49 73 43 61 72 72 79 00 00 00 00 00 00 00 00 00'),
            ('第 1 个变量的变量成员数量', '01 00 00 00'),
            ('第 1 个变量的第 1 个成员变量的偏移', '00 00'),
            ('第 1 个变量的第 1 个成员变量的长度', '01 00'),
            ('第 1 个变量的第 1 个成员变量值', '01 00 00 00'),
            ('第 2 个变量的变量名', '51 52 5f 49 44 00 00 00 00 00 00 00 00 00 00 00'),
            ('第 2 个变量的变量成员数量', '01 00 00 00'),
            ('第 2 个变量的第 1 个成员变量的偏移', '00 00'),
            ('第 2 个变量的第 1 个成员变量的长度', '04 00'),
            ('第 2 个变量的第 1 个成员值', '01 00 00 00'),
        ],
        "deviations": [
        ],
    },
    {
        "id": '5.1-request',
        "section": '5.1.2',
        "command": 0x11,
        "direction": 'request',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 11 00 00 '
            '04 00 00 00 01 00 00 00'
        ),
        "spec_parse": [
            ('手自动切换', '01'),
        ],
        "deviations": [
        ],
    },
    {
        "id": '5.2-request',
        "section": '5.2.2',
        "command": 0x14,
        "direction": 'request',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 14 00 00 '
            '18 00 00 00 00 00 00 00 00 00 28 40 00 00 00 00 00 00 28 40 00 00 00 00 '
            '00 00 f0 3f'
        ),
        "spec_parse": [
            ('机器人坐标 x', '00 00 00 00 00 00 28 40'),
            ('机器人坐标 y', '00 00 00 00 00 00 28 40'),
            ('机器人朝向角 A', '00 00 00 00 00 00 f0 3f'),
        ],
        "deviations": [
        ],
    },
    {
        "id": '5.3-reply',
        "section": '5.3.2',
        "command": 0x15,
        "direction": 'reply',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 01 01 00 00 10 15 00 00 00 '
            '50 00 00 21 7b 3f cd 97 c2 3e 40 6a 1d be c9 97 f9 30 c0 5e fb 71 57 33 '
            'b0 85 3f 00 00 00 40 31 d9 ee 3f 00 00 00 00 00 00 00 00 01 00 18 00 04 '
            '00 02 00 54 cc af db 2a 41 03 c0 96 58 92 89 6c 0a ed 3f 00 e2 55 11 3d '
            'cf a1 3f 04 00 00 00 00 00 00 00'
        ),
        "spec_parse": [
            ('机器人 x 坐标', '7b 3f cd 97 c2 3e 40 6a'),
            ('机器人 y 坐标', '1d be c9 97 f9 30 c0 5e'),
            ('机器人朝向角度', 'fb 71 57 33 b0 85 3f 00'),
            ('定位置信度', '00 00 40 31 d9 ee 3f 00'),
            ('总激光数量', '00 00'),
            ('有效激光数量', '00 00'),
            ('匹配到的有效激光数量', '00 00'),
            ('匹配到的反光柱数量', '00 01'),
            ('机器人所在路径点 ID', '00 18'),
            ('机器人所在路径 ID', '00 04'),
            ('机器人所在高级区域的避障分组编号', '00 02'),
            ('机器人里程计 x 坐标', '00 54 cc af db 2a 41 03'),
            ('机器人里程计 y 坐标', 'c0 96 58 92 89 6c 0a ed'),
            ('机器人里程计角度', '3f 00 e2 55 11 3d cf a1'),
            ('当前所在高级区域 ID', '04 00 00 00 00 00 00 00'),
        ],
        "deviations": [
            ('auth-code-15-bytes',
             'the auth code lacks its last byte 6f (only 15 bytes), so every later byte sits one offset early and the datagram is 107 bytes, not 28+80'),
            ('big-endian-length',
             'data_length written 00 50 (big-endian 80)'),
            ('parse-listing-misaligned',
             'the listing reads the data one byte late (from the as-printed 0x1C, x = 7b 3f .. 6a), so every value it shows is wrong'),
            ('parse-listing-missing-field',
             'the listing omits the U16 at 0x2C (first advanced-area id): 7 U16s listed where the table has 8'),
        ],
    },
    {
        "id": '5.4-request',
        "section": '5.4.2',
        "command": 0x16,
        "direction": 'request',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 16 00 00 '
            'b0 01 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 03 00 01 00 02 00 03 00 04 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00'
        ),
        "spec_parse": [
            ('操作', '00'),
            ('导航方式', '00'),
            ('是否指定导航路径', '00'),
            ('是否启用交通管理', '00'),
            ('路径点 ID', '00 00 00 00 00 00 00 00'),
            ('目标路径起点 ID', '00 00'),
            ('目标路径终点 ID', '00 00'),
            ('目标点坐标 x，单位 m', '00 00 00 00'),
            ('目标点坐标 y，单位 m', '00 00 00 00'),
            ('目标点坐标 theta，单位 rad', '00 00 00 00'),
            ('保留', '00 00'),
            ('指定路径的路径点数量', '03 00'),
            ('指定路径的所有路径点 ID，包括起点和终点', (
                '01 00 02 00 03 00 04 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00'
            )),
            ('保留', '00 00 00 00 00 00 00 00 00 00 00 00'),
            ('禁止通行路径的路径数量', '00'),
            ('保留', '00 00 00'),
            ('禁止通行路径', (
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00'
            )),
        ],
        "deviations": [
            ('count-mismatch',
             'path point count at 0x1E is 3 but 4 non-zero ids (1, 2, 3, 4) follow at 0x20'),
            ('inconsistent-flags',
             "'specify path' (0x02) is 0 and the point id (0x04) is empty, yet a path list is filled in; by the table the list is unused"),
        ],
    },
    {
        "id": '5.5-reply',
        "section": '5.5.2',
        "command": 0x17,
        "direction": 'reply',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 17 00 00 '
            '00 c0 00 00 00 00 00 00 00 00 00 00 56 4d 78 cd 97 c2 3e 40 b1 9c 68 c9 '
            '97 f9 30 c0 98 2d 2b 09 2e b0 85 3f 00 00 00 00 00 00 00 00 00 00 01 00 '
            '01 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 04 00 00 00 00 00 00 00 c6 6f af 72 '
            'f3 cf 73 40 00 00 c0 1c 26 2a 92 40 00 40 db 2f b2 28 18 41 01 00 01 00 '
            '00 00 00 00 30 35 39 30 64 30 62 66 2d 66 61 63 31 2d 34 33 31 35 2d 39 '
            '34 34 31 2d 66 32 65 37 36 63 32 66 65 36 62 38 00 00 00 00 00 00 00 00 '
            '00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 14 0f 7d 3f '
            '00 00 00 00'
        ),
        "spec_parse": [
            ('本体温度', '00 00 00 00 00 00 00 00'),
            ('位置的 X 坐标', '56 4d 78 cd 97 c2 3e 40'),
            ('位置的 Y 坐标', 'b1 9c 68 c9 97 f9 30 c0'),
            ('位置的朝向角度', '98 2d 2b 09 2e b0 85 3f'),
            ('电池电量', '00 00 00 00 00 00 00 00'),
            ('是否被阻挡', '00'),
            ('是否在充电', '00'),
            ('运行模式', '01'),
            ('地图载入状态', '00'),
            ('当前的目标点 id', '01 00 00 00'),
            ('前进速度', '00 00 00 00 00 00 00 00'),
            ('转弯速度', '00 00 00 00 00 00 00 00'),
            ('电池电压，充电为正，放电为负', '00 00 00 00 00 00 00 00'),
            ('电流，充电为正，放电为负', '00 00 00 00 00 00 00 00'),
            ('当前任务状态', '04'),
            ('当前定位方式', '00'),
            ('地图版本号', '00 00'),
            ('保留', '00 00 00 00'),
            ('累计行驶里程，单位 m', '04 00 00 00 00 00 00 00'),
            ('本次运行时间，单位 ms', 'c6 6f af 72 f3 cf 73 40'),
            ('累计运行时间，单位 ms', '00 00 c0 1c 26 2a 92 40'),
            ('机器人定位状态', '01'),
            ('交通管制', '00'),
            ('保留', '01 00'),
            ('地图数量', ''),
            ('当前地图名称', (
                '64 30 62 66 2d 66 61 63 31 2d 34 33 31 35 2d 39 34 34 31 2d 66 32 65 37 '
                '36 63 32 66 65 36 62 38 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 '
                '00 00 00 00 00 00 00 00 00 00 00 00 14 0f 7d 3f'
            )),
            ('置信度', '00 00 00 00'),
        ],
        "deviations": [
            ('big-endian-length',
             'data_length written 00 c0 (big-endian 192)'),
            ('trailing-bytes',
             '192 data bytes but the table ends at 0xBC (188): 4 zero bytes follow the confidence'),
            ('reserved-nonzero',
             'reserved U8[2] at 0x72 holds 01 00'),
            ('enum-unknown',
             'positioning mode at 0x51 is 0, which the table (1..6) does not define'),
            ('parse-listing-misaligned',
             'the listing re-reads 0x50..0x57 as mileage, skips 0x68..0x6F, leaves the map count blank, starts the map name at 0x7C and takes the confidence from the trailing bytes'),
        ],
    },
    {
        "id": '5.6-reply',
        "section": '5.6.2',
        "command": 0x1D,
        "direction": 'reply',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 1D 00 00 '
            '00 c0 00 00 04 00 00 00 01 00 00 00 00 00'
        ),
        "spec_parse": [
            ('状态', '04'),
            ('保留', '00 00 00'),
            ('目标点 ID', '01 00'),
            ('保留', '00 00'),
            ('已经过路径点 ID', '00 00 00 00'),
            ('未经过路径点 ID', '00 00 00 00'),
        ],
        "deviations": [
            ('wrong-length',
             "data_length 00 c0 (copied from 0x17) matches neither the 10 data bytes nor the table's 512, in either byte order"),
            ('truncated',
             "only 10 of the table's 512 data bytes: the two U16[126] arrays are cut to a single U16"),
            ('parse-listing-extra',
             'the listing shows 4 bytes for each array, the hex has 2 bytes for both together'),
        ],
    },
    {
        "id": '6.3-reply',
        "section": '6.3.2',
        "command": 0xF2,
        "direction": 'reply',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 f2 00 00 '
            '00 14 00 00 0a 00 08 07 0a 00 00 00 00 00 00 00 00 00 00 00 0a 00 00 00'
        ),
        "spec_parse": [
            ('1. 运行状态', '0a'),
            ('2. 其他状态', '00'),
            ('3. 小车车头方向角度', '08 07'),
            ('4. 最后一次读到的二维码 ID', '0a 00 00 00'),
            ('5. x 轴方向角度', '00 00 00 00'),
            ('6. y 轴方向角度', '00 00 00 00'),
            ('7. 等待结束中止的二维码 ID', '0a 00 00 00'),
        ],
        "deviations": [
            ('big-endian-length',
             'data_length written 00 14 (big-endian 20)'),
            ('parse-listing-label',
             "the listing calls 0x01 'other state' (table: wait-end stop) and 0x08/0x0C 'x/y angle' (table: distances in cm)"),
        ],
    },
    {
        "id": '6.4-request',
        "section": '6.4.2',
        "command": 0xF5,
        "direction": 'request',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 00 00 00 10 f5 00 00 '
            '30 00 00 00 02 00 00 00 00 00 00 00 00 00 00 00 01 00 01 00 0c 00 01 00 '
            '01 00 01 00 01 00 00 00 01 00 00 00 0e 00 02 00 01 00 01 00 01 00 00 00 '
            '01 00 00 00'
        ),
        "spec_parse": [
            ('1. 总任务段数量', '02 00'),
            ('2. 是否启用角度限制', '00'),
            ('3. 角度限制值', '00'),
            ('4. 本次任务段偏移', '01 00'),
            ('5. 本次任务段数量', '01 00'),
            ('6. 路段 1 / (1) 任务段终点二维码标签 ID', '0c 00'),
            ('6. 路段 1 / (2) 任务段 ID', '01 00'),
            ('6. 路段 1 / (3) 任务段起点到终点 X 方向距离', '01 00'),
            ('6. 路段 1 / (4) 任务段起点到终点 Y 方向距离', '01 00'),
            ('6. 路段 1 / (5) 任务段起点到终点车头方向角度值', '01 00'),
            ('6. 路段 1 / (6) 该任务路段运行线速度', '01 00'),
            ('6. 路段 1 / (7) 到该段终点后中止标志', '00'),
            ('6. 路段 1 / (8) 激光屏蔽使能', '00'),
            ('7. 路段 2 / (1) 任务段终点二维码标签 ID', '0e 00'),
            ('7. 路段 2 / (2) 任务段 ID', '02 00'),
            ('7. 路段 2 / (3) 任务段起点到终点 X 方向距离', '01 00'),
            ('7. 路段 2 / (4) 任务段起点到终点 Y 方向距离', '01 00'),
            ('7. 路段 2 / (5) 任务段起点到终点车头方向角度值', '01 00'),
            ('7. 路段 2 / (6) 该任务路段运行线速度', '01 00'),
            ('7. 路段 2 / (7) 到该段终点后中止标志', '00'),
            ('7. 路段 2 / (8) 激光屏蔽使能', '00'),
        ],
        "deviations": [
            ('count-mismatch',
             'this-batch segment count at 0x0E is 1 but two 16-byte Landmarks follow (data_length 0x30 covers both)'),
            ('batch-offset',
             "this-batch offset at 0x0C is 1; the table's batches start at 0, 30, 60 ... (the reply example answers 0x84 offset mismatch)"),
            ('parse-listing-order',
             'the listing gives heading, speed, stop flag, laser; the table has heading 0x08, stop 0x0A, laser 0x0B, speed 0x0C, and omits 0x0E rotation limit'),
        ],
    },
    {
        "id": '6.4-reply',
        "section": '6.4.2',
        "command": 0xF5,
        "direction": 'reply',
        "hex": (
            '89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 f5 84 00 '
            '00 10 00 00 02 00 00 00 00 00 00 00 00 00 00 00 01 00 01 00'
        ),
        "spec_parse": [],
        "deviations": [
            ('big-endian-length',
             'data_length written 00 10 (big-endian 16)'),
            ('trailing-bytes',
             "the table's reply is 12 bytes; the example carries 16: 01 00 01 00 (the request's offset and count) follow"),
        ],
    },
    {
        "id": '8.1-request',
        "section": '8.1.2',
        "command": 0xAE,
        "direction": 'request',
        "hex": None,
        "spec_parse": [
            ('订单 ID', '03 00 00 00'),
            ('任务 KEY', '02 00 00 00'),
            ('点信息结构体数组中结构体个数', '02'),
            ('边信息结构体数组中结构体个数', '01'),
            ('导航方式', '00'),
            ('Point 1 / 6.1 序列号', '01 00 00 00'),
            ('Point 1 / 6.2 点 ID', '01 00 00 00'),
            ('Point 1 / 6.3 指定角度时路径点的车头角度', '00 00 00 00'),
            ('Point 1 / 6.4 是否指定路径点角度', '00'),
            ('Point 1 / 6.5 动作结构体数组结构体个数', '00'),
            ('Point 2 / 7.1 序列号', '01 00 00 00'),
            ('Point 2 / 7.2 点 ID', '02 00 00 00'),
            ('Point 2 / 7.3 指定角度时路径点的车头角度', '00 00 00 00'),
            ('Point 2 / 7.4 是否指定路径点角度', '00'),
            ('Point 2 / 7.5 动作结构体数组结构体个数', '00'),
            ('Path / 8.1 序列号', '01 00 00 00'),
            ('Path / 8.2 段 ID', '04 00 00 00'),
            ('Path / 8.3 agv 固定角', '00 00 00 00'),
            ('Path / 8.4 是否固定角度', '00'),
            ('Path / 8.5 行驶姿态', '00'),
            ('Path / 8.6 动作结构体数组结构体个数', '00'),
            ('Path / 8.7 指定的目标最大速度', '00 00 80 3f'),
            ('Path / 8.8 指定的目标最大角速度', '00 00 80 3f'),
        ],
        "deviations": [
            ('hex-missing',
             'the spec prints no bytes, only the parse listing'),
            ('duplicate-sequence',
             'both points and the path all carry sequence number 1; the sequence number is meant to tell elements apart (the later edition numbers points 0, 2, 4 ... and paths 1, 3, 5 ...)'),
        ],
    },
    {
        "id": '8.2-reply',
        "section": '8.2.2',
        "command": 0xAF,
        "direction": 'reply',
        "hex": None,
        "spec_parse": [
            ('1.异常事件状态信息长度', '01'),
            ('2.动作状态长度', '00'),
            ('3.上报信息数量', '00'),
            ('4.LocationStatusInfo 参数 / 4.1 机器人全局位置 x 坐标', 'c8 6b f8 41'),
            ('4.LocationStatusInfo 参数 / 4.2 机器人全局位置 y 坐标', 'b0 32 84 c1'),
            ('4.LocationStatusInfo 参数 / 4.3 机器人绝对车体方向角', '4d ab 3a bc'),
            ('4.LocationStatusInfo 参数 / 4.4 最后通过点 ID', '02 00 00 00'),
            ('4.LocationStatusInfo 参数 / 4.5 最后通过段 ID', '04 00 00 00'),
            ('4.LocationStatusInfo 参数 / 4.6 点序列号', '00 00 00 00'),
            ('5.RunningStatusInfo 参数 / 5.1 线速度', '00 00 00 00'),
            ('5.RunningStatusInfo 参数 / 5.2 加速度', '00 00 00 00'),
            ('5.RunningStatusInfo 参数 / 5.3 角速度', '00 00 00 00'),
            ('5.RunningStatusInfo 参数 / 5.4 工作模式', '01'),
            ('5.RunningStatusInfo 参数 / 5.5AGV 状态', '00'),
            ('6.TaskStatusInfo 参数 / 6.1 订单 ID', '00 00 00 00'),
            ('6.TaskStatusInfo 参数 / 6.2 任务 KEY', '00 00 00 00'),
            ('6.TaskStatusInfo 参数 / 6.3 点状态序列长度', '00'),
            ('6.TaskStatusInfo 参数 / 6.4 段状态序列长度', '00'),
            ('7.BatteryStatusInfo 参数 / 7.1 电量百分比', '5c 8f a2 3e'),
            ('7.BatteryStatusInfo 参数 / 7.2 电压', '00 00 40 42'),
            ('7.BatteryStatusInfo 参数 / 7.3 电流', '00 00 c0 bf'),
            ('7.BatteryStatusInfo 参数 / 7.4 充电情况', '00'),
            ('8.AbnormalEventStatusInfo 参数 / 8.1 事件码', '0a 01'),
            ('8.AbnormalEventStatusInfo 参数 / 8.2 异常等级', '02 00'),
        ],
        "deviations": [
            ('hex-missing',
             'the spec prints no bytes, only the parse listing'),
        ],
    },
]

BY_ID = {example["id"]: example for example in SPEC_EXAMPLES}


def example_bytes(example_id: str) -> bytes:
    """The example's bytes exactly as printed (raises for the hex=None examples)."""
    text = BY_ID[example_id]["hex"]
    if text is None:
        raise ValueError(f"{example_id} has no bytes in the spec")
    return bytes.fromhex(text)
