# Upload a saved QR task (qr-task.json beside this file), start it and check it completes.
checklist: QR task upload and status
description: 0xF5 upload in packets, 0xF0 start, 0xF2 status until completed
vehicle: QR-code AGV
steps:
  - name: Switch to automatic
    send: switch_mode
    set: {mode: automatic}
  - name: The vehicle is idle in automatic mode
    send: run_status
    expect: {mode: 1, task_status: {in: [0, 4]}}
  - name: Upload the QR task
    task: qr-task.json
  - name: Start the task
    send: qr_control
    set: {control: 3}
  - name: Poll the QR status until the task is completed
    poll: qr_status
    every: 0.5
    timeout: 120
    until:
      run_status: 0               # idle / task completed
      last_tag_id: 1003           # at the task's last tag
