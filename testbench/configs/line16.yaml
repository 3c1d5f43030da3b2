# 16 modules in a line for scale (docs/performance.md): each module's one
# Ethernet port on a 17-port switch (modules docked in a row, a switch in
# the chain's base; an assumption). Module 1 has the camera and streams
# frames to module 2; the others breathe and keep their tables, mostly in IDLE.
organism:
  name: line16
  seed: 1
  until: 2s

modules:
  - id: 1
    role: camera
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:01
    args: master=1 send_to=2 frames=0
    camera: {sensor: ov7670}
  - id: 2
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:02
  - id: 3
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:03
  - id: 4
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:04
  - id: 5
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:05
  - id: 6
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:06
  - id: 7
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:07
  - id: 8
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:08
  - id: 9
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:09
  - id: 10
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:0a
  - id: 11
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:0b
  - id: 12
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:0c
  - id: 13
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:0d
  - id: 14
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:0e
  - id: 15
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:0f
  - id: 16
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:45:10

switch:
  name: sw
  ports: 17

links:
  - {name: l1, between: [1, switch.0]}
  - {name: l2, between: [2, switch.1]}
  - {name: l3, between: [3, switch.2]}
  - {name: l4, between: [4, switch.3]}
  - {name: l5, between: [5, switch.4]}
  - {name: l6, between: [6, switch.5]}
  - {name: l7, between: [7, switch.6]}
  - {name: l8, between: [8, switch.7]}
  - {name: l9, between: [9, switch.8]}
  - {name: l10, between: [10, switch.9]}
  - {name: l11, between: [11, switch.10]}
  - {name: l12, between: [12, switch.11]}
  - {name: l13, between: [13, switch.12]}
  - {name: l14, between: [14, switch.13]}
  - {name: l15, between: [15, switch.14]}
  - {name: l16, between: [16, switch.15]}
