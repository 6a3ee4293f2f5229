# Read and write controller variables and read them back (0x01, 0x00, 0x03, 0x02).
# The names are those of the simulator's table (kctool/resources/sim/variables.json); give a
# site's own with --var name=… or a site profile.
checklist: Variables read/write check
description: read a variable, write a new value, read it back, write several, read several
variables:
  var: Counter
  value: 42
steps:
  - name: Read ${var}
    send: read_variable
    set: {name: "${var}"}
    expect: {exec: 0x00, name: "${var}"}
    save: {before: value}
  - name: Write ${var} = ${value}
    send: write_variables
    set:
      variables:
        - {name: "${var}", members: [{offset: 0, length: 4, value: "${value}"}]}
  - name: Read ${var} back
    send: read_variables
    set:
      value_id: 7
      variables:
        - {name: "${var}", members: [{offset: 0, length: 4}]}
    expect:
      value_id: 7
      members[0].value: "${value}"
  - name: Write QR_ID = 42 (one variable, raw little-endian bytes)
    send: write_variable
    set: {name: QR_ID, value: "2a 00 00 00"}
  - name: Read QR_ID back
    send: read_variable
    set: {name: QR_ID}
    expect:
      value: "2a 00 00 00"
