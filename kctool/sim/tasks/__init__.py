"""What the vehicle is doing: one module per kind of navigation task (laser 0x16, QR
0xF1/F5/F6/F7, magnetic 0xE0, dispatch orders 0xAE), all driving through `base.DriveTask`."""
