# The thesis' 4-module organism of Ch. 8 (figures.md §1-2): four BF537
# modules joined by 100 Mbit/s Ethernet, module 1 the master with the OV7670
# camera, MACs 3A:15:02:56:44:41 to :44 as Ch. 8 gives them. The thesis does
# not say how the four boards were cabled; each has one Ethernet port, so
# they meet at a small store-and-forward switch (an assumption,
# docs/config.md).
#
# Until the scenario firmware exists every module runs organism_node
# (firmware/apps/organism_node): discovery by breathing frames, then module 1
# captures QVGA YUV 4:2:2 frames and sends each whole frame to module 2 as
# one message.
organism:
  name: organism4
  seed: 1
  until: 3s

modules:
  - id: 1
    role: camera
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:41
    args: master=1 send_to=2 frames=0
    camera: {sensor: ov7670}
  - id: 2
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:42
  - id: 3
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:43
  - id: 4
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:44

switch:
  name: sw
  ports: 5

links:
  - {name: l1, between: [1, switch.0], rate: 100Mbit/s, propagation: 10ns}
  - {name: l2, between: [2, switch.1], rate: 100Mbit/s, propagation: 10ns}
  - {name: l3, between: [3, switch.2], rate: 100Mbit/s, propagation: 10ns}
  - {name: l4, between: [4, switch.3], rate: 100Mbit/s, propagation: 10ns}

outputs:
  window: 100ms
