# The first drive of a laser-navigated vehicle on its site: the routine every commissioning
# starts with. Run it against the simulator first:
#   kctool sim &            (another terminal)
#   kctool run first-drive.yaml --junit first-drive.xml --report first-drive.html
# On a real vehicle give --host (and --arm: the steps move the vehicle).
checklist: First drive
description: manual → relocate → localised → confirm → automatic → navigate → completed
vehicle: laser AGV
variables:
  start_x: 5.0          # where the vehicle stands (map metres); the demo warehouse's point 1
  start_y: 0.0
  start_angle: 0.0
  target: "2"           # the point to drive to (text, as 0x16 carries it)
steps:
  - name: Read the run status
    send: run_status
    expect:
      map_load_state: 0             # map loaded
      battery: {gt: 0.2}
  - name: Switch to manual
    send: switch_mode
    set: {mode: manual}
    expect: {exec: 0x00}
  - name: Relocate to the start point
    send: relocate
    set: {x: "${start_x}", y: "${start_y}", angle: "${start_angle}"}
  - name: Wait until localised
    poll: run_status
    every: 0.2
    timeout: 15
    until:
      localisation_state: {in: [1, 3]}
  - name: Confirm the position
    send: confirm_position
  - name: Switch to automatic
    send: switch_mode
    set: {mode: automatic}
  - name: Navigate to the target point
    send: navigate
    set: {operation: 0, mode: 0, point_id: "${target}"}
  - name: Wait until the task is completed
    poll: nav_status
    every: 0.5
    timeout: 120
    until:
      status: 4
  - name: The vehicle stands at the target
    prompt: Is the vehicle standing at point ${target}, where the map shows it, and did it drive smoothly?
  - name: Check the position at the target
    send: run_status
    expect:
      task_status: 4
      target_id: "${target}"
    save: {final_x: x, final_y: y}
